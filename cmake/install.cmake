# cmake --install: the compiler, the runtime library and its headers, and a CMake package, so that
# find_package(worldc CONFIG REQUIRED) gives worldc::runtime and worldc_add_world. Layout under the
# prefix:
#   bin/worldc                     the launcher (runs share/worldc/worldc)
#   share/worldc/                  the compiler (compiler/, templates/, dsl/world.lark, worldc) and the
#                                  runtime's sources, which `worldc run` and `worldc fmu` compile
#   include/worldc/, lib/libworldc_runtime.a
#   lib/cmake/worldc/              worldcConfig.cmake, its version, the exported target, worldc.cmake
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(WORLDC_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/worldc)
set(WORLDC_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/worldc)

install(TARGETS worldc_runtime EXPORT worldcTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY runtime/include/worldc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT worldcTargets NAMESPACE worldc:: DESTINATION ${WORLDC_INSTALL_CMAKEDIR})

install(PROGRAMS worldc DESTINATION ${WORLDC_INSTALL_DATADIR})
install(DIRECTORY compiler DESTINATION ${WORLDC_INSTALL_DATADIR}
        FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
install(DIRECTORY templates DESTINATION ${WORLDC_INSTALL_DATADIR})
install(FILES dsl/world.lark DESTINATION ${WORLDC_INSTALL_DATADIR}/dsl)
install(DIRECTORY runtime/include runtime/src runtime/fmi2 DESTINATION ${WORLDC_INSTALL_DATADIR}/runtime)
install(DIRECTORY cmake/toolchains DESTINATION ${WORLDC_INSTALL_DATADIR}/cmake)  # examples for cross builds

# bin/worldc finds share/worldc relative to itself: the prefix can move.
file(RELATIVE_PATH bin_to_data /${CMAKE_INSTALL_BINDIR} /${WORLDC_INSTALL_DATADIR})
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/install/worldc
  CONTENT "#!/bin/sh\n# worldc, installed: the launcher in ${WORLDC_INSTALL_DATADIR} (cmake/install.cmake).\nexec \"$(dirname \"$0\")/${bin_to_data}/worldc\" \"$@\"\n")
install(PROGRAMS ${CMAKE_CURRENT_BINARY_DIR}/install/worldc DESTINATION ${CMAKE_INSTALL_BINDIR})

configure_package_config_file(cmake/worldcConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/install/worldcConfig.cmake
  INSTALL_DESTINATION ${WORLDC_INSTALL_CMAKEDIR} PATH_VARS WORLDC_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/install/worldcConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/install/worldcConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/install/worldcConfigVersion.cmake
              cmake/worldc.cmake
        DESTINATION ${WORLDC_INSTALL_CMAKEDIR})

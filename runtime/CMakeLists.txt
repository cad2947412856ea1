# The worldc runtime: a small C++98 library on Eigen 3.4 that generated worlds link against. Its usage
# requirements (its headers, Eigen's as system headers) travel with the target, worldc::runtime, in
# the build tree and once installed (worldcTargets.cmake).
include(GNUInstallDirs)
file(GLOB WORLDC_RUNTIME_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(worldc_runtime STATIC ${WORLDC_RUNTIME_SOURCES})
add_library(worldc::runtime ALIAS worldc_runtime)
set_target_properties(worldc_runtime PROPERTIES EXPORT_NAME runtime POSITION_INDEPENDENT_CODE ON)
target_include_directories(worldc_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# An imported target's include folders are system folders to its users: Eigen's own headers are not
# -pedantic clean in C++98; ours must be.
target_link_libraries(worldc_runtime PUBLIC Eigen3::Eigen)
worldc_strict_cxx98(worldc_runtime)

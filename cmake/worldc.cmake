# worldc's CMake functions. Three ways to have them:
#
#   add_subdirectory(path/to/worldc)              worldc in your tree (only the runtime is built unless
#                                                 worldc is the top-level project)
#   find_package(worldc CONFIG REQUIRED)          an installed worldc (cmake --install)
#   include(path/to/worldc/cmake/worldc.cmake)    this file alone: it adds the runtime itself
#
# worldc_add_world(TARGET WORLD file.world [SOURCES N])
#
# Generates TARGET's C++98 code from a .world file at build time, into
# ${CMAKE_CURRENT_BINARY_DIR}/worldc/NAME/, and defines TARGET, a static library to link against; its
# include directory holds NAME.hpp, and it links worldc::runtime (the runtime's headers and Eigen's
# travel with it). The code is regenerated when the .world file, a template, the grammar, the compiler,
# or a file the .world names (a wind grid, through a depfile) changes, and only then: worldc leaves
# unchanged files untouched and touches a stamp, which is what the build compares. Generated code is
# compiled as C++98 with the strict flags (worldc_strict_cxx98), whatever the user's standard is.
# SOURCES N (default 1) spreads the definitions over N source files, which a parallel build compiles
# at once: for worlds of thousands of frames.
include_guard(GLOBAL)

# WORLDC_ROOT: the folder of the launcher `worldc`, the compiler, the templates, the grammar and the
# runtime's sources: the source tree, or share/worldc once installed (worldcConfig.cmake sets it).
if(NOT WORLDC_ROOT)
  get_filename_component(WORLDC_ROOT ${CMAKE_CURRENT_LIST_DIR}/.. ABSOLUTE)
endif()
set(WORLDC_ROOT ${WORLDC_ROOT} CACHE INTERNAL "worldc's launcher, compiler, templates and runtime sources")

# The flags every runtime and generated translation unit must pass (the C++98 promise): a cache
# entry, so that worldc_add_world sees it from any folder of the user's project.
set(WORLDC_STRICT_FLAGS -pedantic -Wall -Wextra -Werror CACHE INTERNAL "worldc's strict warning flags")

# worldc_strict_cxx98(TARGET): TARGET compiles as C++98 with the strict flags, whatever standard the
# project around it sets (CMAKE_CXX_STANDARD would otherwise come after a plain -std=c++98).
function(worldc_strict_cxx98 target)
  set_target_properties(${target} PROPERTIES CXX_STANDARD 98 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  target_compile_options(${target} PRIVATE ${WORLDC_STRICT_FLAGS})
endfunction()

if(NOT TARGET worldc::runtime)  # this file alone: the runtime from the source tree
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
  add_subdirectory(${WORLDC_ROOT}/runtime ${CMAKE_BINARY_DIR}/worldc-runtime)
endif()

function(worldc_add_world target)
  cmake_parse_arguments(ARG "" "WORLD;SOURCES" "" ${ARGN})
  if(NOT ARG_WORLD)
    message(FATAL_ERROR "worldc_add_world(${target}): WORLD file.world is required")
  endif()
  if(NOT ARG_SOURCES)
    set(ARG_SOURCES 1)
  endif()
  if(NOT ARG_SOURCES MATCHES "^[1-9][0-9]*$")
    message(FATAL_ERROR "worldc_add_world(${target}): SOURCES must be a whole number from 1, got '${ARG_SOURCES}'")
  endif()
  get_filename_component(world ${ARG_WORLD} ABSOLUTE)
  get_filename_component(name ${world} NAME_WE)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/worldc/${name})
  # worldc build --sources N writes NAME.cpp, NAME_2.cpp, ..., NAME_N.cpp (compiled in parallel).
  set(sources ${out}/${name}.cpp)
  if(ARG_SOURCES GREATER 1)
    foreach(k RANGE 2 ${ARG_SOURCES})
      list(APPEND sources ${out}/${name}_${k}.cpp)
    endforeach()
  endif()
  file(GLOB_RECURSE compiler_files CONFIGURE_DEPENDS ${WORLDC_ROOT}/compiler/*.py)
  file(GLOB template_files CONFIGURE_DEPENDS ${WORLDC_ROOT}/templates/*.j2)
  # The stamp is the rule's output: the generated files are byproducts, whose times stay old when
  # their bytes do not change (so a touch of the .world recompiles nothing, and runs worldc once).
  set(stamp ${out}/${name}.stamp)
  add_custom_command(
    OUTPUT ${stamp}
    BYPRODUCTS ${out}/${name}.hpp ${sources}
    COMMAND ${WORLDC_ROOT}/worldc build ${world} -o ${out} --depfile ${out}/${name}.d --stamp ${stamp}
            --expect-name ${name} --sources ${ARG_SOURCES}
    DEPENDS ${world} ${compiler_files} ${template_files} ${WORLDC_ROOT}/dsl/world.lark
    DEPFILE ${out}/${name}.d
    COMMENT "worldc: generating ${name} from ${ARG_WORLD}"
    VERBATIM)
  add_library(${target} STATIC ${sources} ${out}/${name}.hpp ${stamp})
  target_include_directories(${target} PUBLIC ${out})
  target_link_libraries(${target} PUBLIC worldc::runtime)
  worldc_strict_cxx98(${target})
endfunction()

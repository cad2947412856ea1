# worldc_add_world(TARGET WORLD file.world [SOURCES N])
#
# Generates TARGET's C++98 code from a .world file at build time, into
# ${CMAKE_CURRENT_BINARY_DIR}/worldc/NAME/, and defines TARGET, a static library to link against; its
# include directory holds NAME.hpp. The code is regenerated when the .world file, a template, the
# grammar, the compiler, or a file the .world names (a wind grid, through a depfile) changes. Generated code is compiled as C++98 with the strict flags.
# SOURCES N (default 1) spreads the definitions over N source files, which a parallel build compiles
# at once: for worlds of thousands of frames.
set(WORLDC_ROOT ${CMAKE_CURRENT_LIST_DIR}/.. CACHE INTERNAL "")
get_filename_component(WORLDC_ROOT ${WORLDC_ROOT} ABSOLUTE)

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
  add_custom_command(
    OUTPUT ${out}/${name}.hpp ${sources}
    COMMAND ${WORLDC_ROOT}/worldc build ${world} -o ${out} --depfile ${out}/${name}.d --expect-name ${name}
            --sources ${ARG_SOURCES}
    DEPENDS ${world} ${compiler_files} ${template_files} ${WORLDC_ROOT}/dsl/world.lark
    DEPFILE ${out}/${name}.d
    COMMENT "worldc: generating ${name} from ${ARG_WORLD}"
    VERBATIM)
  add_library(${target} STATIC ${sources} ${out}/${name}.hpp)
  target_include_directories(${target} PUBLIC ${out})
  target_link_libraries(${target} PUBLIC worldc_runtime)
  target_compile_options(${target} PRIVATE -std=c++98 ${WORLDC_STRICT_FLAGS})
endfunction()

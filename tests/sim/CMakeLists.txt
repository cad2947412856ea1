# The refueling simulation (examples/refueling_sim.cpp, examples/README-simulation.md), on the
# refueling world of tests/generated: the examples' refueling_sim when the examples are built (the
# same sources on the same world library, not compiled again), else a copy built here (a build with
# -DWORLDC_BUILD_EXAMPLES=OFF). check_sim.py runs it with its
# defaults into a temporary folder and checks the numbers of summary.txt and history.csv and the PNGs
# of examples/plot_refueling.py; and checks its command line.
set(sim_sources ${PROJECT_SOURCE_DIR}/examples)
if(TARGET refueling_sim)
  add_executable(sim_refueling ALIAS refueling_sim)
else()
  add_executable(sim_refueling
    ${sim_sources}/refueling_sim.cpp
    ${sim_sources}/sim/models.cpp
    ${sim_sources}/sim/parameters.cpp)
  target_link_libraries(sim_refueling PRIVATE generated_refueling)
  worldc_strict_cxx98(sim_refueling)
endif()
# The simulation and its world at the build type's -Og, like the other targets: at -O2 their compile
# under the sanitizers costs 16 core-s more, and saves about 5 in the simulation's, the campaign's and
# the generated world's tests (docs/test-time.md). Optimised code is tested by worldc run, the FMU and
# cross.refueling, and examples/demo.sh builds the simulation in Release.

add_test(NAME sim.refueling_default_run
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_sim.py run $<TARGET_FILE:sim_refueling>
          ${sim_sources}/plot_refueling.py)
add_test(NAME sim.refueling_command_line
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_sim.py command-line $<TARGET_FILE:sim_refueling>
          ${sim_sources}/refueling.scenario)
set_tests_properties(sim.refueling_default_run sim.refueling_command_line PROPERTIES TIMEOUT 120)

# The ILS approach of the sensor example (examples/approach_sim.cpp, examples/README-approach.md):
# the examples' approach_sim when they are built, else a copy on the world compiled here.
# check_approach.py runs it into a temporary folder and checks its readings against references of its
# own from the truth columns (numpy), the convergence, the command line and the PNGs of
# examples/plot_approach.py.
if(TARGET approach_sim)
  add_executable(sim_approach ALIAS approach_sim)
else()
  worldc_add_world(sim_approach_world WORLD ${sim_sources}/approach.world)
  add_executable(sim_approach ${sim_sources}/approach_sim.cpp)
  target_link_libraries(sim_approach PRIVATE sim_approach_world)
  worldc_strict_cxx98(sim_approach)
endif()
add_test(NAME sim.approach
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_approach.py run $<TARGET_FILE:sim_approach>
          ${sim_sources}/plot_approach.py ${sim_sources}/approach.terrain)
set_tests_properties(sim.approach PROPERTIES TIMEOUT 60)

# No heap allocation per step: the number of heap calls of a run (counted by count_malloc, loaded with
# LD_PRELOAD) does not depend on its number of steps. Under AddressSanitizer its library must be loaded
# first, and count_malloc counts through its allocator's hook.
add_library(sim_count_malloc MODULE count_malloc.cpp)
set_target_properties(sim_count_malloc PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(sim_count_malloc PRIVATE -Wall -Wextra -Werror)
target_link_libraries(sim_count_malloc PRIVATE ${CMAKE_DL_LIBS})
set(preload $<TARGET_FILE:sim_count_malloc>)
if(WORLDC_SANITIZE MATCHES "address")
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE asan_library OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(preload "${asan_library}:${preload}")
endif()
add_test(NAME sim.refueling_no_heap_per_step
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_sim.py heap $<TARGET_FILE:sim_refueling> ${preload})
set_tests_properties(sim.refueling_no_heap_per_step PROPERTIES TIMEOUT 60)
add_test(NAME sim.approach_no_heap_per_step
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_approach.py heap $<TARGET_FILE:sim_approach> ${preload})
set_tests_properties(sim.approach_no_heap_per_step PROPERTIES TIMEOUT 60)

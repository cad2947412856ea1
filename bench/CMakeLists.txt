# The benchmarks (WORLDC_BUILD_BENCH=ON): Google Benchmark executables, not registered with ctest.
# bench/run.sh configures build/bench as Release with -O2 (CMAKE_CXX_FLAGS_RELEASE="-O2 -DNDEBUG"),
# so that the runtime, the generated world and the benchmark code all get the same flags.
find_package(benchmark REQUIRED)
find_package(orocos_kdl REQUIRED)
# Debian's tf2 (ROS 1, 0.7) ships a catkin-generated tf2Config.cmake whose dependencies need catkin,
# which Debian does not package: find the headers and libraries directly.
find_path(TF2_INCLUDE_DIR tf2/buffer_core.h REQUIRED)
find_library(TF2_LIBRARY tf2 REQUIRED)
find_library(ROSTIME_LIBRARY rostime REQUIRED)
find_library(CONSOLE_BRIDGE_LIBRARY console_bridge REQUIRED)
set(tf2_INCLUDE_DIRS ${TF2_INCLUDE_DIR})
set(tf2_LIBRARIES ${TF2_LIBRARY} ${ROSTIME_LIBRARY} ${CONSOLE_BRIDGE_LIBRARY})

if(NOT CMAKE_BUILD_TYPE STREQUAL "Release" OR NOT CMAKE_CXX_FLAGS_RELEASE MATCHES "-O2")
  message(WARNING "bench: configure with -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE='-O2 -DNDEBUG' "
                  "(bench/run.sh does) for the published numbers")
endif()

# The pose part of the refueling example (bench/worlds/refueling.world: see its header).
worldc_add_world(bench_refueling_world WORLD ${CMAKE_CURRENT_SOURCE_DIR}/worlds/refueling.world)

set(bench_sources refueling_bench.cpp alloc_count.cpp)
set(bench_generated ${CMAKE_CURRENT_BINARY_DIR}/worldc/refueling/refueling.cpp)

function(bench_executable target)
  set_target_properties(${target} PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  target_include_directories(${target} SYSTEM PRIVATE ${tf2_INCLUDE_DIRS} ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(${target} PRIVATE benchmark::benchmark ${tf2_LIBRARIES} ${orocos_kdl_LIBRARIES})
endfunction()

# As a user builds it: the generated library and the runtime library, linked (no LTO).
add_executable(refueling_bench ${bench_sources})
target_link_libraries(refueling_bench PRIVATE bench_refueling_world)
bench_executable(refueling_bench)

# An experiment, not a way worldc is meant to be built: the same sources with link-time optimization,
# the runtime's and the generated code's sources compiled into the executable, so that the compiler
# may inline Transform products and the runtime math across translation units. Shows how much of the
# gap to hand-written code is call overhead.
file(GLOB bench_runtime_sources CONFIGURE_DEPENDS ${WORLDC_ROOT}/runtime/src/*.cpp)
add_executable(refueling_bench_lto ${bench_sources} ${bench_generated} ${bench_runtime_sources})
add_dependencies(refueling_bench_lto bench_refueling_world)
target_include_directories(refueling_bench_lto PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/worldc/refueling
                           ${WORLDC_ROOT}/runtime/include)
target_include_directories(refueling_bench_lto SYSTEM PRIVATE ${EIGEN3_INCLUDE_DIR})
target_compile_options(refueling_bench_lto PRIVATE -flto=auto)
target_link_options(refueling_bench_lto PRIVATE -flto=auto)
bench_executable(refueling_bench_lto)

# Wind queries against the number of fields, and lifting-line steps against the number of stations.
set(wind_worlds)
foreach(n 1 2 4 8)
  worldc_add_world(bench_wind_fields_${n} WORLD ${CMAKE_CURRENT_SOURCE_DIR}/worlds/wind_fields_${n}.world)
  list(APPEND wind_worlds bench_wind_fields_${n})
endforeach()
add_executable(wind_aero_bench wind_aero_bench.cpp alloc_count.cpp)
target_link_libraries(wind_aero_bench PRIVATE ${wind_worlds})
bench_executable(wind_aero_bench)

# One wind field's value at a point: built in, written by a user, and the downburst (issue 15).
add_executable(wind_fields_bench wind_fields_bench.cpp)
target_include_directories(wind_fields_bench PRIVATE ${WORLDC_ROOT}/examples)
target_link_libraries(wind_fields_bench PRIVATE worldc::runtime)
bench_executable(wind_fields_bench)

# The spatial turbulence field: its costs (Google Benchmark), and the program that writes the
# statistics of docs/turbulence-field.md (not run by CI: bench/turbulence_field_report).
add_executable(turbulence_field_bench turbulence_field_bench.cpp)
target_link_libraries(turbulence_field_bench PRIVATE worldc_runtime)
bench_executable(turbulence_field_bench)
add_executable(turbulence_field_report turbulence_field_report.cpp)
set_target_properties(turbulence_field_report PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_include_directories(turbulence_field_report PRIVATE ${WORLDC_ROOT}/tests/wind)
target_link_libraries(turbulence_field_report PRIVATE worldc_runtime)

# The tanker's wake along its path (worldc::wind::VortexWake): at() over a lifting line's points and
# shed() at 1 kHz, against the history's length. Numbers: docs/vortex-wake.md.
add_executable(vortex_wake_bench vortex_wake_bench.cpp)
target_link_libraries(vortex_wake_bench PRIVATE worldc_runtime)
bench_executable(vortex_wake_bench)

# A delayed query's history (worldc/history.hpp): a step's record and a read, against its length.
# Numbers: docs/performance.md.
add_executable(history_bench history_bench.cpp)
target_link_libraries(history_bench PRIVATE worldc_runtime)
bench_executable(history_bench)

# Sensors (issue 17). The runtime classes' methods, one executable per class (each file has its own
# BENCHMARK_MAIN): numbers in docs/sensor-camera.md, sensor-magnetic.md, sensor-sun.md,
# sensor-navaid.md; and each sensor query of the generated approach world (examples/approach.world,
# which reads examples/approach.terrain) on a synchronized View. Numbers: docs/performance.md.
foreach(sensor camera magnetic sun navaid terrain)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/sensor_${sensor}_bench.cpp)
    add_executable(sensor_${sensor}_bench sensor_${sensor}_bench.cpp)
    target_link_libraries(sensor_${sensor}_bench PRIVATE worldc_runtime)
    bench_executable(sensor_${sensor}_bench)
  endif()
endforeach()
worldc_add_world(bench_approach_world WORLD ${WORLDC_ROOT}/examples/approach.world)
add_executable(sensor_queries_bench sensor_queries_bench.cpp alloc_count.cpp)
target_link_libraries(sensor_queries_bench PRIVATE bench_approach_world)
bench_executable(sensor_queries_bench)

# The sensors (worldc/sensors/*.hpp) against independent references. The tests are C++17 or Python;
# the runtime stays C++98.
#
#   camera    closed forms (test_camera.cpp); OpenCV's cv2.projectPoints and numpy on random cameras
#             and points (check_camera.py)
#   magnetic  GeographicLib's MagneticModel on the same coefficients, and closed forms
#             (test_magnetic.cpp); NOAA's 100 published test values (check_magnetic.py); the generated
#             coefficient table against its generator (runtime/data/make_wmm_table.py --check)
#   navaid    closed forms and edge cases (test_navaid.cpp); GeographicLib's geodesics and numpy's exact
#             NED azimuth for the radial, numpy for the slant range and the ILS angles (check_navaid.py)
#   sun       known dates and closed forms (test_sun.cpp); astropy over 1950-2050 (check_sun.py)
#   terrain   closed forms and edge cases (test_terrain.cpp); closed forms, independent roots in numpy
#             and an independent geodetic inverse (check_terrain.py)
#
# Each check_NAME.py runs NAME_driver (cases on stdin, results on stdout) on random cases of a fixed seed.

# Every sensor header compiles on its own, twice, as C++98 with the strict flags, as generated code
# includes them.
worldc_add_header_check(worldc_sensor_headers_cxx98 "sensors/")

list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)

# The unit tests of the five, one executable (one link and one discovery under the sanitizers).
add_executable(worldc_sensor_tests
  test_camera.cpp test_magnetic.cpp test_navaid.cpp test_sun.cpp test_terrain.cpp)
set_target_properties(worldc_sensor_tests PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_include_directories(worldc_sensor_tests SYSTEM PRIVATE ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(worldc_sensor_tests PRIVATE
  worldc_runtime ${GeographicLib_LIBRARIES} GTest::gtest GTest::gtest_main)
target_compile_options(worldc_sensor_tests PRIVATE -Wall -Wextra -Werror)
# The magnetic model's coefficient file and NOAA's test values, which test_magnetic.cpp reads, and the
# folder where it writes GeographicLib's copy of the model.
set(wmm_files
  WORLDC_WMM_COF="${PROJECT_SOURCE_DIR}/runtime/data/WMM2025.COF"
  WORLDC_WMM_TEST_VALUES="${CMAKE_CURRENT_SOURCE_DIR}/magnetic_test_values.csv"
  WORLDC_MAGNETIC_MODEL_DIR="${CMAKE_CURRENT_BINARY_DIR}")
set_source_files_properties(test_magnetic.cpp PROPERTIES COMPILE_DEFINITIONS "${wmm_files}")
worldc_use_test_pch(worldc_sensor_tests)
gtest_discover_tests(worldc_sensor_tests TEST_PREFIX "sensors." DISCOVERY_TIMEOUT 30)

# worldc_add_sensor_reference(NAME TEST): the driver NAME_driver.cpp, and the ctest sensors.TEST that
# runs check_NAME.py over it. GoogleTest is linked only for the precompiled header's include paths
# (Eigen parsed once); the drivers use none of it.
function(worldc_add_sensor_reference name test)
  set(driver worldc_sensor_${name}_driver)
  add_executable(${driver} ${name}_driver.cpp)
  set_target_properties(${driver} PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  target_link_libraries(${driver} PRIVATE worldc_runtime GTest::gtest)
  target_compile_options(${driver} PRIVATE -Wall -Wextra -Werror)
  worldc_use_test_pch(${driver})
  add_test(NAME sensors.${test}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_${name}.py --driver $<TARGET_FILE:${driver}>)
  set_tests_properties(sensors.${test} PROPERTIES TIMEOUT 60)
endfunction()

worldc_add_sensor_reference(camera camera_opencv)
worldc_add_sensor_reference(magnetic magnetic_test_values)
worldc_add_sensor_reference(navaid navaid_geographiclib)
worldc_add_sensor_reference(sun sun_astropy)
worldc_add_sensor_reference(terrain terrain_closed_forms)

add_test(NAME sensors.magnetic_table
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/runtime/data/make_wmm_table.py --check)
set_tests_properties(sensors.magnetic_table PROPERTIES TIMEOUT 60)

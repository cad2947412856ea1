# The World Magnetic Model 2025 (worldc/sensors/magnetic.hpp): against GeographicLib's MagneticModel on the
# same coefficients and closed forms (C++17 gtest), against NOAA's 100 published test values (Python and
# the driver), and the generated coefficient table against its generator (Python).
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)

add_executable(worldc_sensor_magnetic_tests ${CMAKE_CURRENT_SOURCE_DIR}/test_magnetic.cpp)
set_target_properties(worldc_sensor_magnetic_tests PROPERTIES
  CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_include_directories(worldc_sensor_magnetic_tests SYSTEM PRIVATE ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(worldc_sensor_magnetic_tests PRIVATE
  worldc_runtime ${GeographicLib_LIBRARIES} GTest::gtest GTest::gtest_main)
target_compile_options(worldc_sensor_magnetic_tests PRIVATE -Wall -Wextra -Werror)
# The coefficient file and NOAA's test values it reads, and the folder where it writes GeographicLib's
# copy of the model.
target_compile_definitions(worldc_sensor_magnetic_tests PRIVATE
  WORLDC_WMM_COF="${PROJECT_SOURCE_DIR}/runtime/data/WMM2025.COF"
  WORLDC_WMM_TEST_VALUES="${CMAKE_CURRENT_SOURCE_DIR}/magnetic_test_values.csv"
  WORLDC_MAGNETIC_MODEL_DIR="${CMAKE_CURRENT_BINARY_DIR}")
worldc_use_test_pch(worldc_sensor_magnetic_tests)
gtest_discover_tests(worldc_sensor_magnetic_tests TEST_PREFIX "sensors." DISCOVERY_TIMEOUT 30)

# The driver: C++17 and GoogleTest's headers only to start from the tests' precompiled header (Eigen
# parsed once: its build, 2.2 to 1.6 s).
add_executable(worldc_sensor_magnetic_driver ${CMAKE_CURRENT_SOURCE_DIR}/magnetic_driver.cpp)
set_target_properties(worldc_sensor_magnetic_driver PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_link_libraries(worldc_sensor_magnetic_driver PRIVATE worldc_runtime GTest::gtest)
target_compile_options(worldc_sensor_magnetic_driver PRIVATE -Wall -Wextra -Werror)
worldc_use_test_pch(worldc_sensor_magnetic_driver)
add_test(NAME sensors.magnetic_test_values
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_magnetic.py
          --driver $<TARGET_FILE:worldc_sensor_magnetic_driver>)
set_tests_properties(sensors.magnetic_test_values PROPERTIES TIMEOUT 60)

add_test(NAME sensors.magnetic_table
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/runtime/data/make_wmm_table.py --check)
set_tests_properties(sensors.magnetic_table PROPERTIES TIMEOUT 60)

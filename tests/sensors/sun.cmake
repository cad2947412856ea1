# The sun (worldc/sensors/sun.hpp): unit tests against known dates and closed forms
# (test_sun.cpp), and the comparison with astropy over 1950-2050 (check_sun.py, which runs
# sun_driver on random cases).
add_executable(worldc_sensor_sun_tests ${CMAKE_CURRENT_LIST_DIR}/test_sun.cpp)
set_target_properties(worldc_sensor_sun_tests PROPERTIES
  CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_link_libraries(worldc_sensor_sun_tests PRIVATE worldc_runtime GTest::gtest GTest::gtest_main)
target_compile_options(worldc_sensor_sun_tests PRIVATE -Wall -Wextra -Werror)
worldc_use_test_pch(worldc_sensor_sun_tests)
gtest_discover_tests(worldc_sensor_sun_tests TEST_PREFIX "sensors." DISCOVERY_TIMEOUT 30)

add_executable(worldc_sensor_sun_driver ${CMAKE_CURRENT_LIST_DIR}/sun_driver.cpp)
set_target_properties(worldc_sensor_sun_driver PROPERTIES
  CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_link_libraries(worldc_sensor_sun_driver PRIVATE worldc_runtime)
target_compile_options(worldc_sensor_sun_driver PRIVATE -Wall -Wextra -Werror)
add_test(NAME sensors.sun_astropy
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_sun.py
          --driver $<TARGET_FILE:worldc_sensor_sun_driver>)
set_tests_properties(sensors.sun_astropy PROPERTIES TIMEOUT 60)

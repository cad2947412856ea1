# Radio navigation aids (worldc/sensors/navaid.hpp): closed forms and edge cases in C++, and the
# reference comparison (check_navaid.py: GeographicLib's geodesics and numpy's exact NED azimuth for
# the radial, numpy for the slant range and the ILS angles) through a driver.
add_executable(worldc_sensor_navaid_tests ${CMAKE_CURRENT_SOURCE_DIR}/test_navaid.cpp)
set_target_properties(worldc_sensor_navaid_tests PROPERTIES
  CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_link_libraries(worldc_sensor_navaid_tests PRIVATE
  worldc_runtime GTest::gtest GTest::gtest_main)
target_compile_options(worldc_sensor_navaid_tests PRIVATE -Wall -Wextra -Werror)
worldc_use_test_pch(worldc_sensor_navaid_tests)
gtest_discover_tests(worldc_sensor_navaid_tests TEST_PREFIX "sensors." DISCOVERY_TIMEOUT 30)

add_executable(worldc_sensor_navaid_driver ${CMAKE_CURRENT_SOURCE_DIR}/navaid_driver.cpp)
set_target_properties(worldc_sensor_navaid_driver PROPERTIES
  CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_link_libraries(worldc_sensor_navaid_driver PRIVATE worldc_runtime)
target_compile_options(worldc_sensor_navaid_driver PRIVATE -Wall -Wextra -Werror)
add_test(NAME sensors.navaid_geographiclib
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_navaid.py
          --driver $<TARGET_FILE:worldc_sensor_navaid_driver>)
set_tests_properties(sensors.navaid_geographiclib PROPERTIES TIMEOUT 60)

# worldc::sensors::Terrain (worldc/sensors/terrain.hpp): closed forms and edge cases in C++, and the
# reference comparison (check_terrain.py: closed forms, independent roots in numpy, an independent
# geodetic inverse) through a driver that reads cases from stdin.
add_executable(worldc_sensor_terrain_tests test_terrain.cpp)
set_target_properties(worldc_sensor_terrain_tests PROPERTIES
  CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_link_libraries(worldc_sensor_terrain_tests PRIVATE worldc_runtime GTest::gtest GTest::gtest_main)
target_compile_options(worldc_sensor_terrain_tests PRIVATE -Wall -Wextra -Werror)
worldc_use_test_pch(worldc_sensor_terrain_tests)
set_target_properties(worldc_sensor_terrain_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
gtest_discover_tests(worldc_sensor_terrain_tests TEST_PREFIX "sensors." DISCOVERY_TIMEOUT 30)

add_executable(worldc_sensor_terrain_driver terrain_driver.cpp)
set_target_properties(worldc_sensor_terrain_driver PROPERTIES
  CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
# GoogleTest only for the precompiled header's include paths (the driver uses none of it).
target_link_libraries(worldc_sensor_terrain_driver PRIVATE worldc_runtime GTest::gtest)
target_compile_options(worldc_sensor_terrain_driver PRIVATE -Wall -Wextra -Werror)
worldc_use_test_pch(worldc_sensor_terrain_driver)
add_test(NAME sensors.terrain_closed_forms
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_terrain.py
          --driver $<TARGET_FILE:worldc_sensor_terrain_driver>)
set_tests_properties(sensors.terrain_closed_forms PROPERTIES TIMEOUT 60)

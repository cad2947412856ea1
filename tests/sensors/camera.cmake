# The camera (worldc/sensors/camera.hpp): closed forms (test_camera.cpp), and OpenCV's
# cv2.projectPoints and numpy on random cameras and points (check_camera.py over camera_driver).
add_executable(worldc_sensor_camera_tests ${CMAKE_CURRENT_SOURCE_DIR}/test_camera.cpp)
set_target_properties(worldc_sensor_camera_tests PROPERTIES
  CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
target_link_libraries(worldc_sensor_camera_tests PRIVATE worldc_runtime GTest::gtest GTest::gtest_main)
target_compile_options(worldc_sensor_camera_tests PRIVATE -Wall -Wextra -Werror)
worldc_use_test_pch(worldc_sensor_camera_tests)
gtest_discover_tests(worldc_sensor_camera_tests TEST_PREFIX "sensors." DISCOVERY_TIMEOUT 30)

add_executable(worldc_sensor_camera_driver ${CMAKE_CURRENT_SOURCE_DIR}/camera_driver.cpp)
set_target_properties(worldc_sensor_camera_driver PROPERTIES
  CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_link_libraries(worldc_sensor_camera_driver PRIVATE worldc_runtime)
target_compile_options(worldc_sensor_camera_driver PRIVATE -Wall -Wextra -Werror)
add_test(NAME sensors.camera_opencv
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_camera.py
          --driver $<TARGET_FILE:worldc_sensor_camera_driver>)
set_tests_properties(sensors.camera_opencv PROPERTIES TIMEOUT 60)

# The sensors (worldc/sensors/*.hpp) against independent references: OpenCV's projectPoints (cameras),
# the World Magnetic Model's published test values and GeographicLib's MagneticModel (the magnetic
# field), astropy (the sun), GeographicLib's geodesics and numpy (navigation aids), closed forms
# (terrain). The tests are C++17 or Python; the runtime stays C++98. One file per sensor, SENSOR.cmake.
file(GLOB worldc_sensor_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(part ${worldc_sensor_tests})
  include(${part})
endforeach()

# Every sensor header compiles on its own, twice, as C++98 with the strict flags (worldc_add_header_check),
# as generated code includes them.
worldc_add_header_check(worldc_sensor_headers_cxx98 "sensors/")

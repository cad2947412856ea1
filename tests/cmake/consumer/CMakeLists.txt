# A project that uses worldc as its users do (tests/cmake/check_consumer.py builds it three ways):
#   -DWORLDC_SOURCE=DIR    add_subdirectory(DIR)
#   -DWORLDC_INCLUDE=DIR   include(DIR/cmake/worldc.cmake) alone
#   neither                find_package(worldc CONFIG REQUIRED), from CMAKE_PREFIX_PATH
# and with -DCONSUMER_FMU=ON, worldc_add_fmu too.
cmake_minimum_required(VERSION 3.16)
project(consumer CXX)
set(CMAKE_CXX_STANDARD 17)  # the user's own standard: the generated library stays C++98 and strict

if(WORLDC_SOURCE)
  add_subdirectory(${WORLDC_SOURCE} worldc)
elseif(WORLDC_INCLUDE)
  include(${WORLDC_INCLUDE}/cmake/worldc.cmake)
else()
  find_package(worldc 0.1 CONFIG REQUIRED)
endif()

worldc_add_world(beacon_world WORLD beacon.world)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE beacon_world)

if(CONSUMER_FMU)  # the FMU, its binary compiled by this build: beacon.fmu in the build folder
  worldc_add_fmu(beacon_fmu WORLD beacon.world)
endif()

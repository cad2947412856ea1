# The examples: each .world compiled at build time by worldc_add_world; the refueling simulation, the
# main job that the README's main command (examples/demo.sh) runs; and refueling_demo, a minimal use of
# the generated API (inputs, synchronize, queries) over a scripted approach.
worldc_add_world(refueling_world WORLD refueling.world)
worldc_add_world(uav_camera_world WORLD uav_camera.world)
# An approach through a downburst, a wind field written in C++ (downburst/downburst.hpp).
worldc_add_world(downburst_world WORLD downburst.world)
# The sensor example: an ILS approach over a terrain grid (approach.terrain), with a nose camera.
worldc_add_world(approach_world WORLD approach.world)

add_executable(refueling_demo refueling_demo.cpp)
target_link_libraries(refueling_demo PRIVATE refueling_world)
worldc_strict_cxx98(refueling_demo)

# The refueling simulation (examples/README-simulation.md). tests/sim builds a copy of these sources.
add_executable(refueling_sim
  refueling_sim.cpp
  sim/models.cpp
  sim/parameters.cpp)
target_link_libraries(refueling_sim PRIVATE refueling_world)
worldc_strict_cxx98(refueling_sim)

# The ILS approach of the sensor example (examples/README-approach.md). tests/sim builds a copy when
# the examples are not built.
add_executable(approach_sim approach_sim.cpp)
target_link_libraries(approach_sim PRIVATE approach_world)
worldc_strict_cxx98(approach_sim)

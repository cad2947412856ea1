# The examples: each .world compiled at build time by worldc_add_world; the refueling simulation, the
# main job that the README's main command (examples/demo.sh) runs; and refueling_demo, a minimal use of
# the generated API (inputs, synchronize, queries) over a scripted approach.
worldc_add_world(refueling_world WORLD refueling.world)
worldc_add_world(uav_camera_world WORLD uav_camera.world)

add_executable(refueling_demo refueling_demo.cpp)
target_link_libraries(refueling_demo PRIVATE refueling_world)
target_compile_options(refueling_demo PRIVATE -std=c++98 ${WORLDC_STRICT_FLAGS})

# The refueling simulation (examples/README-simulation.md). tests/sim builds a copy of these sources.
add_executable(refueling_sim
  refueling_sim.cpp
  sim/models.cpp
  sim/parameters.cpp)
target_link_libraries(refueling_sim PRIVATE refueling_world)
target_compile_options(refueling_sim PRIVATE -std=c++98 ${WORLDC_STRICT_FLAGS})

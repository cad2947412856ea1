#!/bin/sh
# The main job: installs what is missing, builds the refueling simulation with CMake (worldc generates
# the world's C++98 at build time), flies the default approach (examples/refueling.scenario) to contact
# and plots it, beside the same approach in one-point turbulence, and in a turn against straight in
# the wake along the tanker's path; then the sensor example's ILS approach (examples/approach_sim.cpp)
# and its plots. Build folder: build/demo; results: build/refueling-sim/ (and build/refueling-sim-*/
# for the other runs), build/approach-sim/. Models and outputs: examples/README-simulation.md,
# examples/README-approach.md.
set -eu
cd "$(dirname "$0")/.."
.ci/setup-debian --main
cmake -S . -B build/demo -DCMAKE_BUILD_TYPE=Release -DWORLDC_BUILD_TESTS=OFF >/dev/null
cmake --build build/demo -j "$(nproc 2>/dev/null || echo 2)" --target refueling_sim approach_sim >/dev/null
echo "== refueling: the receiver flies its probe tip onto the tanker's drogue (range, closure, wind at the probe)"
build/demo/examples/refueling_sim --output build/refueling-sim
echo "== the same approach in one-point (Dryden) turbulence, for turbulence.png's side-by-side"
build/demo/examples/refueling_sim --output build/refueling-sim-one-point --turbulence one_point --progress 0
grep -E "^(contact_time|pg_correlation|pg_std_ratio|pg_slope|gust_p_std|standard_sigma_p) " build/refueling-sim/summary.txt
echo "== refueling in a turn (25 deg bank) in the wake along the tanker's path, and straight in that wake"
build/demo/examples/refueling_sim --output build/refueling-sim-turn --wake path --tanker_bank_deg 25 --progress 0
build/demo/examples/refueling_sim --output build/refueling-sim-straight-path --wake path --progress 0
for run in turn straight-path; do
  printf '  %s: %s\n' "$run" "$(grep -E "^(contact_time|max_drogue_wake|tanker_turn_radius) " \
    build/refueling-sim-$run/summary.txt | tr '\n' ' ')"
done
echo "== plots"
/usr/bin/python3 examples/plot_refueling.py build/refueling-sim --compare build/refueling-sim-one-point \
  --turn-compare build/refueling-sim-turn build/refueling-sim-straight-path
echo "== results in build/refueling-sim/: summary.txt, history.csv, circulation.csv, scenario.txt and the PNGs above"
echo "== approach: ILS to runway 22 over a ridge (ILS, VORTAC, radar altimeter, laser, WMM, nose camera, sun)"
build/demo/examples/approach_sim --output build/approach-sim --progress 0
grep -E "^(end_reason|final_localizer_deg|final_glide_slope_deg|min_radar_altitude_beyond_3km|declination_deg|glare_min_deg) " \
  build/approach-sim/summary.txt | sed 's/^/  /'
/usr/bin/python3 examples/plot_approach.py build/approach-sim
echo "== results in build/approach-sim/: summary.txt, history.csv and the PNGs above (examples/README-approach.md)"

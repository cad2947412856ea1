#!/bin/sh
# Every benchmark of worldc, then docs/performance.md and docs/perf_*.png from their results.
#
#   bench/run.sh            about 15 minutes on 2 cores
#   bench/run.sh --full     the same, but g++ -O2 of the 10,000-frame world may take as long as it needs
#
# 1. installs what is missing (.ci/setup-debian; valgrind for the instruction counts);
# 2. configures build/bench (Release, -O2, WORLDC_BUILD_BENCH=ON, no tests or examples) and builds
#    refueling_bench, refueling_bench_lto and wind_aero_bench;
# 3. runs them: agreement and allocation checks, then 5 interleaved repetitions, JSON results in
#    build/bench/results/;
# 4. counts the instructions of 10,000 steps of each implementation with callgrind;
# 5. runs bench/scale.py (synthetic worlds of 10 to 10,000 frames) into build/bench/scale/, and
#    bench/against.py (worldc build of 10,000 frames against c142a5f's worldc);
#    bench/wind_fields.py: the turbulence field's synthesis and samples, user-written wind fields;
#    history_bench and vortex_wake_bench: a delayed query's history, the wake along a path;
#    sensor_queries_bench and sensor_*_bench: the sensor queries, the sensor classes' methods;
# 6. bench/reset_memory.sh (10,000 resets, natively and under valgrind), bench/campaign.py (the
#    refueling simulation's real-time factor, the campaigns' throughput on 1 and 2 workers) and
#    bench/turn.py (the simulation in a turn with the wake along the tanker's path, at -O2 in
#    build/bench-sim, against the straight default);
# 7. bench/report.py writes docs/performance.md and the plots.
set -eu
cd "$(dirname "$0")/.."
timeout=300  # CPU seconds after which g++ -O2 of one synthetic world is killed (the target is 120 at 10,000 frames)
if [ "${1:-}" = "--full" ]; then timeout=0; fi
start=$(date +%s)
load_before=$(cut -d' ' -f1 /proc/loadavg)

missing=0
for package in cmake g++ libeigen3-dev libbenchmark-dev libtf2-dev liborocos-kdl-dev python3-lark python3-jinja2 \
               python3-matplotlib valgrind; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing=1
done
if [ "$missing" = 1 ]; then
  .ci/setup-debian
  if [ "$(id -u)" = 0 ]; then sudo=""; else sudo="sudo"; fi  # valgrind is not in .ci/setup-debian's list
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends valgrind >/dev/null
fi

jobs=$(nproc 2>/dev/null || echo 2)
build=build/bench
results=$build/results
mkdir -p "$results"

# The sensor classes' benchmarks that exist (bench/sensor_CLASS_bench.cpp: bench/CMakeLists.txt builds those)
sensor_benches=""
for source in bench/sensor_*_bench.cpp; do
  name=$(basename "$source" .cpp)
  if [ "$name" != sensor_queries_bench ]; then sensor_benches="$sensor_benches $name"; fi
done

echo "== configure and build ($build)"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O2 -DNDEBUG" \
  -DWORLDC_BUILD_TESTS=OFF -DWORLDC_BUILD_EXAMPLES=OFF -DWORLDC_BUILD_BENCH=ON >/dev/null
# shellcheck disable=SC2086
cmake --build "$build" -j "$jobs" --target refueling_bench refueling_bench_lto wind_aero_bench turbulence_field_bench \
  wind_fields_bench history_bench vortex_wake_bench sensor_queries_bench $sensor_benches >/dev/null

bench=$build/bench/refueling_bench
common="--benchmark_repetitions=5 --benchmark_min_time=0.2 --benchmark_enable_random_interleaving=true
        --benchmark_report_aggregates_only=true --benchmark_out_format=json"
echo "== refueling: checks, then timing"
# shellcheck disable=SC2086
"$bench" $common --benchmark_out="$results/refueling.json"
echo "== refueling with link-time optimization (experiment)"
# shellcheck disable=SC2086
"$build/bench/refueling_bench_lto" $common --benchmark_filter='^refueling/(generated|eigen_expert|eigen_runtime)$' \
  --benchmark_out="$results/refueling_lto.json"

echo "== wind fields and lifting-line stations"
# shellcheck disable=SC2086
"$build/bench/wind_aero_bench" $common --benchmark_out="$results/wind_aero.json" >/dev/null

echo "== the turbulence field, and wind fields written by users"
/usr/bin/python3 bench/wind_fields.py --build "$build" --results "$results" >/dev/null

echo "== a delayed query's history, and the wake along the tanker's path"
# shellcheck disable=SC2086
"$build/bench/history_bench" $common --benchmark_out="$results/history.json" >/dev/null
# shellcheck disable=SC2086
"$build/bench/vortex_wake_bench" $common --benchmark_out="$results/vortex_wake.json" >/dev/null
/usr/bin/python3 bench/history_wake.py "$results"

echo "== sensors: the approach world's sensor queries, and the sensor classes' methods"
# shellcheck disable=SC2086
"$build/bench/sensor_queries_bench" $common --benchmark_out="$results/sensor_queries.json" >/dev/null
for name in $sensor_benches; do
  # shellcheck disable=SC2086
  "$build/bench/$name" $common --benchmark_out="$results/${name%_bench}.json" >/dev/null
done
/usr/bin/python3 bench/sensors.py "$results"

echo "== instruction counts (callgrind, 10,000 steps each)"
for impl in generated eigen_expert eigen_runtime kdl tf2; do
  valgrind --tool=callgrind --instr-atstart=no --callgrind-out-file="$results/callgrind.$impl.out" \
    "$bench" --profile="$impl:10000" 2>&1 | grep -E "Collected" | sed "s/^==[0-9]*==/  $impl:/"
done
callgrind_annotate "$results/callgrind.generated.out" > "$results/callgrind.generated.txt"

echo "== scale (synthetic worlds)"
/usr/bin/python3 bench/scale.py 10 100 1000 10000 -o "$build/scale" --compile-timeout "$timeout"

echo "== worldc build of 10,000 frames against c142a5f (before the typed plan)"
if git rev-parse -q --verify c142a5f^{commit} >/dev/null; then
  /usr/bin/python3 bench/against.py c142a5f -o "$results/against.json" >/dev/null
else
  echo "  skipped: this clone has no commit c142a5f"
  rm -f "$results/against.json"
fi

echo "== resets over many runs (valgrind)"
bench/reset_memory.sh >/dev/null

echo "== the refueling simulation and its campaigns (Dask)"
.ci/setup-debian --campaign >/dev/null
cmake -S . -B build/demo -DCMAKE_BUILD_TYPE=Release -DWORLDC_BUILD_TESTS=OFF >/dev/null
cmake --build build/demo -j "$jobs" --target refueling_sim >/dev/null
/usr/bin/python3 bench/campaign.py --simulator build/demo/examples/refueling_sim
echo "== the refueling simulation in a turn, in the wake along the tanker's path"
/usr/bin/python3 bench/turn.py --results "$results"

end=$(date +%s)
/usr/bin/python3 - "$results/machine.json" "$load_before" "$start" "$end" <<'EOF'
import json, os, platform, re, subprocess, sys
path, load_before, start, end = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
cpu = "unknown"
for line in open("/proc/cpuinfo"):
    if line.startswith("model name"):
        cpu = line.split(":", 1)[1].strip()
        break
mem = "unknown"
for line in open("/proc/meminfo"):
    if line.startswith("MemTotal"):
        mem = f"{int(line.split()[1]) / 1024 / 1024:.1f} GiB"
compiler = subprocess.run(["g++", "--version"], capture_output=True, text=True).stdout.splitlines()[0]
bench = subprocess.run(["dpkg-query", "-W", "-f=${Version}", "libbenchmark-dev"], capture_output=True, text=True).stdout
json.dump({"cpu_model": cpu, "nproc": os.cpu_count(), "memory": mem, "compiler": compiler,
           "kernel": platform.release(), "benchmark": f"libbenchmark-dev {bench}",
           "load_before": load_before, "load_after": open("/proc/loadavg").read().split()[0],
           "run_minutes": (end - start) / 60}, open(path, "w"), indent=1)
EOF
/usr/bin/python3 bench/report.py "$results" --scale "$build/scale" --docs docs
echo "bench: done in $(( ($(date +%s) - start) / 60 )) min; see docs/performance.md"

#!/bin/sh
# World::reset over many runs (issue 14): bench/reset_memory.cpp built at -O2 against the refueling
# world, run natively (resident memory after 100 resets and after 10,000) and under valgrind's memcheck
# (10,000 resets; any leak or invalid access fails). Writes its section of docs/performance.md
# (build/bench/results/sections/, which bench/report.py includes).
set -eu
cd "$(dirname "$0")/.."
out=build/reset-memory
mkdir -p "$out"
./worldc build examples/refueling.world -o "$out/world"
g++ -std=c++98 -O2 -ffp-contract=off -pedantic -Wall -Wextra -Werror -I "$out/world" -I runtime/include \
  -isystem /usr/include/eigen3 bench/reset_memory.cpp "$out/world/refueling.cpp" runtime/src/*.cpp -o "$out/reset_memory"
native=$("$out/reset_memory" 10000)
echo "$native"
memcheck=$(valgrind --quiet --leak-check=full --show-leak-kinds=all --errors-for-leak-kinds=all --error-exitcode=1 \
  "$out/reset_memory" 10000)
echo "$memcheck"
echo "reset_memory: valgrind found no leak and no error"
# The section of docs/performance.md (bench/report.py takes it from there).
mkdir -p build/bench/results/sections
/usr/bin/python3 - "$native" "$memcheck" >build/bench/results/sections/1-resets.md <<'EOF2'
import datetime, sys
def numbers(line):
    words = line.split()
    return {words[i]: int(words[i + 1]) for i in range(0, len(words) - 1, 2)}
native, memcheck = numbers(sys.argv[1]), numbers(sys.argv[2])
print(f"""### Resets over many runs (issue 14)

`bench/reset_memory.sh` builds `bench/reset_memory.cpp` at `-O2` against the refueling world. It
resets the world {native['resets']:,} times, each time with another turbulence seed and wake mass, and every
seventh set refused (`sigma.x` < 0: {native['refused']:,} refused). It runs natively, then under valgrind's memcheck
with every leak kind an error ({datetime.date.today()}, this machine):

| run | resident memory after 100 resets | after {native['resets']:,} | valgrind |
| :--- | ---: | ---: | :--- |
| native | {native['resident_kib_after_100']:,} KiB | {native['resident_kib_after_all']:,} KiB | – |
| memcheck | {memcheck['resident_kib_after_100']:,} KiB | {memcheck['resident_kib_after_all']:,} KiB (valgrind's own records) | no leak, no error |

The memory is flat because a reset allocates nothing. `NoAllocation.Resets`
(tests/generated/test_no_allocation.cpp, in `tests/run.sh`) counts 0 heap calls over 2,000 resets,
under LeakSanitizer, and `tests/compiler/test_parameters.py` runs these 10,000 resets natively and
under memcheck in `tests/run.sh` too.
""")
EOF2

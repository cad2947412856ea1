#!/bin/sh
# World::reset over many runs (issue 14): bench/reset_memory.cpp built at -O2 against the refueling
# world, run natively (resident memory after 100 resets and after 10,000) and under valgrind's memcheck
# (10,000 resets; any leak or invalid access fails). Results: docs/performance.md.
set -eu
cd "$(dirname "$0")/.."
out=build/reset-memory
mkdir -p "$out"
./worldc build examples/refueling.world -o "$out/world"
g++ -std=c++98 -O2 -ffp-contract=off -pedantic -Wall -Wextra -Werror -I "$out/world" -I runtime/include \
  -isystem /usr/include/eigen3 bench/reset_memory.cpp "$out/world/refueling.cpp" runtime/src/*.cpp -o "$out/reset_memory"
"$out/reset_memory" 10000
valgrind --quiet --leak-check=full --show-leak-kinds=all --errors-for-leak-kinds=all --error-exitcode=1 \
  "$out/reset_memory" 10000
echo "reset_memory: valgrind found no leak and no error"

#!/bin/sh
# Every test of worldc, on a fresh Debian 12 or a developer's machine: installs what is missing, then
# runs the compiler tests (pytest) and the fuzz sample while the C++ tests build, under AddressSanitizer
# and UndefinedBehaviorSanitizer, then runs those (ctest). Build folder: build/sanitize (ignored by git).
#
#   tests/run.sh           every test
#   tests/run.sh --quick   everyday work, on a machine that ran tests/run.sh once: the compiler tests
#                          that run no C++ compiler (those are the slow ones), the C++ build (make
#                          rebuilds only what changed) and its tests but the outside project
#                          (tests/cmake) and the other processors (tests/cross); no package
#                          install, no fuzz.
#
# One C++ build, every target under the sanitizers: the same tests as a plain build, and they find more
# (optimised code is tested too: worldc run, which the compiler tests run, compiles at -O2). At -Og: half
# the compile time of -O1, and the tests run as fast. Where the time goes: docs/test-time.md.
set -eu
cd "$(dirname "$0")/.."
case "${1:-}" in
  "") quick=false ;;
  --quick) quick=true ;;
  *) echo "usage: tests/run.sh [--quick]" >&2; exit 2 ;;
esac
jobs=$(nproc 2>/dev/null || echo 2)
start=$(date +%s)
at() { echo "== $1 (at $(($(date +%s) - start)) s)"; }  # where the time goes: docs/test-time.md
$quick || .ci/setup-debian --tests

mkdir -p build
log=build/sanitize.log
cmake -S . -B build/sanitize -DCMAKE_BUILD_TYPE=Release -DWORLDC_SANITIZE=address,undefined \
  -DCMAKE_CXX_FLAGS_RELEASE=-Og >"$log" 2>&1 || { cat "$log"; exit 1; }
# The build runs at low priority in the background while pytest, which keeps one core busy, runs in
# the foreground; its output goes to the log, shown if it fails.
at "the C++ tests build in the background"
(status=0; nice -n 10 cmake --build build/sanitize -j "$jobs" >>"$log" 2>&1 || status=$?; at "C++ build done" >>"$log"; exit $status) &
build=$!

failed=""
if $quick; then
  # Leaves out the compiler tests that run a C++ compiler (marked `compiles`, tests/compiler/conftest.py).
  at "compiler tests that compile no C++ (pytest), while the C++ tests build"
  /usr/bin/python3 -m pytest -q -p no:cacheprovider -m "not compiles" tests/compiler || failed="$failed pytest"
else
  at "compiler tests (pytest), while the C++ tests build"
  /usr/bin/python3 -m pytest -q -p no:cacheprovider tests/compiler || failed="$failed pytest"
  at "fuzz sample (docs/reliability.md)"
  /usr/bin/python3 -m pytest -q -p no:cacheprovider tests/fuzz || failed="$failed fuzz"
fi

at "C++ tests (sanitizers), once the build is done"
if $quick; then
  # the outside project built from scratch three times (tests/cmake), the other processors (tests/cross)
  set -- -LE "fresh-build|cross"
fi
if wait "$build"; then
  tail -n 1 "$log"
  ctest --test-dir build/sanitize --output-on-failure -j "$jobs" "$@" || failed="$failed ctest"
else
  tail -n 60 "$log"
  failed="$failed C++-build"
fi
at "done"
if [ -n "$failed" ]; then
  echo "FAILED:$failed" >&2
  exit 1
fi

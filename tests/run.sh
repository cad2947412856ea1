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
# The packages of a fresh machine unpack without a sync per file (.ci/setup-debian): 5 to 10 s of the
# suite's 6 minutes on a brand-new Debian 12.
export WORLDC_DPKG_UNSAFE_IO=1
start=$(date +%s)
at() { echo "== $1 (at $(($(date +%s) - start)) s)"; }  # where the time goes: docs/test-time.md
mkdir -p build
log=build/sanitize.log
outside_log=build/outside.log
cross_log=build/cross.log
packages_log=build/packages.log
first_log=build/packages-first.log
# Written when the rest of the packages is present (with apt's exit status) and when the C++ build is
# done (with its status).
packages=build/.packages-status
cross_packages=build/.cross-packages-status
built=build/.build-status
rm -f "$packages" "$cross_packages" "$built"
# put STATUS FILE: FILE holds STATUS, whole (written aside, then renamed), for wait_for.
put() { echo "$1" >"$2.part" && mv "$2.part" "$2"; }
# wait_for FILE PID: until FILE exists, or PID (its writer) is gone; then FILE's status, 1 without it.
wait_for() {
  while [ ! -e "$1" ] && kill -0 "$2" 2>/dev/null; do sleep 1; done
  [ -e "$1" ] && return "$(cat "$1")"
  return 1
}
# Packages in three steps: what the compiler tests that compile no C++ need; then what the C++ build
# and the other compiler tests need (apt keeps one core busy: those tests run beside it, in the
# background, their output in build/pytest-nocompile.log, shown at its end); then the rest while the
# build and the compiling tests run.
failed=""
nocompile_log=build/pytest-nocompile.log
nocompiled=build/.pytest-nocompile-status
rm -f "$nocompiled"
if ! $quick; then
  .ci/setup-debian --tests-python
  at "compiler tests that compile no C++ (pytest, in the background), while the C++ build's packages install"
  (
    status=0
    /usr/bin/python3 -m pytest -q -p no:cacheprovider -m "not compiles" tests/compiler >"$nocompile_log" 2>&1 || status=1
    # A run of its own: its conftest is not the compiler tests' (both are imported as `conftest`).
    /usr/bin/python3 -m pytest -q -p no:cacheprovider tests/campaign >>"$nocompile_log" 2>&1 || status=1
    put "$status" "$nocompiled"
  ) &
  nocompile=$!
  if ! .ci/setup-debian --tests-first --no-update >"$first_log" 2>&1; then
    cat "$first_log"
    echo "tests/run.sh: the packages of the C++ build could not be installed" >&2
    exit 1
  fi
fi
cmake -S . -B build/sanitize -DCMAKE_BUILD_TYPE=Release -DWORLDC_SANITIZE=address,undefined \
  -DCMAKE_CXX_FLAGS_RELEASE=-Og >"$log" 2>&1 || { cat "$log"; exit 1; }
if $quick; then
  put 0 "$packages"
  put 0 "$cross_packages"
  installer=$$
else
  # The other processors' compilers first (the cross tests wait for them alone), then the rest.
  (status=0
   .ci/setup-debian --tests-cross --no-update >"$packages_log" 2>&1 || status=$?
   put "$status" "$cross_packages"
   [ "$status" = 0 ] && { .ci/setup-debian --tests --no-update >>"$packages_log" 2>&1 || status=$?; }
   put "$status" "$packages") &
  installer=$!
fi
# The build runs at low priority in the background while pytest, which keeps one core busy, runs in
# the foreground; its output goes to the log, shown if it fails. Beside them, at the lowest priority
# (the last tests wait for the build, not for these): the tests that need neither the build nor
# pytest, the outside project of tests/cmake (built from scratch three times) from the start, and the
# other processors of tests/cross once their compilers are installed.
at "the C++ tests build in the background"
(
  status=0
  nice -n 10 cmake --build build/sanitize -j "$jobs" >>"$log" 2>&1 || status=1
  put "$status" "$built"
  at "C++ build done" >>"$log"
) &
lane=$!
if ! $quick; then
  # The outside project needs only the C++ build's packages, present now: it starts at once, at the
  # build's priority (at the lowest, it waited for every other test and then ran its serial parts alone
  # at the end); the other processors' test starts when their compilers are present.
  (
    status=0
    at "outside-project tests (ctest -L fresh-build)" >"$outside_log"
    nice -n 10 ctest --test-dir build/sanitize --output-on-failure -L fresh-build >>"$outside_log" 2>&1 || status=1
    at "outside-project tests done" >>"$outside_log"
    exit "$status"
  ) &
  outside=$!
  (
    wait_for "$cross_packages" "$installer" || exit 1
    at "other-processor tests (ctest -L cross)" >"$cross_log"
    nice -n 19 ctest --test-dir build/sanitize --output-on-failure -L cross >>"$cross_log" 2>&1 || exit 1
    at "other-processor tests done" >>"$cross_log"
  ) &
  cross=$!
fi

if $quick; then
  # Leaves out the compiler tests that run a C++ compiler (marked `compiles`, tests/compiler/conftest.py).
  at "compiler tests that compile no C++ (pytest), while the C++ tests build"
  /usr/bin/python3 -m pytest -q -p no:cacheprovider -m "not compiles" tests/compiler || failed="$failed pytest"
  /usr/bin/python3 -m pytest -q -p no:cacheprovider tests/campaign || failed="$failed pytest-campaign"
else
  wait_for "$nocompiled" "$nocompile" || failed="$failed pytest"
  cat "$nocompile_log" 2>/dev/null || true
  at "compiler tests that compile C++ (pytest), while the C++ tests build and the rest of the packages installs"
  # One compile cache for both: the fuzz sample links the runtime archive that the compiler tests compiled.
  test_cache="$PWD/build/test-cache"
  WORLDC_TEST_CACHE="$test_cache" /usr/bin/python3 -m pytest -q -p no:cacheprovider -m compiles tests/compiler || failed="$failed pytest"
  at "fuzz sample (docs/reliability.md)"
  WORLDC_TEST_CACHE="$test_cache" /usr/bin/python3 -m pytest -q -p no:cacheprovider tests/fuzz || failed="$failed fuzz"
fi

at "C++ tests (sanitizers), once the build is done"
if ! wait_for "$packages" "$installer"; then
  cat "$packages_log" 2>/dev/null || true
  failed="$failed packages"
elif wait_for "$built" "$lane"; then
  tail -n 1 "$log"
  # Twice the cores: some tests wait (the campaign for its cluster, the simulation tests for their runs).
  ctest --test-dir build/sanitize --output-on-failure -j "$((jobs * 2))" -LE "fresh-build|cross" || failed="$failed ctest"
else
  tail -n 60 "$log"
  failed="$failed C++-build"
fi
if ! $quick; then
  at "waiting for the outside-project and other-processor tests"
  if wait "$outside"; then
    grep -E "^== |Test +#|tests passed" "$outside_log" || true
  else
    cat "$outside_log" 2>/dev/null || true
    failed="$failed outside-project"
  fi
  if wait "$cross"; then
    grep -E "^== |Test +#|tests passed" "$cross_log" || true
  else
    cat "$cross_log" "$packages_log" 2>/dev/null || true
    failed="$failed cross"
  fi
fi
at "done"
if [ -n "$failed" ]; then
  echo "FAILED:$failed" >&2
  exit 1
fi

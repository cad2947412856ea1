#!/bin/sh
# Other processors and compilers (docs/cross-platform.md): installs clang, GCC's 32-bit multilib, the
# aarch64 and armhf cross compilers and qemu-user; compares the refueling world's outputs on every
# supported target with x86-64 g++'s over one input CSV and reports the configurations known to differ
# (tests/cross/compare.py); builds an outside project with each toolchain file of cmake/toolchains and
# runs it (tests/cross/check_toolchain.py). tests/run.sh runs a part of it (ctest -L cross).
set -eu
cd "$(dirname "$0")/../.."
.ci/setup-debian --cross
status=0
/usr/bin/python3 tests/cross/compare.py --findings --control "haswell fused" "$@" || status=1
for toolchain in cmake/toolchains/*.cmake; do
  /usr/bin/python3 tests/cross/check_toolchain.py "$toolchain" "build/toolchain-$(basename "$toolchain" .cmake)" || status=1
done
exit $status

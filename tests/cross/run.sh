#!/bin/sh
# The refueling world on other processors and compilers (tests/cross/compare.py): installs clang, GCC's
# 32-bit multilib, the aarch64 and armhf cross compilers and qemu-user, then compares every target's
# outputs with x86-64 g++'s over one input CSV. Not part of tests/run.sh yet: see docs/cross-platform.md.
set -eu
cd "$(dirname "$0")/../.."
.ci/setup-debian --cross
/usr/bin/python3 tests/cross/compare.py "$@"

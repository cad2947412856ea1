# Cross build for 64-bit ARM (aarch64), with Debian's g++-aarch64-linux-gnu:
#
#   cmake -S . -B build-aarch64 -DCMAKE_TOOLCHAIN_FILE=path/to/worldc/cmake/toolchains/aarch64-linux-gnu.cmake
#
# Programs run on the target, or here under qemu-user: qemu-aarch64 -L /usr/aarch64-linux-gnu PROGRAM.
# aarch64 has fused multiply-adds: worldc's targets compile with -ffp-contract=off (cmake/worldc.cmake),
# which keeps their results those of x86-64; code of yours that must agree needs the same flag.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
# Libraries and headers of the target from its sysroot; Eigen is headers only, found on the build
# machine (find_package(Eigen3) looks there too).
set(CMAKE_FIND_ROOT_PATH /usr/aarch64-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)

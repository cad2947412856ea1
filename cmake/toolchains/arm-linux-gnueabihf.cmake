# Cross build for 32-bit ARM with hardware floating point (Debian's armhf: ARMv7-A, VFPv3-D16), with
# Debian's g++-arm-linux-gnueabihf:
#
#   cmake -S . -B build-armhf -DCMAKE_TOOLCHAIN_FILE=path/to/worldc/cmake/toolchains/arm-linux-gnueabihf.cmake
#
# Programs run on the target, or here under qemu-user: qemu-arm -L /usr/arm-linux-gnueabihf PROGRAM.
# For another target, change the names below; the generated code and the runtime need nothing else
# (docs/cross-platform.md: what they require of a compiler and library).
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-linux-gnueabihf-gcc)
set(CMAKE_CXX_COMPILER arm-linux-gnueabihf-g++)
# Libraries and headers of the target from its sysroot; Eigen is headers only, found on the build
# machine (find_package(Eigen3) looks there too).
set(CMAKE_FIND_ROOT_PATH /usr/arm-linux-gnueabihf)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)

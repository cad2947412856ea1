# 32-bit x86 with SSE2 arithmetic, with Debian's g++-12-multilib (.ci/setup-debian --cross):
#
#   cmake -S . -B build-i686 -DCMAKE_TOOLCHAIN_FILE=path/to/worldc/cmake/toolchains/i686-linux-gnu.cmake
#
# -msse2 -mfpmath=sse: x87's 80-bit registers would round differently from every other processor
# (docs/cross-platform.md). -DEIGEN_DONT_VECTORIZE: Eigen 3.4's SSE code does not compile on 32-bit x86
# under C++98 (make_unsigned<long long>). -idirafter: Debian puts the 32-bit <asm/...> headers in
# gcc-multilib, which conflicts with the cross compilers; the one the runtime reaches (asm/errno.h,
# through <cerrno>) has x86-64's numbers. Programs run on an x86-64 kernel that runs 32-bit programs,
# or under qemu-i386.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR i686)
set(CMAKE_C_COMPILER gcc)
set(CMAKE_CXX_COMPILER g++)
set(CMAKE_C_FLAGS_INIT "-m32 -msse2 -mfpmath=sse")
set(CMAKE_CXX_FLAGS_INIT "-m32 -msse2 -mfpmath=sse -DEIGEN_DONT_VECTORIZE -idirafter /usr/include/x86_64-linux-gnu")
set(CMAKE_EXE_LINKER_FLAGS_INIT "-m32")
set(CMAKE_SHARED_LINKER_FLAGS_INIT "-m32")

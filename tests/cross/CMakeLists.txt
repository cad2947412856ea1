# Another processor and compiler (docs/cross-platform.md). compare.py: the refueling world on armhf under
# qemu-user, and x86-64 clang++ without exceptions and RTTI for AVX2 and FMA (-march=haswell), against
# x86-64 g++; g++'s -march=haswell with fused multiply-adds is the control, which must differ. check_toolchain.py: the armhf
# toolchain file of cmake/toolchains builds an outside project. Every target, toolchain and finding:
# tests/cross/run.sh.
add_test(NAME cross.refueling
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/compare.py --unity
          --targets armhf "clang++ -fno-exceptions -fno-rtti -march=haswell" --control "haswell fused")
add_test(NAME cross.toolchain_armhf
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_toolchain.py
          ${PROJECT_SOURCE_DIR}/cmake/toolchains/arm-linux-gnueabihf.cmake ${CMAKE_CURRENT_BINARY_DIR}/toolchain-armhf)
set_tests_properties(cross.refueling cross.toolchain_armhf PROPERTIES TIMEOUT 300 COST 900 LABELS cross)

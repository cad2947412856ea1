"""A CMake toolchain file of cmake/toolchains, used as its comment says: the outside project of
tests/cmake (add_subdirectory(worldc), one world) configured with it from a clean folder, built, and its
program run under qemu-user; it must be a program for the toolchain's processor and print the numbers
that the world gives in closed form, as on x86-64 (tests/cmake/check_consumer.py).

    /usr/bin/python3 tests/cross/check_toolchain.py TOOLCHAIN WORK_DIR

Exit 1 with the failed checks listed, 0 when all pass.
"""
from __future__ import annotations

import shutil
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests" / "cmake"))

import check_consumer as consumer  # noqa: E402

# toolchain file: (ELF e_machine of its programs, how to run them here)
TOOLCHAINS = {
    "arm-linux-gnueabihf.cmake": (40, ["qemu-arm", "-L", "/usr/arm-linux-gnueabihf"]),
    "aarch64-linux-gnu.cmake": (183, ["qemu-aarch64", "-L", "/usr/aarch64-linux-gnu"]),
    "i686-linux-gnu.cmake": (3, ["qemu-i386"]),
}


def main(argv: list[str]) -> int:
    if len(argv) != 2:
        print(__doc__)
        return 2
    toolchain, work = Path(argv[0]).resolve(), Path(argv[1]).resolve()
    machine, runner = TOOLCHAINS[toolchain.name]
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    source, folder = consumer.fresh_copy(work, "consumer"), work / "build"
    # CMAKE_UNITY_BUILD: the runtime as one unit, a third of its compile time (check_consumer.py builds it
    # file by file).
    consumer.configure(source, folder, f"-DWORLDC_SOURCE={ROOT}", f"-DCMAKE_TOOLCHAIN_FILE={toolchain}", "-DCMAKE_UNITY_BUILD=ON")
    consumer.build(folder, "--target", "consumer")
    program = folder / "consumer"
    header = program.read_bytes()[:20]
    found = int.from_bytes(header[18:20], "little")
    consumer.check(header[:4] == b"\x7fELF" and found == machine,
                   f"{toolchain.name}: the program is for ELF machine {machine}, not {found}")
    printed = [float(x) for x in consumer.run([*runner, str(program)]).split()]
    consumer.check(printed == consumer.BEACON, f"{toolchain.name}: the program prints {printed}, the world gives {consumer.BEACON}")
    if consumer.failures:
        print(f"{len(consumer.failures)} check(s) failed")
        return 1
    print(f"{toolchain.name}: the program is for ELF machine {machine} and prints the world's numbers under {runner[0]}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

"""Reliability defects of the front end (issue 11), one test per defect, named after it.

Every run of worldc here is a child process with a time limit, so that a regression to a hang fails
the test instead of stopping the suite: forked from this one (conftest.run_worldc_forked), which has
worldc imported, not a new Python each.
"""

from __future__ import annotations

import os
import re
import subprocess
import textwrap

import pytest

from conftest import ROOT, run_cli, run_worldc_forked

from compiler import emit, plan
from compiler.read import parse  # noqa: E402 (conftest puts the checkout on sys.path)

TIMEOUT = 20  # seconds; every run here but the 10,000-frame ones (60 s) takes about one
LOCATED = re.compile(r"^(?:.*?):(\d+):(\d+): (error|warning)\[([EW]\d{3})\]", re.M)


def worldc(*args: str, timeout: float = TIMEOUT) -> subprocess.CompletedProcess:
    try:
        return run_worldc_forked(*map(str, args), timeout=timeout)
    except subprocess.TimeoutExpired:
        pytest.fail(f"worldc {' '.join(map(str, args))} ran longer than {timeout} s")


def write(tmp_path, text: str, name: str = "w.world"):
    path = tmp_path / name
    path.write_text(textwrap.dedent(text).lstrip())
    return path


def errors(done: subprocess.CompletedProcess) -> list[tuple[int, int, str]]:
    return sorted((int(line), int(column), code) for line, column, kind, code in LOCATED.findall(done.stderr) if kind == "error")


# Defect 1: a cycle in the pose or twist tree made `check` walk the cycle forever (E406's chain walk).

CYCLES = {
    "pose_self_cycle_velocity": ("""
        world w

        frame A : A
        query v = velocity of A relative_to A in A
        """, [(3, 11, "E301")]),
    "pose_two_cycle_velocity": ("""
        world w

        frame A : B
        frame B : A
        query v = velocity of A relative_to B in A
        """, [(3, 11, "E301")]),
    "twist_cycle_velocity": ((ROOT / "tests" / "errors" / "twist_cycle.world").read_text().split("# ERRORS")[0]
                             + "query v = velocity of A relative_to RootFrame in A\n", [(4, 18, "E302")]),
    "pose_cycle_aero": ("""
        world w
            earth E

        frame E : RootFrame
        frame A : B
        frame B : A

        aero W : A
            density 1.2 kg/m^3

        surface S : W
            section (0, -5, 0) m chord 1 m
            section (0, 5, 0) m chord 1 m
        """, [(5, 11, "E301")]),
    "twist_cycle_relative_wind": ("""
        world w
            earth E

        frame E : RootFrame
        frame A : E
            twist_parent B
        frame B : E
            twist_parent A

        query r = relative_wind of A in A
        """, [(6, 18, "E302")]),
}


@pytest.mark.parametrize("name", sorted(CYCLES))
def test_defect1_cycle_with_motion_query_ends_with_its_error(tmp_path, name):
    text, want = CYCLES[name]
    done = worldc("check", write(tmp_path, text))
    assert done.returncode == 1, done.stderr
    assert errors(done) == want, done.stderr
    assert "internal error" not in done.stderr


# Defect 2: `check` said yes and `build` an internal error (RecursionError) for a deep pose tree: making
# one composed part read the parts below it recursively, one Python frame pair per level of the tree.

def _chain_world(frames: int) -> str:
    """A chain F0 <- F1 <- ... of `frames` frames, each edge a constant translation or an input
    rotation, and the pose of the deepest frame relative to the top one."""
    lines = ["world deep", "", "frame F0 : RootFrame"]
    for i in range(1, frames):
        lines += [f"frame F{i} : F{i - 1}", "    position cartesian (1, 0, 0) m" if i % 2 else "    orientation euler321 input"]
    return "\n".join(lines + [f"query q = pose of F{frames - 1} relative_to F0 in F0", ""])


def _translations_world(frames: int) -> str:
    lines = ["world deep", "", "frame F0 : RootFrame"]
    for i in range(1, frames):
        lines += [f"frame F{i} : F{i - 1}", "    position cartesian (1, 0, 0) m"]
    return "\n".join(lines + [f"query q = pose of F{frames - 1} relative_to F0 in F0", ""])


def test_defect2_deep_chain_that_checks_also_builds(tmp_path):
    """494 constant translations: the depth at which `build` first failed while `check` passed."""
    world = write(tmp_path, _translations_world(494))
    assert worldc("check", world).returncode == 0
    done = worldc("build", world, "-o", tmp_path / "out")
    assert done.returncode == 0, done.stderr
    text = (tmp_path / "out" / "deep.cpp").read_text()
    assert "p_F0_F493_" in text  # the composed position of the deepest frame is a member


def test_defect2_ten_thousand_deep_chain_checks_builds_describes_and_graphs(tmp_path):
    world = write(tmp_path, _chain_world(10_000))
    for args in (("check", world), ("build", world, "-o", tmp_path / "out"), ("describe", world), ("graph", world, "-o", tmp_path / "g.dot")):
        done = worldc(*args, timeout=60)
        assert done.returncode == 0, f"{args[0]}: {done.stderr}"
    assert (tmp_path / "out" / "deep.hpp").exists() and (tmp_path / "out" / "deep.cpp").exists()
    assert "F9999" in (tmp_path / "g.dot").read_text()


def test_defect2_check_runs_plan_and_emit(monkeypatch):
    """`check` runs every stage but the writing of files: a failure of plan or of a template is an
    internal error of check too (exit 70), never hidden behind an exit 0."""

    world = ROOT / "examples" / "refueling.world"
    assert run_cli("check", str(world))[0] == 0
    for module, name in ((plan, "plan"), (emit, "emit_world")):
        with monkeypatch.context() as patch:
            def broken(*args, **kwargs):
                raise RuntimeError("a bug")
            patch.setattr(module, name, broken)
            code, _, err = run_cli("check", str(world))
        assert code == 70 and "internal error" in err, (name, err)


# Defect 3: files were read whole before their size was checked (/dev/zero: MemoryError after 1.9 GB),
# and a FIFO blocked the read. Only regular files are read, and at most the limit plus one byte.

GRID_WORLD = """
    world w

    frame Air : RootFrame
    wind G : Air
        model grid
        file "{name}"
    """


@pytest.fixture
def fifo(tmp_path):
    path = tmp_path / "pipe.grid"
    os.mkfifo(path)
    return path


def test_defect3_world_file_that_is_not_a_regular_file(tmp_path, fifo):
    (tmp_path / "folder.world").mkdir()
    for path, kind in (("/dev/zero", "a character device"), (tmp_path / "folder.world", "a directory"), (fifo, "a FIFO")):
        done = worldc("check", path)
        assert done.returncode == 1, done.stderr
        assert done.stderr.startswith(f"{path}: error: cannot read the .world file: it is {kind}"), done.stderr
        assert "internal error" not in done.stderr


def test_defect3_named_files_that_are_not_regular_files(tmp_path, fifo):
    (tmp_path / "folder.grid").mkdir()
    for name, kind in (("/dev/zero", "a character device"), ("folder.grid", "a directory"), (fifo.name, "a FIFO")):
        done = worldc("check", write(tmp_path, GRID_WORLD.format(name=name)))
        assert errors(done) == [(6, 10, "E330")], done.stderr
        assert f"cannot read the grid file '{name}': it is {kind}" in done.stderr
    surface = """
        world w
            earth Air

        frame Air : RootFrame
        aero Wing : Air
            density 1.2 kg/m^3
        surface Main : Wing
            geometry "/dev/zero"
        """
    done = worldc("check", write(tmp_path, surface))
    assert errors(done) == [(8, 14, "E342")], done.stderr
    assert "it is a character device, not a regular file" in done.stderr


def test_defect3_files_just_over_the_limit(tmp_path, monkeypatch):

    monkeypatch.setattr(parse, "MAX_BYTES", 200)
    world = write(tmp_path, GRID_WORLD.format(name="big.grid"))
    (tmp_path / "big.grid").write_bytes(b"#" * 200)
    code, _, err = run_cli("check", str(world))
    assert "E331" in err and "E330" not in err, err  # 200 bytes are read (and are not a grid)
    (tmp_path / "big.grid").write_bytes(b"#" * 201)
    code, _, err = run_cli("check", str(world))
    assert code == 1 and "error[E330]: cannot read the grid file 'big.grid': it is 201 bytes; at most 200 are allowed" in err, err
    world.write_bytes(world.read_bytes() + b"#" * (201 - len(world.read_bytes())))
    code, _, err = run_cli("check", str(world))
    assert code == 1 and err == f"{world}: error: cannot read the .world file: it is 201 bytes; at most 200 are allowed\n", err


def test_defect3_a_file_that_grows_is_read_only_to_the_limit():
    """/proc files report size 0 and have more: the read itself stops at the limit plus one byte."""

    data = parse.read_file("/proc/self/maps", limit=10)
    assert data == "it has more than 10 bytes; at most 10 are allowed"


# Defect 8: numbers in grid and sections files went through Python's int() and float(), which take
# other scripts' digits ('٢', '１') and '1_0' (as 10); and node values of 1e308 passed, then trilinear
# interpolation overflowed to -nan. One ASCII number syntax everywhere, and bounded values.

GOOD_GRID = ["worldc-wind-grid 1", "origin 0 0 0", "spacing 1 1 1", "size 2 2 2"] + ["1 2 3"] * 8


def _grid_errors(tmp_path, lines):
    (tmp_path / "g.grid").write_text("\n".join(lines) + "\n", encoding="utf-8")
    done = worldc("check", write(tmp_path, GRID_WORLD.format(name="g.grid")))
    return done


def _replace(line: int, old: str, new: str) -> list[str]:
    lines = list(GOOD_GRID)
    lines[line - 1] = lines[line - 1].replace(old, new, 1)
    return lines


def test_defect8_a_good_grid_still_checks(tmp_path):
    assert _grid_errors(tmp_path, GOOD_GRID).returncode == 0
    assert _grid_errors(tmp_path, _replace(5, "1 2 3", "-1e6 +.5 3.e-2")).returncode == 0  # the bound itself, and every form


GRID_CASES = {
    "arabic_indic_size": (_replace(4, "size 2", "size \u0662"), "4:6: '\u0662' is not a whole number"),
    "fullwidth_size": (_replace(4, "2 2 2", "2 \uff12 2"), "4:8: '\uff12' is not a whole number"),
    "underscore_size": (_replace(4, "2 2 2", "2 2 1_0"), "4:10: '1_0' is not a whole number"),
    "underscore_value": (_replace(6, "1 2 3", "1_0 2 3"), "6:1: '1_0' is not a number"),
    "fullwidth_value": (_replace(6, "1 2 3", "1 \uff12 3"), "6:3: '\uff12' is not a number"),
    "arabic_indic_origin": (_replace(2, "0 0 0", "0 \u0660 0"), "2:10: '\u0660' is not a number"),
    "infinity_word": (_replace(6, "1 2 3", "1 2 inf"), "6:5: 'inf' is not a number"),
    "nan_word": (_replace(6, "1 2 3", "nan 2 3"), "6:1: 'nan' is not a number"),
    "huge_positive_value": (_replace(7, "1 2 3", "1e308 2 3"), "7:1: '1e308' is too large: at most 1e+06 m/s in magnitude"),
    "huge_negative_value": (_replace(8, "1 2 3", "1 -1e308 3"), "8:3: '-1e308' is too large: at most 1e+06 m/s in magnitude"),
    "just_over_the_speed_bound": (_replace(8, "1 2 3", "1 2 1000000.1"), "8:5: '1000000.1' is too large"),
    "overflowing_value": (_replace(8, "1 2 3", "1 2 1e999"), "8:5: '1e999' is too large for a double"),
    "huge_spacing": (_replace(3, "1 1 1", "1 1e300 1"), "3:11: '1e300' is too large: at most 1e+12 m in magnitude"),
    "non_ascii_space": (_replace(6, "1 2 3", "1\u00a02 3 4"), "6:1: '1\u00a02' is not a number"),
}


@pytest.mark.parametrize("name", sorted(GRID_CASES))
def test_defect8_grid_numbers_are_ascii_and_bounded(tmp_path, name):
    lines, message = GRID_CASES[name]
    done = _grid_errors(tmp_path, lines)
    assert errors(done) == [(6, 10, "E331")], done.stderr
    assert f"error[E331]: g.grid:{message}" in done.stderr


SURFACE_WORLD = """
    world w
        earth E

    frame E : RootFrame
    aero A : E
        density 1.2 kg/m^3
    surface S : A
        geometry "s.sections"
    """


@pytest.mark.parametrize("row, message", [
    ("0 5 0 1 0", None),
    ("0 5 0 1_0 0", "4:7: '1_0' is not a number"),
    ("0 \u0665 0 1 0", "4:3: '\u0665' is not a number"),
    ("0 5 0 1e300 0", "4:7: '1e300' is too large: at most 1e+06 in magnitude"),
])
def test_defect8_sections_numbers_are_ascii_and_bounded(tmp_path, row, message):
    (tmp_path / "s.sections").write_text(f"worldc-sections 1\nunits m deg\n0 -5 0 1 0\n{row}\n", encoding="utf-8")
    done = worldc("check", write(tmp_path, SURFACE_WORLD))
    if message is None:
        assert done.returncode == 0, done.stderr
    else:
        assert errors(done) == [(8, 14, "E342")], done.stderr
        assert f"error[E342]: s.sections:{message}" in done.stderr


@pytest.mark.parametrize("number", ["\u0662", "\uff11", "\u0661.5", "1\u0660"])
def test_defect8_world_file_numbers_are_ascii(tmp_path, number):
    """dsl/world.lark's SIGNED_NUMBER is [0-9]: a digit of another script is an unexpected character."""
    world = write(tmp_path, f"""
        world w

        frame A : RootFrame
            position cartesian ({number}, 0, 0) m
        """)
    done = worldc("check", world)
    column = 25 + (1 if number[0].isascii() else 0)
    assert errors(done) == [(4, column, "E101")], done.stderr


def test_fuzz_long_cycle_is_reported_on_one_short_line(tmp_path):
    """Found by the fuzzer's long run (a 10,000-frame chain mutated into a ring): the E301 message listed
    every frame of the cycle, a line of 100 kB. A long cycle shows its first and last frames and a count."""
    n = 10_000
    path = tmp_path / "ring.world"
    path.write_text("world w\n\n" + "".join(f"frame F{i} : F{(i + 1) % n}\n" for i in range(n)))
    code, _, err = run_cli("check", str(path))
    first = err.splitlines()[0]
    assert code == 1 and re.match(r".*ring\.world:3:12: error\[E301\]: the pose parents form a cycle: F0 -> F1 -> ", first), first
    assert f"({n - 12} more frames)" in first and first.endswith("-> F9999 -> F0") and len(first) < 300, first
    short = tmp_path / "short.world"
    short.write_text("world w\n\nframe A : B\nframe B : C\nframe C : A\n")
    code, _, err = run_cli("check", str(short))
    assert "the pose parents form a cycle: A -> B -> C -> A" in err, err

"""Every bad file under tests/errors/ ends with the diagnostics it must produce:

    # ERRORS
    # 5:18: error[E204]

`worldc check` must report exactly those line:col: error[CODE] lines, no more, no fewer, and exit 1
(or 0 when only warnings are expected).
"""

from __future__ import annotations

import re

import pytest

from conftest import ROOT, run_cli

CASES = sorted((ROOT / "tests" / "errors").glob("*.world"))
LOCATED = re.compile(r"^(?:.*?):(\d+):(\d+): (error|warning)\[([EW]\d{3})\]", re.M)


def expected(path):
    text = path.read_text(errors="replace")
    if "# ERRORS" not in text:
        return [(1, 1, "error", "E106")]  # the empty file cannot hold its own expectation
    block = text.split("# ERRORS", 1)[1]
    return sorted((int(l), int(c), k, code) for l, c, k, code in re.findall(r"#\s*(\d+):(\d+): (error|warning)\[([EW]\d{3})\]", block))


@pytest.mark.parametrize("path", CASES, ids=[p.stem for p in CASES])
def test_error_case(path):
    code, out, err = run_cli("check", str(path))
    got = sorted((int(l), int(c), k, e) for l, c, k, e in LOCATED.findall(err))
    want = expected(path)
    assert code == (1 if any(kind == "error" for _, _, kind, _ in want) else 0), err
    assert got == want, err
    assert "Traceback" not in err


def test_every_error_code_has_a_case():
    """Each code the compiler can emit is reproduced by at least one file in tests/errors/."""
    source = "".join(p.read_text() for p in sorted((ROOT / "compiler").rglob("*.py")))  # every stage's package
    emitted = set(re.findall(r'error\(\s*"(E\d{3})"', source))
    covered = {code for path in CASES for *_, code in expected(path)}
    assert len(emitted) > 40, sorted(emitted)  # the search sees the stages (a glob of compiler/*.py saw none)
    assert emitted - covered == set()


def test_errors_are_sorted_and_the_caret_points_at_the_word():
    path = ROOT / "tests" / "errors" / "unknown_parent.world"
    code, _, err = run_cli("check", str(path))
    lines = err.splitlines()
    assert lines[0].endswith("error[E204]: unknown frame 'TankerBdy' (pose parent of 'HoseExit')")
    assert lines[1] == "    5 | frame HoseExit : TankerBdy"
    assert lines[2] == "      |                  ^~~~~~~~~"
    assert lines[3].startswith("note: did you mean 'TankerBody'?")



LENGTH = "(a length: m, km, cm, mm, ft, nmi, mi)"
ANGLE = "(an angle: rad, deg)"


@pytest.mark.parametrize("written,meant", [("meters", "m"), ("metres", "m"), ("meter", "m"), ("feet", "ft"), ("foot", "ft"),
                                           ("degrees", "deg"), ("degree", "deg"), ("radians", "rad"),
                                           ("Deg", "deg"), ("grad", "rad")])  # the last two: the closest unit of the kind
def test_e308_spelled_out_unit_suggests_its_symbol_and_names_the_components(tmp_path, written, meant):
    """Issue 18: `unknown unit 'meters'` had no did-you-mean, and "'each of x, y, z' is a length" read awkwardly."""
    world = tmp_path / "bad.world"
    if meant in ("m", "ft"):
        world.write_text(f"world bad\nframe A : RootFrame\n    position cartesian (1, 2, 3) {written}\n"
                         f"frame B : RootFrame\n    position cylindrical (1 {written}, 2 deg, 3 m)\n")
        messages = [f"unknown unit '{written}' for x, y, z {LENGTH}", f"unknown unit '{written}' for 'radius' {LENGTH}"]
    else:
        world.write_text(f"world bad\nframe A : RootFrame\n    orientation euler321 (1, 2, 3) {written}\n"
                         f"frame B : RootFrame\n    position spherical (1 m, 2 {written}, 3 deg)\n")
        messages = [f"unknown unit '{written}' for yaw, pitch, roll {ANGLE}", f"unknown unit '{written}' for 'azimuth' {ANGLE}"]
    code, _, err = run_cli("check", str(world))
    assert code == 1 and err.count("error[") == 2 and err.count(f"note: did you mean '{meant}'?") == 2, err
    for message in messages:
        assert "error[E308]: " + message in err, err


@pytest.mark.parametrize("written,meant", [("knots", "kt"), ("seconds", "s"), ("kilograms", "kg"), ("newtons", "N")])
def test_e308_spelled_out_units_of_other_kinds(written, meant):
    from compiler.kinds import units
    assert units.spelled_out(written, units.KIND_OF_UNIT[meant]) == meant
    assert units.spelled_out(written, "angle") is None  # a symbol of another kind is no hint


def test_e308_knots_for_a_wind_speed(tmp_path):
    world = tmp_path / "bad.world"
    world.write_text("world bad\nframe A : RootFrame\nwind W : A\n    model steady\n    speed 3 knots\n    from_azimuth 270 deg\n")
    code, _, err = run_cli("check", str(world))
    assert code == 1 and "5:13: error[E308]: unknown unit 'knots' for 'speed' (a velocity: m/s," in err, err
    assert "note: did you mean 'kt'?" in err, err

"""Names that the generated C++ cannot use (issue 11, defect 4): a world, frame, wind or query named after
a macro of the headers the generated code includes (EDOM, M_PI, NAN, CHAR_BIT, INT_MAX, offsetof, the
runtime's WORLDC_STATUS_HPP, `linux` under -std=gnu++98) was accepted, and the C++ then failed.

The reference is the real headers: the macros that g++ and clang++ define (-std=c++98 and gnu++98,
with and without -DNDEBUG) after a translation unit that includes every header of the generated code
and the runtime. Each of them is refused with a located E206 that names where it comes from; names
next to them that are accepted compile with both compilers under both standards.
"""

from __future__ import annotations

import re
import subprocess
from pathlib import Path
import sys

import pytest

from conftest import ROOT, run_cli

sys.path.insert(0, str(ROOT / "compiler" / "resolve"))
import make_reserved_names  # noqa: E402

from compiler.resolve import resolver as resolve  # noqa: E402
from compiler.kinds import queries  # noqa: E402
from compiler.resolve.reserved_names import MACROS  # noqa: E402

LISTED = ("EDOM", "M_PI", "NAN", "CHAR_BIT", "INT_MAX", "offsetof", "WORLDC_STATUS_HPP", "linux")
LOCATED = re.compile(r"^.*?:(\d+):(\d+): error\[(E\d{3})\]: (.*)$", re.M)


@pytest.fixture(scope="module")
def real_macros() -> dict[tuple, set[str]]:
    """{configuration: the macros defined after including every header}, from the compilers themselves."""
    unit = make_reserved_names.unit()
    return {c: make_reserved_names.macros(*c, unit) for c in make_reserved_names.configurations()}


@pytest.mark.compiles
def test_the_table_holds_every_macro_of_the_real_headers(real_macros):
    for configuration, names in real_macros.items():
        usable = {n for n in names if resolve.IDENTIFIER.match(n) and "__" not in n}
        missing = sorted(usable - set(MACROS))
        assert not missing, f"{configuration}: compiler/resolve/reserved_names.py misses {missing[:20]}: run /usr/bin/python3 compiler/resolve/make_reserved_names.py"
    for name in LISTED:
        assert name in MACROS
    assert any(name in MACROS for name in ("linux", "unix")), "the gnu++98 predefined macros"


@pytest.mark.compiles
def test_the_generated_members_cannot_be_macros(real_macros):
    """The members the generated code makes of names end in '_' (p_A_B_, wind_W_): no macro does."""
    every = set().union(*real_macros.values())
    assert not [n for n in every if n.endswith("_") and not n.startswith("_")]


def _check(tmp_path, name: str, text: str) -> list[tuple[int, int, str, str]]:
    path = tmp_path / f"{name}.world"
    path.write_text(text)
    code, _, err = run_cli("check", str(path))
    assert "Traceback" not in err and "internal error" not in err
    assert code == 1, err[:2000]
    return [(int(l), int(c), e, m) for l, c, e, m in LOCATED.findall(err)]


def test_every_macro_is_refused_as_a_frame_name(tmp_path):
    names = sorted(MACROS)
    lines = ["world w", ""] + [f"frame {n} : RootFrame" for n in names]
    errors = _check(tmp_path, "frames", "\n".join(lines) + "\n")
    assert [(l, c, e) for l, c, e, _ in errors] == [(3 + i, 7, "E206") for i in range(len(names))]
    for (_, _, _, message), name in zip(errors, names):
        assert message.startswith(f"'{name}' cannot name a frame: it is a macro ")
        assert MACROS[name] in message


def test_every_macro_is_refused_as_a_query_name(tmp_path):
    names = sorted(MACROS)
    lines = ["world w", "", "frame A : RootFrame"] + [f"query {n} = pose of A relative_to RootFrame in A" for n in names]
    errors = _check(tmp_path, "queries", "\n".join(lines) + "\n")
    assert [(l, c, e) for l, c, e, _ in errors] == [(4 + i, 7, "E206") for i in range(len(names))]
    assert all(m.startswith(f"'{n}' cannot name a query: it is a macro ") for (_, _, _, m), n in zip(errors, names))


@pytest.mark.parametrize("name", LISTED)
def test_the_listed_macros_are_refused_as_world_and_wind_names(tmp_path, name):
    world = _check(tmp_path, "world", f"world {name}\n\nframe A : RootFrame\n")
    assert [(l, c, e) for l, c, e, _ in world] == [(1, 7, "E206")]
    wind = _check(tmp_path, "wind", f"world w\n\nframe A : RootFrame\nwind {name} : A\n    model steady\n    velocity (1, 2, 3) m/s\n")
    assert [(l, c, e) for l, c, e, _ in wind] == [(4, 6, "E206")]
    assert "<" in world[0][3] or "predefined" in world[0][3]


def test_a_message_names_the_header(tmp_path):
    edom = _check(tmp_path, "edom", "world w\n\nframe EDOM : RootFrame\n")[0][3]
    assert edom == "'EDOM' cannot name a frame: it is a macro of <asm-generic/errno-base.h>, which the generated code includes"
    linux = _check(tmp_path, "linux", "world w\n\nframe linux : RootFrame\n")[0][3]
    assert linux == "'linux' cannot name a frame: it is a macro predefined by g++ -std=gnu++98"


def test_a_derived_identifier_that_is_a_macro_is_refused(tmp_path, monkeypatch):
    """A query 'q' makes the type 'q_type', a world 'w' the guard 'WORLDC_GENERATED_w_HPP': were either a
    macro, the name is refused, naming the identifier."""
    monkeypatch.setitem(MACROS, "probe_type", "<made_up.h>")
    monkeypatch.setitem(MACROS, "WORLDC_GENERATED_odd_HPP", "<made_up.h>")
    errors = _check(tmp_path, "derived", "world odd\n\nframe A : RootFrame\nquery probe = pose of A relative_to RootFrame in A\n")
    assert [(l, c, e) for l, c, e, _ in errors] == [(1, 7, "E206"), (4, 7, "E206")]
    assert "'WORLDC_GENERATED_odd_HPP', which the generated code makes of it, is a macro of <made_up.h>" in errors[0][3]
    assert "'probe_type', which the generated code makes of it" in errors[1][3]


def _near_names() -> list[str]:
    """Names next to the macros (other case, one more character) and the identifiers of the generated
    examples, that `check` accepts as frame and query names."""
    candidates = set()
    for name in LISTED + ("NULL", "EOF", "assert", "errno", "stdin", "unix", "NDEBUG", "EIGEN_ALIGN16", "WORLDC_RUNTIME_VERSION"):
        candidates |= {name.lower(), name.capitalize(), name + "1", "x" + name}
    for path in sorted((ROOT / "generated").rglob("*.[ch]pp")):
        candidates |= set(re.findall(r"\b[A-Za-z][A-Za-z0-9_]*\b", path.read_text()))
    candidates |= {"sin", "cos", "sqrt", "abs", "exp", "pow", "size_t", "FILE", "printf", "exit", "nan", "isnan", "isfinite",
                   "ptrdiff_t", "div_t", "tm", "time", "signal", "Matrix", "Vector3d", "Quaterniond", "Map", "Ref", "Status"}
    return sorted(n for n in candidates if _accepted(n) and n != "Base")


def _accepted(name: str) -> bool:
    if not resolve.IDENTIFIER.match(name) or "__" in name or name.endswith("_") or name.endswith("_type"):
        return False
    if name in MACROS or name in resolve.GENERATED_NAMES or name in queries.CLAUSES or name == "RootFrame":
        return False
    from compiler.naming import RESERVED_WORDS
    return name not in RESERVED_WORDS


def _near_name_sources(folder: Path) -> list[Path]:
    """Every accepted name next to a macro, and every identifier of the generated examples, used as a
    frame name (with an input, so that it names an Inputs member and struct) in one world and as a query
    name in another, built: their sources (compiled with the world names' worlds, below)."""
    names = _near_names()
    assert len(names) > 200 and "Edom" in names and "edom" in names
    frames = ["world near_frames", "", "frame Base : RootFrame"]
    for n in names:
        frames += [f"frame {n} : Base", "    position cartesian input"]
    frames.append(f"query q = pose of {names[0]} relative_to Base in Base")
    queries = ["world near_queries", "", "frame Base : RootFrame", "    position cartesian input"]
    queries += [f"query {n} = pose of Base relative_to RootFrame in Base" for n in names]
    sources = []
    for world, lines in (("near_frames", frames), ("near_queries", queries)):
        path = folder / f"{world}.world"
        path.write_text("\n".join(lines) + "\n")
        code, _, err = run_cli("build", str(path), "-o", str(folder / world))
        assert code == 0, err[:5000]
        sources.append(folder / world / f"{world}.cpp")
    return sources


# --- World names at global scope ------------------------------------------------------------------
# A world named `sin`, `FILE`, `abs`, `div_t` or `split` passed `check`, and g++ then failed ("'namespace sin'
# redeclared as different kind of entity", "reference to 'split' is ambiguous"): the world's namespace is
# global, and the headers (and the driver of `worldc run`) declare those names there.

# The driver now declares only names ending in '_', which no world may take (its fixed part is the runtime's
# worldc::run_csv): the names of the old driver (`split`, `Column`, `fail`) are free.
GLOBAL_LISTED = ("sin", "FILE", "abs", "div_t", "size_t", "printf", "exit", "tm")


@pytest.mark.compiles
def test_the_table_holds_every_global_name_of_the_real_headers():
    """The probe of the real compilers finds no global name that the committed table misses."""
    from compiler.naming import RESERVED_WORDS
    from compiler.resolve.reserved_names import GLOBALS
    # gnu++98 only: its declarations are c++98's and more (both define _GNU_SOURCE; _compile_failures).
    found = make_reserved_names.global_table(set(MACROS) | RESERVED_WORDS, [(c, "gnu++98") for c in ("g++", "clang++")])
    missing = sorted(set(found) - set(GLOBALS))
    assert not missing, f"compiler/resolve/reserved_names.py misses {missing[:20]}: run /usr/bin/python3 compiler/resolve/make_reserved_names.py"
    for name in GLOBAL_LISTED:
        assert name in found, name
    assert make_reserved_names.DRIVER not in found.values(), [n for n, w in found.items() if w == make_reserved_names.DRIVER]


def test_every_global_name_is_refused_as_a_world_name(tmp_path):
    from compiler.resolve.reserved_names import GLOBALS
    path = tmp_path / "w.world"
    wrong = []
    for name, where in GLOBALS.items():
        path.write_text(f"world {name}\n\nframe A : RootFrame\n")
        code, _, err = run_cli("check", str(path))
        errors = LOCATED.findall(err)
        if code != 1 or [(l, c, e) for l, c, e, _ in errors] != [("1", "7", "E206")] or where not in errors[0][3] \
                or "at global scope" not in errors[0][3]:
            wrong.append((name, code, err[:300]))
    assert not wrong, wrong[:10]
    assert len(GLOBALS) > 1000


def test_a_global_name_message_names_the_header(tmp_path):
    sin = _check(tmp_path, "sin", "world sin\n\nframe A : RootFrame\n")
    assert sin == [(1, 7, "E206", "'sin' cannot name a world: <bits/mathcalls.h>, which the generated code includes, declares it at global scope")]
    (tmp_path / "split.world").write_text("world split\n\nframe A : RootFrame\n")
    assert run_cli("check", str(tmp_path / "split.world"))[0] == 0  # the old driver's, now free


def test_global_names_stay_usable_below_the_world(tmp_path):
    """A frame, wind or query named after a global name is inside the world's namespace: accepted."""
    path = tmp_path / "below.world"
    path.write_text("world below\n\nframe sin : RootFrame\nframe FILE : sin\nwind split : FILE\n    model steady\n"
                    "    velocity (1, 2, 3) m/s\nquery abs = pose of FILE relative_to sin in sin\n")
    code, _, err = run_cli("check", str(path))
    assert code == 0, err


def _near_world_names() -> list[str]:
    from compiler.resolve.reserved_names import GLOBALS
    candidates = set()
    for name in GLOBAL_LISTED + ("split", "Column", "fail", "cos", "sqrt", "strtod", "fopen", "quoted", "invalid", "read_line",
                                 "ptrdiff_t", "time"):
        candidates |= {name.lower(), name.upper(), name.capitalize(), name + "1", "x" + name, "my_" + name}
    # Names that differ only in case (`Abs`, `ABS`) have guards of their own: all compile in one unit.
    return sorted(n for n in candidates if _accepted(n) and n not in GLOBALS)


@pytest.mark.compiles
def test_names_near_the_macros_and_world_names_near_the_global_names_compile_with_gcc_and_clang(tmp_path):
    """The worlds of the names next to the macros (_near_name_sources), and accepted world names next to
    global ones (`Sin`, `sin1`, `file`, `Split`), build; their sources, with the driver of `worldc run`,
    compile with g++ and clang++ under -std=gnu++98 (_compile_failures). One unit for both (Eigen and the
    runtime parsed once per compiler): the first two worlds come first, so their code sees the headers
    alone, as it would in a unit of its own, and every world is in a namespace of its own."""
    from compiler import emit, pipeline
    near = _near_name_sources(tmp_path)
    names = _near_world_names()
    assert {"Sin", "sin1", "file", "Split"} <= set(names) and len(names) > 50
    includes = []
    for name in names:
        path = tmp_path / f"{name}.world"
        path.write_text(f"world {name}\n\nframe A : RootFrame\n    position cartesian input\n\n"
                        "query q = position of A at cartesian input relative_to RootFrame in RootFrame\n")
        code, _, err = run_cli("build", str(path), "-o", str(tmp_path / name))
        assert code == 0, err[:2000]
        includes.append(f'#include "{tmp_path / name / name}.cpp"\n')
    # One driver after every world: its helpers' unqualified uses would be ambiguous with a world's namespace.
    _, plan = pipeline.plan_world(str(tmp_path / f"{names[0]}.world"))
    (tmp_path / names[0] / "main.cpp").write_text(emit.emit_driver(plan))
    unit = tmp_path / "worlds.cpp"
    unit.write_text("".join(f'#include "{s}"\n' for s in near) + "".join(includes) + f'#include "{tmp_path / names[0]}/main.cpp"\n')
    failures = _compile_failures(unit)
    assert not failures, "\n".join(failures)


@pytest.mark.compiles
def test_typeof_is_refused(tmp_path):
    """`typeof` is a keyword of g++ and clang++ under -std=gnu++98: `struct typeof {}` does not compile."""
    assert _check(tmp_path, "typeof", "world w\n\nframe typeof : RootFrame\n")[0][:3] == (3, 7, "E206")
    result = subprocess.run(["g++", "-std=gnu++98", "-fsyntax-only", "-x", "c++", "-"], input="struct typeof {};\n",
                            capture_output=True, text=True)
    assert result.returncode != 0


# --- Names the generated code makes in the world's namespace -----------------------------------------
# A query named `make_aero_A` (the factory of aero element A) or `grid_W` (the data of gridded wind W) passed
# `check`; the View's member function then hid the world's identifier, and g++ failed in the View's
# constructor ("no matching function for call to LiftingLine(make_aero_A_type)").

def test_a_query_named_like_a_generated_identifier_is_refused(tmp_path):
    text = (ROOT / "examples" / "refueling.world").read_text()
    errors = _check(tmp_path, "aero", text + "query make_aero_ReceiverAero = pose of ProbeTip relative_to ECEF in ECEF\n"
                    "query grid_Turbulence = pose of ProbeTip relative_to ECEF in ECEF\n"
                    "query sections_ReceiverWing = pose of ProbeTip relative_to ECEF in ECEF\n")
    line = text.count("\n") + 1
    assert [(l, c, e) for l, c, e, _ in errors] == [(line, 7, "E206"), (line + 1, 7, "E206")]
    assert errors[0][3] == "'make_aero_ReceiverAero' cannot name a query: it is what the generated code makes of aero element 'ReceiverAero'"
    assert errors[1][3] == "'grid_Turbulence' cannot name a query: it is what the generated code makes of wind field 'Turbulence'"
    typed = _check(tmp_path, "typed", "world w\n\nframe A : RootFrame\nwind type : A\n    model steady\n    velocity (1, 2, 3) m/s\n"
                   "query grid = pose of A relative_to RootFrame in A\n")
    assert typed == [(7, 7, "E206", "'grid' cannot name a query: 'grid_type', its type, is also what the generated code makes of wind field 'type'")]


@pytest.mark.compiles
@pytest.mark.parametrize("example", ("refueling", "approach"))
def test_queries_and_frames_named_like_the_generated_identifiers_compile(tmp_path, example):
    """Every identifier of an example's generated code and driver (its aero factories, grid data, members,
    typedefs, the driver's locals) that `check` accepts, as a query name and as a frame name in the same
    world, builds and compiles with g++ and clang++: a name the templates start to use is tested here."""
    from compiler import emit, pipeline
    source = ROOT / "examples" / f"{example}.world"
    text = source.read_text()
    _, plan = pipeline.plan_world(str(source))
    files = emit.emit_world(plan)
    files["main.cpp"] = emit.emit_driver(plan)
    words = set().union(*(re.findall(r"\b[A-Za-z][A-Za-z0-9_]*\b", t) for t in files.values()))
    declared = set(re.findall(r"^(?:frame|wind|aero|surface|camera|magnetic_model|sun|station|terrain|query)\s+(\w+)", text, re.M))
    subject = re.search(r"^frame\s+(\w+)", text, re.M).group(1)
    names = sorted(n for n in words if _accepted(n) and n not in declared)
    assert len(names) > 200
    units = []
    for kind in ("query", "frame"):
        if kind == "query":
            extra = [f"query {n} = pose of {subject} relative_to RootFrame in {subject}" for n in names]
            extra = [line for n, line in zip(names, extra) if not n.startswith(("make_aero_", "grid_", "terrain_"))]  # refused
        else:
            extra = [line for n in names for line in (f"frame {n} : {subject}", "    position cartesian input")]
        world = f"{example}_{kind}"
        path = tmp_path / f"{world}.world"
        path.write_text(text.replace(f"world {example}", f"world {world}", 1) + "\n" + "\n".join(extra) + "\n")
        for data in [*(ROOT / "examples").glob("*.grid"), *(ROOT / "examples").glob("*.terrain")]:
            (tmp_path / data.name).write_bytes(data.read_bytes())
        code, _, err = run_cli("build", str(path), "-o", str(tmp_path / world))
        assert code == 0, err[:3000]
        _, plan = pipeline.plan_world(str(path))
        (tmp_path / world / "main.cpp").write_text(emit.emit_driver(plan))
        unit = tmp_path / world / "all.cpp"
        unit.write_text(f'#include "{world}.cpp"\n#include "main.cpp"\n')
        units.append(unit)
    failures = [f"{unit.parent.name}: {f}" for unit in units for f in _compile_failures(unit, ("c++98",))]
    assert not failures, "\n".join(failures)


def _compile_failures(unit: Path, standards=("gnu++98",)) -> list[str]:
    """The strict syntax checks of `unit` by g++ and clang++ under each standard that fail, with their errors.
    gnu++98 by default: its predefined macros (`linux`, `unix`) and keywords (`typeof`) are -std=c++98's
    and more, and both define _GNU_SOURCE, so the headers declare the same names: a name that compiles
    under gnu++98 compiles under c++98 (the generated code's own C++98 checks are test_generated's)."""
    failures = []
    for compiler in ("g++", "clang++"):
        for standard in standards:
            command = [compiler, f"-std={standard}", "-pedantic", "-Wall", "-Wextra", "-Werror", "-fsyntax-only",
                       "-I", str(ROOT / "runtime" / "include"), "-isystem", "/usr/include/eigen3", str(unit)]
            result = subprocess.run(command, capture_output=True, text=True)
            if result.returncode != 0:
                failures.append(f"{compiler} -std={standard}:\n{result.stderr[:4000]}")
    return failures

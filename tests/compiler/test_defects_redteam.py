"""Defects found by trying to break the fixes of issue 11 (reliability) as its acceptance checks would,
one test per defect, named after what it reproduces.

Every run of worldc here is a child process with a time limit, so that a regression to a hang or to a
quadratic walk fails the test instead of stopping the suite.
"""

from __future__ import annotations

import os
import stat
import subprocess
import time

import pytest

from conftest import ROOT, WORLDC, run_worldc_forked
from compiler.diagnostics import SHOWN

TIMEOUT = 20  # seconds


def worldc(*args, timeout: float = TIMEOUT, env: dict | None = None) -> subprocess.CompletedProcess:
    """worldc in a process of its own with a time limit: forked from this one (conftest.run_worldc_forked),
    which has worldc imported, not a new Python each; `env` added to this one's environment."""
    try:
        return run_worldc_forked(*map(str, args), timeout=timeout, env=env)
    except subprocess.TimeoutExpired:
        pytest.fail(f"worldc {' '.join(map(str, args))} ran longer than {timeout} s")


def _deep_twist_world(frames: int) -> str:
    """A pose chain P0 <- P1 <- ... under E, each frame's twist parent two levels up (a twist tree that
    differs from the pose tree), every frame moving; motion and wind queries at the bottom."""
    lines = ["world deep", "    earth E", "", "frame E : RootFrame"]
    for i in range(frames):
        lines += [f"frame P{i} : {'E' if i == 0 else f'P{i - 1}'}",
                  "    position cartesian (1, 0, 0) m" if i % 2 else "    orientation euler321 input",
                  f"    twist_parent {'E' if i < 2 else f'P{i - 2}'}",
                  f"    velocity input in P{i}", "    angular_velocity input in E"]
    last = f"P{frames - 1}"
    lines += [f"wind S : {last}", "    model vortex_pair", "    profile lamb_oseen", "    span 10 m",
              "    core_radius 1 m", "    circulation input",
              f"query v = velocity of {last} relative_to P{frames - 2} in E",
              f"query tw = twist of {last} at cartesian (1, 2, 3) m relative_to P3 in {last}",
              f"query r = relative_wind of {last} in E", ""]
    return "\n".join(lines)


def test_deep_twist_chain_plans_in_linear_time(tmp_path):
    """10,000 frames whose twist chains cross a 10,000-deep pose chain: each lever arm's lowest common
    ancestor was found by walking the pose chain, so `check` took about 110 s (quadratic)."""
    world = tmp_path / "deep.world"
    world.write_text(_deep_twist_world(10_000))
    start = time.monotonic()
    done = worldc("check", world, timeout=120)
    assert done.returncode == 0, done.stderr
    assert time.monotonic() - start < 30


GRID_WORLD = """world g
    earth E

frame E : RootFrame
wind G : E
    model grid
    file "g.grid"
query w = wind of E in E
"""


def test_grid_size_with_thousands_of_digits_is_a_located_error(tmp_path):
    """Python's int() refuses more than 4,300 digits with a ValueError: `size 2 2 99...9` (5,000 nines)
    was an internal error (exit 70), not E331."""
    (tmp_path / "g.grid").write_text("worldc-wind-grid 1\norigin 0 0 0\nspacing 1 1 1\nsize 2 2 " + "9" * 5000 + "\n")
    (tmp_path / "g.world").write_text(GRID_WORLD)
    done = worldc("check", tmp_path / "g.world")
    assert done.returncode == 1, done.stderr
    assert "error[E331]" in done.stderr and "g.grid:4:10:" in done.stderr and "too large" in done.stderr
    assert len(done.stderr) < 2000  # the 5,000 digits are not echoed


SMALL_WORLD = """world s

frame A : RootFrame
    position cartesian input
query p = position of A relative_to RootFrame in RootFrame
"""
HEADER = "t,A.position.x,A.position.y,A.position.z\n"


def run_csv(tmp_path, cache, text: str | bytes, world: str = SMALL_WORLD) -> subprocess.CompletedProcess:
    (tmp_path / "s.world").write_text(world)
    (tmp_path / "in.csv").write_bytes(text if isinstance(text, bytes) else text.encode())
    env = dict(__import__("os").environ, **cache)
    return worldc("run", tmp_path / "s.world", "--inputs", tmp_path / "in.csv", timeout=300, env=env)


@pytest.mark.parametrize("field", ["0x10", "0x1p3", "-0X1.8P1", "0x0"])
def test_csv_hex_float_is_not_a_number(tmp_path, cache, field):
    """strtod reads C99 hexadecimal floats: `0x10` was read as 16 and `0x1p3` as 8. Decided: a CSV value
    is a decimal number (the .world syntax), or a spelling of NaN or infinity that validation refuses."""
    done = run_csv(tmp_path, cache, HEADER + f"0,{field},2,3\n")
    assert done.returncode == 1, done.stdout
    assert f"in.csv:2: error: column 'A.position.x': '{field}' is not a number" in done.stderr, done.stderr


@pytest.mark.parametrize("field, value", [("+5", "5"), (" 5 ", "5"), (".5", "0.5"), ("5.", "5"), ("-0", "-0"), ("1E2", "100"),
                                          ("4e-324", "4.9406564584124654e-324")])
def test_csv_decimal_spellings_are_read(tmp_path, cache, field, value):
    done = run_csv(tmp_path, cache, HEADER + f"0,{field},2,3\n")
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines()[1] == f"0,{value},2,3"


SHAPE_WORLD = """world s
    earth E

frame E : RootFrame
frame B : E
    velocity input in B
    angular_velocity zero

aero X : B
    density 1.2 kg/m^3

surface S : X
    section (0, -5, 0) m chord 1 m
    section (0, 5, 0) m chord 1 m
    shape input
    stations 4

query d = delta_wrench of X in B
query c = circulation of S
"""
SHAPE_HEADER = ("t,B.velocity.x,B.velocity.y,B.velocity.z," + ",".join(
    f"S.section_{k}.{c}" for k in (1, 2) for c in ("x", "y", "z", "chord", "twist")) + "\n")


@pytest.mark.parametrize("second, why", [("0,-5,0", "two sections at one point"), ("7,-5,0", "a span along x"),
                                         ("1e9,-5,1e-300", "a span along x within 1e-9")])
def test_degenerate_shape_input_is_refused_not_nan(tmp_path, cache, second, why):
    """`shape input` sections that pass their domains but make a degenerate surface (a zero span, a span
    along x) gave NaN loads and circulations with exit 0; inputs that pass validation must never give a
    non-finite output. The shape is now checked as a whole (worldc::aero::is_valid) in synchronize."""
    good = "0,-50,0,0,0,-5,0,1,0,0,5,0,1,0\n"
    bad = f"1,-50,0,0,0,-5,0,1,0,{second},1,0\n"
    done = run_csv(tmp_path, cache, SHAPE_HEADER + good + bad, SHAPE_WORLD)
    assert done.returncode == 1, (why, done.stdout)
    assert "in.csv:3: error: 'S' shape is not a valid surface (two sections at one point, or a strip along x)" in done.stderr, done.stderr


def test_check_with_errors_into_a_closed_pipe_still_exits_1(tmp_path):
    """`worldc check bad.world 2>&1 | head -1`: the reader left, the BrokenPipeError handler returned 0,
    so a world with errors "passed" check (with `set -o pipefail`, or reading $PIPESTATUS)."""
    lines = ["world w", ""] + [f"frame A{i} : B{i}\nframe B{i} : A{i}" for i in range(2000)]
    (tmp_path / "w.world").write_text("\n".join(lines) + "\n")
    process = subprocess.Popen([WORLDC, "check", str(tmp_path / "w.world")], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    process.stdout.close()
    process.stderr.close()  # nobody reads: every write of the diagnostics meets a closed pipe
    assert process.wait(timeout=TIMEOUT) == 1


# An output path that is a device or a named pipe: written into, as a shell redirection would, never replaced
# by a regular file through the temporary-and-rename (as root, `run -o /dev/null` replaced the system's
# /dev/null by a regular file). The devices here are made in tmp_path, never the system's.

def _device(path, minor: int):
    if os.geteuid() != 0:
        pytest.skip("mknod needs root")
    os.mknod(path, stat.S_IFCHR | 0o666, os.makedev(1, minor))  # 1,3: null; 1,7: full
    return path


def _outputs(tmp_path, name: str):
    """(command, output) pairs whose output is tmp_path/name(.dot for graph)."""
    world = tmp_path / "s.world"
    world.write_text(SMALL_WORLD)
    (tmp_path / "in.csv").write_text(HEADER + "0,1,2,3\n")
    return {
        "run": (["run", world, "--inputs", tmp_path / "in.csv", "-o", tmp_path / name], tmp_path / name),
        "depfile": (["build", world, "-o", tmp_path / "out", "--depfile", tmp_path / name], tmp_path / name),
        "graph": (["graph", world, "-o", tmp_path / (name + ".dot")], tmp_path / (name + ".dot")),
    }


@pytest.mark.parametrize("command", ["run", "depfile", "graph"])
def test_output_to_a_null_device_keeps_the_device(tmp_path, cache, command):
    args, path = _outputs(tmp_path, "null")[command]
    _device(path, 3)
    done = worldc(*args, timeout=300, env=dict(os.environ, **cache))
    assert done.returncode == 0, done.stderr
    assert stat.S_ISCHR(os.stat(path).st_mode), "the device was replaced by a regular file"
    assert not [p.name for p in tmp_path.iterdir() if p.name.startswith(".")], "a temporary file was left"


@pytest.mark.parametrize("command", ["run", "depfile", "graph"])
def test_output_to_a_full_device_is_a_user_error(tmp_path, cache, command):
    args, path = _outputs(tmp_path, "full")[command]
    _device(path, 7)
    done = worldc(*args, timeout=300, env=dict(os.environ, **cache))
    assert done.returncode == 1, done.stderr
    assert f"{path}: error: cannot write the" in done.stderr and "no space left" in done.stderr, done.stderr
    assert stat.S_ISCHR(os.stat(path).st_mode)


@pytest.mark.parametrize("command", ["run", "depfile", "graph"])
def test_output_to_a_named_pipe(tmp_path, cache, command):
    """Without a reader: a user error at once (opening it to write would wait for one); with a reader, the
    reader gets the file."""
    import threading
    args, path = _outputs(tmp_path, "pipe")[command]
    os.mkfifo(path)
    env = dict(os.environ, **cache)
    done = worldc(*args, timeout=300, env=env)
    assert done.returncode == 1 and "no reader" in done.stderr, done.stderr
    received = []
    reader = threading.Thread(target=lambda: received.append(open(path, "rb").read()), daemon=True)
    reader.start()
    time.sleep(0.2)
    done = worldc(*args, timeout=300, env=env)
    reader.join(timeout=TIMEOUT)
    assert done.returncode == 0, done.stderr
    assert stat.S_ISFIFO(os.stat(path).st_mode)
    assert received and received[0], "the reader got nothing"


def test_run_output_through_a_symbolic_link(tmp_path, cache):
    """run's rename replaced a symbolic link -o LINK by a regular file (build writes through it)."""
    (tmp_path / "target.csv").write_text("")
    (tmp_path / "link.csv").symlink_to("target.csv")
    args, _ = _outputs(tmp_path, "unused")["run"]
    done = worldc(*args[:-1], tmp_path / "link.csv", timeout=300, env=dict(os.environ, **cache))
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "link.csv").is_symlink()
    assert (tmp_path / "target.csv").read_text().startswith("t,p.x")


# Second red-team pass: text as editors and spreadsheets save it, long inputs in messages, digits of other
# scripts, and literals too long for clang -pedantic.

def test_world_file_starting_with_a_byte_order_mark_is_read(tmp_path):
    """Editors on Windows start UTF-8 files with a byte-order mark: it gave 'E101 unexpected character
    U+FEFF' (run's CSV skipped one). It is skipped, and columns are counted after it."""
    (tmp_path / "ok.world").write_bytes(b"\xef\xbb\xbf" + SMALL_WORLD.encode())
    done = worldc("check", tmp_path / "ok.world")
    assert done.returncode == 0, done.stderr
    (tmp_path / "bad.world").write_bytes(b"\xef\xbb\xbfworld s\n\nframe A : Rot\n")
    done = worldc("check", tmp_path / "bad.world")
    assert done.returncode == 1 and "bad.world:3:11: error[E204]" in done.stderr, done.stderr


def test_csv_blank_lines_before_the_header_are_ignored(tmp_path, cache):
    """The reference says blank lines are ignored, but blank lines before the header gave 'the header line
    is empty'. Line numbers still count them."""
    done = run_csv(tmp_path, cache, "\ufeff\n  \r\n" + HEADER + "0,1,2,3\n")
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines() == ["t,p.x,p.y,p.z", "0,1,2,3"]
    done = run_csv(tmp_path, cache, "\n\n" + HEADER + "0,1,2,x\n")
    assert done.returncode == 1 and "in.csv:4: error: column 'A.position.z': 'x' is not a number" in done.stderr, done.stderr
    done = run_csv(tmp_path, cache, "\n\n" + HEADER.replace("t,", "time,"))
    assert done.returncode == 1 and "in.csv:3: error: unknown column 'time'" in done.stderr, done.stderr
    done = run_csv(tmp_path, cache, "\n \n")
    assert done.returncode == 1 and "in.csv:2: error: the file has no header" in done.stderr, done.stderr


def test_csv_with_old_mac_line_ends_is_read(tmp_path, cache):
    """Lines ending in a lone CR (old Mac OS) gave `unknown column 'A.position.z\\x0D0'`: a lone CR now ends
    a line, as LF and CRLF do."""
    done = run_csv(tmp_path, cache, (HEADER + "0,1,2,3\n1,4,5,6\n").replace("\n", "\r"))
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines() == ["t,p.x,p.y,p.z", "0,1,2,3", "1,4,5,6"]
    done = run_csv(tmp_path, cache, (HEADER + "0,1,2,3\n1,4,5,y\n").replace("\n", "\r"))
    assert done.returncode == 1 and "in.csv:3: error: column 'A.position.z': 'y' is not a number" in done.stderr, done.stderr


def test_constant_of_300000_digits_is_not_echoed_whole(tmp_path):
    """E310 quoted the whole constant: a 300,000-digit number gave a 300 kB message."""
    digits = "1" + "0" * 300_000
    (tmp_path / "w.world").write_text(SMALL_WORLD.replace("cartesian input", f"cartesian ({digits}, 2, 3) m"))
    done = worldc("check", tmp_path / "w.world")
    assert done.returncode == 1 and "error[E310]: '" + digits[:SHOWN] + "...' is too large for a double" in done.stderr, done.stderr
    assert len(done.stderr) < 1000


def test_long_name_is_not_echoed_whole(tmp_path):
    """A misspelt parent of 1,000 characters was quoted whole, in the message and in its note."""
    name = "B" * 1000
    (tmp_path / "w.world").write_text(f"world s\n\nframe {name} : RootFrame\nframe A : {name}x\n")
    done = worldc("check", tmp_path / "w.world")
    assert done.returncode == 1 and "error[E204]: unknown frame '" + "B" * SHOWN + "...'" in done.stderr, done.stderr
    assert "note: did you mean '" + "B" * SHOWN + "...'?" in done.stderr, done.stderr
    assert len(done.stderr) < 1000


def test_name_of_70000_characters_is_refused(tmp_path):
    """A frame named by 70,000 letters was accepted, and its CSV column and Status literals were longer than
    the 65,536 characters clang -pedantic accepts: names have at most 1,024 characters (C++98 Annex B's
    significant characters of an identifier)."""
    name = "B" * 70_000
    (tmp_path / "w.world").write_text(SMALL_WORLD.replace("frame A ", f"frame {name} ").replace("position of A ", f"position of {name} "))
    done = worldc("check", tmp_path / "w.world")
    assert done.returncode == 1, done.stderr
    assert "w.world:3:7: error[E206]: '" + "B" * SHOWN + "...' cannot name a frame: a name has at most 1024 characters" in done.stderr, done.stderr
    (tmp_path / "ok.world").write_text(SMALL_WORLD.replace("frame A ", f"frame {name[:1024]} ").replace("position of A ", f"position of {name[:1024]} "))
    done = worldc("check", tmp_path / "ok.world")
    assert done.returncode == 0, done.stderr[:2000]


def test_station_count_of_1e308_is_printed_short(tmp_path):
    """`stations 1e308` was printed as a 309-digit whole number in E341."""
    world = SHAPE_WORLD.replace("    shape input\n    stations 4\n", "    stations 1e308\n").replace("query c = circulation of S\n", "")
    (tmp_path / "w.world").write_text(world)
    done = worldc("check", tmp_path / "w.world")
    assert done.returncode == 1 and "error[E341]: 1e+308 stations: a surface has from 2 to 1000 strips" in done.stderr, done.stderr


@pytest.mark.parametrize("count", ["\u0662", "\uff12", "\u00b2", "2\u0662", "0" * 5000 + "2"],
                         ids=["arabic_indic_two", "fullwidth_two", "superscript_two", "mixed", "5001_digits"])
def test_sources_in_digits_of_other_scripts_is_usage_error(tmp_path, count):
    """`--sources ٢` (Arabic-Indic two) was taken as 2: str.isdigit() accepts the digits of every script
    (and '²', on which int() then failed). Only ASCII digits make a count."""
    (tmp_path / "s.world").write_text(SMALL_WORLD)
    done = worldc("build", tmp_path / "s.world", "-o", tmp_path / "out", "--sources", count)
    assert done.returncode == 2 and "expected a whole number from 1 to 64" in done.stderr, done.stderr
    assert not (tmp_path / "out").exists()
    assert len(done.stderr) < 1000


@pytest.mark.compiles
def test_driver_of_600_queries_compiles_with_clang_pedantic(tmp_path):
    """With about 500 queries the output header of run's driver was one string literal of more than 65,536
    characters, which clang -pedantic refuses (-Woverlength-strings; g++ accepts it)."""
    from compiler import emit, pipeline
    queries = "".join(f"query pose_of_the_probe_relative_to_the_root_number_{i} = pose of A relative_to RootFrame in RootFrame\n"
                      for i in range(600))
    (tmp_path / "big.world").write_text(SMALL_WORLD + queries)
    _, plan = pipeline.plan_world(str(tmp_path / "big.world"))
    files = emit.emit_world(plan)
    files["main.cpp"] = emit.emit_driver(plan)
    assert sum(len(c.output_columns) for c in plan.queries) > 4000
    emit.write_files(tmp_path / "out", files)
    for name in ("main.cpp", plan.source):
        command = ["clang++", "-std=c++98", "-pedantic", "-Werror", "-fsyntax-only", "-I", str(tmp_path / "out"),
                   "-I", str(ROOT / "runtime" / "include"), "-isystem", "/usr/include/eigen3", str(tmp_path / "out" / name)]
        result = subprocess.run(command, capture_output=True, text=True, timeout=600)
        assert result.returncode == 0, result.stderr[:3000]


def test_fuzz_world_name_longer_than_a_file_name_is_refused(tmp_path):
    """Found by the fuzzer's long run (seed 2, m5791): a world named by 300 characters passed check, and
    build exited 70 with 'File name too long', since the world's name is its files' name."""
    from compiler.resolve.resolver import MAX_WORLD_NAME
    for length, code in ((MAX_WORLD_NAME + 1, 1), (300, 1), (MAX_WORLD_NAME, 0)):
        name = "w" * length
        path = tmp_path / "long.world"
        path.write_text(f"world {name}\n\nframe A : RootFrame\n")
        out = tmp_path / f"out{length}"
        done = subprocess.run([WORLDC, "build", str(path), "-o", str(out)], capture_output=True, text=True)
        assert done.returncode == code, done.stderr
        if code:
            assert "long.world:1:7: error[E206]:" in done.stderr and "internal error" not in done.stderr, done.stderr
        else:
            assert sorted(p.name for p in out.iterdir()) == [f"{name}.cpp", f"{name}.hpp"]
            done = subprocess.run([WORLDC, "build", str(path), "-o", str(out), "--sources", "64"], capture_output=True, text=True)
            assert done.returncode == 0 and (out / f"{name}_64.cpp").exists(), done.stderr


def test_output_folder_whose_name_is_too_long_is_a_user_error(tmp_path):
    """An output path with a 300-character component: exit 1, the path named, no traceback."""
    path = tmp_path / "w.world"
    path.write_text("world w\n\nframe A : RootFrame\n")
    out = tmp_path / ("d" * 300)
    done = subprocess.run([WORLDC, "build", str(path), "-o", str(out)], capture_output=True, text=True)
    assert done.returncode == 1 and "error: cannot write" in done.stderr and "too long" in done.stderr, done.stderr
    assert "internal error" not in done.stderr and not any(tmp_path.glob("d*"))

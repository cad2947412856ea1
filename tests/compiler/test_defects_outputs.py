"""Issue 11, defects 6 and 9: the paths worldc writes and reads.

Defect 6: a path the user gave that cannot be written (or read) is a user error (exit 1, a message naming
the path and why), not an internal error (exit 70), and nothing is written when it is reported.
Defect 9: `build` writes each file through a temporary file and a rename, keeps unchanged files
untouched, and removes the source files an earlier build with more --sources left (only its own).
"""

from __future__ import annotations

import errno
import os
import subprocess

import pytest

from compiler import emit
from conftest import ROOT, run_cli

UAV = str(ROOT / "examples" / "uav_camera.world")
TINY = """world tiny

frame A : RootFrame
    position cartesian input

frame B : A
    position cartesian (1, 2, 3) m

query b_in_root = position of B relative_to RootFrame in RootFrame
query a_in_b = pose of A relative_to B in B
"""


def _tree(folder) -> dict[str, bytes | None]:
    """Every path under `folder` with its bytes (None for a folder): to show that nothing changed."""
    return {str(p.relative_to(folder)): None if p.is_dir() else p.read_bytes() for p in sorted(folder.rglob("*"))}


def _assert_user_error(code: int, err: str, path) -> None:
    assert code == 1, err
    assert str(path) in err.split(": error:")[0], err
    assert "internal error" not in err and "Traceback" not in err, err


# ---- Defect 6: unwritable and unreadable paths are user errors.

def _cases(tmp):
    """(arguments, the path the message must name), against a folder holding a folder, a file and inputs."""
    inputs = str(tmp / "in.csv")
    return {
        "build -o FILE": (["build", UAV, "-o", str(tmp / "file")], tmp / "file"),
        "build -o FILE/sub": (["build", UAV, "-o", str(tmp / "file" / "sub")], tmp / "file" / "sub"),
        "build -o /proc/x": (["build", UAV, "-o", "/proc/x"], "/proc/x"),
        "build --depfile DIR": (["build", UAV, "-o", str(tmp / "out"), "--depfile", str(tmp / "dir")], tmp / "dir"),
        "build --depfile /nonexistent/x.d": (["build", UAV, "-o", str(tmp / "out"), "--depfile", "/nonexistent/x.d"], "/nonexistent/x.d"),
        "build -o DIR with DIR/NAME.hpp a folder": (["build", UAV, "-o", str(tmp / "dir")], tmp / "dir" / "uav_camera.hpp"),
        "graph -o /proc/x.dot": (["graph", UAV, "-o", "/proc/x.dot"], "/proc/x.dot"),
        "graph -o /proc/x/g.dot": (["graph", UAV, "-o", "/proc/x/g.dot"], "/proc/x/g.dot"),
        "graph -o DIR.dot": (["graph", UAV, "-o", str(tmp / "g.dot")], tmp / "g.dot"),
        "graph -o FILE/g.dot": (["graph", UAV, "-o", str(tmp / "file" / "g.dot")], tmp / "file" / "g.dot"),
        "graph -o g.txt": (["graph", UAV, "-o", str(tmp / "g.txt")], tmp / "g.txt"),
        "run -o DIR": (["run", UAV, "--inputs", inputs, "-o", str(tmp / "dir")], tmp / "dir"),
        "run -o /proc/x/out.csv": (["run", UAV, "--inputs", inputs, "-o", "/proc/x/out.csv"], "/proc/x/out.csv"),
        "run --inputs DIR": (["run", UAV, "--inputs", str(tmp / "dir"), "-o", str(tmp / "out.csv")], tmp / "dir"),
        "run --inputs missing": (["run", UAV, "--inputs", str(tmp / "missing.csv"), "-o", str(tmp / "out.csv")], tmp / "missing.csv"),
    }


CASES = list(_cases(ROOT))


@pytest.mark.parametrize("case", CASES)
def test_defect6_unusable_path_is_a_user_error_and_writes_nothing(case, tmp_path, monkeypatch, cache):
    monkeypatch.setenv("XDG_CACHE_HOME", cache["XDG_CACHE_HOME"])
    (tmp_path / "dir" / "uav_camera.hpp").mkdir(parents=True)
    (tmp_path / "g.dot").mkdir()
    (tmp_path / "file").write_text("a file\n")
    (tmp_path / "in.csv").write_text("t\n0\n")
    before = _tree(tmp_path)
    args, path = _cases(tmp_path)[case]
    code, _, err = run_cli(*args)
    _assert_user_error(code, err, path)
    assert _tree(tmp_path) == before
    assert not os.path.exists("/proc/x") and not os.path.exists("/nonexistent")


@pytest.mark.skipif(os.geteuid() == 0, reason="root reads a file of mode 000")
def test_defect6_unreadable_inputs_are_a_user_error(tmp_path):
    (tmp_path / "in.csv").write_text("t\n0\n")
    (tmp_path / "in.csv").chmod(0)
    code, _, err = run_cli("run", UAV, "--inputs", str(tmp_path / "in.csv"), "-o", str(tmp_path / "out.csv"))
    _assert_user_error(code, err, tmp_path / "in.csv")
    assert "permission denied" in err and not (tmp_path / "out.csv").exists()


def test_defect6_depfile_in_the_output_folder_it_makes(tmp_path):
    """worldc.cmake's case: the depfile's folder is the output folder, which build creates."""
    out = tmp_path / "a" / "b"
    code, _, err = run_cli("build", UAV, "-o", str(out), "--depfile", str(out / "uav_camera.d"))
    assert code == 0, err
    assert sorted(p.name for p in out.iterdir()) == ["uav_camera.cpp", "uav_camera.d", "uav_camera.hpp"]


# ---- Defect 9: stale and torn outputs.

def _link_folder(folder) -> subprocess.CompletedProcess:
    """Compile every .cpp of `folder` as strict C++98 and link the objects into one (ld -r reports any
    definition made twice, as the link of a program would)."""
    objects = []
    for source in sorted(folder.glob("*.cpp")):
        target = folder.parent / (source.stem + ".o")
        done = subprocess.run(["g++", "-std=c++98", "-pedantic", "-Wall", "-Wextra", "-Werror", "-c", "-I", str(ROOT / "runtime" / "include"),
                               "-isystem", "/usr/include/eigen3", str(source), "-o", str(target)], capture_output=True, text=True)
        assert done.returncode == 0, done.stderr
        objects.append(str(target))
    return subprocess.run(["ld", "-r", *objects, "-o", str(folder.parent / "all.o")], capture_output=True, text=True)


@pytest.mark.compiles
def test_defect9_fewer_sources_remove_the_stale_sources(tmp_path):
    world = tmp_path / "tiny.world"
    world.write_text(TINY)
    out = tmp_path / "out"
    for count in ("3", "2", "1"):
        code, _, err = run_cli("build", str(world), "-o", str(out), "--sources", count)
        assert code == 0 and err == "", err
    assert sorted(p.name for p in out.iterdir()) == ["tiny.cpp", "tiny.hpp"]
    linked = _link_folder(out)
    assert linked.returncode == 0, linked.stderr


def test_defect9_a_users_file_with_a_source_name_is_kept(tmp_path):
    world = tmp_path / "tiny.world"
    world.write_text(TINY)
    out = tmp_path / "out"
    out.mkdir()
    mine = {"tiny_2.cpp": b"// my own code\n", "tiny_3.cpp": b"// Generated by worldc from other.world with templates/world.cpp.j2. DO NOT EDIT.\n",
            "tiny_x.cpp": b"", "other_2.cpp": b""}
    for name, data in mine.items():
        (out / name).write_bytes(data)
    code, _, err = run_cli("build", str(world), "-o", str(out))
    assert code == 0, err
    assert {name: (out / name).read_bytes() for name in mine} == mine
    for name in ("tiny_2.cpp", "tiny_3.cpp"):
        assert f"{out / name}: warning: kept" in err, err
    assert "tiny_x.cpp" not in err and "other_2.cpp" not in err


def test_defect9_unchanged_rebuild_keeps_the_mtimes(tmp_path):
    out = tmp_path / "out"
    assert run_cli("build", UAV, "-o", str(out), "--depfile", str(out / "uav_camera.d"))[0] == 0
    for path in out.iterdir():
        os.utime(path, ns=(10**18, 10**18))
    before = _tree(out)
    assert run_cli("build", UAV, "-o", str(out), "--depfile", str(out / "uav_camera.d"))[0] == 0
    assert _tree(out) == before
    assert all(path.stat().st_mtime_ns == 10**18 for path in out.iterdir())


def test_defect9_failed_rename_keeps_the_old_file_and_no_temporary(tmp_path, monkeypatch):
    out = tmp_path / "out"
    assert run_cli("build", UAV, "-o", str(out))[0] == 0
    (out / "uav_camera.cpp").chmod(0o640)
    before = _tree(out)

    def refuse(source, target):
        raise OSError(errno.EIO, "Input/output error", str(target))

    monkeypatch.setattr(emit.files.os, "replace", refuse)
    code, _, err = run_cli("build", UAV, "-o", str(out), "--sources", "2")  # would change uav_camera.cpp
    monkeypatch.undo()
    _assert_user_error(code, err, out / "uav_camera.cpp")
    assert _tree(out) == before
    # A rename that works keeps the file's mode.
    assert run_cli("build", UAV, "-o", str(out), "--sources", "2")[0] == 0
    assert (out / "uav_camera.cpp").stat().st_mode & 0o777 == 0o640
    assert (out / "uav_camera_2.cpp").stat().st_mode & 0o777 == 0o666 & ~_umask()


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def test_defect9_a_symbolic_link_is_written_through(tmp_path):
    """The rename must not replace a user's link by a file: the file it points to is written."""
    real, out = tmp_path / "real", tmp_path / "out"
    real.mkdir()
    out.mkdir()
    (real / "uav_camera.hpp").write_text("old\n")
    (out / "uav_camera.hpp").symlink_to(real / "uav_camera.hpp")
    assert run_cli("build", UAV, "-o", str(out))[0] == 0
    assert (out / "uav_camera.hpp").is_symlink()
    assert (real / "uav_camera.hpp").read_bytes() == (ROOT / "generated" / "uav_camera" / "uav_camera.hpp").read_bytes()
    assert sorted(p.name for p in real.iterdir()) == ["uav_camera.hpp"]

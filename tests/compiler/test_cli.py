"""The command line: help, exit codes, describe, graph, and bad command-line usage."""

from __future__ import annotations


import pytest

from conftest import ROOT, run_cli, run_worldc

COMMANDS = ["check", "build", "graph", "describe", "run"]


@pytest.mark.parametrize("command", COMMANDS)
def test_help_of_every_command(command):
    code, out, _ = run_cli(command, "--help")
    assert code == 0 and "usage: worldc " + command in out


def test_usage_errors_exit_2():
    assert run_cli()[0] == 2
    assert run_cli("frobnicate")[0] == 2
    assert run_cli("build", str(ROOT / "examples" / "refueling.world"))[0] == 2  # -o missing
    assert run_cli("check", "a.world", "--bogus")[0] == 2


def test_launcher_runs_from_any_directory(tmp_path):
    done = run_worldc("check", str(ROOT / "examples" / "refueling.world"), cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    done = run_worldc("check", str(ROOT / "tests" / "errors" / "unknown_parent.world"), cwd=tmp_path)
    assert done.returncode == 1 and "error[E204]" in done.stderr and "Traceback" not in done.stderr


def test_check_reports_nothing_for_a_good_file(example):
    code, out, err = run_cli("check", str(example))
    assert (code, out, err) == (0, "", "")


def test_build_writes_nothing_on_error(tmp_path):
    code, _, _ = run_cli("build", str(ROOT / "tests" / "errors" / "unknown_parent.world"), "-o", str(tmp_path / "out"))
    assert code == 1 and not (tmp_path / "out").exists()


def test_describe_names_inputs_and_outputs_in_one_vocabulary():
    code, out, _ = run_cli("describe", str(ROOT / "examples" / "refueling.world"))
    assert code == 0
    rows = [line.split("  ") for line in out.splitlines()]
    inputs = [r[1] for r in rows if r[0] == "input"]
    outputs = [r[1] for r in rows if r[0] == "output"]
    assert inputs[0] == "t" and outputs[0] == "t"
    assert "TankerCarriedNED.position.latitude" in inputs and "TankerBody.orientation.yaw" in inputs
    assert "hdu_point_wgs84.at.x" in inputs
    assert "probe_in_drogue.position.x" in outputs and "probe_in_drogue.orientation.w" in outputs
    assert "probe_position.latitude" in outputs and "receiver_in_tanker.orientation.roll" in outputs
    units = {r[1]: r[2] for r in rows if r[0] == "input"}
    assert units["TankerCarriedNED.position.latitude"] == "rad" and units["Drogue.position.x"] == "m"
    assert len(set(inputs)) == len(inputs) and len(set(outputs)) == len(outputs)


def test_graph_dot_shows_both_trees(tmp_path):
    out = tmp_path / "g.dot"
    assert run_cli("graph", str(ROOT / "examples" / "refueling.world"), "-o", str(out))[0] == 0
    text = out.read_text()
    assert "cluster_pose" in text and "cluster_twist" in text
    assert '"pose.HoseExit" -> "pose.Drogue"' in text
    assert '"twist.ECEF" -> "twist.TankerBody"' in text  # the twist parent differs from the pose parent
    assert '"pose.TankerCarriedNED" -> "pose.TankerBody"' in text


def test_graph_svg(tmp_path):
    out = tmp_path / "g.svg"
    assert run_cli("graph", str(ROOT / "examples" / "uav_camera.world"), "-o", str(out))[0] == 0
    assert out.read_text().lstrip().startswith("<?xml") and "GimbalYaw" in out.read_text()


def test_graph_png(tmp_path):
    out = tmp_path / "g.png"
    assert run_cli("graph", str(ROOT / "examples" / "refueling.world"), "-o", str(out))[0] == 0
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and out.stat().st_size > 10_000


def test_graph_rejects_other_formats(tmp_path):
    code, _, err = run_cli("graph", str(ROOT / "examples" / "uav_camera.world"), "-o", str(tmp_path / "g.pdf"))
    assert code == 1 and ".dot, .svg or .png" in err


def test_build_expect_name_guards_the_cmake_file_names(tmp_path):
    (tmp_path / "other.world").write_text("world mine\nframe A : RootFrame\n")
    code, _, err = run_cli("build", str(tmp_path / "other.world"), "-o", str(tmp_path / "out"), "--expect-name", "other")
    assert code == 1 and "'world mine'" in err and not (tmp_path / "out").exists()
    assert run_cli("build", str(tmp_path / "other.world"), "-o", str(tmp_path / "out"), "--expect-name", "mine")[0] == 0


def test_depfile_lists_the_world_and_its_grid(tmp_path):
    world = ROOT / "examples" / "uav_camera.world"
    assert run_cli("build", str(world), "-o", str(tmp_path), "--depfile", str(tmp_path / "d"))[0] == 0
    text = (tmp_path / "d").read_text()
    assert text.split(":")[0].split() == [str(tmp_path / "uav_camera.cpp"), str(tmp_path / "uav_camera.hpp")]
    assert str(world) in text and str(ROOT / "examples" / "airfield_wind.grid") in text


def test_stamp_is_touched_and_is_the_depfiles_target(tmp_path):
    """--stamp: a build system compares the stamp, not the generated files, which keep their times when
    their bytes do not change."""
    import os
    world, out = ROOT / "examples" / "uav_camera.world", tmp_path / "out"
    args = ["build", str(world), "-o", str(out), "--depfile", str(out / "d"), "--stamp", str(out / "s")]
    assert run_cli(*args)[0] == 0
    assert (out / "d").read_text().split(":")[0].split() == [str(out / "s")]
    os.utime(out / "s", ns=(1, 1))
    header = (out / "uav_camera.hpp").stat().st_mtime_ns
    assert run_cli(*args)[0] == 0
    assert (out / "s").stat().st_mtime_ns > 1 and (out / "uav_camera.hpp").stat().st_mtime_ns == header


def test_a_stamp_that_cannot_be_written_is_refused_before_any_work(tmp_path):
    world, out = ROOT / "examples" / "uav_camera.world", tmp_path / "out"
    code, _, err = run_cli("build", str(world), "-o", str(out), "--stamp", str(tmp_path / "no" / "such" / "s"))
    assert code == 1 and "cannot write the stamp" in err and not out.exists(), err


def test_describe_into_a_closed_pipe_is_not_an_error():
    """`worldc describe X | head -1`: the reader leaves early; worldc stops quietly with exit code 0.
    (`true` reads nothing and exits at once, so every write of worldc meets a closed pipe.)"""
    import subprocess
    done = subprocess.run(f"'{ROOT / 'worldc'}' describe '{ROOT / 'examples' / 'refueling.world'}' | true; exit ${{PIPESTATUS[0]}}",
                          shell=True, executable="/bin/bash", capture_output=True, text=True)
    assert done.returncode == 0 and done.stderr == "", done.stderr


def test_run_says_when_it_compiles_and_not_on_a_cache_hit(tmp_path, cache):
    """Issue 18: the first `worldc run` of a world compiles it for up to minutes; it says so on stderr.
    The second run takes the program from the cache and prints nothing."""
    (tmp_path / "said.world").write_text("world said_compiling\nframe A : RootFrame\n    position cartesian input\n"
                                         "query p = position of A relative_to RootFrame in RootFrame\n")
    (tmp_path / "in.csv").write_text("t,A.position.x,A.position.y,A.position.z\n0,1,2,3\n")
    first = run_worldc("run", str(tmp_path / "said.world"), "--inputs", str(tmp_path / "in.csv"), env=cache)
    assert first.returncode == 0, first.stderr
    assert (f"worldc: compiling world 'said_compiling' and its CSV driver (first run of this version; cached in "
            f"{cache['XDG_CACHE_HOME']}/worldc/") in first.stderr, first.stderr
    second = run_worldc("run", str(tmp_path / "said.world"), "--inputs", str(tmp_path / "in.csv"), env=cache)
    assert second.returncode == 0 and second.stdout == first.stdout
    assert second.stderr == "", second.stderr


def test_graph_help_and_reference_list_every_format_it_writes():
    """Issue 18: graph writes .png too, but its --help and the reference listed only .dot|.svg."""
    from compiler.cli import graph
    _, out, _ = run_cli("graph", "--help")
    reference = (ROOT / "dsl" / "REFERENCE.md").read_text()
    synopsis = next(line for line in reference.splitlines() if line.startswith("worldc graph"))
    for suffix in graph.FORMATS:
        assert "OUT" + suffix in synopsis and "OUT" + suffix in out and suffix in out.split("--output")[-1]


def test_check_verbose_summarises_a_good_world_and_check_stays_silent(tmp_path):
    """Issue 18: `check --verbose` gives one line on success (counted here from the file by hand);
    plain `check` still prints nothing."""
    world = tmp_path / "small.world"
    world.write_text("world small\nframe A : RootFrame\n    position cartesian input\n"
                     "frame B : A\n    position cartesian (1, 0, 0) m\n"
                     "wind W : A\n    model steady\n    speed 3 m/s\n    from_azimuth 270 deg\n"
                     "query p = position of B relative_to RootFrame in RootFrame\n")
    assert run_cli("check", str(world)) == (0, "", "")
    assert run_cli("check", "--verbose", str(world)) == (0, f"{world}: 2 frames (1 moving), 1 query, 1 wind field, 0 aero elements: ok\n", "")
    code, out, err = run_cli("check", "-v", str(ROOT / "tests" / "errors" / "unknown_parent.world"))
    assert code == 1 and out == "" and "error[E204]" in err

"""Generated code follows the source: adding a query or a frame to a world only adds lines to each
generated file (no line of the others moves or changes), so that a reviewer's diff shows the addition
and nothing else."""

from __future__ import annotations

import difflib
import shutil
from pathlib import Path

import pytest

from compiler import emit, pipeline

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "examples" / "refueling.world"

# What is added right after the world block, at the top of the file (before every frame and query).
ADDITIONS = {
    "pose query sharing parts": "query added_pose = pose of ProbeTip relative_to Drogue in TankerBody as matrix\n",
    "position through the Earth": "query added_position = position of Drogue relative_to ReceiverHDU in ECEF\n",
    "reverse relative rotation": "query added_orientation = orientation of TankerBody relative_to ReceiverBody\n",
    "velocity query": "query added_velocity = velocity of Drogue relative_to ReceiverBody in ReceiverBody\n",
    "twist at a point": "query added_twist = twist of HoseExit at cartesian (1, 2, 3) m relative_to ECEF in TankerCarriedNED\n",
    "wind at a point": "query added_wind = wind of ReceiverBody at cartesian input in ReceiverBody\n",
    "relative wind": "query added_airflow = relative_wind of Drogue in Drogue\n",
    "wrench": "query added_wrench = wrench of Drogue at cartesian (0, 0, 1) m moved_to TankerBody in ECEF\n",
    "moving frame": "frame AddedTarget : RootFrame\n    position cartesian input\n    orientation euler321 input\n",
    "frame and query": ("frame AddedSensor : ReceiverBody\n    position cartesian (1, 0, -1) m\n"
                        "    orientation euler321 (0, 10, 0) deg\n"
                        "query added_sensor = pose of Drogue relative_to AddedSensor in AddedSensor\n"),
}


def _files(path: Path) -> dict[str, str]:
    result, plan = pipeline.plan_world(str(path))
    assert plan is not None, [d.message for d in result.sink.diagnostics]
    files = emit.emit_world(plan)
    files["main.cpp"] = emit.emit_driver(plan)
    return files


def _copy(folder: Path, addition: str) -> Path:
    """The example in `folder` (with the files it names), `addition` inserted after its world block."""
    shutil.copytree(EXAMPLE.parent, folder, ignore=shutil.ignore_patterns("*.md", "sim", "*.py", "*.sh"))
    path = folder / EXAMPLE.name
    lines = path.read_text().splitlines(keepends=True)
    first_frame = next(k for k, line in enumerate(lines) if line.startswith("frame "))
    path.write_text("".join(lines[:first_frame]) + addition + "\n" + "".join(lines[first_frame:]))
    return path


@pytest.mark.parametrize("case", list(ADDITIONS))
def test_an_addition_at_the_top_only_adds_lines(case, tmp_path):
    before = _files(_copy(tmp_path / "before", ""))
    after = _files(_copy(tmp_path / "after", ADDITIONS[case]))
    assert set(before) == set(after)
    added = 0
    for name in before:
        diff = list(difflib.ndiff(before[name].splitlines(), after[name].splitlines()))
        removed = [line for line in diff if line.startswith("- ")]
        assert not removed, f"{name}: lines removed or changed:\n" + "\n".join(removed[:10])
        added += sum(1 for line in diff if line.startswith("+ "))
    assert added > 0  # the addition is in the code: the test compares what it should

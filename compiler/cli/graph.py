"""`worldc graph`: the pose tree and the twist tree of a world as Graphviz .dot, or .svg or .png through `dot`."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

from .. import emit
from ..diagnostics import EnvironmentFailure, UserError


FORMATS = (".dot", ".svg", ".png")


def check_output(output: Path) -> None:
    """Raise UserError or emit.OutputError unless `output` names a file of a known format we may write."""
    if output.suffix.lower() not in FORMATS:
        raise UserError(f"{output}: error: the output of 'graph' ends in .dot, .svg or .png")
    emit.check_file(output)


def write_graph(world_plan, output: Path) -> None:
    text = emit.emit_graph(world_plan)
    suffix = output.suffix.lower()
    if suffix == ".dot":
        emit.write_bytes(output, text.encode("ascii"))
        return
    dot = shutil.which("dot")
    if dot is None:
        raise EnvironmentFailure(f"'dot' not found: install Debian's graphviz to write {suffix[1:].upper()} (or write .dot)")
    done = subprocess.run([dot, "-T" + suffix[1:]], input=text.encode("utf-8"), capture_output=True)
    if done.returncode != 0:
        raise EnvironmentFailure("graphviz failed: " + done.stderr.decode("utf-8", "replace").strip())
    emit.write_bytes(output, done.stdout)

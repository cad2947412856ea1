"""Stage 5, emit: a plan to file contents through the Jinja2 templates, and the only writer of files.

Input: `plan.Plan`; output: {file name: text}. Templates print; every decision was made by the plan.
`write_files` writes a file only when its bytes change, so build systems do not rebuild needlessly.
"""

from __future__ import annotations

import functools
from pathlib import Path

import jinja2

TEMPLATES = Path(__file__).resolve().parent.parent / "templates"


@functools.lru_cache(maxsize=1)
def _environment() -> jinja2.Environment:
    return jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(TEMPLATES)),
        undefined=jinja2.StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
        autoescape=False,
    )


def render(template: str, **context) -> str:
    """One template rendered and checked against the house rules for generated text."""
    text = _environment().get_template(template).render(template=template, **context)
    _check_text(template, text)
    return text


def emit_world(plan) -> dict[str, str]:
    """The header and the source files of one world."""
    files = {plan.header: render("world.hpp.j2", plan=plan)}
    for source in plan.sources:
        files[source.name] = render("world.cpp.j2", plan=plan, source=source)
    return files


def write_files(directory: Path, files: dict[str, str]) -> list[Path]:
    """Write each file whose bytes differ from what is there; returns the paths written."""
    directory.mkdir(parents=True, exist_ok=True)
    return [directory / name for name in sorted(files) if write_bytes(directory / name, files[name].encode("ascii"))]


def write_bytes(path: Path, data: bytes) -> bool:
    """Write `data` unless the file already holds exactly these bytes; True if it was written."""
    if path.exists() and path.read_bytes() == data:
        return False
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(data)
    return True


def _check_text(template: str, text: str) -> None:
    """Generated text is ASCII, LF-only, without trailing spaces, and ends with exactly one newline."""
    problems = []
    if not text.isascii():
        problems.append("non-ASCII text")
    if "\r" in text:
        problems.append("a CR")
    if not text.endswith("\n") or text.endswith("\n\n"):
        problems.append("not exactly one final newline")
    for number, line in enumerate(text.split("\n"), start=1):
        if line != line.rstrip():
            problems.append(f"trailing space on line {number}")
            break
    if "\n\n\n" in text:
        problems.append("two blank lines in a row")
    if problems:
        raise AssertionError(f"template {template} produced " + ", ".join(problems))

"""Stage 5, emit: a plan to file contents through the Jinja2 templates.

Input: `plan.Plan`; output: {file name: text}. `printed` spells the plan (with `spell`) into the strings
the templates print; every decision was made by the plan. Generated C++ is wrapped at 100 columns.
"""

from __future__ import annotations

import functools
from pathlib import Path

import jinja2

from . import printed, wrap

TEMPLATES = Path(__file__).resolve().parents[2] / "templates"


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
    if template.endswith((".cpp.j2", ".hpp.j2")):
        text = wrap.wrap_cpp(text)  # at most 100 columns, broken as a person would
    _check_text(template, text)
    return text


def emit_world(plan) -> dict[str, str]:
    """The header and the source files of one world."""
    text = printed.world(plan)
    files = {plan.header: render("world.hpp.j2", plan=text)}
    for source in text.sources:
        files[source.name] = render("world.cpp.j2", plan=text, source=source)
    return files


def emit_driver(plan) -> str:
    """The program behind `worldc run`: the world's CSV columns and query calls for the runtime's driver."""
    return render("driver.cpp.j2", plan=printed.driver(plan))


def emit_graph(plan) -> str:
    """The pose and twist trees in Graphviz's language (names and summaries: nothing to spell)."""
    return render("graph.dot.j2", plan=plan)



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

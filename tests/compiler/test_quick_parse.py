"""quick_parse, the parse without Lark, against Lark, the reference (dsl/world.lark).

Both must accept the same texts and give the same syntax tree: every .world file of the repository,
random valid worlds, the 10,000-frame scale world, a few hand-made corners of the grammar, and
thousands of mutants of the repository's files (most of which are syntax errors).
"""

from __future__ import annotations

import sys

import lark
import pytest

from conftest import ROOT
from compiler.read import lark_parse, parse
from compiler.read.quick_parse import quick_parse

sys.path.insert(0, str(ROOT / "tests" / "fuzz"))
sys.path.insert(0, str(ROOT / "bench"))
import mutate  # noqa: E402
import synth  # noqa: E402
import valid  # noqa: E402


def _lark(text: str):
    """Lark's declarations, or None where it refuses the text."""
    try:
        tree = lark_parse._parser().parse(text)
    except lark.exceptions.LarkError:
        return None
    return tuple(lark_parse._declaration(child) for child in tree.children)


def _text(data: bytes) -> str:
    return parse.decode_source("x.world", data).text + "\n"


def _agree(text: str) -> tuple | None:
    quick, reference = quick_parse(text), _lark(text)
    assert quick == reference, f"quick_parse and Lark differ on:\n{text[:2000]}"
    return quick


@pytest.mark.parametrize("name", [name for name, _ in mutate.SOURCES])
def test_every_world_file_of_the_repository(name):
    _agree(_text(dict(mutate.SOURCES)[name]))


def test_random_valid_worlds_and_the_scale_world_are_read_without_lark():
    texts = [valid.Gen(20261224, case).generate()["text"] + "\n" for case in range(100)]
    texts.append(synth.world_text(synth.make_world(2000, 1), 1) + "\n")
    for text in texts:
        assert _agree(text) is not None


CORNERS = [
    "",
    "# only a comment",
    "\n\n   \n# a\n\n",
    "world w\nframe A : B\n    position cartesian (1,\n   2 m, # a comment inside\n\n 3) m\n    orientation ned\n",
    "world w\nquery q = pose of A relative_to B in C\n",
    "world w\nquery q =\n",
    "frame A : B\n    position\n        cartesian (1, 2, 3)\n",
    "frame A : B\n      p 1\n    q 2\n",
    "frame A : B\n    p 1\n  q 2\n",
    "frame A : B\n\tp 1\n",
    "  world w\n",
    "world w\nframe A : B\n    p (1 m 2)\n",
    "world w\nframe A : B\n    p ()\n",
    "world w\nframe A : B\n    p (1,)\n",
    "world w\nframe A : B\n    p (1, 2\n",
    "world w\nframe A : B\n    p 1, 2)\n",
    "world w\nframe A : B\n    p (a, 2)\n",
    "world w\nframe A : B C\n",
    "world w\nframe A :\n",
    "world w\nframe A = \"f.txt\" 1e5 -2. .5 m/s kg/m^3 m^2/s N.m (1 m, -2 deg)\n",
    "world w\nframe A : B\n    file \"wake grid.txt\"\n    s \"unclosed\n",
    "world w\r\nframe A : B\n",
    "world w\nframe A : B\n    p 1 @\n",
    "world w\nframe A : B\n    p 1e\n    q 1e+ 5\n    r --1 +.5e-3\n",
    "world w # trailing\nframe A : B # trailing\n    p 1 # trailing\n# between\n    q 2\n",
    "world w\nframe A : B\n    p 1\n\n\n",
    "world w\nframe A : B\n    p 1\nworld",
    "world w\nframe A : B\n    p 1 \u00e9\n",
    "world\n",
    ": w\n",
]


@pytest.mark.parametrize("text", CORNERS)
def test_corners_of_the_grammar(text):
    _agree(text + "\n")


def test_mutants_of_the_repository_files():
    """3,000 mutants (tests/fuzz/mutate.py): Lark and quick_parse accept and refuse the same ones."""
    accepted = 0
    for case in range(3000):
        _, _, data = mutate.mutant(20261224, case)
        accepted += _agree(_text(data)) is not None
    assert 300 < accepted < 2700, accepted  # both outcomes were exercised


def test_the_comparison_can_fail():
    """A tree that differs in one span is not equal: the comparison above sees such a difference."""
    text = "world w\nframe A : B\n    p (1 m, 2)\n"
    quick = quick_parse(text)
    moved = quick_parse(text.replace("(1 m", "(1  m"))
    assert quick is not None and moved is not None and quick != moved

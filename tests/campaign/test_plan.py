"""The campaign file (examples/campaign/plan.py): located errors, and the approaches it draws, checked
against the distributions' closed-form moments with stated uncertainty."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from campaign import plan

KEYS = {"duration", "start_y", "tanker_speed", "Turbulence.seed", "Turbulence.sigma.z", "TankerVortices.mass"}


def read(tmp_path: Path, text: str) -> plan.Campaign:
    path = tmp_path / "c.campaign"
    path.write_text(text)
    return plan.read(path, KEYS)


@pytest.mark.parametrize("text, line, says", [
    ("approaches = 10\n", 0, "'seed = ...' is missing"),
    ("approaches = 10\nseed = 1\nvary start_x = uniform 0 1\n", 3, "'start_x' is neither a key"),
    ("approaches = 10\nseed = 1\nvary start_yy = uniform 0 1\n", 3, "did you mean 'start_y'"),
    ("approaches = 10\nseed = 1\nvary start_y = uniform 1 0\n", 3, "LOW < HIGH"),
    ("approaches = 10\nseed = 1\nvary start_y = normal 0 0\n", 3, "SD > 0"),
    ("approaches = 10\nseed = 1\nvary start_y = normal 0\n", 3, "expected 'normal MEAN SD'"),
    ("approaches = 10\nseed = 1\nvary start_y = gauss 0 1\n", 3, "'gauss' is not a distribution"),
    ("approaches = 10\nseed = 1\nvary start_y = uniform 0 x\n", 3, "'x' is not a finite number"),
    ("approaches = 10\nseed = 1\nvary start_y = uniform 0 inf\n", 3, "'inf' is not a finite number"),
    ("approaches = 10\nseed = 1\nvary Turbulence.seed = integers 1 2.5\n", 3, "whole numbers"),
    ("approaches = 10\nseed = 1\nvary start_y = list 1 2 1\n", 3, "listed twice"),
    ("approaches = 10\nseed = 1\nvary start_y = grid 1 2 3\n", 1, "multiple of 3"),
    ("approaches = 10\nseed = 1\nset start_y = 1\nvary start_y = uniform 0 1\n", 4, "already set or varied on line 3"),
    ("approaches = 10\nseed = 1\nset start_y = 1 2\n", 3, "takes one value"),
    ("approaches = ten\nseed = 1\n", 1, "a whole number from 1"),
    ("approaches = 0\nseed = 1\n", 1, "a whole number from 1"),
    ("approaches = 10\nseed = 1\nseed = 2\n", 3, "already given on line 2"),
    ("approaches = 10\nseed = 1\nspeed = 2\n", 3, "not a setting"),
    ("approaches = 10\nseed = 1\nvary start_y uniform 0 1\n", 3, "expected 'KEY = VALUE'"),
    ("approaches = 10\nseed = 1\nscenario = missing.scenario\n", 3, "does not exist"),
])
def test_mistakes_are_located(tmp_path: Path, text: str, line: int, says: str) -> None:
    with pytest.raises(plan.CampaignError) as raised:
        read(tmp_path, text)
    where = f"c.campaign:{line}: " if line else "c.campaign: "
    assert where in str(raised.value) and says in str(raised.value), str(raised.value)


def test_an_unreadable_file_is_an_error(tmp_path: Path) -> None:
    with pytest.raises(plan.CampaignError, match="cannot be read"):
        plan.read(tmp_path / "missing.campaign", KEYS)


BASE = "approaches = {n}\nseed = {seed}\n# a comment\nset duration = 30   # s\n"


def test_the_same_seed_draws_the_same_approaches_and_more_approaches_keep_the_first(tmp_path: Path) -> None:
    body = "vary start_y = uniform -2 2\nvary Turbulence.seed = integers 1 4294967295\n"
    a = plan.approaches(read(tmp_path, BASE.format(n=50, seed=7) + body))
    b = plan.approaches(read(tmp_path, BASE.format(n=100, seed=7) + body))
    c = plan.approaches(read(tmp_path, BASE.format(n=50, seed=8) + body))
    assert all(a[k] == b[k] for k in a)
    assert all(a[k] != c[k] for k in a)
    assert len({v for k in b for v in b[k]}) == 200  # no value drawn twice: independent approaches
    assert read(tmp_path, BASE.format(n=50, seed=7) + body).fixed == (("duration", "30"),)


def test_draws_follow_their_distributions(tmp_path: Path) -> None:
    # n = 4000 draws each. A mean is within 4 standard errors of its closed form (a false alarm
    # about once in 16,000 per check), a variance within 4 of its standard errors (for the uniform
    # Var(s^2) = (mu4 - sigma^4) / n, mu4 = (b - a)^4 / 80; for the normal 2 sigma^4 / n).
    n = 4000
    text = BASE.format(n=n, seed=2026) + ("vary start_y = uniform -2 3\nvary TankerVortices.mass = normal 120000 15000\n"
                                          "vary Turbulence.seed = integers 3 9\nvary tanker_speed = list 180 192 205\n")
    drawn = plan.approaches(read(tmp_path, text))
    columns = {name: [float(dict(v)[name]) for v in drawn.values()] for name in ("start_y", "TankerVortices.mass",
                                                                                  "Turbulence.seed", "tanker_speed")}

    def moments(x: list[float]) -> tuple[float, float]:
        m = sum(x) / len(x)
        return m, sum((v - m) ** 2 for v in x) / (len(x) - 1)

    m, var = moments(columns["start_y"])
    assert all(-2 <= v < 3 for v in columns["start_y"])
    assert abs(m - 0.5) < 4 * math.sqrt(25 / 12 / n)
    assert abs(var - 25 / 12) < 4 * math.sqrt((5 ** 4 / 80 - (25 / 12) ** 2) / n)
    m, var = moments(columns["TankerVortices.mass"])
    assert abs(m - 120000) < 4 * 15000 / math.sqrt(n)
    assert abs(var - 15000 ** 2) < 4 * math.sqrt(2 / n) * 15000 ** 2
    # Whole numbers 3..9, both ends included, each 1/7: every count within 4 binomial standard errors.
    for values, choices in ((columns["Turbulence.seed"], range(3, 10)), (columns["tanker_speed"], (180, 192, 205))):
        assert set(values) == set(map(float, choices))
        p = 1 / len(choices)
        for c in choices:
            assert abs(values.count(float(c)) - n * p) < 4 * math.sqrt(n * p * (1 - p)), (c, values.count(float(c)))
    assert all(dict(v)["Turbulence.seed"].isdigit() for v in drawn.values())
    assert {dict(v)["tanker_speed"] for v in drawn.values()} == {"180", "192", "205"}  # as written


def test_grids_form_a_full_factorial(tmp_path: Path) -> None:
    text = BASE.format(n=24, seed=1) + "vary start_y = grid -1 0 1\nvary tanker_speed = grid 180 205\n" \
                                       "vary Turbulence.sigma.z = uniform 0.5 1\n"
    drawn = plan.approaches(read(tmp_path, text))
    cells = [(dict(v)["start_y"], dict(v)["tanker_speed"]) for v in drawn.values()]
    assert {c: cells.count(c) for c in set(cells)} == {(y, s): 4 for y in ("-1", "0", "1") for s in ("180", "205")}
    assert cells[:6] == [("-1", "180"), ("-1", "205"), ("0", "180"), ("0", "205"), ("1", "180"), ("1", "205")]
    assert len({dict(v)["Turbulence.sigma.z"] for v in drawn.values()}) == 24

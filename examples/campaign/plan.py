"""The campaign file and the approaches it stands for.

A campaign file has `key = value` lines ('#' starts a comment):

    approaches = 200                     how many approaches (a whole number from 1)
    seed = 2026                          the campaign's seed: the same file, the same approaches
    scenario = refueling.scenario        optional: the base scenario, relative to this file
    set NAME = VALUE                     every approach: a key of the simulation or a world parameter
    vary NAME = DISTRIBUTION ARGUMENTS   drawn for each approach (DISTRIBUTIONS below)

Approach k (from 1) draws its values from its own random generator, seeded with (seed, k): the first
approaches of a campaign stay what they are when `approaches` grows. The `grid` variables form a
full factorial: approach k takes cell (k - 1) mod cells, the first grid variable changing slowest,
so that every cell has approaches / cells approaches.
"""

from __future__ import annotations

import difflib
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np


class CampaignError(Exception):
    """A mistake in the campaign, its message located ("FILE:LINE: ...")."""


@dataclass(frozen=True)
class Distribution:
    """One kind of `vary` line: how many arguments, their check, and one draw as the text the
    simulation is given (from the generator, the arguments and the arguments as written)."""

    usage: str
    arity: int  # 0: one or more
    check: Callable[[list[float]], str]  # '' when the arguments are fine, else the problem
    draw: Callable[[np.random.Generator, list[float], tuple[str, ...]], str] | None  # None: a grid


def _uniform_check(a: list[float]) -> str:
    return "" if a[0] < a[1] else "uniform LOW HIGH needs LOW < HIGH"


def _normal_check(a: list[float]) -> str:
    return "" if a[1] > 0 else "normal MEAN SD needs SD > 0"


def _integers_check(a: list[float]) -> str:
    if not all(v == int(v) for v in a):
        return "integers LOW HIGH takes whole numbers"
    return "" if a[0] <= a[1] else "integers LOW HIGH needs LOW <= HIGH"


def _values_check(a: list[float]) -> str:
    return "" if len(set(a)) == len(a) else "a value is listed twice"


# The distributions, by the word after `vary NAME =`. Uniform draws in [LOW, HIGH); integers in
# LOW..HIGH, both included; a list's values are equally likely, and given as written.
DISTRIBUTIONS: dict[str, Distribution] = {
    "uniform": Distribution("uniform LOW HIGH", 2, _uniform_check,
                            lambda g, a, texts: format_value(float(g.uniform(a[0], a[1])))),
    "normal": Distribution("normal MEAN SD", 2, _normal_check,
                           lambda g, a, texts: format_value(float(g.normal(a[0], a[1])))),
    "integers": Distribution("integers LOW HIGH", 2, _integers_check,
                             lambda g, a, texts: str(int(g.integers(int(a[0]), int(a[1]), endpoint=True)))),
    "list": Distribution("list VALUE VALUE ...", 0, _values_check, lambda g, a, texts: texts[int(g.integers(len(texts)))]),
    "grid": Distribution("grid VALUE VALUE ...", 0, _values_check, None),
}


@dataclass(frozen=True)
class Variable:
    name: str
    distribution: str
    arguments: tuple[float, ...]
    texts: tuple[str, ...]  # the arguments as written: a list's or a grid's values are given so
    line: int


@dataclass(frozen=True)
class Campaign:
    path: Path
    approaches: int
    seed: int
    scenario: Path | None
    fixed: tuple[tuple[str, str], ...]  # `set` lines: (name, value as written)
    variables: tuple[Variable, ...]  # `vary` lines, in file order

    @property
    def grid(self) -> tuple[Variable, ...]:
        return tuple(v for v in self.variables if v.distribution == "grid")

    @property
    def cells(self) -> int:
        return math.prod(len(v.arguments) for v in self.grid)


def _number(text: str) -> float | None:
    try:
        value = float(text)
    except ValueError:
        return None
    return value if math.isfinite(value) else None


def read(path: Path, keys: set[str]) -> Campaign:
    """The campaign in path; keys are the names the simulation takes (--print-scenario's)."""
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as error:
        raise CampaignError(f"{path}: cannot be read ({getattr(error, 'strerror', None) or error})") from None
    settings: dict[str, tuple[str, int]] = {}
    fixed: list[tuple[str, str]] = []
    variables: list[Variable] = []
    named: dict[str, int] = {}

    def fail(line: int, message: str) -> CampaignError:
        return CampaignError(f"{path}:{line}: {message}")

    def known(name: str, line: int) -> None:
        if name not in keys:
            close = difflib.get_close_matches(name, sorted(keys), n=1)
            hint = f" (did you mean '{close[0]}'?)" if close else ""
            raise fail(line, f"'{name}' is neither a key of the simulation nor a parameter of the world{hint}")
        if name in named:
            raise fail(line, f"'{name}' is already set or varied on line {named[name]}")
        named[name] = line

    for number, raw in enumerate(text.splitlines(), start=1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        head, equals, value = line.partition("=")
        words, value = head.split(), value.strip()
        if not equals or not words or not value:
            raise fail(number, f"expected 'KEY = VALUE', 'set NAME = VALUE' or 'vary NAME = DISTRIBUTION ...', got '{line}'")
        if words[0] in ("set", "vary"):
            if len(words) != 2:
                raise fail(number, f"'{words[0]}' takes one name before '='")
            known(words[1], number)
            if words[0] == "set":
                if len(value.split()) != 1:
                    raise fail(number, f"'set {words[1]}' takes one value")
                fixed.append((words[1], value))
                continue
            kind, *arguments = value.split()
            distribution = DISTRIBUTIONS.get(kind)
            if distribution is None:
                raise fail(number, f"'{kind}' is not a distribution: {', '.join(DISTRIBUTIONS)}")
            values = [_number(a) for a in arguments]
            if None in values:
                raise fail(number, f"'{arguments[values.index(None)]}' is not a finite number ({distribution.usage})")
            if (distribution.arity and len(values) != distribution.arity) or not values:
                raise fail(number, f"expected '{distribution.usage}'")
            problem = distribution.check(values)
            if problem:
                raise fail(number, problem)
            variables.append(Variable(words[1], kind, tuple(values), tuple(arguments), number))
            continue
        if len(words) != 1 or words[0] not in ("approaches", "seed", "scenario"):
            raise fail(number, f"'{head.strip()}' is not a setting: approaches, seed, scenario, set NAME, vary NAME")
        if words[0] in settings:
            raise fail(number, f"'{words[0]}' is already given on line {settings[words[0]][1]}")
        settings[words[0]] = (value, number)

    for required in ("approaches", "seed"):
        if required not in settings:
            raise CampaignError(f"{path}: '{required} = ...' is missing")
    approaches = _whole(settings["approaches"], 1, 10**7, fail)
    seed = _whole(settings["seed"], 0, 2**63 - 1, fail)
    scenario = None
    if "scenario" in settings:
        scenario = (path.parent / settings["scenario"][0]).resolve()
        if not scenario.is_file():
            raise fail(settings["scenario"][1], f"the scenario file {scenario} does not exist")
    campaign = Campaign(path, approaches, seed, scenario, tuple(fixed), tuple(variables))
    if approaches % campaign.cells:
        raise fail(settings["approaches"][1], f"{approaches} approaches do not fill the grid's {campaign.cells} cells "
                   f"evenly: give a multiple of {campaign.cells}")
    return campaign


def _whole(setting: tuple[str, int], low: int, high: int, fail) -> int:
    text, line = setting
    if not text.isdigit() or not low <= int(text) <= high:
        raise fail(line, f"expected a whole number from {low} to {high}, got '{text}'")
    return int(text)


def format_value(value: float | int) -> str:
    """The shortest text that reads back as the same number (what the simulation is given)."""
    if isinstance(value, int):
        return str(value)
    return repr(float(value))


def approach_values(campaign: Campaign, k: int) -> tuple[tuple[str, str], ...]:
    """The varied values of approach k (from 1), in the file's order, as text."""
    generator = np.random.default_rng([campaign.seed, k])
    cell = (k - 1) % campaign.cells
    digits: dict[str, str] = {}
    for variable in reversed(campaign.grid):  # the last grid variable changes fastest
        cell, digit = divmod(cell, len(variable.texts))
        digits[variable.name] = variable.texts[digit]
    values = []
    for variable in campaign.variables:
        draw = DISTRIBUTIONS[variable.distribution].draw
        text = digits[variable.name] if draw is None else draw(generator, list(variable.arguments), variable.texts)
        values.append((variable.name, text))
    return tuple(values)


def approaches(campaign: Campaign) -> dict[int, tuple[tuple[str, str], ...]]:
    """Every approach's varied values, by its number (from 1)."""
    return {k: approach_values(campaign, k) for k in range(1, campaign.approaches + 1)}

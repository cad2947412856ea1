"""An FMI 2.0 Co-Simulation FMU of a world: the world's part of its C++ (fmu.cpp.j2, over the runtime's FMI
functions) and its modelDescription.xml (modelDescription.xml.j2), from the plan's columns: every input of
`describe` a real input, every output a real output, in that order (value references 0, 1, ...), with
describe's units and meanings (an array element NAME.k named NAME[k]), the units defined in SI base units.
"""

from __future__ import annotations

import hashlib
import re
from dataclasses import dataclass

from ..kinds import units
from . import printed
from .render import render


def described_columns(plan) -> list[tuple[str, str, str, str]]:
    """(direction, name, unit, meaning) of every column after t, inputs first: describe's lines, the FMU's
    variables."""
    columns = [("input", c.name, c.unit, c.description) for c in plan.input_columns]
    columns += [("input", c.name, c.unit, c.description) for q in plan.queries for c in q.argument_columns]
    columns += [("output", c.name, c.unit, f"{q.name}: {c.description}") for q in plan.queries for c in q.output_columns]
    return columns


@dataclass(frozen=True)
class Variable:
    name: str
    reference: int
    causality: str  # input | output | parameter
    unit: str
    description: str
    index: int  # 1-based, in ModelVariables (ModelStructure's references)
    # An input or output is continuous and starts at 0 (an output with initial="exact"); a run-time
    # parameter is fixed (set before fmi2ExitInitializationMode, which applies it: World::reset) and
    # starts at its default.
    variability: str = "continuous"
    initial: str = ""
    start: str = "0"


@dataclass(frozen=True)
class Unit:
    name: str
    exponents: tuple[tuple[str, int], ...]  # (base unit, exponent), non-zero only


@dataclass(frozen=True)
class Description:
    """What modelDescription.xml prints."""

    model: str
    guid: str
    description: str
    variables: tuple[Variable, ...]
    units: tuple[Unit, ...]
    sources: tuple[str, ...]  # relative to the FMU's sources/ folder

    @property
    def outputs(self) -> tuple[Variable, ...]:
        return tuple(v for v in self.variables if v.causality == "output")


def variable_name(column: str) -> str:
    """A column's name as an FMU variable's in FMI's structured convention: an array element, column NAME.k,
    is NAME[k] (an identifier cannot begin with a digit)."""
    return re.sub(r"\.([0-9]+)(?=\.|$)", r"[\1]", column)


def _guid(text: str) -> str:
    """A GUID from the content it identifies: the same world gives the same FMU, byte for byte."""
    h = hashlib.sha256(text.encode("utf-8")).hexdigest()
    return "{" + f"{h[:8]}-{h[8:12]}-{h[12:16]}-{h[16:20]}-{h[20:32]}" + "}"


def fmu_files(plan, world_files: dict[str, str], runtime_sources: list[str]) -> dict[str, str]:
    """The FMU's generated files: NAME_fmu.cpp and modelDescription.xml. world_files: the world's own
    (emit_world); runtime_sources: the runtime's sources as the FMU's sources/ folder holds them."""
    columns = described_columns(plan)
    variables = tuple(Variable(variable_name(name), k, direction, unit, meaning, k + 1, initial="exact" if direction == "output" else "")
                      for k, (direction, name, unit, meaning) in enumerate(columns))
    # Then the run-time parameters, whose value references follow the outputs' (those of a world
    # without parameters stay what they were).
    variables += tuple(Variable(variable_name(p.column.name), len(variables) + k, "parameter", p.column.unit, p.column.description,
                                len(variables) + k + 1, "fixed", "exact", p.default)
                       for k, p in enumerate(plan.parameters))
    used = sorted({v.unit for v in variables})
    unknown = [u for u in used if u not in units.SI_BASE_UNITS]
    if unknown:  # a unit kind added without its base units: worldc's mistake, not the user's
        raise AssertionError(f"no SI base units for {unknown} (compiler/kinds/units.py SI_BASE_UNITS)")
    unit_list = tuple(Unit(u, tuple(sorted(units.SI_BASE_UNITS[u].items()))) for u in used)
    source = f"{plan.namespace}_fmu.cpp"
    sources = tuple(sorted(n for n in world_files if n.endswith(".cpp"))) + (source,) + tuple(runtime_sources)
    # The GUID identifies the variables and the code: hash the description (with a placeholder where the
    # GUID goes) and the world's files (the FMU part follows from the same plan).
    draft = Description(plan.world, "", f"worldc world {plan.world} ({plan.source_path})", variables, unit_list, sources)
    guid = _guid(render("modelDescription.xml.j2", plan=draft) + "".join(world_files[n] for n in sorted(world_files)))
    driver = printed.driver(plan)
    names = [v.name for v in variables]
    description = Description(draft.model, guid, draft.description, variables, unit_list, sources)
    return {source: render("fmu.cpp.j2", plan=driver, guid=guid, names=names),
            "modelDescription.xml": render("modelDescription.xml.j2", plan=description)}

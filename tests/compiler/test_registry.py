"""The registries of kinds (compiler/kinds) are complete, and the reference's tables say what they hold.

Each entry of the query, coordinate, orientation and declaration registries must hold everything its
kind needs (clauses and their refusals, components with units and domains, run-time types, makers,
conversions, readers, resolvers), and dsl/REFERENCE.md (with MOTION-AND-WIND.md and AERODYNAMICS.md for
the motion, wind and aerodynamic queries) must list the same kinds, components, units, types and
makers: a kind added to a registry but not to the reference, or the other way round, fails here.
"""

from __future__ import annotations

import re

from compiler import naming
from compiler.plan.ir import Local
from compiler.emit.spell import Speller
import pytest

from conftest import ROOT
from compiler.kinds import domains, units
from compiler.plan import queries as plan, wind as plan_wind
from compiler.read import syntax
from compiler.resolve import resolver as resolve
from compiler.kinds import coordinates, declarations, orientations, queries
from compiler.kinds.base import Reader

DSL = ROOT / "dsl"
REFERENCE = (DSL / "REFERENCE.md").read_text(encoding="utf-8")
QUERY_DOCS = REFERENCE + "".join((DSL / part).read_text(encoding="utf-8") for part in ("MOTION-AND-WIND.md", "AERODYNAMICS.md", "SENSORS.md"))


def _table(heading: str) -> list[list[str]]:
    """The body rows (cells stripped) of the first table after the line `heading` of the reference."""
    lines = REFERENCE.splitlines()
    start = lines.index(heading)
    rows = []
    for line in lines[start + 1:]:
        if line.startswith("|"):
            rows.append([cell.strip() for cell in line.strip("|").split("|")])
        elif rows:
            break
    assert len(rows) > 2, f"no table after {heading!r}"
    return rows[2:]  # after the header and the |---| line


def _code(cell: str) -> list[str]:
    """The `quoted` words of a cell, in order."""
    return re.findall(r"`([^`]*)`", cell)


def _error_row(code: str) -> list[str]:
    return next(row for row in _table("### 8.2 All error codes") if row[0].startswith(f"[{code}]") or row[0] == code)


# --- every entry is complete --------------------------------------------------------------------------

@pytest.mark.parametrize("name", list(queries.KINDS))
def test_query_kind_entry_is_complete(name):
    kind = queries.KINDS[name]
    assert kind.name == name
    assert kind.subject in queries.SUBJECTS and kind.plan in queries.PLANS and kind.twists in queries.TWISTS
    assert "of" in kind.required and set(kind.required) <= set(kind.allowed) <= set(queries.CLAUSES)
    # every clause is either taken or refused with its E403 text (possibly none), never both
    assert [c for c, _ in kind.refused] == [c for c in queries.CLAUSES if c not in kind.allowed]
    assert bool(kind.representations) == ("as" in kind.allowed)
    readable = {**{k: c.reader for k, c in coordinates.KINDS.items()}, **{k: o.reader for k, o in orientations.KINDS.items()}}
    assert all(isinstance(readable.get(r), Reader) for r in kind.representations), kind.representations
    assert not kind.points or "at" in kind.allowed
    assert kind.usage.startswith(f"'{name} of ") and kind.usage.endswith("'")
    for clause in kind.required:
        assert clause in kind.usage


@pytest.mark.parametrize("name", list(coordinates.KINDS))
def test_coordinate_kind_entry_is_complete(name):
    kind = coordinates.KINDS[name]
    assert kind.name == name and len(kind.components) == 3
    for component in kind.components:
        assert component.unit in units.SI_UNIT and component.domain in domains.DOMAINS
        assert domains.DOMAINS[component.domain].unit == units.SI_UNIT[component.unit]
    for cpp_name in (kind.runtime_type, kind.maker, kind.to_cartesian):
        assert re.fullmatch(r"worldc::[A-Za-z0-9_]+", cpp_name), cpp_name
    # the reader reads the components in their order, in their units
    assert [(r.column, r.unit) for r in kind.reader.reads] == [(c.name, c.unit) for c in kind.components]
    assert kind.nonnegative in ("",) + tuple(c.name for c in kind.components)


@pytest.mark.parametrize("name", list(orientations.KINDS))
def test_orientation_kind_entry_is_complete(name):
    kind = orientations.KINDS[name]
    assert kind.name == name and kind.meaning
    assert kind.declared or kind.reader is not None  # a word of 'orientation', or a representation
    for component in kind.components:
        assert component.unit in units.SI_UNIT and (component.domain == "" or component.domain in domains.DOMAINS)
    if kind.takes_values:
        for cpp_name in (kind.runtime_type, kind.maker, kind.to_rotation):
            assert re.fullmatch(r"worldc::[A-Za-z0-9_]+", cpp_name), cpp_name
    if kind.reader is not None and kind.takes_values:
        assert [(r.column, r.unit) for r in kind.reader.reads] == [(c.name, c.unit) for c in kind.components]


def test_declaration_kinds_are_the_parser_s_keywords_and_complete():
    assert tuple(declarations.KINDS) == syntax.DECLARATION_KEYWORDS
    for keyword, kind in declarations.KINDS.items():
        assert kind.keyword == keyword and kind.form.startswith(f"{keyword} NAME")
        assert (" : " in kind.form) == kind.parent and (" = " in kind.form) == kind.definition
        assert callable(kind.resolver) and kind.called
        assert kind.properties is None or kind.listing or not kind.body
        assert set(kind.repeated) <= set(kind.properties or ())
    called = {k.called for k in declarations.KINDS.values()}
    assert {what for what in ("world", "query", "wind field") if naming.derived(what, "n")} <= called


def test_one_si_unit_per_unit_kind():
    """units.SI_UNIT is the one table of SI units: every unit kind has its SI unit, whose factor is 1."""
    assert set(units.SI_UNIT) == set(units.UNITS) | {"dimensionless"}
    for kind, table in units.UNITS.items():
        if kind == "lift_slope":  # SI is 1/rad, written per_rad in a file
            assert table["per_rad"] == 1.0 and units.SI_UNIT[kind] == "1/rad"
            continue
        assert table[units.SI_UNIT[kind]] == 1.0, kind


# --- the reference says what the registries hold -----------------------------------------------------

def test_reference_position_table_is_the_coordinate_registry():
    rows = _table("### 2.1 position")
    assert [_code(row[0])[0] for row in rows] == list(coordinates.KINDS)
    for row in rows:
        kind = coordinates.KINDS[_code(row[0])[0]]
        assert row[1] == ", ".join(c.name for c in kind.components)
        assert row[2] == ", ".join(c.unit for c in kind.components)


def test_reference_orientation_table_is_the_orientation_registry():
    rows = _table("### 2.2 orientation")
    assert sorted(_code(row[0])[0] for row in rows) == sorted(orientations.WORDS)
    for row in rows:
        kind = orientations.KINDS[_code(row[0])[0]]
        if kind.takes_values:
            assert row[1].startswith(", ".join(c.name for c in kind.components) + " ")
        else:
            assert row[1] == "none"


def test_reference_input_types_and_makers_are_the_registries():
    rows = {_code(row[0])[0]: row for row in _table("### 6.2 Inputs")}
    for name, kind in coordinates.KINDS.items():
        assert _code(rows[f"position {name} input"][2]) == [kind.runtime_type]
        assert f"`{kind.maker}(" in REFERENCE
    for name, kind in orientations.VALUED.items():
        assert _code(rows[f"orientation {name} input"][2]) == [kind.runtime_type]
        assert f"`{kind.maker}(" in REFERENCE
    assert len(rows) == len(coordinates.KINDS) + len(orientations.VALUED)


def test_reference_unit_table_is_units_py():
    rows = _table("## 4 Units")
    documented = {row[0].replace(" ", "_"): row for row in rows}
    # lift slopes are documented with the surfaces (AERODYNAMICS.md), not in this table
    assert set(documented) == set(units.SI_UNIT) - {"lift_slope"}
    for kind, row in documented.items():
        assert row[2] == units.SI_UNIT[kind]
        assert _code(row[1]) == list(units.UNITS.get(kind, ())), kind


def test_reference_lists_the_query_kinds_and_their_forms():
    assert _code(_error_row("E401")[3]) == list(queries.KINDS)
    for name, kind in queries.KINDS.items():
        assert f"| `{name} of " in QUERY_DOCS, f"no table row of the reference describes '{name}' queries"
    # the `as` words of §5's forms are the representations, the default first
    block = REFERENCE[REFERENCE.index("## 5 Queries"):REFERENCE.index("POINT = KIND")]
    for line in block.splitlines():
        match = re.match(r"query NAME = (\w+) .*\[as ([\w |]+)\]", line)
        if match:
            assert tuple(w.strip() for w in match.group(2).split("|")) == queries.KINDS[match.group(1)].representations
    assert block.count("[as ") == sum(1 for k in queries.KINDS.values() if k.representations)


def test_reference_lists_the_declaration_kinds_and_properties():
    assert _code(_error_row("E201")[3]) == list(declarations.KINDS)
    assert _code(_error_row("E207")[3]) == list(declarations.KINDS["frame"].properties) + list(declarations.KINDS["world"].properties)
    frame_rows = _table("## 2 Frames")
    assert [w for row in frame_rows for w in _code(row[0])] == list(declarations.KINDS["frame"].properties)


# --- the readers are the columns that describe and run print -----------------------------------------

def _spell(reader: Reader, result: str) -> list[str]:
    """The C++ that reads each column, as the reader describes it: what the plan's columns must spell."""
    base = f"{result}.{reader.method}()" if reader.method else f"{reader.function}({result})" if reader.function else result
    out = []
    for read in reader.reads:
        if read.index is not None:
            out.append(f"{base}({read.index[0]}, {read.index[1]})")
        else:
            out.append(f"{base}.{read.accessor}" + ("()" if read.call else ""))
    return out


@pytest.mark.parametrize("name", list(coordinates.KINDS))
def test_coordinate_reader_gives_the_position_columns(name):
    reader = coordinates.KINDS[name].reader
    columns = plan._position_columns("q", Local("r"), name, "")
    assert [c.name for c in columns] == [f"q.{r.column}" for r in reader.reads]
    assert [c.unit for c in columns] == [units.SI_UNIT[r.unit] for r in reader.reads]
    assert [Speller("w").expr(c.read) for c in columns] == _spell(reader, "r")


@pytest.mark.parametrize("name", [k for k, o in orientations.KINDS.items() if o.reader is not None])
def test_orientation_reader_gives_the_orientation_columns(name):
    reader = orientations.KINDS[name].reader
    columns = plan._orientation_columns("q", Local("r"), name, "")
    assert [c.name for c in columns] == [f"q.{r.column}" for r in reader.reads]
    assert [c.unit for c in columns] == [units.SI_UNIT[r.unit] for r in reader.reads]
    assert [Speller("w").expr(c.read) for c in columns] == _spell(reader, "r")




def test_every_si_unit_has_its_base_units():
    """An FMU's modelDescription.xml defines each unit of its variables in SI base units (emit/fmu.py)."""
    assert set(units.SI_UNIT.values()) <= set(units.SI_BASE_UNITS)

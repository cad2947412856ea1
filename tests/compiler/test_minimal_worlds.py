"""Minimal worlds, one feature each: every wind model with each alternative set of parameters and each
parameter in each form (constant, per-step input), every query kind with each of its options, every
aero option. Each must build and compile alone, so that generated files include what they use
(issue 11, defect 5: a `vortex_pair` given by mass, airspeed and density used
`worldc::wind::standard_gravity` without including its header).

The lists come from the compiler's own tables (`wind_models.MODELS`, the query registry
`kinds.queries`, the declaration registry's aero and surface properties, `resolve_aero`'s choices), so a new kind is covered, or fails
here, without editing this file. The worlds are compiled in batches (one g++ -fsyntax-only per batch,
two at a time), and one of them fully, with a driver calling its queries.
"""

from __future__ import annotations

import concurrent.futures
import subprocess
from pathlib import Path

import pytest

from conftest import CXX98, ROOT, run_cli
from compiler.kinds import domains, sensors, wind_models
from compiler.resolve import aero as resolve_aero
from compiler.kinds import declarations, queries
from compiler.kinds.units import UNITS

GRID = ROOT / "examples" / "airfield_wind.grid"
TERRAIN_GRID = "minimal.terrain"

# The frames every minimal world has: a WGS-84 Earth (winds are relative to it), a moving body with a
# twist, a fixed child of it, one steady wind, one aero element with one surface.
BASE = """world {name}
    earth E
    max_step_rate 100 Hz

frame E : RootFrame
    ellipsoid wgs84

frame A : E
    position         cartesian input
    orientation      euler321 input
    velocity         input in A
    angular_velocity input in A

frame B : A
    position cartesian (1, 2, 3) m
"""
STEADY = """
wind W : E
    model    steady
    velocity (1, 2, 3) m/s
"""
AERO = """
aero X : B
{aero}
surface S : X
{surface}"""
REFERENCE = "    reference_area 10 m^2\n    reference_span 10 m\n    reference_chord 1 m\n"
AERO_DEFAULT = ("    density 1.2 kg/m^3\n" + REFERENCE, "    section (0, -5, 0) m  chord 1 m\n    section (0, 5, 0) m  chord 1 m\n")

# One query of each kind, with the clauses it needs; options are added by `_query_variants`.
QUERY = {
    "pose": "pose of B relative_to E in E",
    "position": "position of B relative_to E in E",
    "distance": "distance of B relative_to E",
    "orientation": "orientation of B relative_to E",
    "velocity": "velocity of B relative_to E in A",
    "angular_velocity": "angular_velocity of B relative_to E in B",
    "twist": "twist of B relative_to E in A",
    "wrench": "wrench of B moved_to A in A",
    "wind": "wind of B in A",
    "relative_wind": "relative_wind of B in A",
    "gust_rates": "gust_rates of B span 10 m length 4 m",
    "aero_wrench": "aero_wrench of X in B",
    "coefficients": "coefficients of X",
    "delta_wrench": "delta_wrench of X in B",
    "mean_wind": "mean_wind of X in B",
    "circulation": "circulation of S",
    "angle_of_attack": "angle_of_attack of S",
    "image": "image of A by C",
    "magnetic_field": "magnetic_field of B in A by M",
    "sun_direction": "sun_direction of B in A by N",
    "sun_angle": "sun_angle of B by N",
    "radial": "radial of A by V",
    "slant_range": "slant_range of A by V",
    "localizer_deviation": "localizer_deviation of A by L",
    "glide_slope_deviation": "glide_slope_deviation of A by G",
    "height_above_terrain": "height_above_terrain of B by T",
    "terrain_range": "terrain_range of B by T",
}
# The sensors that the queries above read: one of each kind, its simplest model.
SENSORS = """
camera C : B
    model  brown_conrady
    fx     800 px
    fy     800 px
    cx     320 px
    cy     240 px
    width  640 px
    height 480 px

magnetic_model M : E
    model        wmm2025
    decimal_year 2027.5

sun N : E
    model almanac
    utc   1.8e9 s

station V : B
    model vortac

station L : B
    model localizer

station G : B
    model glide_slope

terrain T : B
    model  plane
    height -100 m
"""
# The value of each optional clause of a query.
CLAUSE = {
    "at": ("at cartesian input", "at spherical (1 m, 10 deg, 20 deg)", "at points"),
    "from": ("from W",),
    # Each kind's history: its value type's interpolation (worldc/history.hpp) and the run-time delay.
    "delayed": ("delayed 0.05 s", "delayed input up_to 0.1 s"),
}
# One example of each aero element and surface property (and each of its choices).
AERO_OPTIONS = {
    "position": [("    density 1.2 kg/m^3\n    position cartesian (1, 0, 0) m\n", None)],
    "orientation": [("    density 1.2 kg/m^3\n    orientation euler321 (10 deg, 0 deg, 0 deg)\n", None)],
    "density": [("    density input\n", None)],
    **{key: [("    density 1.2 kg/m^3\n" + REFERENCE.replace(" 10 m^2", " 107.6 ft^2" if key == "reference_area" else " 10 m^2"), None)]
       for key in ("reference_area", "reference_span", "reference_chord")},
    "wake": [(f"    density 1.2 kg/m^3\n    wake {w}\n", None) for w in resolve_aero.WAKES],
    "section": [(None, AERO_DEFAULT[1] + "    section (0, 6, 0) m  chord 0.5 m  twist -2 deg\n")],
    "geometry": [(None, '    geometry "minimal.sections"\n')],
    "planform": [(None, "    planform elliptic span 10 m root_chord 1 m\n    stations 8\n")],
    "reference": [(None, AERO_DEFAULT[1] + f"    reference {r}\n") for r in resolve_aero.REFERENCES],
    # The surface's lift constants, each also as a run-time parameter (World::reset sets it).
    "lift_slope": [(None, AERO_DEFAULT[1] + "    lift_slope 5.7 per_rad\n"), (None, AERO_DEFAULT[1] + "    lift_slope parameter 5.7 per_rad\n")],
    "zero_lift_angle": [(None, AERO_DEFAULT[1] + "    zero_lift_angle -2 deg\n"),
                        (None, AERO_DEFAULT[1] + "    zero_lift_angle parameter -2 deg\n")],
    "incidence": [(None, AERO_DEFAULT[1] + "    incidence 1 deg\n"), (None, AERO_DEFAULT[1] + "    incidence parameter 1 deg\n")],
    "stations": [(None, AERO_DEFAULT[1] + "    stations 8\n")],
    "spacing": [(None, AERO_DEFAULT[1] + f"    spacing {s}\n") for s in resolve_aero.SPACINGS],
    "shape": [(None, AERO_DEFAULT[1] + "    shape input\n")],
}
SECTIONS = "worldc-sections 1\nunits m deg\n0 -5 0 1 0\n0 5 0 1 0\n"
TERRAIN = "worldc-terrain-grid 1\naxes local\norigin 0 0\nspacing 10 10\nsize 2 2\n1\n2\n3\n4\n"


def _constant(parameter: wind_models.Parameter, file: str = GRID.name) -> str:
    """A valid constant of the parameter; `file`: the file a `file` parameter names."""
    if parameter.shape == "word":
        return parameter.words[0]
    if parameter.shape == "integer":
        return "7"
    if parameter.shape == "integers":  # a turbulence field's grid, its smallest
        return "(4, 4, 4)"
    if parameter.shape == "file":
        return f'"{file}"'
    if parameter.shape == "frame":  # a wake shed by the moving frame A
        return "A"
    unit = "" if parameter.unit == "dimensionless" else " " + next(iter(UNITS[parameter.unit]))
    direction = parameter.unit == "dimensionless"  # a unit vector
    # 2 (in the kind's first unit), or at most 0.5 where the run-time domain ends below 2
    small = parameter.domain and domains.DOMAINS[parameter.domain].high < 2
    inside = f"{min(0.5, domains.DOMAINS[parameter.domain].high):g}" if small else "2"  # F_g <= 1, exceedance <= 0.2
    domain = domains.DOMAINS.get(parameter.domain)
    if domain is not None and not small and not domain.contains(2.0):  # a date of the magnetic model
        inside = f"{(domain.low + domain.high) / 2:g}"
    value = ("(0, 0, -1)" if direction else "(1, 2, 3)") if parameter.shape == "vector" else inside
    return value + unit


def _wind_variants():
    """(id, wind declaration) for each model, each alternative set, and each input-able parameter of it
    as an input alone (and all of them constant)."""
    for spec in wind_models.MODELS.values():
        for index, group in enumerate(spec.groups):
            inputs = [None] + [p for p in group if spec.parameter(p).input]
            for chosen in inputs:
                lines = [f"wind V : B", f"    model {spec.name}"]
                lines += [f"    {p} " + ("input" if p == chosen else _constant(spec.parameter(p))) for p in group]
                yield f"wind-{spec.name}-{index}-{chosen or 'constant'}", "\n".join(lines) + "\n"


def _sensor_variants():
    """(id, sensor declaration) for each sensor kind, each model and alternative set, and each input-able
    parameter of it as an input alone (and all of them constant), every optional parameter given."""
    for keyword, kind in sensors.SENSORS.items():
        frame = "E" if kind.earth else "B"
        for spec in kind.models.values():
            for index, group in enumerate(spec.groups):
                given = tuple(group) + spec.optional()
                for chosen in [None] + [p for p in given if spec.parameter(p).input]:
                    lines = [f"{keyword} Z : {frame}", f"    model {spec.name}"]
                    lines += [f"    {p} " + ("input" if p == chosen else _constant(spec.parameter(p), TERRAIN_GRID)) for p in given]
                    yield f"sensor-{keyword}-{spec.name}-{index}-{chosen or 'constant'}", "\n".join(lines) + "\n"


def _query_variants():
    for kind, spec in queries.KINDS.items():
        base = QUERY[kind]
        yield f"query-{kind}", base
        for clause in spec.allowed:
            if clause == "as":
                for representation in spec.representations:
                    yield f"query-{kind}-as-{representation}", f"{base} as {representation}"
            elif clause in CLAUSE and clause not in spec.required:
                for k, value in enumerate(CLAUSE[clause]):
                    if clause == "at" and value == "at points" and not spec.points:
                        continue  # only the winds are asked at many points
                    words = base.split(" ")
                    at = words.index("of") + 3  # after 'of FRAME'
                    yield f"query-{kind}-{clause}{k}", " ".join(words[:at - 1] + [value] + words[at - 1:])


def _worlds() -> list[tuple[str, str]]:
    worlds = []
    for ident, wind in _wind_variants():
        worlds.append((ident, "\n" + wind))
    for ident, sensor in _sensor_variants():
        worlds.append((ident, "\n" + sensor))
    for ident, query in _query_variants():
        sensed = SENSORS if queries.KINDS[query.split(" ")[0]].sensor else ""
        worlds.append((ident, STEADY + AERO.format(aero=AERO_DEFAULT[0], surface=AERO_DEFAULT[1]) + sensed + f"\nquery q = {query}\n"))
    for prop, examples in AERO_OPTIONS.items():
        for k, (aero, surface) in enumerate(examples):
            text = AERO.format(aero=aero or AERO_DEFAULT[0], surface=surface or AERO_DEFAULT[1])
            worlds.append((f"aero-{prop}-{k}", text + "\nquery q = delta_wrench of X in B\nquery c = circulation of S\n"))
    return [(ident, BASE.format(name=ident.replace("-", "_")) + body) for ident, body in worlds]


WORLDS = _worlds()


def test_every_registry_entry_has_a_minimal_world():
    """A new wind model, alternative set, query kind, representation or aero option without a minimal
    world fails here."""
    ids = {ident for ident, _ in WORLDS}
    for spec in wind_models.MODELS.values():
        for index, group in enumerate(spec.groups):
            assert f"wind-{spec.name}-{index}-constant" in ids
            assert all(f"wind-{spec.name}-{index}-{p}" in ids for p in group if spec.parameter(p).input)
    for keyword, kind in sensors.SENSORS.items():
        for spec in kind.models.values():
            for index, group in enumerate(spec.groups):
                assert f"sensor-{keyword}-{spec.name}-{index}-constant" in ids
    assert set(QUERY) == set(queries.KINDS)
    for kind, spec in queries.KINDS.items():
        assert all(f"query-{kind}-as-{r}" in ids for r in spec.representations if "as" in spec.allowed)
        for clause in set(spec.allowed) - set(spec.required) - {"as"}:
            assert clause in CLAUSE, f"no minimal world for the '{clause}' clause of '{kind}' queries"
    assert set(AERO_OPTIONS) == set(declarations.KINDS["aero"].properties) | set(declarations.KINDS["surface"].properties)


@pytest.fixture(scope="module")
def built(tmp_path_factory) -> dict[str, Path]:
    """Each minimal world built into a folder of its own: {id: its .cpp}."""
    root = tmp_path_factory.mktemp("minimal")
    (root / GRID.name).write_text(GRID.read_text())
    (root / "minimal.sections").write_text(SECTIONS)
    (root / TERRAIN_GRID).write_text(TERRAIN)
    out = {}
    for ident, text in WORLDS:
        path = root / f"{ident}.world"
        path.write_text(text)
        code, _, err = run_cli("build", str(path), "-o", str(root / ident))
        assert code == 0, f"{ident}:\n{err}\n{text}"
        out[ident] = root / ident / f"{ident.replace('-', '_')}.cpp"
    return out


def _includes(source: Path) -> tuple[str, ...]:
    """The #include lines of a world's header and source, but for the source's own header."""
    header = source.with_suffix(".hpp")
    lines = (header.read_text() + source.read_text()).splitlines()
    return tuple(sorted(line for line in lines if line.startswith("#include") and line != f'#include "{header.name}"'))


def _syntax_check(batch: tuple[Path, list[Path], list[str]]) -> tuple[int, str]:
    """One translation unit that includes the sources of several worlds, each in a namespace of its own;
    the runtime's headers are guarded, so the runtime is parsed once per batch (and Eigen/Core, which
    the flags bring precompiled, once per session)."""
    unit, sources, flags = batch
    unit.write_text("".join(f'#include "{source}"\n' for source in sources))
    result = subprocess.run(CXX98 + flags + ["-fsyntax-only", str(unit)], capture_output=True, text=True)
    return result.returncode, result.stderr


@pytest.mark.compiles
def test_each_minimal_world_compiles_alone(built, tmp_path, cxx98_eigen):
    """g++ -std=c++98 -pedantic -Wall -Wextra -Werror -fsyntax-only over every minimal world. Worlds that
    include the same headers share a translation unit: none of them can then see a declaration that
    its own includes do not bring (a world whose includes differ would hide a missing include). Each
    unit starts from a precompiled <Eigen/Core> (conftest.cxx98_eigen), which no world names."""
    batches: dict[tuple[str, ...], list[Path]] = {}
    for source in built.values():
        assert "eigen" not in (source.read_text() + source.with_suffix(".hpp").read_text()).lower(), source
        batches.setdefault(_includes(source), []).append(source)
    units = [(tmp_path / f"batch_{k}.cpp", sources, cxx98_eigen) for k, sources in enumerate(batches.values())]
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        results = list(pool.map(_syntax_check, units))
    errors = "\n".join(err for code, err in results if code != 0)
    assert all(code == 0 for code, _ in results), errors[:20000]


@pytest.mark.compiles
def test_a_minimal_world_compiles_fully(built, tmp_path):
    """The vortex pair given by mass, airspeed and density (the defect's world) compiled to objects, with
    a main that constructs the world and synchronizes it (-O2, so that the optimizer's warnings run)."""
    ident = "wind-vortex_pair-1-constant"
    source = built[ident]
    name = ident.replace("-", "_")
    main = tmp_path / "main.cpp"
    main.write_text(f'#include "{name}.hpp"\n\nint main()\n{{\n    {name}::World world;\n    {name}::Inputs inputs;\n'
                    f'    worldc::Status status;\n    (void)world.synchronize(inputs, status);\n    return 0;\n}}\n')
    result = subprocess.run(CXX98 + ["-O2", "-c", "-I", str(source.parent), str(source), str(main)], cwd=tmp_path,
                            capture_output=True, text=True)
    assert result.returncode == 0, result.stderr[:20000]
    assert (tmp_path / f"{name}.o").is_file() and (tmp_path / "main.o").is_file()

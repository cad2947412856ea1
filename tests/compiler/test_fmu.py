"""`worldc fmu`: the FMI 2.0 Co-Simulation FMU of a world, loaded by an importer written here (Python's ctypes
over the FMU's binary, calling the standard's functions as an FMI master does) and checked against
`worldc run` on the same inputs; its modelDescription.xml against the rules of the FMI 2.0 standard
(unique names and value references, causality/variability/initial combinations, units defined in SI base
units that a unit parser of this file derives independently)."""

from __future__ import annotations

import csv
import ctypes
import math
import random
import re
import xml.etree.ElementTree as ElementTree
import zipfile
from pathlib import Path

import pytest

from conftest import ROOT, run_worldc, run_worldc_here

pytestmark = pytest.mark.compiles

REFUELING = ROOT / "examples" / "refueling.world"
UAV = ROOT / "examples" / "uav_camera.world"
OK, WARNING, DISCARD, ERROR = 0, 1, 2, 3
CO_SIMULATION = 1

LOGGER = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p,
                          ctypes.c_char_p)


class Callbacks(ctypes.Structure):
    _fields_ = [("logger", LOGGER), ("allocateMemory", ctypes.c_void_p), ("freeMemory", ctypes.c_void_p),
                ("stepFinished", ctypes.c_void_p), ("componentEnvironment", ctypes.c_void_p)]


class Fmu:
    """An FMU unpacked and loaded: its variables (from modelDescription.xml) and its functions."""

    def __init__(self, path: Path, folder: Path):
        with zipfile.ZipFile(path) as z:
            z.extractall(folder)
        self.description = ElementTree.parse(folder / "modelDescription.xml").getroot()
        self.model = self.description.find("CoSimulation").get("modelIdentifier")
        self.library = ctypes.CDLL(str(folder / "binaries" / "linux64" / f"{self.model}.so"))
        self.variables = self.description.find("ModelVariables").findall("ScalarVariable")
        self.inputs = [v.get("name") for v in self.variables if v.get("causality") == "input"]
        self.outputs = [v.get("name") for v in self.variables if v.get("causality") == "output"]
        self.parameters = [v.get("name") for v in self.variables if v.get("causality") == "parameter"]
        self.reference = {v.get("name"): int(v.get("valueReference")) for v in self.variables}
        self.messages: list[tuple[int, str]] = []

        def log(env, name, status, category, message, argument):
            text = argument.decode() if message == b"%s" and argument is not None else message.decode()
            self.messages.append((status, text))

        self._logger = LOGGER(log)  # kept alive as long as the FMU
        self.callbacks = Callbacks(self._logger, None, None, None, None)
        f = self.library
        f.fmi2Instantiate.restype = ctypes.c_void_p
        f.fmi2Instantiate.argtypes = [ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p,
                                      ctypes.POINTER(Callbacks), ctypes.c_int, ctypes.c_int]
        for name in ("fmi2SetupExperiment", "fmi2EnterInitializationMode", "fmi2ExitInitializationMode", "fmi2DoStep",
                     "fmi2SetReal", "fmi2GetReal", "fmi2Reset", "fmi2FreeInstance", "fmi2GetFMUstate", "fmi2SetFMUstate",
                     "fmi2FreeFMUstate", "fmi2Terminate"):
            getattr(f, name).restype = ctypes.c_int if name != "fmi2FreeInstance" else None
        f.fmi2SetupExperiment.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_double, ctypes.c_double, ctypes.c_int,
                                          ctypes.c_double]
        f.fmi2DoStep.argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int]
        for name in ("fmi2SetReal", "fmi2GetReal"):
            getattr(f, name).argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_uint), ctypes.c_size_t,
                                         ctypes.POINTER(ctypes.c_double)]
        for name in ("fmi2EnterInitializationMode", "fmi2ExitInitializationMode", "fmi2Reset", "fmi2FreeInstance",
                     "fmi2Terminate"):
            getattr(f, name).argtypes = [ctypes.c_void_p]
        f.fmi2GetFMUstate.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_void_p)]
        f.fmi2FreeFMUstate.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_void_p)]
        f.fmi2SetFMUstate.argtypes = [ctypes.c_void_p, ctypes.c_void_p]

    def instantiate(self, name: str = "instance", guid: str | None = None, parameters: dict[str, float] | None = None):
        guid = guid if guid is not None else self.description.get("guid")
        c = self.library.fmi2Instantiate(name.encode(), CO_SIMULATION, guid.encode(), b"file:///", ctypes.byref(self.callbacks),
                                         0, 0)
        if c:
            assert self.library.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == OK
            assert self.library.fmi2EnterInitializationMode(c) == OK
            if parameters:
                assert self.set(c, parameters) == OK
            assert self.library.fmi2ExitInitializationMode(c) == OK, self.messages
        return c

    def set(self, c, row: dict[str, float]) -> int:
        names = list(row)
        refs = (ctypes.c_uint * len(names))(*(self.reference[n] for n in names))
        values = (ctypes.c_double * len(names))(*(row[n] for n in names))
        return self.library.fmi2SetReal(c, refs, len(names), values)

    def get(self, c, names: list[str]) -> list[float]:
        refs = (ctypes.c_uint * len(names))(*(self.reference[n] for n in names))
        values = (ctypes.c_double * len(names))()
        assert self.library.fmi2GetReal(c, refs, len(names), values) == OK
        return list(values)

    def step(self, c, row: dict[str, float], time: float) -> int:
        assert self.set(c, row) == OK
        return self.library.fmi2DoStep(c, time, 0.01, 1)


def _rows(world: Path, count: int, seed: int) -> tuple[list[str], list[dict[str, float]]]:
    """Inputs of an approach: every input column of describe, each a smooth function of the step around a
    valid state (positions near 45 deg N at 7600 m, body velocities of 200 m/s, airspeeds 200 m/s)."""
    columns = [line.split("  ")[1] for line in run_worldc_here("describe", str(world)).stdout.splitlines()
               if line.startswith("input") and line.split("  ")[1] != "t"]
    rng = random.Random(seed)
    phase = {c: rng.uniform(0, 2 * math.pi) for c in columns}
    rows = []
    for k in range(count):
        row = {}
        for c in columns:
            wave = math.sin(0.3 * k + phase[c])
            last = c.rsplit(".", 1)[1]
            if c.endswith(".latitude"):
                row[c] = 0.785 + 1e-6 * wave
            elif c.endswith(".longitude"):
                row[c] = 0.1745 + 1e-6 * wave
            elif c.endswith(".height"):
                row[c] = 7600.0 + wave
            elif "airspeed" in c:
                row[c] = 200.0 + wave
            elif c.endswith(".delay"):  # a delayed query's run-time delay, within its bound
                row[c] = 0.1 + 0.05 * wave
            elif c.endswith("time_step"):
                row[c] = 0.0 if k == 0 else 0.01
            elif ".orientation." in c and last in "wxyz":
                row[c] = {"w": 1.0}.get(last, 0.0)
            elif ".orientation." in c:
                row[c] = 0.1 * wave
            elif c.endswith("velocity.x") and "angular" not in c and "Body" in c:
                row[c] = 200.0 + wave
            elif "Drogue.position" in c:
                row[c] = {"x": -25.0, "y": 0.5, "z": 3.0}[last] + 0.2 * wave
            elif c.endswith((".range", "speed")):
                row[c] = 50.0 + wave
            else:
                row[c] = wave
        rows.append(row)
    return columns, rows


def _run_worldc(world: Path, columns, rows, folder: Path, cache) -> list[dict[str, float]]:
    with open(folder / "in.csv", "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(["t"] + columns)
        writer.writerows([[repr(0.01 * k)] + [repr(row[c]) for c in columns] for k, row in enumerate(rows)])
    done = run_worldc_here("run", str(world), "--inputs", str(folder / "in.csv"), "-o", str(folder / "out.csv"), env=cache)
    assert done.returncode == 0, done.stderr
    with open(folder / "out.csv") as handle:  # keyed by the FMU's names: column NAME.k is NAME[k]
        return [{re.sub(r"\.(\d+)$", r"[\1]", k): float(v) for k, v in r.items()} for r in csv.DictReader(handle)]


@pytest.fixture(scope="module")
def fmus(tmp_path_factory, cache):
    """The FMUs of both examples, built by `worldc fmu` and loaded."""
    loaded = {}
    for world in (REFUELING, UAV):
        folder = tmp_path_factory.mktemp(world.stem)
        done = run_worldc("fmu", str(world), "-o", str(folder / f"{world.stem}.fmu"), env=cache)
        assert done.returncode == 0, done.stderr
        loaded[world.stem] = Fmu(folder / f"{world.stem}.fmu", folder / "unpacked")
    return loaded


def _close(a: float, b: float) -> bool:
    """Equal to rounding; NaN and NaN are alike (a delayed query before its history covers the delay)."""
    return a == b or abs(a - b) <= 1e-12 * max(abs(a), abs(b)) or (math.isnan(a) and math.isnan(b))


def _same(a, b) -> bool:
    """The same outputs, bit for bit but for NaN, which is NaN's (the delayed queries' first steps)."""
    return len(a) == len(b) and all(x == y or (math.isnan(x) and math.isnan(y)) for x, y in zip(a, b))


@pytest.mark.parametrize("world", [REFUELING, UAV], ids=["refueling", "uav_camera"])
def test_every_output_is_worldc_runs(world, fmus, tmp_path, cache):
    fmu = fmus[world.stem]
    columns, rows = _rows(world, 25, seed=7)
    assert columns == fmu.inputs  # describe's order is the value references'
    expected = _run_worldc(world, columns, rows, tmp_path, cache)
    c = fmu.instantiate()
    assert c
    assert all(v == 0.0 for v in fmu.get(c, fmu.outputs))  # start values until the first step
    for k, row in enumerate(rows):
        assert fmu.step(c, row, 0.01 * k) == OK, fmu.messages
        got = fmu.get(c, fmu.outputs)
        bad = [(n, g, expected[k][n]) for n, g in zip(fmu.outputs, got) if not _close(g, expected[k][n])]
        assert not bad, f"step {k}: {bad[:5]}"
    assert fmu.get(c, fmu.inputs) == [rows[-1][n] for n in fmu.inputs]  # inputs read back as set
    fmu.library.fmi2FreeInstance(c)


def test_instances_are_independent_and_reset_and_state_restore_the_past(fmus):
    fmu = fmus["refueling"]
    _, rows = _rows(REFUELING, 12, seed=11)
    _, others = _rows(REFUELING, 12, seed=12)
    a, b = fmu.instantiate("a"), fmu.instantiate("b")
    first = []
    saved = ctypes.c_void_p()
    for k in range(12):
        assert fmu.step(a, rows[k], 0.01 * k) == OK and fmu.step(b, others[k], 0.01 * k) == OK
        first.append(fmu.get(a, fmu.outputs))
        if k == 5:
            assert fmu.library.fmi2GetFMUstate(a, ctypes.byref(saved)) == OK and saved.value
    alone = fmu.instantiate("alone")
    for k in range(12):
        assert fmu.step(alone, rows[k], 0.01 * k) == OK
        assert _same(fmu.get(alone, fmu.outputs), first[k]), f"b's steps changed a's at step {k}"
    # The turbulence has a state: the steps after the saved one repeat only from the saved state.
    assert fmu.library.fmi2SetFMUstate(a, saved) == OK
    for k in range(6, 12):
        assert fmu.step(a, rows[k], 0.01 * k) == OK
        assert _same(fmu.get(a, fmu.outputs), first[k]), f"after fmi2SetFMUstate, step {k}"
    assert fmu.library.fmi2FreeFMUstate(a, ctypes.byref(saved)) == OK and not saved.value
    assert fmu.library.fmi2Reset(a) == OK
    assert all(v == 0.0 for v in fmu.get(a, fmu.outputs + fmu.inputs))
    assert fmu.library.fmi2EnterInitializationMode(a) == OK and fmu.library.fmi2ExitInitializationMode(a) == OK
    for k in range(12):
        assert fmu.step(a, rows[k], 0.01 * k) == OK
        assert _same(fmu.get(a, fmu.outputs), first[k]), f"after fmi2Reset, step {k}"
    turbulence = [n for n in fmu.outputs if "turbulence" in n.lower()]
    assert turbulence and any(first[3][fmu.outputs.index(n)] != first[9][fmu.outputs.index(n)] for n in turbulence)
    for c in (a, b, alone):
        fmu.library.fmi2FreeInstance(c)


def test_an_invalid_input_is_an_error_naming_the_frame_and_field_and_changes_nothing(fmus):
    fmu = fmus["refueling"]
    _, rows = _rows(REFUELING, 6, seed=3)
    c, reference = fmu.instantiate("checked"), fmu.instantiate("reference")
    for k in range(3):
        assert fmu.step(c, rows[k], 0.01 * k) == OK and fmu.step(reference, rows[k], 0.01 * k) == OK
    before = fmu.get(c, fmu.outputs)
    fmu.messages.clear()
    assert fmu.step(c, dict(rows[3], **{"TankerVortices.airspeed": 0.0}), 0.03) == ERROR
    assert [status for status, _ in fmu.messages] == [ERROR]
    assert "'TankerVortices' airspeed is outside its domain [1, 1e5] m/s" in fmu.messages[0][1], fmu.messages
    assert _same(fmu.get(c, fmu.outputs), before)  # the outputs, and the world, as before the step
    for k in range(3, 6):
        assert fmu.step(c, rows[k], 0.01 * k) == OK and fmu.step(reference, rows[k], 0.01 * k) == OK
        assert _same(fmu.get(c, fmu.outputs), fmu.get(reference, fmu.outputs)), f"step {k} after the refused one"
    refs = (ctypes.c_uint * 1)(10 ** 6)
    assert fmu.library.fmi2SetReal(c, refs, 1, (ctypes.c_double * 1)(1.0)) == ERROR  # no such value reference
    assert "no variable has that value reference" in fmu.messages[-1][1]
    output = fmu.outputs[0]
    assert fmu.set(c, {output: 1.0}) == ERROR and f"'{output}' is an output" in fmu.messages[-1][1]
    assert _same(fmu.get(c, fmu.outputs), fmu.get(reference, fmu.outputs))  # nothing moved
    assert not fmu.instantiate("wrong", guid="{00000000-0000-0000-0000-000000000000}")
    assert "GUID" in fmu.messages[-1][1]


# An independent reading of the unit strings worldc uses: powers of SI base units.
BASE = {"m": {"m": 1}, "s": {"s": 1}, "kg": {"kg": 1}, "rad": {"rad": 1}, "N": {"kg": 1, "m": 1, "s": -2}, "1": {}}


def _dimensions(unit: str) -> dict[str, int]:
    numerator, _, denominator = unit.partition("/")
    total: dict[str, int] = {}
    for sign, part in ((1, numerator), (-1, denominator)):
        for factor in filter(None, re.split(r"[.*]", part)):
            name, _, power = factor.partition("^")
            for base, exponent in BASE[name].items():
                total[base] = total.get(base, 0) + sign * exponent * int(power or 1)
    return {k: v for k, v in total.items() if v}


@pytest.mark.parametrize("world", [REFUELING, UAV], ids=["refueling", "uav_camera"])
def test_model_description_follows_the_standard(world, fmus):
    fmu = fmus[world.stem]
    root = fmu.description
    assert root.get("fmiVersion") == "2.0" and re.fullmatch(r"\{[0-9a-f-]{36}\}", root.get("guid"))
    assert root.find("CoSimulation").get("modelIdentifier") == world.stem
    variables = fmu.variables
    names = [v.get("name") for v in variables]
    references = [int(v.get("valueReference")) for v in variables]
    assert len(set(names)) == len(names) and sorted(references) == list(range(len(variables)))
    # Structured names (FMI 2.0 section 2.2.9): identifiers, each with optional array indices, joined by dots.
    part = r"[A-Za-z_][A-Za-z0-9_]*(\[[0-9]+(,[0-9]+)*\])?"
    assert all(re.fullmatch(rf"{part}(\.{part})*", n) for n in names), [n for n in names if not re.fullmatch(rf"{part}(\.{part})*", n)]
    # The inputs and outputs in describe's order, then its run-time parameters (their value references
    # follow the outputs').
    lines = [line.split("  ") for line in run_worldc_here("describe", str(world)).stdout.splitlines()
             if not line.startswith("#") and line.split("  ")[1] != "t"]
    described = [d for d in lines if d[0] != "parameter"] + [d[:3] + [d[3].rsplit(", default ", 1)[0]] for d in lines
                                                            if d[0] == "parameter"]
    # describe's column NAME.k of an array's element k is the variable NAME[k].
    assert [(d[0], re.sub(r"\.(\d+)$", r"[\1]", d[1]), d[2]) for d in described] == [
        (v.get("causality"), v.get("name"), v.find("Real").get("unit")) for v in variables]
    assert [d[3] for d in described] == [v.get("description") for v in variables]
    units = {u.get("name"): u.find("BaseUnit").attrib for u in root.find("UnitDefinitions")}
    for v in variables:
        causality, variability, initial = v.get("causality"), v.get("variability"), v.get("initial")
        real = v.find("Real")
        assert causality in ("input", "output", "parameter")
        if causality == "parameter":  # fixed or tunable, with its start value (initial exact, FMI 2.0 table)
            assert variability in ("fixed", "tunable") and initial == "exact" and real.get("start") is not None
            continue
        assert variability == "continuous"
        if causality == "input":  # an input needs a start value and no initial attribute
            assert initial is None and real.get("start") is not None
        else:  # an output: initial exact (with its start) or calculated (without)
            assert initial in ("exact", "calculated") and (real.get("start") is not None) == (initial == "exact")
        assert real.get("unit") in units
    for name, attributes in units.items():
        assert {k: int(x) for k, x in attributes.items()} == _dimensions(name), name
    outputs = [int(u.get("index")) for u in root.find("ModelStructure").find("Outputs")]
    assert outputs == [k + 1 for k, v in enumerate(variables) if v.get("causality") == "output"]
    files = [f.get("name") for f in root.find("CoSimulation").find("SourceFiles")]
    unpacked = Path(fmu.library._name).parents[2] / "sources"
    assert all((unpacked / f).is_file() for f in files) and f"{world.stem}_fmu.cpp" in files


def test_the_fmu_is_the_same_bytes_every_time(tmp_path, fmus, cache):
    """Packed again around the binary that `worldc fmu` compiled for the fixture (--binary, as
    worldc_add_fmu packs), the archive is the fixture's, byte for byte: the description, the sources,
    the note and the zip's entries are the same every time (the compiler's own output is g++'s)."""
    built = Path(fmus["uav_camera"].library._name)
    for name in ("a.fmu", "b.fmu"):
        assert run_worldc("fmu", str(UAV), "-o", str(tmp_path / name), "--binary", str(built), env=cache).returncode == 0
    first = built.parents[3] / "uav_camera.fmu"
    assert (tmp_path / "a.fmu").read_bytes() == (tmp_path / "b.fmu").read_bytes() == first.read_bytes()


def test_a_bad_output_name_or_world_changes_nothing(tmp_path, cache):
    done = run_worldc("fmu", str(UAV), "-o", str(tmp_path / "uav.zip"), env=cache)
    assert done.returncode == 1 and "ends in .fmu" in done.stderr and not (tmp_path / "uav.zip").exists()
    (tmp_path / "bad.world").write_text("world bad\nframe A : Nowhere\n")
    done = run_worldc("fmu", str(tmp_path / "bad.world"), "-o", str(tmp_path / "bad.fmu"), env=cache)
    assert done.returncode == 1 and "bad.world:2:" in done.stderr and not (tmp_path / "bad.fmu").exists()


def test_a_world_without_variables_has_no_fmu(tmp_path):
    """FMI 2.0's schema wants at least one ScalarVariable (and a Unit in a UnitDefinitions): a world of
    frames only was packed into an FMU that no importer validates. Now both ways refuse it, writing nothing."""
    (tmp_path / "bare.world").write_text("world bare\n\nframe A : RootFrame\nframe B : A\n    position cartesian (1, 2, 3) m\n")
    done = run_worldc("fmu", str(tmp_path / "bare.world"), "-o", str(tmp_path / "bare.fmu"))
    assert done.returncode == 1 and not (tmp_path / "bare.fmu").exists()
    assert done.stderr == (f"{tmp_path / 'bare.world'}: error: world 'bare' has no input and no query, and an FMU has at "
                           "least one variable (FMI 2.0): declare an input or a query\n")
    done = run_worldc("build", "--fmu", str(tmp_path / "bare.world"), "-o", str(tmp_path / "out"))
    assert done.returncode == 1 and "an FMU has at least one variable" in done.stderr and not (tmp_path / "out").exists()
    assert run_worldc("build", str(tmp_path / "bare.world"), "-o", str(tmp_path / "out")).returncode == 0  # a world still


def test_parameters_are_set_before_initialization_as_run_sets_them(fmus, tmp_path, cache):
    """The world's run-time parameters are fixed parameters of the FMU, starting at describe's defaults:
    set before fmi2ExitInitializationMode, they give what `worldc run --param` gives; set after it, they
    are refused; a value out of its domain fails fmi2ExitInitializationMode, naming the field."""
    fmu = fmus["refueling"]
    assert fmu.parameters[0] == "TankerVortices.mass" and "Turbulence.seed" in fmu.parameters
    settings = {"TankerVortices.mass": 240000.0, "Turbulence.seed": 8.0}
    columns, rows = _rows(REFUELING, 20, seed=11)
    with open(tmp_path / "in.csv", "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(["t"] + columns)
        writer.writerows([[repr(0.01 * k)] + [repr(row[c]) for c in columns] for k, row in enumerate(rows)])
    done = run_worldc_here("run", str(REFUELING), "--inputs", str(tmp_path / "in.csv"), "-o", str(tmp_path / "out.csv"),
                      "--param", "TankerVortices.mass=240000", "--param", "Turbulence.seed=8", env=cache)
    assert done.returncode == 0, done.stderr
    with open(tmp_path / "out.csv") as handle:
        expected = [{re.sub(r"\.(\d+)$", r"[\1]", k): float(v) for k, v in r.items()} for r in csv.DictReader(handle)]
    c = fmu.instantiate("with parameters")
    assert fmu.get(c, ["TankerVortices.mass", "Turbulence.seed"]) == [120000.0, 7.0]  # the defaults, until set
    fmu.library.fmi2FreeInstance(c)
    c = fmu.instantiate("with parameters", parameters=settings)
    assert fmu.get(c, list(settings)) == list(settings.values())
    for k, row in enumerate(rows):
        assert fmu.step(c, row, 0.01 * k) == OK, fmu.messages
        assert all(_close(g, expected[k][n]) for n, g in zip(fmu.outputs, fmu.get(c, fmu.outputs))), k
    fmu.messages.clear()
    assert fmu.set(c, {"Turbulence.seed": 9.0}) == ERROR
    assert "'Turbulence.seed' is a fixed parameter" in fmu.messages[-1][1]
    fmu.library.fmi2FreeInstance(c)
    for bad, message in (({"Turbulence.sigma.y": -1.0}, "'Turbulence' sigma.y is outside its domain [0, 1e5] m/s"),
                         ({"Turbulence.seed": 2.5}, "parameter 'Turbulence.seed' is a whole number from 0")):
        c = fmu.library.fmi2Instantiate(b"bad", CO_SIMULATION, fmu.description.get("guid").encode(), b"file:///",
                                        ctypes.byref(fmu.callbacks), 0, 0)
        assert fmu.library.fmi2EnterInitializationMode(c) == OK and fmu.set(c, bad) == OK
        fmu.messages.clear()
        assert fmu.library.fmi2ExitInitializationMode(c) == ERROR
        assert message in fmu.messages[-1][1], fmu.messages
        fmu.library.fmi2FreeInstance(c)

"""Synthetic .world files for the scale benchmark, and the C++ driver that times one of them.

Input: a frame count and a seed; output: the text of a .world file (a seeded random tree of frames) and
the text of a C++ program that links the world generated from it and times its steps. Deterministic:
the same (frames, seed) gives the same bytes.

The tree: 'Earth' (ellipsoid wgs84) under RootFrame, then frames F00001, F00002, ... each hung under an
earlier frame, the previous one with probability CHAIN (long chains) and otherwise any earlier one,
never deeper than MAX_DEPTH. Children of Earth are placed in wgs84 (orientation ned or euler321); the
others in cartesian, spherical or cylindrical, oriented by identity, euler321 or quaternion_wxyz. A
frame moves (its position, its orientation or both are inputs) with probability MOVING. Each frame
except Earth gets one query (pose, position or orientation) relative to a random other frame.
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass

MAX_DEPTH = 50
CHAIN = 0.65
MOVING = 0.3
EARTH = "Earth"
TABLE_STEPS = 8  # input sets in the driver's table, cycled


@dataclass(frozen=True)
class Frame:
    name: str
    parent: str
    depth: int
    position: str  # cartesian | spherical | cylindrical | wgs84 | '' (no position line)
    position_input: bool
    orientation: str  # identity | euler321 | quaternion_wxyz | ned | ''
    orientation_input: bool


@dataclass(frozen=True)
class Query:
    name: str
    kind: str  # pose | position | orientation
    subject: str
    reference: str
    in_frame: str
    at: tuple[float, float, float] | None
    representation: str


@dataclass(frozen=True)
class World:
    name: str
    frames: tuple[Frame, ...]  # Earth first
    queries: tuple[Query, ...]

    @property
    def moving(self) -> list[Frame]:
        return [f for f in self.frames if f.position_input or f.orientation_input]


def make_world(n_frames: int, seed: int) -> World:
    """A random world of `n_frames` frames (Earth included) and one query per other frame."""
    rng = random.Random(seed)
    frames = [Frame(EARTH, "RootFrame", 1, "", False, "", False)]
    shallow = [0]  # indices of frames that may take a child (depth < MAX_DEPTH)
    for i in range(1, n_frames):
        last = frames[-1]
        if rng.random() < CHAIN and last.depth < MAX_DEPTH:
            parent = last
        else:
            parent = frames[rng.choice(shallow)]
        depth = parent.depth + 1
        moving = rng.random() < MOVING
        what = rng.choice(("position", "orientation", "both")) if moving else ""
        if parent.name == EARTH:
            position = "wgs84"
            orientation = rng.choice(("ned", "ned", "euler321"))
        else:
            position = rng.choice(("cartesian", "cartesian", "spherical", "cylindrical"))
            orientation = rng.choice(("identity", "euler321", "euler321", "quaternion_wxyz"))
        position_input = what in ("position", "both")
        orientation_input = what in ("orientation", "both") and orientation in ("euler321", "quaternion_wxyz")
        if moving and not position_input and not orientation_input:
            position_input = True
        frame = Frame(f"F{i:05d}", parent.name, depth, position, position_input, orientation, orientation_input)
        frames.append(frame)
        if depth < MAX_DEPTH:
            shallow.append(i)
    names = [f.name for f in frames]
    queries = []
    for frame in frames[1:]:
        reference = frame.name
        while reference == frame.name:
            reference = rng.choice(names)
        kind = rng.choice(("pose", "position", "position", "orientation"))
        roll = rng.random()
        in_frame = reference if roll < 0.7 else frame.name if roll < 0.85 else rng.choice(names)
        at = None
        if kind == "position" and rng.random() < 0.2:
            at = (round(rng.uniform(-5, 5), 3), round(rng.uniform(-5, 5), 3), round(rng.uniform(-5, 5), 3))
        if kind == "orientation":
            in_frame = reference
            representation = rng.choice(("matrix", "euler321", "quaternion_wxyz"))
        elif kind == "pose":
            representation = rng.choice(("matrix", "euler321", "quaternion_wxyz"))
        elif reference == EARTH and in_frame == EARTH:
            representation = "wgs84"
        else:
            representation = rng.choice(("cartesian", "spherical", "cylindrical"))
        queries.append(Query(f"q_{frame.name}", kind, frame.name, reference, in_frame, at, representation))
    return World(f"synth{n_frames}", tuple(frames), tuple(queries))


def _constant_position(kind: str, rng: random.Random) -> str:
    if kind == "cartesian":
        return f"({rng.uniform(-50, 50):.3f}, {rng.uniform(-50, 50):.3f}, {rng.uniform(-50, 50):.3f}) m"
    if kind == "spherical":
        return f"({rng.uniform(1, 50):.3f} m, {rng.uniform(-180, 180):.2f} deg, {rng.uniform(-80, 80):.2f} deg)"
    if kind == "cylindrical":
        return f"({rng.uniform(1, 50):.3f} m, {rng.uniform(-180, 180):.2f} deg, {rng.uniform(-20, 20):.3f} m)"
    return f"({rng.uniform(-60, 60):.4f} deg, {rng.uniform(-180, 180):.4f} deg, {rng.uniform(0, 12000):.1f} m)"


def _constant_orientation(kind: str, rng: random.Random) -> str:
    if kind == "euler321":
        return f"({rng.uniform(-180, 180):.2f} deg, {rng.uniform(-80, 80):.2f} deg, {rng.uniform(-180, 180):.2f} deg)"
    q = [rng.gauss(0, 1) for _ in range(4)]
    norm = math.sqrt(sum(v * v for v in q))
    return "(" + ", ".join(f"{v / norm:.9f}" for v in q) + ")"


def world_text(world: World, seed: int) -> str:
    """The .world file of `world`; constant values drawn from `seed`."""
    rng = random.Random(seed + 1)
    lines = [f"# Synthetic scale-benchmark world: {len(world.frames)} frames, seed {seed} (bench/synth.py).",
             f"world {world.name}", ""]
    for frame in world.frames:
        lines.append(f"frame {frame.name} : {frame.parent}")
        if frame.name == EARTH:
            lines.append("    ellipsoid wgs84")
        if frame.position:
            value = "input" if frame.position_input else _constant_position(frame.position, rng)
            lines.append(f"    position {frame.position} {value}")
        if frame.orientation == "ned":
            lines.append("    orientation ned")
        elif frame.orientation and frame.orientation != "identity":
            value = "input" if frame.orientation_input else _constant_orientation(frame.orientation, rng)
            lines.append(f"    orientation {frame.orientation} {value}")
        lines.append("")
    for q in world.queries:
        at = f" at cartesian ({q.at[0]}, {q.at[1]}, {q.at[2]}) m" if q.at else ""
        in_clause = "" if q.kind == "orientation" else f" in {q.in_frame}"
        lines.append(f"query {q.name} = {q.kind} of {q.subject}{at} relative_to {q.reference}{in_clause} as {q.representation}")
    return "\n".join(lines) + "\n"


# --- the driver ---------------------------------------------------------------------------------------

_SETTERS = {
    # kind -> (fields, expression of (base, amplitude-scaled phase) for each field)
    "cartesian": ("x", "y", "z"),
    "spherical": ("range", "azimuth", "elevation"),
    "cylindrical": ("radius", "azimuth", "z"),
    "wgs84": ("latitude", "longitude", "height"),
    "euler321": ("yaw", "pitch", "roll"),
}


def _input_lines(frame: Frame, rng: random.Random) -> list[str]:
    """C++ statements that fill the inputs of one moving frame in `in` for phase `s` (smooth in s)."""
    out = []
    src = f"in.{frame.name}"
    if frame.position_input:
        kind = frame.position
        if kind == "wgs84":
            lat, lon, h = rng.uniform(-1.0, 1.0), rng.uniform(-3.0, 3.0), rng.uniform(0, 10000)
            out.append(f"{src}.position.latitude = {lat:.6f} + 1e-4 * s;")
            out.append(f"{src}.position.longitude = {lon:.6f} + 1e-4 * c;")
            out.append(f"{src}.position.height = {h:.1f} + 10.0 * s;")
        else:
            a, b, c = _SETTERS[kind]
            out.append(f"{src}.position.{a} = {rng.uniform(1, 40):.3f} + 0.5 * s;")
            out.append(f"{src}.position.{b} = {rng.uniform(-1, 1):.3f} + 0.1 * c;")
            out.append(f"{src}.position.{c} = {rng.uniform(-1, 1):.3f} + 0.1 * s;")
    if frame.orientation_input:
        if frame.orientation == "euler321":
            out.append(f"{src}.orientation.yaw = {rng.uniform(-3, 3):.3f} + 0.2 * s;")
            out.append(f"{src}.orientation.pitch = {rng.uniform(-1, 1):.3f} + 0.1 * c;")
            out.append(f"{src}.orientation.roll = {rng.uniform(-3, 3):.3f} + 0.2 * c;")
        else:  # quaternion_wxyz: a unit quaternion from half angles
            out.append(f"{{ const double h = 0.5 * ({rng.uniform(-3, 3):.3f} + 0.2 * s); "
                       f"{src}.orientation.w = std::cos(h); {src}.orientation.x = 0.6 * std::sin(h); "
                       f"{src}.orientation.y = 0.0; {src}.orientation.z = 0.8 * std::sin(h); }}")
    return out


def driver_text(world: World, seed: int) -> str:
    """A C++ program: fills a table of input sets, checks one step, then times steps (synchronize on
    varying inputs + every query; best of 5 CPU-time measurements) and prints 'ns_per_step N' and
    'world_bytes N'."""
    rng = random.Random(seed + 2)
    ns = world.name
    fill = []
    for frame in world.moving:
        fill.extend("        " + line for line in _input_lines(frame, rng))
    calls = []
    for q in world.queries:
        calls.append(f"    escape(view.{q.name}());")  # 'at' points are constants: no argument
    fill_text = "\n".join(fill) if fill else "        (void)s; (void)c;"
    return f"""// Scale-benchmark driver for {ns} (generated by bench/synth.py; not a worldc output).
#include "{ns}.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <vector>

namespace {{

// CPU time of the process [s]: the machine may be shared, and wall time would count the others' turns.
double cpu_seconds() {{
    timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}}

template <class T>
inline void escape(const T& value) {{ asm volatile("" : : "r"(&value) : "memory"); }}

const int kTable = {TABLE_STEPS};

void fill(std::vector<{ns}::Inputs>& table) {{
    for (int k = 0; k < kTable; ++k) {{
        const double s = std::sin(0.3 * k), c = std::cos(0.3 * k);
        {ns}::Inputs& in = table[k];
{fill_text}
    }}
}}

__attribute__((noinline)) void step({ns}::World& world, const {ns}::Inputs& inputs) {{
    worldc::Status status;
    const {ns}::View& view = world.synchronize(inputs, status);
    if (!status.is_ok()) {{
        std::fprintf(stderr, "invalid input: %s field %s %s\\n", status.element(), status.field(), status.what());
        std::exit(1);
    }}
{chr(10).join(calls)}
}}

}}  // namespace

int main(int argc, char** argv) {{
    const double min_seconds = argc > 1 ? std::atof(argv[1]) : 0.3;
    std::vector<{ns}::Inputs> table(kTable);
    fill(table);
    {ns}::World* world = new {ns}::World();  // large for big worlds: not on the stack
    step(*world, table[0]);
    double best = 1e300;
    for (int rep = 0; rep < 5; ++rep) {{  // the best of 5 CPU-time measurements
        long steps = 0;
        const double start = cpu_seconds();
        double elapsed = 0;
        do {{
            for (int k = 0; k < kTable; ++k) step(*world, table[k]);
            steps += kTable;
            elapsed = cpu_seconds() - start;
        }} while (elapsed < min_seconds / 5);
        const double ns_per_step = 1e9 * elapsed / steps;
        if (ns_per_step < best) best = ns_per_step;
    }}
    std::printf("ns_per_step %.1f\\n", best);
    std::printf("world_bytes %lu\\n", (unsigned long)sizeof({ns}::World));
    delete world;
    return 0;
}}
"""

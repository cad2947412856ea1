"""Runs random valid worlds: one C++ program per batch of K worlds (each world in its own namespace, as
worldc build writes it), which sets the inputs of every step through the generated API (§6), calls
synchronize, and prints every representation of every query's result with %.17g. The batch is compiled
as one C++98 translation unit at -O0 with -pedantic -Wall -Wextra -Werror, so every valid world is also a
C++98 compile check. A batch that does not compile is split in halves until the failing worlds are found.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))
CXX98 = ["g++", "-std=c++98", "-pedantic", "-Wall", "-Wextra", "-Werror", "-I", str(ROOT / "runtime" / "include"),
         "-isystem", "/usr/include/eigen3"]
# What the compiles add to CXX98: a precompiled <Eigen/Core> (use_precompiled_eigen), else nothing.
EIGEN: list[str] = []


def use_precompiled_eigen(folder: Path) -> None:
    """Every compile of the campaign starts from <Eigen/Core> precompiled, as the compiler tests' syntax
    checks do (tests/compiler/conftest.py, cxx98_eigen: generated code names nothing of Eigen and
    reaches it through worldc/types.hpp, whose first include is <Eigen/Core>): the header their session
    built under WORLDC_TEST_CACHE (tests/run.sh), if g++ takes it, else one built into `folder`.
    -Winvalid-pch with -Werror: a header g++ would not use is an error, never a silent parse."""
    shared = os.environ.get("WORLDC_TEST_CACHE")
    if shared:
        header = Path(shared) / "cxx98-eigen" / "eigen_core.hpp"
        flags = ["-include", str(header), "-Winvalid-pch"]
        taken = Path(f"{header}.gch").is_file() and subprocess.run(
            CXX98 + flags + ["-fsyntax-only", "-x", "c++", "-"], input=b"", capture_output=True).returncode == 0
        if taken:
            EIGEN[:] = flags
            return
    folder.mkdir(parents=True, exist_ok=True)
    header = folder / "eigen_core.hpp"
    header.write_text("#include <Eigen/Core>\n")
    subprocess.run(CXX98 + ["-x", "c++-header", str(header), "-o", f"{header}.gch"], check=True)
    EIGEN[:] = ["-include", str(header), "-Winvalid-pch"]


def _f(x: float) -> str:
    """A C++ double expression: the shortest round-trip literal, or the limits of NaN and infinity."""
    x = float(x)
    if x != x:
        return "std::numeric_limits<double>::quiet_NaN()"
    if x in (float("inf"), -float("inf")):
        return ("-" if x < 0 else "") + "std::numeric_limits<double>::infinity()"
    return repr(x)


def runtime_library(cache: Path) -> Path:
    """`worldc run`'s runtime archive (compiler/cli/runner.py: -O2, the strict flags), from the compile
    cache under `cache` (its XDG_CACHE_HOME), compiled there once per content of runtime/. tests/run.sh
    points it at the compiler tests' cache, where their session compiled it a moment before. Each
    runtime source compiled alone is the outside project's check (tests/cmake)."""
    from compiler.cli import runner

    saved = os.environ.get("XDG_CACHE_HOME")
    os.environ["XDG_CACHE_HOME"] = str(cache)
    try:
        return runner.runtime_archive()
    finally:
        if saved is None:
            del os.environ["XDG_CACHE_HOME"]
        else:
            os.environ["XDG_CACHE_HOME"] = saved


def _point(ns: str, frame: str, kind: str, v) -> str:
    if kind == "cartesian":
        return f"worldc::Point<{ns}::frame::{frame}>({_f(v[0])}, {_f(v[1])}, {_f(v[2])})"
    make = {"spherical": "spherical", "cylindrical": "cylindrical", "wgs84": "geodetic"}[kind]
    return f"worldc::point_from<{ns}::frame::{frame}>(worldc::{make}({_f(v[0])}, {_f(v[1])}, {_f(v[2])}))"


def world_code(world: dict, steps: list[dict]) -> str:
    ns = world["name"]
    frames = {f["name"]: f for f in world["frames"]}
    lines = [f"static void run_{ns}() {{", f"    {ns}::World world;", f"    {ns}::Inputs in;", "    worldc::Status status;"]
    for s, values in enumerate(steps):
        for (owner, field), v in values.items():
            if owner.startswith("@"):
                continue
            if owner in frames:
                f = frames[owner]
                if field == "position":
                    make = {"cartesian": "cartesian", "spherical": "spherical", "cylindrical": "cylindrical",
                            "wgs84": "geodetic"}[f["pos"]["kind"]]
                elif field == "orientation":
                    make = "euler321" if f["ori"]["kind"] == "euler321" else "quaternion"
                else:
                    make = "cartesian"
                lines.append(f"    in.{owner}.{field} = worldc::{make}({', '.join(_f(x) for x in v)});")
            elif len(v) == 3:
                lines.append(f"    in.{owner}.{field} = worldc::cartesian({', '.join(_f(x) for x in v)});")
            else:
                lines.append(f"    in.{owner}.{field} = {_f(v[0])};")
        lines.append("    {")
        lines.append("        const " + ns + "::View& v = world.synchronize(in, status);")
        lines.append(f'        if (!status.is_ok()) std::printf("{ns} {s} STATUS %s %s %s\\n", status.element(), status.field(), status.what());')
        lines.append("        {  // printed also after a failed synchronize: the View keeps the last state (section 6.3)")
        for q in world["queries"]:
            name, kind, a = q["name"], q["kind"], q["of"]
            args = []
            if kind == "wrench":
                w = values[("@wrench", name)]
                of = f"worldc::PointOf<{ns}::frame::{a}>" if q["at"] is not None else f"{ns}::frame::{a}"
                args.append(f"worldc::WrenchAt<{of}, {ns}::frame::{a}>(worldc::Vec3({_f(w[0])}, {_f(w[1])}, {_f(w[2])}), "
                            f"worldc::Vec3({_f(w[3])}, {_f(w[4])}, {_f(w[5])}))")
            if q["at"] is not None and q["at"]["input"]:
                args.append(_point(ns, a, q["at"]["kind"], values[("@", name)]))
            head = f'"{ns} {s} {name} '
            checked = bool(args)  # a query with run-time arguments checks them into a Status (section 6.3)
            call = f"v.{name}({', '.join(args + ['qs'] if checked else args)})"
            lines.append(f"            {{ worldc::Status qs; const {ns}::{name}_type r = {call};" if checked
                         else f"            {{ const {ns}::{name}_type r = {call};")
            if checked:
                lines.append(f'              if (!qs.is_ok()) std::printf("{ns} {s} QSTATUS {name} %s %s\\n", qs.field(), qs.what());')
            if kind in ("pose", "position"):
                pos = "r.position()" if kind == "pose" else "r"
                lines.append(f'              pv({head}p.xyz", {pos}.xyz());')
                lines.append(f"              const worldc::Spherical sp = {pos}.spherical(); p3({head}p.spherical\", sp.range, sp.azimuth, sp.elevation);")
                lines.append(f"              const worldc::Cylindrical cy = {pos}.cylindrical(); p3({head}p.cylindrical\", cy.radius, cy.azimuth, cy.z);")
                if q["rel"] == q["in"] and frames.get(q["rel"], {}).get("ellipsoid"):
                    lines.append(f"              const worldc::Geodetic g = worldc::geodetic({pos}); p3({head}geo\", g.latitude, g.longitude, g.height);")
            if kind in ("pose", "orientation"):
                o = "r.orientation()" if kind == "pose" else "r"
                lines.append(f'              pm({head}R.matrix", {o}.matrix());')
                lines.append(f"              const worldc::Quaternion qq = {o}.quaternion(); p4({head}R.quaternion\", qq.w, qq.x, qq.y, qq.z);")
                lines.append(f"              const worldc::Euler321 e = {o}.euler321(); p3({head}R.euler321\", e.yaw, e.pitch, e.roll);")
            if kind in ("velocity", "angular_velocity", "wind", "relative_wind"):
                tag = {"velocity": "v", "angular_velocity": "w", "wind": "wind", "relative_wind": "wind"}[kind]
                lines.append(f'              pv({head}{tag}", r.xyz());')
            if kind == "twist":
                lines.append(f'              pv({head}w", r.angular().xyz()); pv({head}v", r.linear().xyz());')
            if kind == "wrench":
                lines.append(f'              pv({head}f", r.force()); pv({head}m", r.moment());')
            lines.append("            }")
        lines.append("        }")
        lines.append("    }")
    lines.append("}")
    return "\n".join(lines)


PRELUDE = r"""#include <cstdio>
#include <limits>
static void p3(const char* tag, double a, double b, double c) { std::printf("%s %.17g %.17g %.17g\n", tag, a, b, c); }
static void p4(const char* tag, double a, double b, double c, double d) { std::printf("%s %.17g %.17g %.17g %.17g\n", tag, a, b, c, d); }
static void pv(const char* tag, const worldc::Vec3& v) { p3(tag, v.x(), v.y(), v.z()); }
static void pm(const char* tag, const worldc::Mat3& m)
{
    std::printf("%s", tag);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) std::printf(" %.17g", m(i, j));
    std::printf("\n");
}
"""


def program(batch: list[tuple[dict, list[dict], Path]]) -> str:
    head = [f'#include "{d}/{w["name"]}.hpp"' for w, _, d in batch]
    head.append("#include <worldc/make.hpp>")
    body = [PRELUDE]
    body += [f'#include "{d}/{w["name"]}.cpp"' for w, _, d in batch]
    body += [world_code(w, steps) for w, steps, _ in batch]
    body.append("int main()\n{")
    body += [f"    run_{w['name']}();" for w, _, _ in batch]
    body.append("    return 0;\n}")
    return "\n".join(head + body) + "\n"


def parse(output: str) -> dict:
    """{world: {step: {query: {tag: [floats]}}}}, and the STATUS lines as {world: {step: text}}."""
    results: dict = {}
    status: dict = {}
    for line in output.splitlines():
        parts = line.split()
        if len(parts) >= 3 and parts[2] == "STATUS":
            status.setdefault(parts[0], {})[int(parts[1])] = " ".join(parts[3:])
            continue
        if len(parts) >= 4 and parts[2] == "QSTATUS":  # a query refused its argument: reported as the step's status
            status.setdefault(parts[0], {}).setdefault(int(parts[1]), f"query {parts[3]} refused its argument: " + " ".join(parts[4:]))
            continue
        world, step, query, tag = parts[:4]
        results.setdefault(world, {}).setdefault(int(step), {}).setdefault(query, {})[tag] = [float(x) for x in parts[4:]]
    return results, status


def compile_and_run(batch, folder: Path, library: Path, timeout: float = 300) -> tuple[str, list[tuple[dict, str]]]:
    """Compile and run a batch; (stdout, [(world, compiler output)] of the worlds that do not compile)."""
    folder.mkdir(parents=True, exist_ok=True)
    source = folder / "batch.cpp"
    exe = folder / "batch"
    source.write_text(program(batch))
    done = subprocess.run(CXX98 + EIGEN + ["-O0", str(source), str(library), "-o", str(exe)], capture_output=True, text=True,
                          timeout=timeout)
    if done.returncode != 0:
        if len(batch) == 1:
            return "", [(batch[0][0], done.stderr[-4000:])]
        half = len(batch) // 2
        out1, bad1 = compile_and_run(batch[:half], folder / "a", library, timeout)
        out2, bad2 = compile_and_run(batch[half:], folder / "b", library, timeout)
        return out1 + out2, bad1 + bad2
    run = subprocess.run([str(exe)], capture_output=True, text=True, timeout=timeout)
    if run.returncode != 0:
        return run.stdout + f"\nCRASH {run.returncode} {run.stderr[-2000:]}\n", []
    return run.stdout, []


def syntax_check(folder: Path) -> str:
    """g++ -std=c++98 ... -fsyntax-only of each generated source of one world; the errors, or ''."""
    for cpp in sorted(folder.glob("*.cpp")):
        done = subprocess.run(CXX98 + EIGEN + ["-fsyntax-only", str(cpp)], capture_output=True, text=True)
        if done.returncode != 0:
            return done.stderr[-3000:]
    return ""

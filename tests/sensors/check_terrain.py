#!/usr/bin/python3
"""worldc::sensors::Terrain (worldc/sensors/terrain.hpp) against independent references, through
terrain_driver (stdin: commands; stdout: one %.17g number per measurement).

Random cases with a fixed seed, in groups, each with its reference:
  plane          height -z - H; range (-z - H) / d_z (downward rays), NaN (upward or level rays)
  sphere         height |p| - R; range the ray-sphere quadratic's first root, NaN when none
  hill           height the closed form; vertical rays the closed form; oblique rays the first root of
                 g(s) in numpy: g sampled every width / 400 m, the first sign change bisected to 1e-12
  grid           grids sampled from a plane (bilinear exact: the plane's closed form, inside the grid)
                 and from a hill (a bilinear interpolation written here with numpy's clip; the range
                 by the same sampled root)
  geodetic       grids of constant elevation E: the height against an independent geodetic inverse
                 (the fixed-point iteration on the latitude, h = p cos(lat) + z sin(lat) - a sqrt(1 -
                 e2 sin^2(lat)), to convergence), E = 0 ranges against the ray-ellipsoid quadratic;
                 sloping geodetic grids: the sampled root of that inverse minus the bilinear elevation

  skims         level rays from afar through the top of a hill, of a grid of a hill, of a geodetic
                 grid of a hill, 0.5 to 20 m under it: a march whose slope bound is too small steps
                 over the top (these cases fail when the bound is cut to a tenth)

Tolerances, derived:
  heights: local 1e-9 m (values below 2e4 m, whose ulp is 3.6e-12 m, a few operations); sphere and
    geodetic 1e-8 m (ECEF coordinates of 6.4e6 m have an ulp of 9.3e-10 m; geodesy.hpp's inverse is
    within 6 nm, the reference's iteration within a few ulp).
  ranges: the march's guarantee, one tolerance (the secant's root lies in a bracket at most one
    tolerance wide that holds the crossing), plus the error of deciding g's sign near the crossing:
    the rounding of g (1e-11 m local, 1e-8 m geodetic) over the rate |dg/ds| at which the ray enters
    the terrain, at least 0.05 (1e-3 for the skims; shallower entries are not drawn: the crossing
    is then ill-conditioned for any method), plus the references' own error (1e-12 m): tolerance +
    1e-6 m covers it.
  Misses: NaN must agree; rays passing within 0.5 m of the terrain without meeting it, and rays
    whose depth into it stays below 0.5 m along their first chord, are not drawn (either answer is
    within the sliver the march may step over).
The ray tolerance is drawn per case, log-uniform in [1e-5, 1e-1] m.  Prints the worst error of each
group and its ratio to the tolerance, and exits 1 beyond it.
"""

from __future__ import annotations

import argparse
import math
import subprocess
import sys

import numpy as np

A = 6378137.0
F = 1 / 298.257223563
E2 = F * (2 - F)
RNG = np.random.default_rng(20260117)


def unit(v):
    return v / np.linalg.norm(v)


def random_unit(down_min: float, down_max: float = 1.0) -> np.ndarray:
    """A random unit vector whose z component (down) is within [down_min, down_max]."""
    z = RNG.uniform(down_min, down_max)
    a = RNG.uniform(0, 2 * math.pi)
    r = math.sqrt(max(0.0, 1 - z * z))
    return np.array([r * math.cos(a), r * math.sin(a), z])


def first_root(g, s_max: float, ds: float):
    """The first s in [0, s_max] with g(s) <= 0 (g vectorised), sampled every ds then bisected, with
    (the entry rate |g'|, the smallest sampled g before it, the depth of the chord); None when none."""
    s = np.linspace(0.0, s_max, int(math.ceil(s_max / ds)) + 1)
    values = g(s)
    under = np.nonzero(values <= 0)[0]
    if len(under) == 0:
        return None, values.min(), 0.0
    k = under[0]
    lo, hi = s[k - 1], s[k]
    for _ in range(12):  # each round cuts the bracket 32 times (5 bisections at once): below 1e-12 m
        inner = np.linspace(lo, hi, 33)
        first = np.nonzero(g(inner) <= 0)[0][0]
        lo, hi = inner[first - 1], inner[first]
    root = 0.5 * (lo + hi)
    after = values[k:]
    out = np.nonzero(after > 0)[0]
    depth = -after[: out[0]].min() if len(out) else -after.min()
    return root, values[:k].min(), depth


def geodetic_inverse(x, y, z):
    """Latitude [rad], height [m] by the fixed-point iteration on the latitude (not Vermeille's)."""
    p = np.hypot(x, y)
    lat = np.arctan2(z, p * (1 - E2))
    for _ in range(10):  # the error shrinks ~e2 = 0.0067 times an iteration: 1e-22 after 10
        s = np.sin(lat)
        n = A / np.sqrt(1 - E2 * s * s)
        h = p * np.cos(lat) + z * s - A * np.sqrt(1 - E2 * s * s)
        lat = np.arctan2(z, p * (1 - E2 * n / (n + h)))
    s = np.sin(lat)
    h = p * np.cos(lat) + z * s - A * np.sqrt(1 - E2 * s * s)
    return lat, np.arctan2(y, x), h


def ecef(lat, lon, h):
    n = A / math.sqrt(1 - E2 * math.sin(lat) ** 2)
    return np.array([(n + h) * math.cos(lat) * math.cos(lon), (n + h) * math.cos(lat) * math.sin(lon),
                     (n * (1 - E2) + h) * math.sin(lat)])


def ned_to_ecef(lat, lon):
    sl, cl, so, co = math.sin(lat), math.cos(lat), math.sin(lon), math.cos(lon)
    return np.array([[-sl * co, -so, -cl * co], [-sl * so, co, -cl * so], [cl, 0.0, -sl]])


def bilinear(e, nx, ny, u, v):
    """Elevations at fractional node coordinates, each clamped to the grid; e[i + nx j]."""
    u = np.clip(u, 0, nx - 1)
    v = np.clip(v, 0, ny - 1)
    i = np.minimum(np.floor(u).astype(int), nx - 2)
    j = np.minimum(np.floor(v).astype(int), ny - 2)
    t, w = u - i, v - j
    at = lambda a, b: e[a + nx * b]  # noqa: E731
    return (1 - w) * ((1 - t) * at(i, j) + t * at(i + 1, j)) + w * ((1 - t) * at(i, j + 1) + t * at(i + 1, j + 1))


class Cases:
    """Commands for the driver and, per measurement, its group, reference and tolerance."""

    def __init__(self) -> None:
        self.lines: list[str] = []
        self.expected: list[tuple[str, float, float]] = []

    def command(self, *words) -> None:
        self.lines.append(" ".join(w if isinstance(w, str) else repr(float(w)) for w in words))

    def height(self, group, p, reference, tolerance) -> None:
        self.command("h", *p)
        self.expected.append((group + " height", reference, tolerance))

    def ray(self, group, p, d, reference, tolerance) -> None:
        self.command("r", *p, *d)
        self.expected.append((group + " range", reference, tolerance))


def ray_tolerance(cases: Cases, max_range: float) -> float:
    tolerance = 10 ** RNG.uniform(-5, -1)
    cases.command("ray", tolerance, max_range)
    return tolerance


def planes(cases: Cases, count: int) -> None:
    for _ in range(count):
        H = RNG.uniform(-500, 2000)
        cases.command("plane", H)
        tol = ray_tolerance(cases, 1e5)
        p = np.array([RNG.uniform(-1e4, 1e4), RNG.uniform(-1e4, 1e4), -H - RNG.uniform(0.5, 5000)])
        cases.height("plane", p, -p[2] - H, 1e-9)
        d = random_unit(0.1) if RNG.uniform() < 0.8 else random_unit(-1.0, -0.01)
        cases.ray("plane", p, d, (-p[2] - H) / d[2] if d[2] > 0 else math.nan, tol + 1e-6)


def spheres(cases: Cases, count: int) -> None:
    drawn = 0
    while drawn < count:
        R = 10 ** RNG.uniform(3, 6.9)
        p = unit(RNG.normal(size=3)) * (R + RNG.uniform(1, 1e5))
        # Half aimed at a point of the sphere (hits, mostly), half anywhere (misses, mostly).
        aim = R * unit(unit(p) + 0.8 * RNG.normal(size=3))
        d = unit(aim - p) if drawn % 2 == 0 else unit(RNG.normal(size=3))
        b, c = p @ d, p @ p - R * R
        closest = math.sqrt(max(0.0, p @ p - b * b))
        if b < 0 and abs(closest - R) < 1.0:
            continue  # near-tangent: a sliver or a near miss
        disc = b * b - c
        s = -b - math.sqrt(disc) if disc >= 0 and b < 0 else math.nan
        # Entry rate at the crossing: |d . n| = |b + s| / R; grazing entries are not drawn.
        if not math.isnan(s) and abs(b + s) / R < 0.05:
            continue
        cases.command("sphere", R)
        tol = ray_tolerance(cases, 1e7)
        cases.height("sphere", p, np.linalg.norm(p) - R, 1e-8)
        cases.ray("sphere", p, d, s, tol + 1e-6)
        drawn += 1


def sampled(cases: Cases, group, g, p, d, max_range, ds, tol, slack, slowest=0.05) -> bool:
    """A ray case with the sampled root of g as reference; False (not drawn) when ill-conditioned."""
    root, before, depth = first_root(g, max_range, ds)
    if root is None:
        if before < 0.5:
            return False
        cases.ray(group, p, d, math.nan, tol + slack)
        return True
    if depth < 0.5:
        return False
    rate = abs(g(np.array([root + 1e-3]))[0] - g(np.array([root - 1e-3]))[0]) / 2e-3
    if rate < slowest:
        return False
    cases.ray(group, p, d, root, tol + slack)
    return True


def hills(cases: Cases, count: int) -> None:
    drawn = 0
    while drawn < count:
        base, peak, width = RNG.uniform(-100, 100), RNG.uniform(-500, 1000), RNG.uniform(50, 2000)
        h = lambda x, y: base + peak * np.exp(-(x * x + y * y) / (2 * width * width))  # noqa: E731
        x, y = RNG.uniform(-3 * width, 3 * width, size=2)
        p = np.array([x, y, -h(x, y) - RNG.uniform(0.5, 3000)])
        d = random_unit(-0.3) if RNG.uniform() < 0.7 else np.array([0.0, 0.0, 1.0])
        max_range = 2e4
        g = lambda s: -(p[2] + s * d[2]) - h(p[0] + s * d[0], p[1] + s * d[1])  # noqa: E731
        cases.command("hill", base, peak, width)
        tol = ray_tolerance(cases, max_range)
        if d[2] == 1.0:
            cases.height("hill", p, -p[2] - h(x, y), 1e-9)
            cases.ray("hill vertical", p, d, -p[2] - h(x, y), tol + 1e-6)
        elif not sampled(cases, "hill oblique", g, p, d, max_range, width / 400, tol, 1e-6):
            cases.lines.pop()
            cases.lines.pop()
            continue
        drawn += 1


def skims(cases: Cases, count: int) -> None:
    """Level rays from afar through the top of a hill or a grid's highest node, 0.5 to 20 m under
    it: a march whose steps overrate the slope bound steps over it (the chord is short)."""
    drawn = 0
    while drawn < count:
        base, peak, width = RNG.uniform(-100, 100), RNG.uniform(100, 1000), RNG.uniform(50, 2000)
        depth, offset = RNG.uniform(0.5, 20), RNG.uniform(-0.5, 0.5) * width
        on_grid = drawn % 2 == 1
        if on_grid:
            n, spacing = 41, width / 8
            x0 = -20 * spacing
            X, Y = np.meshgrid(x0 + spacing * np.arange(n), x0 + spacing * np.arange(n), indexing="ij")
            e = (base + peak * np.exp(-(X * X + Y * Y) / (2 * width * width))).flatten(order="F")
            cases.command("grid", str(n), str(n), x0, x0, spacing, spacing, *e)
            h = lambda x, y: bilinear(e, n, n, (x - x0) / spacing, (y - x0) / spacing)  # noqa: E731
        else:
            cases.command("hill", base, peak, width)
            h = lambda x, y: base + peak * np.exp(-(x * x + y * y) / (2 * width * width))  # noqa: E731
        top = h(np.linspace(-width, width, 20001), np.full(20001, offset)).max()
        p = np.array([-6 * width, offset, -(top - depth)])
        d = unit(np.array([1.0, RNG.uniform(-1e-5, 1e-5), RNG.uniform(-1e-5, 1e-5)]))
        g = lambda s: -(p[2] + s * d[2]) - h(p[0] + s * d[0], p[1] + s * d[1])  # noqa: E731
        tol = ray_tolerance(cases, 12 * width)
        group = "skim " + ("grid" if on_grid else "hill")
        if not sampled(cases, group, g, p, d, 12 * width, width / 2000, tol, 1e-6, 1e-3):
            cases.lines.pop()
            cases.lines.pop()
            continue
        drawn += 1


def grids(cases: Cases, count: int) -> None:
    drawn = 0
    while drawn < count:
        nx, ny = RNG.integers(2, 31, size=2)
        dx, dy = RNG.uniform(10, 300, size=2)
        x0, y0 = -RNG.uniform(0, nx - 1) * dx, -RNG.uniform(0, ny - 1) * dy
        X, Y = np.meshgrid(x0 + dx * np.arange(nx), y0 + dy * np.arange(ny), indexing="ij")
        plane = drawn % 2 == 0
        if plane:
            c, a, b = RNG.uniform(-200, 200), RNG.uniform(-0.5, 0.5), RNG.uniform(-0.5, 0.5)
            E = c + a * X + b * Y
        else:
            peak, width = RNG.uniform(-300, 600), RNG.uniform(100, 1000)
            E = peak * np.exp(-(X * X + Y * Y) / (2 * width * width)) + RNG.uniform(-5, 5, size=X.shape)
        e = E.flatten(order="F")  # first index (x) fastest
        cases.command("grid", str(nx), str(ny), x0, y0, dx, dy, *e)

        def h(x, y):
            return bilinear(e, nx, ny, (x - x0) / dx, (y - y0) / dy)

        # Heights: inside (a plane: its closed form) and outside (clamped) the grid.
        for _ in range(3):
            inside = RNG.uniform() < 0.7
            span = 0.0 if inside else 500.0
            x = RNG.uniform(x0 - span, x0 + (nx - 1) * dx + span)
            y = RNG.uniform(y0 - span, y0 + (ny - 1) * dy + span)
            z = -RNG.uniform(-300, 3000)
            xin = x0 <= x <= x0 + (nx - 1) * dx and y0 <= y <= y0 + (ny - 1) * dy
            ref = -z - (c + a * x + b * y) if plane and xin else -z - h(np.array([x]), np.array([y]))[0]
            cases.height("grid of a plane" if plane and xin else "grid", np.array([x, y, z]), ref, 1e-9)
        tol = ray_tolerance(cases, 2e4)
        x = RNG.uniform(x0, x0 + (nx - 1) * dx)
        y = RNG.uniform(y0, y0 + (ny - 1) * dy)
        p = np.array([x, y, -h(np.array([x]), np.array([y]))[0] - RNG.uniform(1, 2000)])
        d = random_unit(-0.2)
        g = lambda s: -(p[2] + s * d[2]) - h(p[0] + s * d[0], p[1] + s * d[1])  # noqa: E731
        if not sampled(cases, "grid", g, p, d, 2e4, min(dx, dy) / 10, tol, 1e-6):
            continue  # the grid's lines stay: their heights are compared all the same
        drawn += 1


def geodetic(cases: Cases, constant: int, sloping: int) -> None:
    deg = math.pi / 180
    for k in range(constant):
        E = 0.0 if k % 2 == 0 else RNG.uniform(-400, 4000)
        nlat, nlon = 3, 4
        lat0, lon0 = RNG.uniform(-85, 80) * deg, RNG.uniform(-180, 180) * deg
        cases.command("geogrid", str(nlat), str(nlon), lat0, lon0, 1 * deg, 1 * deg, *([E] * (nlat * nlon)))
        tol = ray_tolerance(cases, 1e6)
        lat, lon = RNG.uniform(-89.9, 89.9) * deg, RNG.uniform(-180, 180) * deg
        p = ecef(lat, lon, RNG.uniform(-300, 9e5))
        reference = geodetic_inverse(*p)[2] - E
        cases.height("geodetic constant", p, reference, 1e-8)
        if E != 0.0:
            continue
        # E = 0: the ellipsoid itself; scale z by a / b and solve the sphere's quadratic.
        lat, lon = RNG.uniform(-85, 85) * deg, RNG.uniform(-180, 180) * deg
        p = ecef(lat, lon, RNG.uniform(10, 2e4))
        d = ned_to_ecef(lat, lon) @ random_unit(0.1)
        q = np.array([1, 1, 1 / (1 - F)])
        P, D = p * q, d * q
        b, c, aa = P @ D, P @ P - A * A, D @ D
        s = (-b - math.sqrt(b * b - aa * c)) / aa
        cases.ray("geodetic ellipsoid", p, d, s, tol + 1e-6)
    drawn = 0
    while drawn < sloping:
        nlat, nlon = RNG.integers(2, 8, size=2)
        dlat, dlon = RNG.uniform(0.005, 0.05, size=2) * deg
        lat0, lon0 = RNG.uniform(-75, 70) * deg, RNG.uniform(-180, 180) * deg
        e = RNG.uniform(0, 1500, size=nlat * nlon)
        lat = lat0 + RNG.uniform(0, nlat - 1) * dlat
        lon = lon0 + RNG.uniform(0, nlon - 1) * dlon
        middle = lon0 + 0.5 * (nlon - 1) * dlon

        def gap(points):
            la, lo, h = geodetic_inverse(points[:, 0], points[:, 1], points[:, 2])
            east = (lo - middle + math.pi) % (2 * math.pi) - math.pi
            return h - bilinear(e, nlat, nlon, (la - lat0) / dlat, (east + 0.5 * (nlon - 1) * dlon) / dlon)

        p = ecef(lat, lon, 0.0)
        p = ecef(lat, lon, -gap(p[None, :])[0] + RNG.uniform(5, 3000))
        d = ned_to_ecef(lat, lon) @ random_unit(0.1)
        g = lambda s: gap(p[None, :] + s[:, None] * d[None, :])  # noqa: E731
        cases.command("geogrid", str(nlat), str(nlon), lat0, lon0, dlat, dlon, *e)
        tol = ray_tolerance(cases, 3e4)
        # The ray can meet the terrain only until it is below its lowest node (with 100 m for the
        # Earth's curvature over 30 km, 71 m).
        reach = min(3e4, (gap(p[None, :])[0] + 1500 + 100) / (ned_to_ecef(lat, lon).T @ d)[2])
        if not sampled(cases, "geodetic grid", g, p, d, reach, 2.0, tol, 1e-6):
            cases.lines.pop()
            cases.lines.pop()
            continue
        cases.height("geodetic grid", p, gap(p[None, :])[0], 1e-8)
        drawn += 1


def geodetic_skims(cases: Cases, count: int) -> None:
    """Level rays (in the NED frame where they start) from 5 km through the top of a geodetic grid's
    Gaussian hill of 21 x 21 nodes, a few metres under it (the Earth's curvature lifts the ray by
    about 2 m over 5 km): a march that overrates its slope bound steps over it."""
    deg = math.pi / 180
    drawn = 0
    while drawn < count:
        n, step = 21, RNG.uniform(0.001, 0.004) * deg
        lat0, lon0 = RNG.uniform(-70, 70) * deg, RNG.uniform(-180, 180) * deg
        i = np.arange(n) - 10.0
        I, J = np.meshgrid(i, i, indexing="ij")
        peak = RNG.uniform(200, 1000)
        e = (peak * np.exp(-(I * I + J * J) / 18.0)).flatten(order="F")
        middle = lon0 + 10 * step
        lat = lat0 + 10 * step

        def gap(points):
            la, lo, h = geodetic_inverse(points[:, 0], points[:, 1], points[:, 2])
            east = (lo - middle + math.pi) % (2 * math.pi) - math.pi
            return h - bilinear(e, n, n, (la - lat0) / step, (east + 10 * step) / step)

        west = 5000.0 / (A * math.cos(lat))
        p = ecef(lat, middle - west, peak - RNG.uniform(3, 20) - 2.0)
        d = ned_to_ecef(lat, middle - west) @ np.array([0.0, 1.0, 0.0])
        g = lambda s: gap(p[None, :] + s[:, None] * d[None, :])  # noqa: E731
        cases.command("geogrid", str(n), str(n), lat0, lon0, step, step, *e)
        tol = ray_tolerance(cases, 1e4)
        if not sampled(cases, "skim geodetic", g, p, d, 1e4, 0.5, tol, 1e-6, 1e-3):
            cases.lines.pop()
            cases.lines.pop()
            continue
        drawn += 1


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--driver", required=True)
    args = parser.parse_args()
    cases = Cases()
    planes(cases, 120)
    spheres(cases, 120)
    hills(cases, 120)
    grids(cases, 80)
    skims(cases, 40)
    geodetic(cases, 80, 40)
    geodetic_skims(cases, 10)
    run = subprocess.run([args.driver], input="\n".join(cases.lines) + "\n", capture_output=True, text=True,
                         check=False, timeout=60)
    if run.returncode != 0:
        print(f"the driver failed ({run.returncode}): {run.stderr}", file=sys.stderr)
        return 1
    got = [float(w) for w in run.stdout.split()]
    if len(got) != len(cases.expected):
        print(f"{len(got)} results for {len(cases.expected)} cases", file=sys.stderr)
        return 1
    worst: dict[str, tuple[float, float, int]] = {}
    failed = 0
    for (group, reference, tolerance), value in zip(cases.expected, got):
        if math.isnan(reference) or math.isnan(value):
            error = 0.0 if math.isnan(reference) and math.isnan(value) else math.inf
        else:
            error = abs(value - reference)
        ratio = error / tolerance
        old = worst.get(group, (-1.0, 0.0, 0))
        worst[group] = (ratio, error, old[2] + 1) if ratio > old[0] else (old[0], old[1], old[2] + 1)
        if not ratio <= 1.0:
            failed += 1
            print(f"FAIL {group}: {value!r} vs {reference!r} (tolerance {tolerance:.3g})")
    for group in sorted(worst):
        ratio, error, count = worst[group]
        print(f"{group:28s} {count:4d} cases, worst error {error:.3g} m = {ratio:.3g} of the tolerance")
    if failed:
        print(f"{failed} of {len(got)} measurements beyond their tolerance")
        return 1
    print(f"all {len(got)} measurements within their tolerance")
    return 0


if __name__ == "__main__":
    sys.exit(main())

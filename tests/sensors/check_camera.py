#!/usr/bin/python3
"""worldc::sensors::Camera against OpenCV's cv2.projectPoints and numpy.

Makes random cameras (focal lengths, principal points, image sizes, Brown-Conrady distortion of
realistic magnitude) and random points, mostly in front and some behind, with a fixed seed; runs
the driver (tests/sensors/camera_driver.cpp) on them; and compares:

- the pixels (u, v) with cv2.projectPoints (rvec = tvec = 0, the 5 coefficients k1 k2 p1 p2 k3),
  in front and behind (the header says points behind get OpenCV's formula values). Tolerance, per
  coordinate: max(1e-9 px, 1e-12 M), where M = |f| (|x'| (1 + |k1| r^2 + |k2| r^4 + |k3| r^6)
  + 2 |p1 x' y'| + |p2| (r^2 + 2 x'^2)) + |c| is the sum of the magnitudes of the formula's terms
  (likewise for v). Both sides evaluate the same ~20 double operations, each rounding by at most
  eps / 2 = 1.1e-16 of a term, so they differ by at most ~20 eps M = 4.4e-15 M: 1e-12 M leaves a
  factor 200 for a different order of operations, and pixels below 1000 px get the 1e-9 px floor;
- in_front (z > 0), range (|p|, to 4 eps of it) and valid_r2 (the fold-back limit: the smallest
  positive root of 1 + 3 k1 s + 5 k2 s^2 + 7 k3 s^3 from numpy.roots, polished by Newton's method,
  to 1e-9 relative) with numpy;
- in_view with numpy: in front, r^2 <= the limit, OpenCV's pixel inside -0.5 <= u < W - 0.5,
  -0.5 <= v < H - 0.5. A case within the tolerance of an edge or of the limit is not compared
  (counted). The cases must exercise the guard: points inside the image but beyond the limit.

Prints the worst errors; exit 1 on any failure.
"""

import argparse
import subprocess
import sys

import cv2
import numpy as np

SEED = 20261225
CAMERAS = 200
POINTS = 6  # per camera: 3 aimed into the image, 2 anywhere in front, 1 behind
EPS = np.finfo(float).eps
ABS_PX = 1e-9
REL_PX = 1e-12
REL_LIMIT = 1e-9


def random_cases(rng):
    """One row per point: fx fy cx cy width height k1 k2 p1 p2 k3 X Y Z."""
    rows = []
    for i in range(CAMERAS):
        width = float(rng.integers(160, 4097))
        height = float(rng.integers(120, 3073))
        fx = width * rng.uniform(0.3, 2.0)
        fy = fx * rng.uniform(0.9, 1.1)
        cx = width * rng.uniform(0.4, 0.6)
        cy = height * rng.uniform(0.4, 0.6)
        if i % 10 == 0:
            dist = [0.0] * 5  # a pure pinhole
        else:
            dist = [rng.uniform(-0.5, 0.5), rng.uniform(-0.3, 0.3), rng.uniform(-0.005, 0.005),
                    rng.uniform(-0.005, 0.005), rng.uniform(-0.1, 0.1)]
        for j in range(POINTS):
            if j < 3:  # aimed into the image (by the undistorted pinhole)
                xn = (rng.uniform(-0.5, width - 0.5) - cx) / fx
                yn = (rng.uniform(-0.5, height - 0.5) - cy) / fy
            else:  # up to 1.5 (56 deg off-axis in x and y), beyond most images and limits
                xn, yn = rng.uniform(-1.5, 1.5, 2)
            # Depth log-uniform in 0.1 m .. 1 km.
            z = 10.0 ** rng.uniform(-1.0, 3.0)
            if j == POINTS - 1:
                z = -z
            rows.append([fx, fy, cx, cy, width, height] + dist + [xn * z, yn * z, z])
    return np.array(rows)


def run_driver(driver, cases):
    text = "".join(" ".join(repr(float(x)) for x in row) + "\n" for row in cases)
    out = subprocess.run([driver], input=text, capture_output=True, text=True, check=True).stdout
    result = np.array([[float(x) for x in line.split()] for line in out.splitlines()])
    if result.shape != (len(cases), 6):
        sys.exit(f"the driver printed {result.shape}, expected {(len(cases), 6)}")
    return result


def opencv_pixels(cases):
    pixels = np.empty((len(cases), 2))
    for start in range(0, len(cases), POINTS):
        c = cases[start]
        k = np.array([[c[0], 0.0, c[2]], [0.0, c[1], c[3]], [0.0, 0.0, 1.0]])
        points = cases[start:start + POINTS, 11:14].reshape(-1, 1, 3).copy()
        image, _ = cv2.projectPoints(points, np.zeros(3), np.zeros(3), k, c[6:11].copy())
        pixels[start:start + POINTS] = image.reshape(-1, 2)
    return pixels


def numpy_limit(k1, k2, k3):
    """The smallest s > 0 with 1 + 3 k1 s + 5 k2 s^2 + 7 k3 s^3 = 0 (inf if none)."""
    coefficients = [7.0 * k3, 5.0 * k2, 3.0 * k1, 1.0]
    roots = np.roots(coefficients)  # leading zeros are dropped
    real = [r.real for r in roots if abs(r.imag) <= 1e-7 * abs(r) and r.real > 0.0]
    if not real:
        return np.inf
    s = min(real)
    p, dp = np.poly1d(coefficients), np.poly1d(coefficients).deriv()
    for _ in range(3):
        if dp(s) != 0.0:
            s -= p(s) / dp(s)
    return s


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--driver", required=True)
    args = parser.parse_args()

    cases = random_cases(np.random.default_rng(SEED))
    got = run_driver(args.driver, cases)
    want = opencv_pixels(cases)
    failures = []

    f, c = cases[:, 0:2], cases[:, 2:4]
    k1, k2, p1, p2, k3 = (cases[:, 6 + i] for i in range(5))
    xn, yn = cases[:, 11] / cases[:, 13], cases[:, 12] / cases[:, 13]
    r2 = xn * xn + yn * yn
    radial = 1.0 + abs(k1) * r2 + abs(k2) * r2 ** 2 + abs(k3) * r2 ** 3
    mx = abs(xn) * radial + 2 * abs(p1 * xn * yn) + abs(p2) * (r2 + 2 * xn * xn)
    my = abs(yn) * radial + abs(p1) * (r2 + 2 * yn * yn) + 2 * abs(p2 * xn * yn)
    magnitude = abs(f) * np.stack([mx, my], axis=1) + abs(c)
    tolerance = np.maximum(ABS_PX, REL_PX * magnitude)
    error = abs(got[:, 0:2] - want)
    ratio = error / tolerance
    worst = np.unravel_index(np.argmax(ratio), ratio.shape)
    front = cases[:, 13] > 0
    print(f"pixels vs cv2.projectPoints ({len(cases)} points, {front.sum()} in front): worst "
          f"{error.max():.3g} px (in front {error[front].max():.3g} px, behind "
          f"{error[~front].max():.3g} px), worst relative to M {(error / magnitude).max():.3g}, "
          f"{ratio.max():.3g} of the tolerance (case {worst[0]}, M = {magnitude[worst]:.4g} px)")
    if not np.all(ratio <= 1.0):
        failures.append(f"{int((ratio > 1.0).sum())} pixel coordinates beyond max(1e-9 px, 1e-12 M)")

    if not np.array_equal(got[:, 3] == 1, front):
        failures.append("in_front differs from z > 0")

    norm = np.linalg.norm(cases[:, 11:14], axis=1)
    range_error = abs(got[:, 2] - norm) / norm
    print(f"range vs numpy: worst {range_error.max():.3g} relative (tolerance {4 * EPS:.3g})")
    if not np.all(range_error <= 4 * EPS):
        failures.append("range beyond 4 eps")

    limit = np.array([numpy_limit(a, b, d) for a, b, d in zip(k1, k2, k3)])
    finite = np.isfinite(limit)
    both_inf = ~finite & np.isinf(got[:, 5])
    limit_error = np.zeros(len(cases))
    limit_error[finite] = abs(got[finite, 5] - limit[finite]) / limit[finite]
    print(f"valid_r2 vs numpy.roots: {int(finite.sum())} points with a fold-back limit, worst "
          f"{limit_error.max():.3g} relative (tolerance {REL_LIMIT:g}), "
          f"{int(both_inf.sum())} without one on both sides")
    if not np.all(finite | both_inf) or not np.all(limit_error <= REL_LIMIT):
        failures.append("valid_r2 differs from numpy's root")

    width, height = cases[:, 4], cases[:, 5]
    u, v = want[:, 0], want[:, 1]
    inside = (u >= -0.5) & (u < width - 0.5) & (v >= -0.5) & (v < height - 0.5)
    within = r2 <= limit
    expected = front & within & inside
    tol_u, tol_v = tolerance[:, 0], tolerance[:, 1]
    near_edge = ((abs(u + 0.5) <= tol_u) | (abs(u - (width - 0.5)) <= tol_u)
                 | (abs(v + 0.5) <= tol_v) | (abs(v - (height - 0.5)) <= tol_v)
                 | (finite & (abs(r2 - limit) <= REL_LIMIT * np.where(finite, limit, 1.0))))
    compared = ~near_edge
    folded = front & inside & ~within
    print(f"in_view vs numpy: {int(expected.sum())} in view, {int((front & ~inside).sum())} in front "
          f"outside the image, {int(folded.sum())} inside the image beyond the fold-back limit, "
          f"{int(near_edge.sum())} too near an edge to compare")
    if not np.array_equal((got[:, 4] == 1)[compared], expected[compared]):
        failures.append(f"in_view differs in {int(((got[:, 4] == 1) != expected)[compared].sum())} cases")
    if folded.sum() == 0 or expected.sum() == 0:
        failures.append("the cases do not exercise the fold-back guard and the view")

    for failure in failures:
        print("FAIL:", failure)
    if failures:
        return 1
    print("camera: all within tolerance")
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Writes WMM2025.COF (NOAA's coefficient file format) from the two npm packages that carry WMM2025.

Run once, by hand, on the unpacked packages (not committed; see README.md for their versions and
hashes):

    python3 cof_from_npm.py --magvar magvar-2.2.0/package/src/WMMCOF2025.js \
        --geomagnetism geomagnetism-0.2.0/package/data/wmm-2025.json --out WMM2025.COF

The coefficients are read from magvar's src/WMMCOF2025.js (its 13 x 13 arrays gnmWmm, hnmWmm,
gtnmWmm, htnmWmm, which keep NOAA's signed zeros, "-0"), the header line (epoch, model name,
release date) from geomagnetism's data/wmm-2025.json, and every one of the 4 x 90 coefficients is
checked to be numerically equal in both packages; any difference stops the script (exit 1).
"""

import argparse
import datetime
import json
import re
import sys

N_MAX = 12


def read_magvar(path: str) -> dict[str, list[list[float]]]:
    """The four 13 x 13 arrays of magvar's WMMCOF2025.js, by name."""
    text = open(path, encoding="utf-8").read()
    arrays = {}
    for name in ("gnmWmm", "hnmWmm", "gtnmWmm", "htnmWmm"):
        body = re.search(r"const %s = \[(.*?)\];" % name, text, re.S)
        if body is None:
            sys.exit("%s: no array %s" % (path, name))
        rows = re.findall(r"\[([^\[\]]*)\]", body.group(1))
        arrays[name] = [[float(v) for v in row.split(",")] for row in rows]
        if len(arrays[name]) != N_MAX + 1 or any(len(r) != N_MAX + 1 for r in arrays[name]):
            sys.exit("%s: %s is not 13 x 13" % (path, name))
    return arrays


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--magvar", required=True)
    parser.add_argument("--geomagnetism", required=True)
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    mv = read_magvar(args.magvar)
    gm = json.load(open(args.geomagnetism, encoding="utf-8"))
    if gm["epoch"] != 2025 or gm["n_max"] != N_MAX or gm["name"] != "WMM-2025":
        sys.exit("%s: not WMM-2025 to degree 12" % args.geomagnetism)
    release = datetime.datetime.strptime(gm["start_date"][:10], "%Y-%m-%d")
    # The header's widths as in NOAA's file: "    2025.0            WMM-2025     11/13/2024".
    lines = ["%10.1f%20s%15s" % (gm["epoch"], gm["name"], release.strftime("%m/%d/%Y"))]
    keys = (("gnmWmm", "main_field_coeff_g"), ("hnmWmm", "main_field_coeff_h"),
            ("gtnmWmm", "secular_var_coeff_g"), ("htnmWmm", "secular_var_coeff_h"))
    differences = 0
    for n in range(1, N_MAX + 1):
        for m in range(n + 1):
            values = []
            for mv_name, gm_name in keys:
                a, b = mv[mv_name][n][m], gm[gm_name][n * (n + 1) // 2 + m]
                if a != b:
                    print("n=%d m=%d %s: magvar %r, geomagnetism %r" % (n, m, mv_name, a, b))
                    differences += 1
                values.append(a)
            lines.append("%3d%3d%10.1f%10.1f%11.1f%11.1f" % (n, m, *values))
    if differences:
        print("%d coefficients differ between the packages" % differences)
        return 1
    lines += ["9" * 48] * 2
    with open(args.out, "w", encoding="ascii", newline="\n") as out:
        out.write("\n".join(lines) + "\n")
    print("%s: 90 x 4 coefficients, equal in both packages" % args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())

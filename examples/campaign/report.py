"""The summary of a campaign: a table (summary.txt), every approach (approaches.csv), the
sensitivities (sensitivity.csv) and the plots.

- Success is an accepted contact (examples/README-simulation.md, "Contact acceptance"); its rate
  has Wilson's 95% score interval (Wilson 1927; Newcombe 1998, method 3).
- The distributions at contact: miss distance (the probe tip's distance from the drogue's axis),
  the closure along and across the drogue's axis, the contact time; over every approach flown, the
  largest bank and delta force.
- The sensitivity of each outcome to each varied parameter is Spearman's rank correlation (ties
  share their mean rank), with a 95% interval from Fisher's z and the standard error
  1.06 / sqrt(n - 3) (Fieller, Hartley and Pearson 1957): monotonic effects of any shape, no
  assumption of linearity; 'yes' when the interval excludes 0.
"""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np

from .simulator import OUTCOMES

Z95 = 1.959963984540054  # the standard normal's 97.5% quantile

# The outcomes whose sensitivity is reported: (name, label, its value in a record, None where it has none)
MEASURES = (
    ("success", "accepted contact (0/1)", lambda r: 1.0 if r["outcome"] == "accepted" else 0.0),
    ("contact", "contact (0/1)", lambda r: 0.0 if r["outcome"] == "no_contact" else 1.0),
    ("miss_distance", "miss distance at contact [m]", lambda r: _at_contact(r, "miss_distance")),
    ("closure_axial", "closure along the axis at contact [m/s]", lambda r: r.get("closure_axial")),
    ("closure_lateral", "closure across the axis at contact [m/s]", lambda r: r.get("closure_lateral")),
    ("contact_time", "contact time [s]", lambda r: r.get("contact_time")),
    ("max_bank_deg", "largest bank [deg]", lambda r: r.get("max_bank_deg")),
    ("max_delta_force", "largest delta force [N]", lambda r: r.get("max_delta_force")),
)


def _at_contact(record: dict, key: str):
    return None if record["outcome"] == "no_contact" else record.get(key)


def wilson(successes: int, n: int, z: float = Z95) -> tuple[float, float]:
    """Wilson's score interval of a binomial proportion."""
    if n == 0:
        return (0.0, 1.0)
    p = successes / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return (max(0.0, centre - half), min(1.0, centre + half))


def ranks(values) -> np.ndarray:
    """Ranks from 1, ties sharing their mean rank."""
    values = np.asarray(values, dtype=float)
    order = np.argsort(values, kind="mergesort")
    ranked = np.empty(len(values))
    sorted_values = values[order]
    start = 0
    while start < len(values):
        end = start
        while end + 1 < len(values) and sorted_values[end + 1] == sorted_values[start]:
            end += 1
        ranked[order[start:end + 1]] = (start + end) / 2 + 1
        start = end + 1
    return ranked


def spearman(x, y) -> float | None:
    """Spearman's rank correlation: Pearson's of the ranks; None if either is constant."""
    rx, ry = ranks(x), ranks(y)
    rx, ry = rx - rx.mean(), ry - ry.mean()
    norm = math.sqrt(float(rx @ rx) * float(ry @ ry))
    return None if norm == 0 else float(rx @ ry) / norm


def spearman_interval(rho: float, n: int) -> tuple[float, float] | None:
    if n <= 3:
        return None
    if abs(rho) >= 1:
        return (rho, rho)
    z, se = math.atanh(rho), 1.06 / math.sqrt(n - 3)
    return (math.tanh(z - Z95 * se), math.tanh(z + Z95 * se))


def describe(values) -> dict[str, float]:
    v = np.asarray(values, dtype=float)
    return {"n": len(v), "mean": float(v.mean()), "sd": float(v.std(ddof=1)) if len(v) > 1 else 0.0,
            "min": float(v.min()), "p5": float(np.percentile(v, 5)), "median": float(np.median(v)),
            "p95": float(np.percentile(v, 95)), "max": float(v.max())}


def sensitivities(records: list[dict], names: list[str]) -> list[dict]:
    """One row per (parameter, measure): rho, its interval, n, significant."""
    rows = []
    for name in names:
        for measure, label, value in MEASURES:
            pairs = [(float(r["parameters"][name]), value(r)) for r in records if r["outcome"] != "error"]
            pairs = [(x, y) for x, y in pairs if y is not None]
            rho = spearman([x for x, _ in pairs], [y for _, y in pairs]) if len(pairs) > 1 else None
            interval = spearman_interval(rho, len(pairs)) if rho is not None else None
            rows.append({"parameter": name, "measure": measure, "label": label, "n": len(pairs), "rho": rho,
                         "low": interval[0] if interval else None, "high": interval[1] if interval else None,
                         "significant": bool(interval and (interval[0] > 0 or interval[1] < 0))})
    return rows


def _number(v) -> str:
    return "" if v is None else f"{v:.6g}"


def write(folder: Path, records: dict[int, dict], total: int, names: list[str], limits: dict[str, float]) -> list[Path]:
    """Writes the summary of the finished approaches into folder; returns the files written."""
    done = [records[k] for k in sorted(records)]
    flown = [r for r in done if r["outcome"] != "error"]
    contacts = [r for r in flown if r["outcome"] != "no_contact"]
    counts = {o: sum(1 for r in done if r["outcome"] == o) for o in OUTCOMES}
    lines = [f"# Campaign summary: {len(done)} of {total} approaches finished" +
             ("" if len(done) == total else " (incomplete: run the same command to resume)"), ""]
    n = len(flown)
    low, high = wilson(counts["accepted"], n)
    lines.append(f"{'outcome':<18}{'approaches':>11}{'share':>9}")
    for outcome in OUTCOMES:
        lines.append(f"{outcome:<18}{counts[outcome]:>11}{(counts[outcome] / len(done) if done else 0):>9.1%}")
    lines += ["", f"contact success rate (accepted contacts / approaches flown): {counts['accepted']}/{n} = "
              f"{(counts['accepted'] / n if n else 0):.1%}, 95% interval {low:.1%} to {high:.1%} (Wilson)", ""]
    table = [("miss distance at contact [m]", [r["miss_distance"] for r in contacts]),
             ("closure along the axis at contact [m/s]", [r["closure_axial"] for r in contacts]),
             ("closure across the axis at contact [m/s]", [r["closure_lateral"] for r in contacts]),
             ("contact time [s]", [r["contact_time"] for r in contacts]),
             ("largest bank, every approach [deg]", [r["max_bank_deg"] for r in flown]),
             ("largest delta force, every approach [N]", [r["max_delta_force"] for r in flown]),
             ("largest delta moment, every approach [N m]", [r["max_delta_moment"] for r in flown])]
    columns = ("n", "mean", "sd", "min", "p5", "median", "p95", "max")
    lines.append(f"{'distribution':<44}" + "".join(f"{c:>10}" for c in columns))
    for label, values in table:
        if values:
            d = describe(values)
            lines.append(f"{label:<44}" + f"{d['n']:>10}" + "".join(f"{d[c]:>10.4g}" for c in columns[1:]))
        else:
            lines.append(f"{label:<44}{0:>10}")
    rows = sensitivities(done, names)
    lines += ["", "sensitivity: Spearman's rank correlation [95% interval], * where it excludes 0", ""]
    width = max([len(name) for name in names] + [9])
    lines.append(f"{'parameter':<{width}}" + "".join(f"{m:>22}" for m, _, _ in MEASURES))
    for name in names:
        cells = []
        for measure, _, _ in MEASURES:
            row = next(r for r in rows if r["parameter"] == name and r["measure"] == measure)
            interval = "" if row["low"] is None else f" [{row['low']:+.2f}, {row['high']:+.2f}]"
            cells.append(f"{'':>22}" if row["rho"] is None else
                         f"{row['rho']:+.2f}{'*' if row['significant'] else ' '}{interval}".rjust(22))
        lines.append(f"{name:<{width}}" + "".join(cells))
    errors = [r for r in done if r["outcome"] == "error"]
    if errors:
        lines += ["", "errors (first 10):"] + [f"  approach {r['approach']}: {r.get('error')}" for r in errors[:10]]
    written = [folder / "summary.txt", folder / "approaches.csv", folder / "sensitivity.csv"]
    written[0].write_text("\n".join(lines) + "\n", encoding="utf-8")
    fields = ["approach", *names, "outcome", "contact_time", "miss_distance", "closure_axial", "closure_lateral",
              "max_bank_deg", "max_delta_force", "max_delta_moment", "min_distance", "attempts", "final_time", "error"]
    with written[1].open("w", newline="", encoding="utf-8") as f:
        out = csv.writer(f)
        out.writerow(fields)
        for r in done:
            out.writerow([r["approach"], *(r["parameters"].get(k, "") for k in names),
                          *(("" if r.get(k) is None else r.get(k)) for k in fields[1 + len(names):])])
    with written[2].open("w", newline="", encoding="utf-8") as f:
        out = csv.writer(f)
        out.writerow(["parameter", "measure", "n", "rho", "low", "high", "significant"])
        for r in rows:
            out.writerow([r["parameter"], r["measure"], r["n"], _number(r["rho"]), _number(r["low"]),
                          _number(r["high"]), int(r["significant"])])
    written += plot(folder, done, contacts, rows, names, limits)
    return written


def plot(folder: Path, done: list[dict], contacts: list[dict], rows: list[dict], names: list[str],
         limits: dict[str, float]) -> list[Path]:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    written = []

    def save(fig, name: str) -> None:
        path = folder / name
        fig.savefig(path, dpi=100)
        plt.close(fig)
        written.append(path)

    fig, ax = plt.subplots(figsize=(7, 4), layout="constrained")
    counts = [sum(1 for r in done if r["outcome"] == o) for o in OUTCOMES]
    ax.bar(OUTCOMES, counts, color=["tab:green", "tab:orange", "tab:red", "tab:gray", "k"])
    for i, c in enumerate(counts):
        ax.text(i, c, str(c), ha="center", va="bottom")
    ax.set_ylabel("approaches")
    ax.set_title(f"Outcomes of {len(done)} approaches")
    save(fig, "outcomes.png")

    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2), layout="constrained")
    accepted = [r for r in contacts if r["outcome"] == "accepted"]
    rejected = [r for r in contacts if r["outcome"] != "accepted"]
    a.hist([[r["miss_distance"] for r in accepted], [r["miss_distance"] for r in rejected]], bins=20, stacked=True,
           color=["tab:green", "tab:red"], label=["accepted", "rejected"])
    a.set_xlabel("miss distance at contact: probe tip to the drogue's axis [m]")
    a.set_ylabel("approaches")
    a.legend()
    a.set_title("Miss distance at contact")
    b.scatter([r["closure_axial"] for r in accepted], [r["closure_lateral"] for r in accepted], s=12, c="tab:green",
              label="accepted")
    b.scatter([r["closure_axial"] for r in rejected], [r["closure_lateral"] for r in rejected], s=12, c="tab:red",
              label="rejected")
    if "contact_max_closure" in limits:
        b.axvline(limits["contact_max_closure"], color="k", ls="--", lw=0.8, label="limits")
    if "contact_max_lateral_rate" in limits:
        b.axhline(limits["contact_max_lateral_rate"], color="k", ls="--", lw=0.8)
    b.set_xlabel("closure along the drogue's axis at contact [m/s]")
    b.set_ylabel("closure across it [m/s]")
    b.legend()
    b.set_title("Closure speed at contact")
    save(fig, "contact.png")

    measures = [m for m, _, _ in MEASURES]
    if names:
        fig, ax = plt.subplots(figsize=(1.3 * len(measures) + 3, 0.5 * len(names) + 2.2), layout="constrained")
        grid = np.full((len(names), len(measures)), np.nan)
        for r in rows:
            if r["rho"] is not None:
                grid[names.index(r["parameter"]), measures.index(r["measure"])] = r["rho"]
        image = ax.imshow(grid, cmap="coolwarm", vmin=-1, vmax=1, aspect="auto")
        for r in rows:
            if r["rho"] is not None:
                i, j = names.index(r["parameter"]), measures.index(r["measure"])
                ax.text(j, i, f"{r['rho']:+.2f}{'*' if r['significant'] else ''}", ha="center", va="center",
                        fontsize=8, color="k" if r["significant"] else "0.55")
        ax.set_xticks(range(len(measures)), measures, rotation=30, ha="right")
        ax.set_yticks(range(len(names)), names)
        fig.colorbar(image, ax=ax, label="Spearman's rank correlation")
        ax.set_title("Sensitivity of each outcome to each varied parameter (* : 95% interval excludes 0)")
        save(fig, "sensitivity.png")

        columns = min(3, len(names))
        lines = math.ceil(len(names) / columns)
        fig, axes = plt.subplots(lines, columns, figsize=(4.2 * columns, 3.2 * lines), layout="constrained",
                                 squeeze=False)
        flown = [r for r in done if r["outcome"] != "error"]
        for ax, name in zip(axes.flat, names):
            x = np.array([float(r["parameters"][name]) for r in flown])
            ok = np.array([r["outcome"] == "accepted" for r in flown])
            distinct = np.unique(x)
            groups = [x == v for v in distinct] if len(distinct) <= 8 else \
                _quantile_bins(x, min(8, max(2, len(x) // 25)))
            centres, rates, lows, highs = [], [], [], []
            for g in groups:
                if g.sum() == 0:
                    continue
                centres.append(float(x[g].mean()))
                rates.append(ok[g].mean())
                lo, hi = wilson(int(ok[g].sum()), int(g.sum()))
                lows.append(max(0.0, rates[-1] - lo))  # >= 0 also where rounding puts lo above the rate
                highs.append(max(0.0, hi - rates[-1]))
            ax.errorbar(centres, rates, yerr=[lows, highs], fmt="o-", capsize=3)
            ax.set_ylim(-0.02, 1.02)
            ax.set_xlabel(name)
            ax.set_ylabel("success rate")
        for ax in list(axes.flat)[len(names):]:
            ax.axis("off")
        fig.suptitle("Contact success rate by parameter (95% Wilson intervals)")
        save(fig, "success_by_parameter.png")
    return written


def _quantile_bins(x: np.ndarray, count: int) -> list[np.ndarray]:
    edges = np.quantile(x, np.linspace(0, 1, count + 1))
    index = np.clip(np.searchsorted(edges, x, side="right") - 1, 0, count - 1)
    return [index == i for i in range(count)]

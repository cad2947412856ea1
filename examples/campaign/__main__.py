"""The campaign command: /usr/bin/python3 examples/campaign CAMPAIGN --simulator PATH [options]
(examples/campaign.sh builds the simulation and calls it). Exit status 0 when every approach is
flown and the summary written, 1 when some are missing (interrupted, or their workers died: the
same command resumes), 2 on a mistake in the campaign or the command line.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

if __package__ in (None, ""):  # run as `python3 examples/campaign`: the folder is the package
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
    __package__ = "campaign"

from campaign import plan, report, run, simulator, store  # noqa: E402


def arguments(argv: list[str]) -> argparse.Namespace:
    parser = argparse.ArgumentParser(prog="campaign", description=(
        "Flies a Monte Carlo campaign of refueling approaches on Dask distributed: every approach that "
        "the output folder does not hold yet, then writes the summary and the plots there."))
    parser.add_argument("campaign", type=Path, help="the campaign file (examples/refueling.campaign)")
    parser.add_argument("--simulator", required=True, help="the refueling simulation's binary (refueling_sim)")
    parser.add_argument("--output", type=Path, help="the results folder (default build/campaign/NAME, NAME the "
                        "campaign file's without its suffix); a campaign resumes in it")
    where = parser.add_mutually_exclusive_group()
    where.add_argument("--workers", type=int, help=f"workers of the local cluster (default: the cores, {run.cores()})")
    where.add_argument("--scheduler", metavar="ADDRESS", help="a running Dask scheduler (tcp://HOST:8786) instead "
                       "of a local cluster")
    parser.add_argument("--chunk", type=int, default=4, help="approaches per task (default 4): fewer tasks cost "
                        "Dask less; a worker that dies loses its task's")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.add_argument("--summarize", action="store_true", help="write the summary of the approaches finished "
                        "so far, and fly none")
    options = parser.parse_args(argv)
    for name in ("workers", "chunk"):
        if getattr(options, name) is not None and getattr(options, name) < 1:
            parser.error(f"--{name}: a whole number from 1, not {getattr(options, name)}")
    return options


def main(argv: list[str]) -> int:
    options = arguments(argv)
    try:
        binary = str(Path(options.simulator).resolve())
        keys = simulator.keys(binary)
        campaign = plan.read(options.campaign, set(keys))
        base = simulator.base(binary, str(campaign.scenario) if campaign.scenario else None, list(campaign.fixed))
        planned = plan.approaches(campaign)
        folder = options.output or Path("build") / "campaign" / options.campaign.stem
        results = store.Store(folder, {"simulator_sha256": store.sha256(binary), "base": base})
        records = results.load(planned)
    except (plan.CampaignError, simulator.SimulatorError) as error:
        print(f"campaign: error: {error}", file=sys.stderr)
        return 2
    for note in results.notes:
        print(f"campaign: {note}", file=sys.stderr)
    todo = {k: v for k, v in planned.items() if k not in records}
    print(f"campaign: {campaign.approaches} approaches, {len(records)} already in {folder}, {len(todo)} to fly",
          file=sys.stderr)
    missing: list[int] = []
    if todo and not options.summarize:
        try:
            missing, flying = run.fly(todo, results, records, campaign.approaches, binary, simulator.options(base),
                                      options.workers or run.cores(), options.scheduler, not options.no_progress,
                                      options.chunk)
            flown = len(todo) - len(missing)
            print(f"campaign: flew {flown} approaches in {flying:.2f} s ({flown / flying:.1f} per second)",
                  file=sys.stderr)
        except KeyboardInterrupt:
            print(f"campaign: interrupted with {len(records)} of {campaign.approaches} approaches in {folder}: "
                  "the same command resumes", file=sys.stderr)
            return 1
        except OSError as error:
            print(f"campaign: error: the cluster: {error}", file=sys.stderr)
            return 1
        finally:
            results.close()
    names = [v.name for v in campaign.variables]
    limits = {k: float(base[k]) for k in ("contact_max_closure", "contact_max_lateral_rate") if k in base}
    written = report.write(folder, records, campaign.approaches, names, limits)
    print((folder / "summary.txt").read_text(encoding="utf-8"), end="")
    print(f"campaign: wrote {', '.join(p.name for p in written)} in {folder}", file=sys.stderr)
    if len(records) < campaign.approaches:
        print(f"campaign: {campaign.approaches - len(records)} approaches missing"
              f"{' (' + ', '.join(map(str, missing[:10])) + ')' if missing else ''}: the same command flies them",
              file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

#!/usr/bin/python3
"""The fuzz campaign of worldc (docs/reliability.md).

    /usr/bin/python3 tests/fuzz/run.py --mutants 20000 --valid 10000 --seed 1 --jobs 2

(a) mutants of every .world file of the repository, through `check` and (if accepted) `build`;
(b) random valid worlds: check, build, a C++98 compile of the generated code in batches, a run on random
inputs, and a comparison with the numpy evaluator. Every failure is saved under build/fuzz-failures/ with
the command that replays it (`--seed X --only ID`). Exit 1 if anything failed.
"""

from __future__ import annotations

import argparse
import concurrent.futures
import json
import os
import random
import re
import subprocess
import sys
import time
from collections import Counter
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import evaluate  # noqa: E402
import harness  # noqa: E402
import mutate  # noqa: E402
import valid  # noqa: E402
import worker  # noqa: E402

ROOT = worker.ROOT
LOCATED = re.compile(r"^\S.*:\d+:\d+: error\[E\d{3}\]", re.M)
KINDS = ["hang", "out of memory", "traceback", "unlocated error", "unexpected exit", "accepted but failing build", "C++98 compile failure",
         "valid world rejected", "run failure", "disagreement"]


class Campaign:
    def __init__(self, args):
        self.args = args
        self.work = ROOT / "build" / "fuzz-work" / f"seed{args.seed}"
        self.failures_dir = ROOT / args.failures
        self.counts = Counter()
        self.phase_seconds: list[float] = []
        self.alone_keys: set = set()
        self.extreme: dict[str, bool] = {}  # case -> its last step has inputs that synchronize must refuse
        self.slowest: list = []  # (seconds, case, operators) of the slowest mutants that answered
        self.coverage = Counter()  # what the valid worlds that ran contained
        self.failures: list[tuple[str, str, str]] = []  # (kind, case id, detail)
        self.pool = worker.Pool(args.jobs, args.timeout)
        worker.clean(self.work)
        harness.use_precompiled_eigen(self.work / "eigen")

    # ---- bookkeeping
    def fail(self, kind: str, case: str, detail: str, files: dict[str, bytes]) -> None:
        self.counts[kind] += 1
        self.failures.append((kind, case, detail))
        folder = self.failures_dir / f"seed{self.args.seed}-{case}"
        folder.mkdir(parents=True, exist_ok=True)
        for name, data in files.items():
            (folder / name).write_bytes(data)
        # The case depends on the seed and on the campaign's shape (which mutants are large, the steps).
        a = self.args
        replay = (f"/usr/bin/python3 tests/fuzz/run.py --seed {a.seed} --mutants {a.mutants} --big {a.big} "
                  f"--valid {a.valid} --steps {a.steps}" + ("" if a.extreme else " --no-extreme")
                  + (" --avoid " + ",".join(a.avoid) if a.avoid else "") + f" --only {case}")
        (folder / "failure.txt").write_text(f"{kind}\n{detail}\n\nreplay: {replay}\n")
        print(f"FAIL {kind} [{case}] {detail.splitlines()[0][:200] if detail else ''}\n     saved in "
              f"{folder.relative_to(ROOT)}; replay: {replay}", flush=True)

    def classify(self, case: str, result: dict | None, files: dict[str, bytes], expect_ok: bool = False) -> bool:
        """Record the failures of one check/build; True when it was accepted and built."""
        if result is None:
            self.fail("hang", case, f"no answer within the per-case timeout ({self.args.timeout} s of CPU, 6 times that for "
                      f"the large cases; or {worker.WALL_FACTOR} times that of wall-clock time)", files)
            return False
        for stage in ("check", "build"):
            code, text = result[stage], result[stage + "_text"]
            if code is None:
                continue
            if "MemoryError" in text:
                self.fail("out of memory", case, f"{stage} exit {code} with more than {worker.MEMORY_LIMIT >> 30} GiB: {text.strip()[-1500:]}", files)
                return False
            if code == 70 or "Traceback" in text or "internal error" in text:
                self.fail("traceback", case, f"{stage} exit {code}: {text.strip()[-1500:]}", files)
                return False
            if code not in (0, 1):
                self.fail("unexpected exit", case, f"{stage} exit {code}: {text.strip()[-1500:]}", files)
                return False
            if code == 1 and not LOCATED.search(text):
                self.fail("unlocated error", case, f"{stage} exit 1 without FILE:LINE:COL: error[CODE]: {text.strip()[-1500:]}", files)
                return False
            if stage == "build" and code != 0:
                self.fail("accepted but failing build", case, f"check exit 0, build exit {code}: {text.strip()[-1500:]}", files)
                return False
        if expect_ok and result["check"] != 0:
            self.fail("valid world rejected", case, result["check_text"].strip()[-1500:], files)
        return result["check"] == 0 and result["build"] == 0

    # ---- (a) mutants
    def mutants(self, count: int, deadline: float, only: set[str] | None) -> None:
        folder = self.work / "mutants"
        for side in mutate.side_files():
            (folder / side.name).parent.mkdir(parents=True, exist_ok=True)
            (folder / side.name).write_bytes(side.read_bytes())
        big_every = max(1, count // max(1, self.args.big)) if self.args.big else 0
        cases = {}

        def tasks():
            for i in range(count):
                case = f"m{i}"
                if only is not None and case not in only:
                    continue
                if time.monotonic() > deadline:
                    return
                big = bool(big_every) and i % big_every == big_every - 1
                source, ops, data = mutate.mutant(self.args.seed, i, big)
                path = folder / f"{case}.world"
                path.write_bytes(data)
                cases[case] = (source, ops, data, path)
                yield case, str(path), str(folder / f"{case}.out"), self.args.timeout * (6 if big else 1)

        cxx_left = self.args.cxx98
        for case, result in self.pool.map(tasks()):
            source, ops, data, path = cases.pop(case)
            self.counts["mutants"] += 1
            if result is not None:
                self.slowest = sorted(self.slowest + [(result["seconds"], case, ops)], reverse=True)[:5]
            files = {"input.world": data, "about.txt": f"mutant of {source} by {ops}\n".encode()}
            if self.classify(f"{case}", result, files):
                self.counts["mutants accepted"] += 1
                out = folder / f"{case}.out"
                if cxx_left > 0:
                    cxx_left -= 1
                    self.counts["C++98 compiles (mutants)"] += 1
                    for cpp in sorted(out.glob("*.cpp")):
                        done = subprocess.run(harness.CXX98 + harness.EIGEN + ["-fsyntax-only", str(cpp)], capture_output=True,
                                              text=True)
                        if done.returncode != 0:
                            self.fail("C++98 compile failure", case, done.stderr[-3000:], files)
                            break
            worker.shutil.rmtree(folder / f"{case}.out", ignore_errors=True)
            path.unlink(missing_ok=True)

    # ---- (b) valid worlds
    def valid_worlds(self, count: int, deadline: float, only: set[str] | None) -> None:
        # WORLDC_TEST_CACHE: the compiler tests' compile cache (tests/run.sh), which has the archive already.
        library = harness.runtime_library(Path(os.environ.get("WORLDC_TEST_CACHE") or ROOT / "build" / "fuzz-cache"))
        avoid = frozenset(self.args.avoid)
        per_round = self.args.batch * self.args.jobs
        i = 0
        with concurrent.futures.ThreadPoolExecutor(self.args.jobs) as threads:
            while i < count and time.monotonic() < deadline:
                ids = [j for j in range(i, min(count, i + per_round)) if only is None or f"v{j}" in only]
                i += per_round
                if not ids:
                    continue
                folder = self.work / f"valid{ids[0]}"
                worker.clean(folder)
                worlds = {}
                for j in ids:
                    world = valid.Gen(self.args.seed, j, avoid).generate()
                    d = folder / world["name"]
                    d.mkdir()
                    (d / f"{world['name']}.world").write_text(world["text"])
                    for name, grid in world["grids"].items():
                        (d / name).write_text(valid.grid_text(grid))
                    rng = random.Random(f"inputs-{self.args.seed}-{j}")
                    steps = [valid.inputs(world, rng) for _ in range(self.args.steps)]
                    if self.args.extreme and any(not k[0].startswith("@") for k in steps[-1]):
                        values, refuse = valid.extreme_inputs(world, steps[-1], rng)
                        steps.append(values)
                        self.extreme[f"v{j}"] = refuse
                    worlds[f"v{j}"] = (world, steps, d)
                tasks = [(case, str(d / f"{w['name']}.world"), str(d)) for case, (w, _, d) in worlds.items()]
                built = []
                for case, result in self.pool.map(tasks):
                    self.counts["valid worlds"] += 1
                    world, steps, d = worlds[case]
                    if self.classify(case, result, self.world_files(world, steps), expect_ok=True):
                        built.append(case)
                batches = [built[k:k + self.args.batch] for k in range(0, len(built), self.args.batch)]
                futures = [threads.submit(harness.compile_and_run, [worlds[c] for c in b], folder / f"batch{n}", library)
                           for n, b in enumerate(batches)]
                # A batch shares its includes: a header that misses one of its own is found only alone. So
                # the first world with a single wind field of each model and parameter set (or none), with
                # and without an ellipsoid frame, is also compiled by itself.
                alone = []
                for case in built:
                    world = worlds[case][0]
                    if len(world["winds"]) > 1:
                        continue
                    key = (bool(world["ecef"]),) + tuple((w["model"],) + tuple(sorted(w["params"])) for w in world["winds"])
                    if key not in self.alone_keys and len(self.alone_keys) < self.args.alone:
                        self.alone_keys.add(key)
                        alone.append((case, threads.submit(harness.syntax_check, worlds[case][2])))
                for batch, future in zip(batches, futures):
                    output, broken = future.result()
                    self.compare(batch, worlds, output, broken)
                for case, future in alone:
                    self.counts["C++98 compiles (valid, alone)"] += 1
                    error = future.result()
                    if error:
                        self.fail("C++98 compile failure", case, "compiled alone: " + error, self.world_files(*worlds[case][:2]))
                worker.shutil.rmtree(folder, ignore_errors=True)

    def world_files(self, world, steps) -> dict[str, bytes]:
        files = {f"{world['name']}.world": world["text"].encode()}
        files.update({name: valid.grid_text(g).encode() for name, g in world["grids"].items()})
        files["inputs.json"] = json.dumps([{f"{k[0]}.{k[1]}": v for k, v in s.items()} for s in steps], indent=1).encode()
        return files

    def compare(self, batch, worlds, output, broken) -> None:
        broken_names = {w["name"]: text for w, text in broken}
        crash = output.find("\nCRASH ")
        if crash >= 0:
            detail, output = output[crash:].strip(), output[:crash]
        results, status = harness.parse(output)
        for case in batch:
            world, steps, _ = worlds[case]
            files = self.world_files(world, steps)
            name = world["name"]
            if name in broken_names:
                self.fail("C++98 compile failure", case, broken_names[name], files)
                continue
            if name not in results and name not in status:
                if crash >= 0:
                    self.fail("run failure", case, detail, files)
                continue
            self.counts["valid worlds run"] += 1
            problems = []
            for s, values in enumerate(steps):
                if case in self.extreme and s == len(steps) - 1:
                    problems += self.check_extreme(case, status.get(name, {}).get(s), results.get(name, {}))
                    continue
                if s in status.get(name, {}):
                    problems.append(f"step {s}: synchronize failed: {status[name][s]}")
                    continue
                try:
                    problems += [f"step {s}: {p}" for p in evaluate.compare(world, values, results.get(name, {}).get(s, {}))]
                except Exception as error:  # noqa: BLE001 - the evaluator's own bug must not stop the campaign
                    problems.append(f"step {s}: evaluator error {type(error).__name__}: {error}")
            for q in world["queries"]:
                label = q["kind"] + (f" at {q['at']['kind']}" if q["at"] else "") + (f" as {q['as']}" if q["as"] else "")
                self.coverage[label] += len(steps)
            for w in world["winds"]:
                self.coverage["wind model " + w["model"]] += 1
            for f in world["frames"]:
                self.coverage[f"position {f['pos']['kind']}" + (" input" if f["pos"].get("input") else "")] += 1
                self.coverage[f"orientation {f['ori']['kind']}" + (" input" if f["ori"].get("input") else "")] += 1
                for key in ("vel", "ang"):
                    if f[key] is not None:
                        self.coverage[f"{'velocity' if key == 'vel' else 'angular_velocity'} {f[key]['kind']}"] += 1
                if f["tparent"] != f["parent"]:
                    self.coverage["twist_parent != pose parent"] += 1
            if problems:
                self.fail("disagreement", case, "\n".join(problems[:20]), files)

    def check_extreme(self, case: str, status: str | None, results: dict) -> list[str]:
        """The last step's extreme inputs: refused when §6.3 says so, and then the View shows the state
        of the step before, bit for bit; accepted, they must not give NaN."""
        s = max(results) if results else 0
        self.counts["extreme steps"] += 1
        if self.extreme[case]:
            self.counts["extreme steps refused"] += 1
            if status is None:
                return [f"step {s}: synchronize accepted a non-finite or out-of-domain input"]
            before, now = results.get(s - 1, {}), results.get(s, {})
            if repr(before) != repr(now):
                return [f"step {s}: after a refused synchronize the View changed: {now} (before: {before})"]
            return []
        nans = [f"{q} {tag}" for q, tags in results.get(s, {}).items() for tag, v in tags.items() if any(x != x for x in v)]
        if status is None and nans:
            return [f"step {s}: finite inputs give NaN outputs: {', '.join(nans[:8])}"]
        return []

    def summary(self, elapsed: float) -> int:
        print(f"\nfuzz campaign seed {self.args.seed}: {elapsed:.1f} s, jobs {self.args.jobs}")
        if len(self.phase_seconds) == 2:
            (tm, tv), m, v = self.phase_seconds, self.counts["mutants"], self.counts["valid worlds"]
            print(f"  mutants: {tm:.1f} s ({m / max(tm, 1e-9):.1f}/s); valid worlds: {tv:.1f} s ({v / max(tv, 1e-9):.2f}/s)")
        rows = [("mutants", self.counts["mutants"]), ("  accepted (and built)", self.counts["mutants accepted"]),
                ("  C++98 syntax checks of accepted mutants", self.counts["C++98 compiles (mutants)"]),
                ("valid worlds", self.counts["valid worlds"]), ("  run (compiled, executed, compared)", self.counts["valid worlds run"]),
                ("  also compiled alone (C++98 syntax check)", self.counts["C++98 compiles (valid, alone)"]),
                ("  steps with extreme inputs (of which synchronize must refuse)",
                 f"{self.counts['extreme steps']} ({self.counts['extreme steps refused']})")]
        plural = {"out of memory": "out of memory", "accepted but failing build": "accepted but failing builds",
                  "valid world rejected": "valid worlds rejected"}
        rows += [(plural.get(kind, kind + "s"), self.counts[kind]) for kind in KINDS]
        for label, value in rows:
            print(f"  {label:62s} {value}")
        if self.coverage and self.args.coverage:
            print("  coverage of the valid worlds run (queries: per step):")
            for label, value in sorted(self.coverage.items()):
                print(f"    {label:45s} {value}")
        if self.slowest:
            print("  slowest mutants: " + ", ".join(f"{c} {t:.1f} s ({o})" for t, c, o in self.slowest))
        bad = sum(self.counts[k] for k in KINDS)
        print("FAILED" if bad else "OK", f"({bad} failure{'s' if bad != 1 else ''})")
        return 1 if bad else 0


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--mutants", type=int, default=1000)
    p.add_argument("--valid", type=int, default=100)
    p.add_argument("--seconds", type=float, default=0, help="stop starting new cases after this time (0: no limit)")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--timeout", type=float, default=10.0, help="per check/build case [s of CPU]; 6 times that for large cases")
    p.add_argument("--big", type=int, default=None, help="large mutants (10,000-deep chains, megabyte lines); default 1 per 1000, at least 2")
    p.add_argument("--cxx98", type=int, default=3, help="accepted mutants whose generated code gets a C++98 syntax check")
    p.add_argument("--batch", type=int, default=80, help="valid worlds per compiled program")
    p.add_argument("--alone", type=int, default=24, help="at most this many valid worlds compiled alone as well (one per wind model variant)")
    p.add_argument("--steps", type=int, default=2, help="synchronize calls per valid world")
    p.add_argument("--no-extreme", dest="extreme", action="store_false",
                   help="no last step with extreme inputs (huge, NaN, infinite, out of domain)")
    p.add_argument("--avoid", type=lambda s: [x for x in s.split(",") if x], default=[],
                   help=f"leave features out of the valid worlds: {', '.join(valid.FEATURES)}")
    p.add_argument("--only", type=lambda s: set(s.split(",")), default=None, help="replay these case ids (m12,v3)")
    p.add_argument("--failures", default="build/fuzz-failures")
    p.add_argument("--coverage", action="store_true", help="print what the valid worlds contained")
    args = p.parse_args(argv)
    if args.big is None:
        args.big = max(2, args.mutants // 1000) if args.mutants >= 100 else 0
    start = time.monotonic()
    limit = args.seconds or 1e12
    campaign = Campaign(args)
    try:
        # The time budget is split by the measured costs: about 20 mutants/s and 4.5 valid worlds/s per core.
        share = (args.mutants / 20) / (args.mutants / 20 + args.valid / 4.5 + 1e-9)
        campaign.mutants(args.mutants, start + limit * share, args.only)
        campaign.phase_seconds.append(time.monotonic() - start)
        campaign.valid_worlds(args.valid, start + limit, args.only)
        campaign.phase_seconds.append(time.monotonic() - start - campaign.phase_seconds[0])
    finally:
        campaign.pool.close()
    return campaign.summary(time.monotonic() - start)


if __name__ == "__main__":
    sys.exit(main())

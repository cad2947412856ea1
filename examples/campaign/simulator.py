"""What the campaign asks of the refueling simulation, and what a worker does with one approach.

A worker keeps one `refueling_sim --serve` process (started at its first approach, given the
campaign's base as options, so that a worker on another machine needs the simulation's binary at
the same path and nothing else): each approach is one line of KEY=VALUE words on its stdin, and
its summary.txt lines come back on its stdout, closed by '# end'. No process starts per approach,
and the world is reset, not built, for each.

This module goes to the workers by value (cloudpickle): it imports only the standard library.
"""

from __future__ import annotations

import subprocess
import threading

# What the campaign keeps of each approach's summary.txt (examples/README-simulation.md), as named
# in the record: the study's outcome measures.
KEPT = {
    "contact_time": "contact_time",
    "miss_distance": "miss_distance",
    "closure_axial": "contact_closure_axial",
    "closure_lateral": "contact_closure_lateral",
    "max_bank_deg": "max_bank_deg",
    "max_delta_force": "max_delta_force",
    "max_delta_moment": "max_delta_moment",
    "min_distance": "min_distance",
    "attempts": "attempts",
    "final_time": "final_time",
    "cpu_time": "cpu_time",
}
# The outcomes, in the order the summary lists them.
OUTCOMES = ("accepted", "rejected_closure", "rejected_lateral", "no_contact", "error")


class SimulatorError(Exception):
    """The simulation refused the campaign's base or could not be run."""


def _run(simulator: str, arguments: list[str]) -> str:
    try:
        done = subprocess.run([simulator, *arguments], capture_output=True, text=True, timeout=60)
    except OSError as error:
        raise SimulatorError(f"cannot run the simulation {simulator}: {error.strerror or error}") from None
    if done.returncode != 0:
        message = done.stderr.strip().removeprefix("refueling_sim: error: ")
        raise SimulatorError(message or f"{simulator} exited with status {done.returncode}")
    return done.stdout


def key_values(text: str) -> dict[str, str]:
    """`key = value` lines ('#' comments) as a dict of texts."""
    pairs = {}
    for line in text.splitlines():
        line = line.split("#", 1)[0]
        if "=" in line:
            key, value = line.split("=", 1)
            pairs[key.strip()] = value.strip()
    return pairs


def keys(simulator: str) -> dict[str, str]:
    """The simulation's keys, world parameters among them, with their defaults."""
    return key_values(_run(simulator, ["--print-scenario"]))


def base(simulator: str, scenario: str | None, fixed: list[tuple[str, str]]) -> dict[str, str]:
    """Every key's value for the campaign: the scenario file's, then the `set` lines'. Raises
    SimulatorError naming what the simulation refuses."""
    arguments = ["--scenario", scenario] if scenario else []
    for name, value in fixed:
        arguments += [f"--{name}", value]
    return key_values(_run(simulator, [*arguments, "--print-scenario"]))


def options(values: dict[str, str]) -> list[str]:
    """The base as the server's options (progress off: a server prints nothing else)."""
    return [a for key, value in values.items() for a in (f"--{key}", value)] + ["--progress", "0"]


def record(approach: int, values: tuple[tuple[str, str], ...], lines: list[str]) -> dict:
    """The campaign's record of one approach from the lines the server answered."""
    result: dict = {"approach": approach, "parameters": dict(values)}
    errors = [line.strip() for line in lines if line.startswith("refueling_sim:")]
    summary = key_values("".join(line for line in lines if not line.startswith("refueling_sim:")))
    if errors or "contact_reached" not in summary:
        result["outcome"] = "error"
        result["error"] = (errors[0].removeprefix("refueling_sim: ") if errors else "no summary")
        return result
    numbers = {key: float(value) for key, value in summary.items()}
    if numbers["contact_reached"] != 1:
        result["outcome"] = "no_contact"
    elif numbers["contact_accepted"] == 1:
        result["outcome"] = "accepted"
    else:
        result["outcome"] = "rejected_closure" if numbers["contact_axial_ok"] != 1 else "rejected_lateral"
    contact = result["outcome"] != "no_contact"
    for name, key in KEPT.items():
        if name in ("contact_time", "closure_axial", "closure_lateral") and not contact:
            result[name] = None
        else:
            result[name] = int(numbers[key]) if name == "attempts" else numbers[key]
    return result


class Server:
    """One `refueling_sim --serve` process: an approach in, its summary out."""

    def __init__(self, simulator: str, arguments: list[str]) -> None:
        self.process = subprocess.Popen([simulator, "--serve", *arguments], stdin=subprocess.PIPE,
                                        stdout=subprocess.PIPE, text=True, bufsize=1)
        self.lock = threading.Lock()

    def ask(self, lines: list[str]) -> list[list[str]]:
        """The answers to lines, in order. Every line is written before the first answer is read, so
        that the simulation flies them back to back (a pipe holds 64 KiB: a few hundred lines). Stops at
        the first answer missing, if the simulation stops: fewer answers than lines."""
        with self.lock:
            answers: list[list[str]] = []
            try:
                self.process.stdin.write("".join(line + "\n" for line in lines))
                self.process.stdin.flush()
            except OSError:
                return answers
            current: list[str] = []
            while len(answers) < len(lines):
                answer = self.process.stdout.readline()
                if answer == "":
                    return answers
                if answer == "# end\n":
                    answers.append(current)
                    current = []
                else:
                    current.append(answer)
            return answers

    def alive(self) -> bool:
        return self.process.poll() is None


def fly(simulator: str, arguments: list[str], approaches: list[tuple[int, tuple[tuple[str, str], ...]]]) -> list[dict]:
    """A worker's task: the records of a few approaches, from this worker's server (started if it
    has none). If the server stops, a new one flies the approaches it left; an approach on which a
    second server stops too gets an error record."""
    from distributed import get_worker  # on the worker only

    return fly_with(get_worker().__dict__.setdefault("worldc_campaign_servers", {}), simulator, arguments, approaches)


def fly_with(servers: dict, simulator: str, arguments: list[str],
             approaches: list[tuple[int, tuple[tuple[str, str], ...]]]) -> list[dict]:
    """fly with the servers of a worker (a dict it keeps)."""
    key = (simulator, tuple(arguments))
    records: list[dict] = []
    left, tries = list(approaches), 0
    while left:
        server = servers.get(key)
        if server is None or not server.alive():
            server = servers[key] = Server(simulator, arguments)
        answers = server.ask([" ".join(f"{name}={value}" for name, value in values) for _, values in left])
        records += [record(k, values, lines) for (k, values), lines in zip(left, answers)]
        tries = 0 if answers else tries + 1
        left = left[len(answers):]
        if left:
            status = server.process.wait()
            servers.pop(key, None)
            if tries == 2:  # two servers stopped on this approach: its own fault
                k, values = left.pop(0)
                records.append({"approach": k, "parameters": dict(values), "outcome": "error",
                                "error": f"the simulation stopped on this approach (exit status {status})"})
                tries = 0
    return records

"""The results folder of a campaign: what makes the campaign itself, and one record per approach.

    FOLDER/campaign.json   the identity: the simulation's binary (its SHA-256) and every key's base
                           value; a campaign resumed in FOLDER must have the same
    FOLDER/results.jsonl   one JSON record per finished approach, appended as each finishes and
                           handed to the system at once (a kill of the command loses only the
                           approaches in flight, and at most cuts the last line short), on the disk
                           (fsync) within a second and at the end (a crash of the machine loses at
                           most the last second's)

Resuming reads the records, drops a last line cut short by a kill (and cuts it off the file), checks
that every record's varied values are the ones the campaign draws for its approach, and runs only the
approaches that have none. An approach recorded twice (not possible through this module) counts once.
"""

from __future__ import annotations

import hashlib
import json
import os
import time
from pathlib import Path

from .plan import CampaignError

IDENTITY = "campaign.json"
RESULTS = "results.jsonl"


def sha256(path: str) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


class Store:
    def __init__(self, folder: Path, identity: dict) -> None:
        """Opens folder for the campaign of this identity, creating it if needed. Raises
        CampaignError if it holds another campaign's results."""
        self.folder = folder
        self.notes: list[str] = []  # what resuming found and mended, for the user
        try:
            folder.mkdir(parents=True, exist_ok=True)
            path = folder / IDENTITY
            if path.exists():
                held = json.loads(path.read_text(encoding="utf-8"))
                if held != identity:
                    raise CampaignError(f"{folder} holds the results of another campaign ({_difference(held, identity)}): "
                                        "give another --output, or move that folder away")
            else:
                _write_whole(path, json.dumps(identity, indent=1, sort_keys=True) + "\n")
        except (OSError, ValueError) as error:
            raise CampaignError(f"{folder}: {getattr(error, 'strerror', None) or error}") from None
        self.results = folder / RESULTS
        self._file = None
        self._synced = time.monotonic()

    def load(self, planned: dict[int, tuple[tuple[str, str], ...]]) -> dict[int, dict]:
        """The finished approaches' records, by approach number (only those the campaign plans)."""
        if not self.results.exists():
            return {}
        data = self.results.read_bytes()
        records: dict[int, dict] = {}
        good = 0  # bytes up to the end of the last whole line
        for number, line in enumerate(data.split(b"\n"), start=1):
            end = good + len(line) + 1
            if end > len(data):  # no newline: cut short by a kill (or empty after the last one)
                if line.strip():
                    self.notes.append(f"{self.results}:{number}: a record cut short by an interruption, dropped")
                break
            try:
                record = json.loads(line)
                approach = record["approach"]
            except (ValueError, KeyError, TypeError):
                raise CampaignError(f"{self.results}:{number}: not a record of an approach") from None
            good = end
            if approach in records:
                self.notes.append(f"{self.results}:{number}: approach {approach} again, the first record kept")
                continue
            if approach in planned and record.get("parameters") != dict(planned[approach]):
                raise CampaignError(f"{self.results}:{number}: approach {approach} was flown with {record.get('parameters')}, "
                                    f"but this campaign draws {dict(planned[approach])}: give another --output")
            records[approach] = record
        if good < len(data):
            with open(self.results, "r+b") as f:
                f.truncate(good)
        return {k: r for k, r in records.items() if k in planned}

    def append(self, record: dict) -> None:
        """Keeps one record: with the system when this returns, on the disk within a second."""
        if self._file is None:
            self._file = open(self.results, "a", encoding="utf-8")
        self._file.write(json.dumps(record, sort_keys=True) + "\n")
        self._file.flush()
        if time.monotonic() - self._synced > 1.0:
            os.fsync(self._file.fileno())
            self._synced = time.monotonic()

    def close(self) -> None:
        if self._file is not None:
            self._file.flush()
            os.fsync(self._file.fileno())
            self._file.close()
            self._file = None


def _write_whole(path: Path, text: str) -> None:
    """Writes text to path through a temporary file: whole or not at all."""
    temporary = path.with_name(path.name + ".tmp")
    temporary.write_text(text, encoding="utf-8")
    os.replace(temporary, path)


def _difference(held: dict, identity: dict) -> str:
    if held.get("simulator_sha256") != identity.get("simulator_sha256"):
        return "another build of the simulation"
    old, new = held.get("base", {}), identity.get("base", {})
    changed = sorted(k for k in set(old) | set(new) if old.get(k) != new.get(k))
    if changed:
        key = changed[0]
        return f"{key} was {old.get(key)}, is {new.get(key)}"
    return "another campaign"

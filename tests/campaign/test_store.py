"""The results folder (examples/campaign/store.py): resuming after a kill, and refusing another
campaign's results."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from campaign import store
from campaign.plan import CampaignError

PLANNED = {k: (("start_y", str(k / 10)),) for k in range(1, 6)}
IDENTITY = {"simulator_sha256": "ab" * 32, "base": {"duration": "60"}}


def record(k: int) -> dict:
    return {"approach": k, "parameters": dict(PLANNED[k]), "outcome": "no_contact"}


def test_records_survive_a_reopen_and_a_line_cut_short_is_dropped(tmp_path: Path) -> None:
    s = store.Store(tmp_path, IDENTITY)
    for k in (2, 4):
        s.append(record(k))
    # A kill while writing: half a line at the end, no newline.
    with open(tmp_path / store.RESULTS, "a") as f:
        f.write(json.dumps(record(5))[:20])
    again = store.Store(tmp_path, IDENTITY)
    assert sorted(again.load(PLANNED)) == [2, 4]
    assert any("cut short" in note for note in again.notes)
    again.append(record(5))
    again.close()
    lines = (tmp_path / store.RESULTS).read_text().splitlines()
    assert [json.loads(line)["approach"] for line in lines] == [2, 4, 5]  # the half line is gone


def test_an_approach_twice_counts_once(tmp_path: Path) -> None:
    s = store.Store(tmp_path, IDENTITY)
    for k in (1, 1, 3):
        s.append(record(k))
    s.close()
    again = store.Store(tmp_path, IDENTITY)
    assert sorted(again.load(PLANNED)) == [1, 3]
    assert any("again" in note for note in again.notes)


def test_another_campaign_is_refused(tmp_path: Path) -> None:
    store.Store(tmp_path, IDENTITY).append(record(1))
    with pytest.raises(CampaignError, match="duration was 60, is 30"):
        store.Store(tmp_path, {**IDENTITY, "base": {"duration": "30"}})
    with pytest.raises(CampaignError, match="another build of the simulation"):
        store.Store(tmp_path, {**IDENTITY, "simulator_sha256": "cd" * 32})
    other = {k: (("start_y", "9"),) for k in PLANNED}
    with pytest.raises(CampaignError, match=r"results.jsonl:1: approach 1 was flown with"):
        store.Store(tmp_path, IDENTITY).load(other)


def test_a_line_that_is_no_record_is_an_error(tmp_path: Path) -> None:
    s = store.Store(tmp_path, IDENTITY)
    s.append(record(1))
    s.close()
    with open(tmp_path / store.RESULTS, "a") as f:
        f.write("not json\n")
    with pytest.raises(CampaignError, match=r"results.jsonl:2: not a record"):
        store.Store(tmp_path, IDENTITY).load(PLANNED)

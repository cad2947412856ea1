"""A worker's task (examples/campaign/simulator.py) with a stand-in simulation that stops where told:
a server that stops leaves its approaches to a new one; an approach that stops two servers is an
error record, and the others still fly."""

from __future__ import annotations

import os
from pathlib import Path

from campaign import simulator

# Answers each line with a summary, or exits where the line says stop=1 (once only where it says
# once=1: a marker file makes the second server fly it).
STAND_IN = r"""#!/bin/sh
while read -r line; do
  case "$line" in
    *stop=1*) exit 3 ;;
    *once=1*) if [ ! -e "$MARK" ]; then : >"$MARK"; exit 4; fi ;;
  esac
  printf 'contact_reached = 1\ncontact_accepted = 1\ncontact_axial_ok = 1\n'
  for key in contact_time miss_distance contact_closure_axial contact_closure_lateral max_bank_deg \
             max_delta_force max_delta_moment min_distance attempts final_time cpu_time; do
    printf '%s = 1\n' "$key"
  done
  printf '# end\n'
done
"""


def approaches(*words: str) -> list:
    return [(k, (("start_y", str(k)),) + ((word.split("=")[0], "1"),) if word else (("start_y", str(k)),))
            for k, word in enumerate(words, start=1)]


def test_a_stopped_server_is_replaced_and_an_approach_that_stops_two_is_an_error(tmp_path: Path) -> None:
    program = tmp_path / "stand_in"
    program.write_text(STAND_IN)
    program.chmod(0o755)
    os.environ["MARK"] = str(tmp_path / "mark")
    servers: dict = {}
    records = simulator.fly_with(servers, str(program), [], approaches("", "once=1", "", "stop=1", ""))
    assert [r["approach"] for r in records] == [1, 2, 3, 4, 5]
    assert [r["outcome"] for r in records] == ["accepted", "accepted", "accepted", "error", "accepted"]
    assert "stopped on this approach (exit status 3)" in records[3]["error"]
    assert records[1]["parameters"] == {"start_y": "2", "once": "1"}
    # The server that flew the last approach is kept for the next task.
    server = next(iter(servers.values()))
    assert server.alive()
    again = simulator.fly_with(servers, str(program), [], approaches(""))
    assert next(iter(servers.values())) is server and again[0]["outcome"] == "accepted"
    server.process.stdin.close()
    server.process.wait()

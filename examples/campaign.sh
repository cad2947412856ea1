#!/bin/sh
# A Monte Carlo campaign of refueling approaches: installs what is missing, builds the refueling
# simulation (as examples/demo.sh does, in build/demo) and flies the campaign on Dask distributed,
# by default on a local cluster of this machine's cores. Interrupted, the same command resumes.
#   examples/campaign.sh [CAMPAIGN] [--output DIR] [--workers N | --scheduler ADDRESS] [--chunk N]
#                        [--no-progress] [--summarize]
# CAMPAIGN defaults to examples/refueling.campaign, DIR to build/campaign/NAME (relative to the
# working directory). Usage and outputs: examples/README-campaign.md.
set -eu
root="$(cd "$(dirname "$0")/.." && pwd)"
campaign="$root/examples/refueling.campaign"
if [ $# -gt 0 ] && [ "${1#-}" = "$1" ]; then
  campaign="$1"
  shift
fi
"$root/.ci/setup-debian" --campaign
cmake -S "$root" -B "$root/build/demo" -DCMAKE_BUILD_TYPE=Release -DWORLDC_BUILD_TESTS=OFF >/dev/null
cmake --build "$root/build/demo" -j "$(nproc 2>/dev/null || echo 2)" --target refueling_sim >/dev/null
exec /usr/bin/python3 "$root/examples/campaign" "$campaign" --simulator "$root/build/demo/examples/refueling_sim" "$@"

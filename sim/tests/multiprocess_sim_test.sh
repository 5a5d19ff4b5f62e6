#!/bin/sh
# The robot world in three processes inside a private network namespace: bluefoot_sim
# --multiprocess (the world, the servos and the ground station; clock master) with the lower
# brain and the RM48 end as lockstep nodes over LCM UDP multicast (ttl=0, only on this
# namespace's lo). Its `--json` summary must equal the in-process run's, field for field, bit for
# bit (only the wall-clock figures differ), the fields the nodes computed must be there, and the
# two LCM logs must be the same bytes.
#   multiprocess_sim_test.sh <bluefoot_sim> <scenario> [duration_s]   (ctest; exit 77 = skip)
# Signals: as multi_vs_inproc.sh says.
set -eu
. "$(dirname "$0")/netns_lo.sh"
netns_lo multiprocess_sim_test "$0" "$@"
. "$(dirname "$0")/multi_vs_inproc.sh"
multi_vs_inproc multiprocess_sim_test "$1" "$2" "${3:-}"
python3 - "$OUT" <<'PY'
import json, sys
d = sys.argv[1]
multi, inproc = (json.load(open(f"{d}/{n}.json")) for n in ("multi", "inproc"))
# Wall-clock figures are the only ones that may differ (they are not simulation data).
WALL = {"wall_time_s", "real_time_factor", "us_per_step", "physics_us_per_step",
        "sensors_us_per_step", "harness_log_us_per_step"}
for k in WALL:
    multi.pop(k), inproc.pop(k)
for fw in (multi.get("firmware"), inproc.get("firmware")):
    if fw:
        fw.pop("app_us_per_step"), fw.pop("app_wall_s")
def diff(a, b, path=""):
    if isinstance(a, dict) and isinstance(b, dict):
        return [p for k in sorted(set(a) | set(b)) for p in diff(a.get(k), b.get(k), f"{path}/{k}")]
    return [] if a == b else [f"{path}: multi-process {a!r}, in-process {b!r}"]
bad = diff(multi, inproc)
assert not bad, "\n".join(bad)
# The fields only the nodes compute are there (a master that stepped nothing would have none):
# the lower brain's safety events and bus counters, the RM48 end's receive counters.
links = multi["links"]
assert multi["safety_events"], multi["safety_events"]
assert links["servo_bus"]["packets"] > 0 and links["gs_tm4c"]["packets"] > 0, links
assert links["tm4c_rm48"]["packets"] > 0 and links["rm48_tm4c"]["sent"] > 0, links
assert multi["servo_cycle_hz"] > 100, multi["servo_cycle_hz"]
print(f"three processes equal the in-process run: the log, and all {len(json.dumps(multi))} bytes "
      f"of the summary: servo_cycle_hz {multi['servo_cycle_hz']}, safety events "
      f"{[e['cause'] for e in multi['safety_events']]}")
PY

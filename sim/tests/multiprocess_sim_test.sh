#!/bin/sh
# The robot world in three processes inside a private network namespace: bluefoot_sim
# --multiprocess (the world, the servos and the ground station; clock master) with the lower
# brain and the RM48 end as lockstep nodes over LCM UDP multicast (ttl=0, only on this
# namespace's lo). Its `--json` summary must equal the in-process run's, field for field, bit for
# bit (only the wall-clock figures differ), the fields the nodes computed must be there, and the
# two LCM logs must be the same bytes.
#   multiprocess_sim_test.sh <bluefoot_sim> <scenario> [duration_s]   (ctest; exit 77 = skip)
# SIGTERM, SIGINT or SIGHUP stop the programs and remove the temporary folder (exit 128 +
# signal); the master takes its nodes along (their parent-death signal is set).
set -eu
SIM=$1
SCENARIO=$2
DURATION=${3:-}
. "$(dirname "$0")/netns_lo.sh"
netns_lo multiprocess_sim_test "$0" "$@"
OUT=$(mktemp -d)
PID=""
stop() {
  trap - EXIT INT TERM HUP
  [ -n "$PID" ] && kill -TERM $PID 2>/dev/null || true
  [ -n "$PID" ] && wait $PID 2>/dev/null || true
  rm -rf "$OUT"
  echo "multiprocess_sim_test: stopped by SIG$1" >&2
  exit "$2"
}
trap 'rm -rf "$OUT"' EXIT
trap 'stop HUP 129' HUP
trap 'stop INT 130' INT
trap 'stop TERM 143' TERM
ARGS="--scenario $SCENARIO --json"
[ -n "$DURATION" ] && ARGS="$ARGS --duration $DURATION"
"$SIM" $ARGS --log "$OUT/multi.lcmlog" --multiprocess > "$OUT/multi.json" &
PID=$!
wait $PID
"$SIM" $ARGS --log "$OUT/inproc.lcmlog" > "$OUT/inproc.json" &
PID=$!
wait $PID
PID=""
if ! cmp -s "$OUT/multi.lcmlog" "$OUT/inproc.lcmlog"; then
  echo "multiprocess_sim_test: the logs differ: $(cmp "$OUT/multi.lcmlog" "$OUT/inproc.lcmlog" 2>&1)"
  exit 1
fi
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

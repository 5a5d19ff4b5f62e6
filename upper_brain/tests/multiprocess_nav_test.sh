#!/bin/sh
# The upper brain as its own process: bluefoot_nav_sim --multiprocess (the world, the servos, the
# ground station, the URG emulator and the camera's exposures: clock master) with the lower
# brain, the motion brain and the upper brain as three lockstep nodes over LCM UDP multicast
# (ttl=0, only on a private network namespace's lo). Its `--json` summary must equal the
# in-process run's, field for field, bit for bit (only the wall-clock and CPU figures differ), the
# upper brain's fields must be there (its node computed them: scans fused from the crossed URG
# bytes, frames rendered from the crossed exposures and the goal seen in them, commands the RM48
# took), and the two LCM logs must be the same bytes.
#   multiprocess_nav_test.sh <bluefoot_nav_sim> <scenario> [duration_s]   (ctest; exit 77 = skip)
# SIGTERM, SIGINT or SIGHUP stop the programs and remove the temporary folder (exit 128 +
# signal); the master takes its nodes along (their parent-death signal is set).
set -eu
SIM=$1
SCENARIO=$2
DURATION=${3:-}
. "$(dirname "$0")/../../sim/tests/netns_lo.sh"
netns_lo multiprocess_nav_test "$0" "$@"
OUT=$(mktemp -d)
PID=""
stop() {
  trap - EXIT INT TERM HUP
  [ -n "$PID" ] && kill -TERM $PID 2>/dev/null || true
  [ -n "$PID" ] && wait $PID 2>/dev/null || true
  rm -rf "$OUT"
  echo "multiprocess_nav_test: stopped by SIG$1" >&2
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
  echo "multiprocess_nav_test: the logs differ: $(cmp "$OUT/multi.lcmlog" "$OUT/inproc.lcmlog" 2>&1)"
  exit 1
fi
python3 - "$OUT" <<'PY'
import json, sys
d = sys.argv[1]
multi, inproc = (json.load(open(f"{d}/{n}.json")) for n in ("multi", "inproc"))
# Wall-clock and CPU figures are the only ones that may differ (they are not simulation data).
WALL = {"wall_time_s", "real_time_factor"}
CPU = {"cpu_s", "cpu_share_one_core", "fuse_ms_per_scan", "vision_ms_per_frame", "render_cpu_s"}
wall = {"multi": multi["wall_time_s"], "inproc": inproc["wall_time_s"]}
for s in (multi, inproc):
    for k in WALL:
        s.pop(k)
    for k in CPU:
        s["upper"].pop(k)
def diff(a, b, path=""):
    if isinstance(a, dict) and isinstance(b, dict):
        return [p for k in sorted(set(a) | set(b)) for p in diff(a.get(k), b.get(k), f"{path}/{k}")]
    return [] if a == b else [f"{path}: multi-process {a!r}, in-process {b!r}"]
bad = diff(multi, inproc)
assert not bad, "\n".join(bad)
# The fields only the nodes compute are there (a master that stepped nothing would have none):
# the upper brain's scans from the URG's bytes, frames with the goal in them, its commands taken
# by the motion brain; the simulator's own side of the URG line.
up, fw = multi["upper"], multi["firmware"]
assert up["urg_scans"] > 10 and up["scans"] > 0 and up["urg_parser_errors"] == 0, up
assert up["urg_sweeps"] >= up["urg_scans"] and up["urg_bytes"] > 0, up
assert up["frames"] > 0 and up["detections"] > 0, up
assert up["link_states"] > 100 and up["commands_sent"] > 10, up
assert fw["odroid_packets"] == up["commands_sent"] and fw["odroid_rejected"] == 0, (fw, up)
assert multi["distance_m"] > 0.05, multi["distance_m"]
print(f"four processes equal the in-process run: the log, and all {len(json.dumps(multi))} bytes "
      f"of the summary: {up['urg_scans']} URG scans, {up['detections']}/{up['frames']} frames "
      f"with the goal, {fw['odroid_packets']} commands; wall {wall['multi']:.2f} s in four "
      f"processes, {wall['inproc']:.2f} s in one")
PY

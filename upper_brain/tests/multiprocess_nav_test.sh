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
# Signals: as multi_vs_inproc.sh says.
set -eu
. "$(dirname "$0")/../../sim/tests/netns_lo.sh"
netns_lo multiprocess_nav_test "$0" "$@"
. "$(dirname "$0")/../../sim/tests/multi_vs_inproc.sh"
multi_vs_inproc multiprocess_nav_test "$1" "$2" "${3:-}"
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

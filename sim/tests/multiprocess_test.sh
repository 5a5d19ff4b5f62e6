#!/bin/sh
# Multi-process SIL inside a private network namespace: the clock master and the two processor
# nodes of the HAL demo as three processes over LCM UDP multicast (ttl=0, only on this
# namespace's lo), with link faults; their counters must equal the in-process run's.
#   multiprocess_test.sh <bluefoot_sil_demo> [duration_ms]   (ctest; exit 77 = skip)
# (a long duration_ms is for the test that signals this script: sim/tests/test_stop_signals.py)
# SIGTERM, SIGINT or SIGHUP stop the three processes and remove the temporary folder (exit 128 +
# signal); the programs are started in the background and waited for, because sh runs a trap only
# after the foreground command ended. If this script is SIGKILLed, the programs get SIGHUP from
# the kernel (bluefoot_sil_demo sets the parent-death signal).
set -eu
DEMO=$1
DURATION_MS=${2:-3000}
. "$(dirname "$0")/netns_lo.sh"
netns_lo multiprocess_test "$0" "$@"
OUT=$(mktemp -d)
PIDS=""
stop() {
  trap - EXIT INT TERM HUP
  [ -n "$PIDS" ] && kill -TERM $PIDS 2>/dev/null || true
  [ -n "$PIDS" ] && wait $PIDS 2>/dev/null || true
  rm -rf "$OUT"
  echo "multiprocess_test: stopped by SIG$1" >&2
  exit "$2"
}
trap 'rm -rf "$OUT"' EXIT
trap 'stop HUP 129' HUP
trap 'stop INT 130' INT
trap 'stop TERM 143' TERM
URL="udpm://239.255.76.67:7667?ttl=0"
ARGS="--duration-ms $DURATION_MS --seed 7 --ber 1e-4 --drop 5e-4 --cut-start-ms 1000 --cut-end-ms 1100 --latency-us 150"
"$DEMO" --mode node --node tm4c --url "$URL" $ARGS > "$OUT/tm4c.json" &
P1=$!
"$DEMO" --mode node --node rm48 --url "$URL" $ARGS > "$OUT/rm48.json" &
P2=$!
"$DEMO" --mode clock --url "$URL" $ARGS > "$OUT/clock.json" &
P3=$!
PIDS="$P1 $P2 $P3"
wait $P3
wait $P1
wait $P2
"$DEMO" --mode inproc $ARGS > "$OUT/inproc.json" &
PIDS=$!
wait $PIDS
PIDS=""
python3 - "$OUT" <<'PY'
import json, sys
d = sys.argv[1]
tm4c, rm48, inproc = (json.load(open(f"{d}/{n}.json")) for n in ("tm4c", "rm48", "inproc"))
assert tm4c["ok"] and rm48["ok"], (tm4c["ok"], rm48["ok"])
for side, node in (("tm4c", tm4c), ("rm48", rm48)):
    assert node[side] == inproc[side], (side, node[side], inproc[side])
links = {**tm4c["links"], **rm48["links"]}
assert links == inproc["links"], (links, inproc["links"])
for node in (tm4c, rm48):
    for ch, r in node["receivers"].items():
        assert r["gaps"] == 0, (ch, r)
        assert r == inproc["receivers"][ch], (ch, r, inproc["receivers"][ch])
rx = inproc["rm48"]["exi"]
assert rx["bad_crc"] + rx["bad_header_crc"] > 0 and rx["seq_gaps"] > 0, rx
print("multi-process counters equal the in-process run:", json.dumps(inproc["rm48"]["exi"]))
PY

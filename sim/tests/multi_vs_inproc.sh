# Sourced by the multi-process equality tests (not run on its own): runs a program once with
# --multiprocess and once in one process on the same scenario, each with --json and an LCM log,
# into a temporary folder, and fails unless the two logs are the same bytes.
#   . "$(dirname "$0")/multi_vs_inproc.sh"; multi_vs_inproc NAME PROGRAM SCENARIO [DURATION_S]
# Afterwards $OUT holds multi.json and inproc.json for the caller's own checks; it is removed on
# exit. SIGTERM, SIGINT or SIGHUP stop the running program and remove the folder (exit 128 +
# signal); a master takes its nodes along (their parent-death signal is set).
multi_vs_inproc() {
  MVI_NAME=$1
  MVI_PROGRAM=$2
  MVI_ARGS="--scenario $3 --json"
  [ -n "${4:-}" ] && MVI_ARGS="$MVI_ARGS --duration $4"
  OUT=$(mktemp -d)
  MVI_PID=""
  trap 'rm -rf "$OUT"' EXIT
  trap 'mvi_stop HUP 129' HUP
  trap 'mvi_stop INT 130' INT
  trap 'mvi_stop TERM 143' TERM
  "$MVI_PROGRAM" $MVI_ARGS --log "$OUT/multi.lcmlog" --multiprocess > "$OUT/multi.json" &
  MVI_PID=$!
  wait $MVI_PID
  "$MVI_PROGRAM" $MVI_ARGS --log "$OUT/inproc.lcmlog" > "$OUT/inproc.json" &
  MVI_PID=$!
  wait $MVI_PID
  MVI_PID=""
  if ! cmp -s "$OUT/multi.lcmlog" "$OUT/inproc.lcmlog"; then
    echo "$MVI_NAME: the logs differ: $(cmp "$OUT/multi.lcmlog" "$OUT/inproc.lcmlog" 2>&1)"
    exit 1
  fi
}

mvi_stop() {
  trap - EXIT INT TERM HUP
  [ -n "$MVI_PID" ] && kill -TERM $MVI_PID 2>/dev/null || true
  [ -n "$MVI_PID" ] && wait $MVI_PID 2>/dev/null || true
  rm -rf "$OUT"
  echo "$MVI_NAME: stopped by SIG$1" >&2
  exit "$2"
}

# Sourced by the multi-process test scripts (not run on its own): puts the calling script into a
# private network namespace that has nothing but `lo`, with a multicast route for LCM's group, so
# that no membership report or datagram can leave the machine (docs/simulator.md).
#   . "$(dirname "$0")/netns_lo.sh"; netns_lo NAME "$0" "$@"
# Outside the namespace it re-executes the script under `unshare -n` (or exits 77, ctest's skip,
# where that is refused); inside, it brings lo up and checks that no other interface exists.
netns_lo() {
  name=$1
  shift
  if [ "${BLUEFOOT_IN_NETNS:-}" != 1 ]; then
    if ! unshare -n true 2>/dev/null; then
      echo "$name: cannot create a network namespace (unshare -n): skipped"
      exit 77
    fi
    BLUEFOOT_IN_NETNS=1 exec unshare -n "$@"
  fi
  ip link set lo up
  ip link set lo multicast on
  ip route add 239.255.76.67/32 dev lo
  if [ "$(ip -o link show | grep -vc ': lo:')" != 0 ]; then
    echo "$name: unexpected interfaces in the namespace"
    exit 1
  fi
}

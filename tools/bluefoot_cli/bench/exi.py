"""`tools/bluefoot bench exi`: the EXI link budget (thesis Table 2 links at their packet rates) and,
with --run, the Google Benchmark encode/decode throughput program (build/host/exi_protocol/exi_bench).

Bytes per packet are the worst case: a text packet counts with its longest text. A UART byte costs
10 bits on the wire (8N1). Every link must stay under LIMIT of its capacity (docs/protocol.md).
"""
import os
import sys

from .. import exi_path  # noqa: F401
from .. import paths, procs

import bluefoot_exi as exi  # noqa: E402

NAME = "exi"
HELP = "EXI link-budget table; --run also runs the encode/decode throughput benchmark"
LIMIT = 0.60  # largest fraction of a link's capacity the protocol may use


def add_arguments(parser):
    parser.add_argument("--run", action="store_true",
                        help="also run build/host/exi_protocol/exi_bench (Google Benchmark)")
    parser.add_argument("--chips", action="store_true",
                        help="also count instructions of encode/decode on both chips under QEMU -icount "
                             "(needs the tm4c123 and rm48 presets built)")
    parser.add_argument("--bench-args", default="",
                        help="extra arguments for exi_bench, e.g. '--benchmark_min_time=0.5'")


def budget_rows(schema=None):
    """One row per link: (link, [(packet, frame bytes, Hz)], bytes/s, capacity bytes/s, fraction)."""
    schema = schema or exi.SCHEMA
    rows = []
    for link in schema.links:
        pk = [(p.name, p.max_frame, p.rate_hz) for p in schema.packets if p.link.name == link.name]
        bps = sum(size * hz for _, size, hz in pk)
        rows.append((link, pk, bps, link.bytes_per_s, bps / link.bytes_per_s))
    return rows


def print_budget(out=sys.stdout):
    rows = budget_rows()
    out.write("EXI link budget (worst case: longest text; UART 8N1 = 10 bits per byte)\n\n")
    head = (f"{'link':16s} {'baud':>7s} {'packet':18s} {'bytes':>5s} {'Hz':>5s} {'bytes/s':>8s} "
            f"{'capacity B/s':>12s} {'used':>6s}  ok<{LIMIT:.0%}\n")
    out.write(head + "-" * (len(head) - 1) + "\n")
    worst_ok = True
    for link, pk, bps, cap, frac in rows:
        for i, (name, size, hz) in enumerate(pk):
            first = i == 0
            out.write(f"{link.name if first else '':16s} {link.baud if first else '':>7} {name:18s} "
                      f"{size:5d} {hz:5g} {size * hz:8.0f}\n")
        ok = frac < LIMIT
        worst_ok = worst_ok and ok
        out.write(f"{'':16s} {'':>7s} {'= link total':18s} {'':>5s} {'':>5s} {bps:8.0f} {cap:12.0f} "
                  f"{frac:6.1%}  {'yes' if ok else 'NO'}\n")
    xbee = next(r for r in rows if r[0].name == "gs_to_tm4c")
    out.write(f"\nAt the 55.7 kbps of thesis Table 2 the ground-station uplink would use "
              f"{xbee[2] / (55700 / 10):.1%}.\n")
    return worst_ok


def chip_costs(out=sys.stdout):
    """Instruction counts of the on-target test's BENCH section on each chip (QEMU -icount)."""
    from .. import qemu
    rc = 0
    out.write("\nInstructions on the chips (QEMU -icount shift=0; Tm4cToRm48, 51-byte frames)\n\n")
    out.write(f"{'chip':10s} {'encode/frame':>13s} {'decode/byte':>12s} {'decode/frame':>13s} "
              f"{'+typed decode/frame':>20s}\n")
    for preset, machine in (("tm4c123", "m4"), ("rm48", "r5")):
        elf = os.path.join(paths.build_dir(preset), "target_tests", "exi.elf")
        code, lines = qemu.run_qemu(machine, elf, icount=True)
        b = qemu.parse(lines)["bench"]
        if code != 0 or "stream_decode_bytes" not in b:
            out.write(f"{preset:10s} not available ({elf}: build the {preset} preset)\n")
            rc = 1
            continue
        n = 100
        dec = b["stream_decode_tm4c_rm48_x100"]
        out.write(f"{preset:10s} {b['encode_tm4c_rm48_x100'] / n:13.0f} {dec / b['stream_decode_bytes']:12.1f} "
                  f"{dec / n:13.0f} {b['stream_decode_typed_tm4c_rm48_x100'] / n:20.0f}\n")
    return rc


def run(args):
    ok = print_budget()
    if args.chips and chip_costs() != 0:
        return 1
    if not ok:
        sys.stderr.write(f"bench exi: a link is at or above {LIMIT:.0%} of its capacity\n")
    if args.run:
        exe = os.path.join(paths.build_dir("host"), "exi_protocol", "exi_bench")
        if not os.path.exists(exe):
            sys.stderr.write(f"bench exi: {exe} is not built; run `tools/bluefoot build host` first\n")
            return 1
        sys.stdout.write("\n")
        sys.stdout.flush()
        r = procs.run([exe] + args.bench_args.split())
        if r.returncode != 0:
            return r.returncode
    return 0 if ok else 1

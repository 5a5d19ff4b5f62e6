"""`tools/bluefoot bench firmware`: instruction counts of the heaviest firmware calls under QEMU,
as a fraction of each chip's control period.

Method (docs/firmware.md "Cost"): the on-target program firmware_bench (built in the tm4c123 and
rm48 presets) runs under `qemu -icount shift=0`, where one instruction advances virtual time by
1 ns; the program reads the R5F PMU cycle counter (QEMU counts it at 1 GHz of virtual time, so
one count per instruction) or, on mps2-an386, SysTick at 25 MHz (40 instructions per count), and
prints instructions per call. QEMU does not model pipelines, flash wait states or caches, so
cycles = instructions x an assumed CPI (stated in the table), at the chip's clock.
"""
import os
import sys

from .. import paths
from .. import qemu

NAME = "firmware"
HELP = "instruction counts of the firmware's heaviest calls under QEMU vs the control periods"

# chip preset -> (QEMU machine, label, clock Hz, control period s, assumed CPI, why)
CHIPS = {
    "tm4c123": ("m4", "TM4C123 M4F", 80e6, 0.020, 1.5,
                "flash 2 wait states at 80 MHz behind the prefetch buffer"),
    "rm48": ("r5", "RM48 R4F", 220e6, 0.010, 1.5,
             "flash 3 wait states at 220 MHz (pipeline mode), no cache"),
}
BUDGET = 0.20  # issue 5: under 20 % of the period on each chip


def add_arguments(parser):
    parser.add_argument("--no-build", action="store_true", help="use the ELFs as built")


def _measure(preset):
    machine = CHIPS[preset][0]
    elf = os.path.join(paths.build_dir(preset), "target_tests", "firmware_bench.elf")
    rc, lines = qemu.run_qemu(machine, elf, icount=True)
    parsed = qemu.parse(lines)
    if rc != 0 or not parsed["bench"]:
        sys.stderr.write("\n".join(lines) + f"\nbench firmware: {preset} run failed (rc {rc})\n")
        return None
    bench = dict(parsed["bench"])
    # The whole motion brain step (firmware/apps/motion_brain's on-target test), on the RM48.
    if preset == "rm48":
        mb = os.path.join(paths.build_dir(preset), "target_tests", "motion_brain.elf")
        rc, lines = qemu.run_qemu(machine, mb, icount=True)
        got = qemu.parse(lines)["bench"] if rc == 0 else {}
        if not got:
            sys.stderr.write("\n".join(lines) + "\nbench firmware: the motion brain run failed\n")
            return None
        bench.update(got)
    return bench


def run(args):
    if not args.no_build:
        from ..commands import build
        for preset in CHIPS:
            if build.build_preset(preset) != 0:
                return 1
    results = {p: _measure(p) for p in CHIPS}
    if any(r is None for r in results.values()):
        return 1
    names = sorted(set().union(*[set(r) for r in results.values()]))
    print("\nfirmware cost under QEMU 7.2 (-icount shift=0), per call")
    head = f"{'workload':30s}"
    for p, (_m, label, clk, period, cpi, _why) in CHIPS.items():
        head += f" | {label + ' instr':>16s} {'us':>7s} {'% period':>8s}"
    print(head)
    over = []
    for n in names:
        row = f"{n:30s}"
        for p, (_m, label, clk, period, cpi, _why) in CHIPS.items():
            instr = results[p].get(n)
            if instr is None:
                row += f" | {'-':>16s} {'-':>7s} {'-':>8s}"
                continue
            us = instr * cpi / clk * 1e6
            frac = us * 1e-6 / period
            if frac > BUDGET:
                over.append(f"{n} on {label}: {100 * frac:.2f} %")
            row += f" | {instr:16d} {us:7.1f} {100 * frac:7.3f}%"
        print(row)
    for p, (_m, label, clk, period, cpi, why) in CHIPS.items():
        print(f"  {label}: {clk / 1e6:.0f} MHz, control period {period * 1e3:.0f} ms, "
              f"assumed CPI {cpi} ({why})")
    print(f"  budget: each call under {100 * BUDGET:.0f} % of its chip's period: "
          + ("met" if not over else "EXCEEDED: " + "; ".join(over)))
    return 1 if over else 0

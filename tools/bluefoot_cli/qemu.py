"""Run on-target test programs under QEMU 7.2 and compare them with their host build.

Used by ctest (as a script: `qemu.py run|compare|native ...`, see cmake/BlueFootTarget.cmake) and
by `tools/bluefoot bench firmware` (as a module). Machines (docs/toolchain_notes.md 4):
  m4  Cortex-M4F code on `-M mps2-an386` (-kernel)
  r5  Cortex-R4F code on `-M none -cpu cortex-r5f` (generic loader device; -kernel is refused)
Output of the test programs arrives through semihosting (stderr of QEMU); its lines are
  VALUE <name> 0x<float32 bits>   compared within a float32 tolerance
  INT <name> <decimal>            compared exactly
  BENCH <name> <count>            instruction counts (bench only)
  FAIL ...                        a failed expectation
  RESULT checks=<n> failures=<m>  the summary; the exit code is the number of failures
"""
import argparse
import math
import os
import shutil
import struct
import subprocess
import sys

if __package__:
    from . import procs
else:  # run as a script by ctest: tools/bluefoot_cli/qemu.py run|compare|native ...
    sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    from bluefoot_cli import procs

QEMU = "qemu-system-arm"
TIMEOUT_S = 30


def qemu_command(machine, elf, icount=False):
    if machine == "m4":
        cmd = [QEMU, "-M", "mps2-an386", "-kernel", elf]
    elif machine == "r5":
        cmd = [QEMU, "-M", "none", "-cpu", "cortex-r5f", "-m", "16M",
               "-device", f"loader,file={elf},cpu-num=0"]
    else:
        raise ValueError(f"unknown QEMU machine '{machine}' (m4 or r5)")
    cmd += ["-display", "none", "-monitor", "none", "-serial", "null",
            "-semihosting-config", "enable=on,target=native"]
    if icount:
        # One instruction per virtual nanosecond: timers and the PMU then count instructions.
        cmd += ["-icount", "shift=0"]
    return cmd


def run_program(cmd, timeout=TIMEOUT_S):
    """Returns (exit code, output lines). A timeout is exit code -1 with a message line."""
    try:
        r = procs.run(cmd, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return -1, [f"TIMEOUT after {timeout} s: {' '.join(cmd)}"]
    return r.returncode, (r.stdout + r.stderr).splitlines()


def run_qemu(machine, elf, icount=False, timeout=TIMEOUT_S):
    if shutil.which(QEMU) is None:
        return -1, [f"{QEMU} not found: install qemu-system-arm (tools/bluefoot setup)"]
    if not os.path.exists(elf):
        return -1, [f"no such ELF: {elf}"]
    return run_program(qemu_command(machine, elf, icount), timeout)


def parse(lines):
    """{'values': {name: float}, 'ints': {name: int}, 'bench': {name: int}, 'fails': [...],
    'result': (checks, failures) or None}"""
    out = {"values": {}, "ints": {}, "bench": {}, "fails": [], "result": None}
    for ln in lines:
        parts = ln.split()
        if not parts:
            continue
        if parts[0] == "VALUE" and len(parts) == 3:
            out["values"][parts[1]] = struct.unpack("<f", struct.pack("<I", int(parts[2], 16)))[0]
        elif parts[0] == "INT" and len(parts) == 3:
            out["ints"][parts[1]] = int(parts[2])
        elif parts[0] == "BENCH" and len(parts) == 3:
            out["bench"][parts[1]] = int(parts[2])
        elif parts[0].startswith("FAIL") or parts[0].startswith("FAULT"):
            out["fails"].append(ln)
        elif parts[0] == "RESULT":
            kv = dict(p.split("=") for p in parts[1:])
            out["result"] = (int(kv["checks"]), int(kv["failures"]))
    return out


def check_run(what, rc, lines):
    """Prints the program's output; returns 0 if it ran every check and none failed."""
    print("\n".join(lines))
    p = parse(lines)
    if p["result"] is None:
        print(f"{what}: no RESULT line (crashed or did not finish), exit code {rc}")
        return 1
    checks, failures = p["result"]
    if rc != 0 or failures != 0 or checks == 0:
        print(f"{what}: FAILED (exit code {rc}, {failures} of {checks} checks failed)")
        return 1
    print(f"{what}: {checks} checks passed")
    return 0


def compare(host, target, tolerance):
    """List of differences between two parsed runs (empty when they agree)."""
    diffs = []
    for kind in ("values", "ints"):
        h, t = host[kind], target[kind]
        for name in sorted(set(h) | set(t)):
            if name not in h or name not in t:
                diffs.append(f"{name}: reported only by the {'target' if name in t else 'host'}")
                continue
            a, b = h[name], t[name]
            if kind == "ints":
                ok = a == b
            else:
                ok = (math.isfinite(a) and math.isfinite(b)
                      and abs(a - b) <= tolerance * max(1.0, abs(a), abs(b)))
            if not ok:
                diffs.append(f"{name}: host {a!r} target {b!r}")
    if not host["values"] and not host["ints"]:
        diffs.append("the program reports no values: nothing to compare")
    return diffs


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    n = sub.add_parser("native", help="run a host build of an on-target test")
    n.add_argument("exe")
    r = sub.add_parser("run", help="run an on-target test under QEMU")
    r.add_argument("--machine", required=True, choices=["m4", "r5"])
    r.add_argument("elf")
    f = sub.add_parser("fault", help="expect the program to end in a reported CPU fault")
    f.add_argument("--machine", required=True, choices=["m4", "r5"])
    f.add_argument("elf")
    c = sub.add_parser("compare", help="run under QEMU and natively, compare the numbers")
    c.add_argument("--machine", required=True, choices=["m4", "r5"])
    c.add_argument("--native", required=True)
    c.add_argument("--tolerance", type=float, default=1e-5)
    c.add_argument("elf")
    args = ap.parse_args(argv)

    if args.cmd == "native":
        rc, lines = run_program([args.exe])
        return check_run("native", rc, lines)
    rc, lines = run_qemu(args.machine, args.elf)
    if args.cmd == "fault":
        print("\n".join(lines))
        faulted = 100 <= rc <= 109 and any(ln.startswith("FAULT") for ln in lines)
        print(f"fault: exit code {rc}: " + ("reported as a CPU fault" if faulted else "NOT reported"))
        return 0 if faulted else 1
    if args.cmd == "run":
        return check_run(f"qemu {args.machine}", rc, lines)
    if not os.path.exists(args.native):
        print(f"compare: host build of this test not found: {args.native}\n"
              "build the host preset first (tools/bluefoot test does, in that order)")
        return 1
    hrc, hlines = run_program([args.native])
    if check_run("host", hrc, hlines) != 0 or check_run(f"qemu {args.machine}", rc, lines) != 0:
        return 1
    host, target = parse(hlines), parse(lines)
    diffs = compare(host, target, args.tolerance)
    if diffs:
        print(f"compare: {len(diffs)} difference(s) beyond tolerance {args.tolerance}:")
        print("\n".join("  " + d for d in diffs))
        return 1
    print(f"compare: {len(host['values'])} values and {len(host['ints'])} integers agree "
          f"(float32 tolerance {args.tolerance} relative)")
    return 0


def script_main(argv):
    """As a script: SIGTERM, SIGINT, SIGHUP stop QEMU too (issue 14), exit status 128 + signal."""
    procs.install()
    try:
        return main(argv)
    except procs.Interrupted as e:
        procs.finish()
        sys.stderr.write(e.line("") + "\n")
        return e.exit_code


if __name__ == "__main__":
    sys.exit(script_main(sys.argv[1:]))

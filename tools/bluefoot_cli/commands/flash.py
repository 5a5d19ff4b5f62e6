"""`tools/bluefoot flash tm4c|rm48 [--dry-run]`: program a chip image (docs/flashing.md).

TM4C123: lm4flash (raw .bin over the ICDI) or OpenOCD (`board/ti_ek-tm4c123gxl.cfg`, ELF).
RM48: TI UniFlash's command line `dslite` only: OpenOCD 0.12 has no Hercules F021 flash driver
(it can debug the RM48 and load RAM, not program its flash). Nothing here has been run against a
board in this project's machines; --dry-run prints the exact command.
"""
import os
import shutil
import sys

from .. import paths, procs

NAME = "flash"
HELP = "program the TM4C123 or RM48 image (lm4flash / openocd / TI dslite); --dry-run prints it"
NEEDS_VENV = False

CHIPS = {
    "tm4c": {"preset": "tm4c123", "images": ["lower_brain", "bringup_tm4c123"],
             "tools": ["lm4flash", "openocd"]},
    "rm48": {"preset": "rm48", "images": ["motion_brain", "bringup_rm48"], "tools": ["dslite"]},
}
DSLITE_NAMES = ["dslite.sh", "dslite"]


def add_arguments(parser):
    parser.add_argument("chip", choices=sorted(CHIPS), help="which processor of the AutoPilot")
    parser.add_argument("--dry-run", action="store_true", help="print the command, run nothing")
    parser.add_argument("--image", help="application image name (default: the first built of "
                        "lower_brain/bringup_tm4c123 or motion_brain/bringup_rm48)")
    parser.add_argument("--image-file", help="explicit ELF (its .bin beside it) instead of --image")
    parser.add_argument("--tool", choices=["lm4flash", "openocd", "dslite"],
                        help="TM4C: lm4flash (default) or openocd; RM48: dslite")
    parser.add_argument("--ccxml", help="RM48: UniFlash target configuration (.ccxml) of your "
                        "probe, e.g. XDS110 + RM48L952 made in UniFlash")


def _image(args, chip):
    if args.image_file:
        return args.image_file
    images = os.path.join(paths.build_dir(CHIPS[chip]["preset"]), "images")
    names = [args.image] if args.image else CHIPS[chip]["images"]
    for n in names:
        elf = os.path.join(images, n + ".elf")
        if os.path.exists(elf):
            return elf
    return os.path.join(images, names[0] + ".elf")


def _dslite():
    for n in DSLITE_NAMES:
        if shutil.which(n):
            return shutil.which(n)
    return None


def command(args):
    """(argv, notes): the exact command for this chip, tool and image."""
    chip = args.chip
    elf = _image(args, chip)
    bin_ = os.path.splitext(elf)[0] + ".bin"
    notes = []
    if chip == "tm4c":
        tool = args.tool or "lm4flash"
        if tool == "lm4flash":
            # -v verify after writing; lm4flash takes the raw image (flash starts at 0).
            return ["lm4flash", "-v", bin_], [bin_], notes
        if tool == "openocd":
            return (["openocd", "-f", "board/ti_ek-tm4c123gxl.cfg",
                     "-c", f"program {elf} verify reset exit"], [elf], notes)
        raise SystemExit(f"flash: {tool} cannot program the TM4C123 (use lm4flash or openocd)")
    tool = args.tool or "dslite"
    if tool != "dslite":
        raise SystemExit("flash: OpenOCD cannot program the RM48's flash (no Hercules F021 flash "
                         "driver in OpenOCD 0.12); use TI UniFlash's dslite (--tool dslite)")
    ccxml = args.ccxml or "<your-probe-RM48L952.ccxml>"
    if not args.ccxml:
        notes.append("no --ccxml given: create a target configuration for your probe and the "
                     "RM48L952 in UniFlash and pass it with --ccxml")
    notes.append("enable UniFlash's flash ECC generation for the RM48 (the start-up turns flash "
                 "ECC checking on) [U: option name, see docs/flashing.md]")
    exe = _dslite() or "dslite.sh"
    return [exe, "--mode", "flash", "-c", ccxml, "-e", "-f", "-v", elf], [elf], notes


def run(args):
    argv, needed, notes = command(args)
    missing = [f for f in needed if not os.path.exists(f)]
    tool = argv[0]
    have_tool = shutil.which(tool) is not None or os.path.exists(tool)
    print(" ".join(f'"{a}"' if " " in a else a for a in argv))
    for n in notes:
        print(f"note: {n}")
    if missing:
        sys.stderr.write("flash: image not found: " + ", ".join(missing) +
                         f"\n  build it first: tools/bluefoot build firmware\n")
        return 1
    if not have_tool:
        hint = {"lm4flash": "apt-get install lm4flash (tools/bluefoot setup)",
                "openocd": "apt-get install openocd (tools/bluefoot setup)"}.get(
            os.path.basename(tool),
            "install TI UniFlash (not in Debian; proprietary download) and put dslite.sh on PATH; "
            "OpenOCD cannot program the RM48's flash")
        msg = f"flash: {os.path.basename(tool)} not found: {hint}\n"
        if args.dry_run:
            sys.stderr.write("(dry run) " + msg)
            return 0
        sys.stderr.write(msg)
        return 1
    if args.dry_run:
        return 0
    if args.chip == "rm48":
        # dslite needs the probe's target configuration: never run it with the placeholder.
        if not args.ccxml:
            sys.stderr.write("flash: the RM48 needs --ccxml FILE (your probe's UniFlash target "
                             "configuration, see docs/flashing.md)\n")
            return 1
        if not os.path.isfile(args.ccxml):
            sys.stderr.write(f"flash: --ccxml {args.ccxml}: no such file\n")
            return 1
    rc = procs.run(argv).returncode
    if rc != 0:
        sys.stderr.write(f"flash: {os.path.basename(tool)} failed (exit {rc}): is the board "
                         "connected and powered, and the probe's USB visible? (docs/flashing.md)\n")
    return rc

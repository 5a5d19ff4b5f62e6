"""`tools/bluefoot flash tm4c|rm48 [--dry-run]`: program a chip image (docs/flashing.md).

TM4C123: lm4flash (raw .bin over the ICDI) or OpenOCD (`board/ti_ek-tm4c123gxl.cfg`, ELF).
RM48: TI UniFlash's command line `dslite` only: OpenOCD 0.12 has no Hercules F021 flash driver
(it can debug the RM48 and load RAM, not program its flash). Nothing here has been run against a
board in this project's machines; --dry-run prints the exact command.

Exit codes: 0 done (or, with --dry-run, the command printed and every check passed); 1 a file or
program is missing (the image is not built or not found, the --ccxml file does not exist, the tool
is not installed) or the tool failed; 2 the arguments contradict each other (the image is not an
ELF for this chip, the tool cannot program this chip, --ccxml for the TM4C). --dry-run runs every
check except running the tool.
"""
import os
import shutil
import sys

from .. import elf_check, paths, procs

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
    parser.add_argument("--image", type=paths.path_arg, help="application image name (default: the first built of "
                        "lower_brain/bringup_tm4c123 or motion_brain/bringup_rm48)")
    parser.add_argument("--image-file", type=paths.path_arg, help="explicit ELF (its .bin beside it) instead of --image")
    parser.add_argument("--tool", choices=["lm4flash", "openocd", "dslite"],
                        help="TM4C: lm4flash (default) or openocd; RM48: dslite")
    parser.add_argument("--ccxml", type=paths.path_arg, help="RM48: UniFlash target configuration (.ccxml) of your "
                        "probe, e.g. XDS110 + RM48L952 made in UniFlash")


class FlashError(Exception):
    """The arguments are wrong: exit code `code`."""

    def __init__(self, msg, code=2):
        super().__init__(msg)
        self.code = code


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
        raise FlashError(f"{tool} cannot program the TM4C123 (use lm4flash or openocd)")
    tool = args.tool or "dslite"
    if tool == "openocd":
        raise FlashError("OpenOCD cannot program the RM48's flash (no Hercules F021 flash driver "
                         "in OpenOCD 0.12); use TI UniFlash's dslite (--tool dslite)")
    if tool != "dslite":
        raise FlashError(f"{tool} cannot program the RM48 (it programs only TI's Tiva/Stellaris "
                         "parts such as the TM4C123); use TI UniFlash's dslite (--tool dslite)")
    ccxml = args.ccxml or "<your-probe-RM48L952.ccxml>"
    if not args.ccxml:
        notes.append("no --ccxml given: create a target configuration for your probe and the "
                     "RM48L952 in UniFlash and pass it with --ccxml")
    notes.append("enable UniFlash's flash ECC generation for the RM48 (the start-up turns flash "
                 "ECC checking on) [U: option name, see docs/flashing.md]")
    exe = _dslite() or "dslite.sh"
    return [exe, "--mode", "flash", "-c", ccxml, "-e", "-f", "-v", elf], [elf], notes


def _check_arguments(args):
    """FlashError if a named file is missing or the image is not for this chip."""
    if args.ccxml is not None and args.chip != "rm48":
        raise FlashError("--ccxml is for the RM48 (dslite) only")
    if args.ccxml is not None and not os.path.isfile(args.ccxml):
        raise FlashError(f"--ccxml {args.ccxml}: no such file", code=1)
    elf = _image(args, args.chip)
    if os.path.exists(elf):
        try:
            wrong = elf_check.check(args.chip, elf)
        except ValueError as e:
            raise FlashError(str(e)) from None
        if wrong:
            raise FlashError(wrong)


def run(args):
    try:
        argv, needed, notes = command(args)
        _check_arguments(args)
    except FlashError as e:
        sys.stderr.write(f"flash {args.chip}: {e}\n")
        return e.code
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
    rc = procs.run(argv).returncode
    if rc != 0:
        sys.stderr.write(f"flash: {os.path.basename(tool)} failed (exit {rc}): is the board "
                         "connected and powered, and the probe's USB visible? (docs/flashing.md)\n")
    return rc

"""Argument parsing and dispatch. Each command is a module in bluefoot_cli/commands/ with

    NAME = "sim"            # the sub-command word
    HELP = "one line"       # shown by `tools/bluefoot --help`
    NEEDS_VENV = True       # re-run inside .venv (after set-up) before run() is called
    def add_arguments(parser): ...
    def run(args) -> int: ...
"""
import argparse
import importlib
import os
import pkgutil
import sys

from . import paths, procs
from .argv import parse_args as argv_parse_args
from .commands import __path__ as _commands_path


def load_modules(package_path, package):
    """The modules of `package` that define NAME (sub-commands, benchmarks), in name order."""
    mods = []
    for info in sorted(pkgutil.iter_modules(package_path), key=lambda m: m.name):
        mod = importlib.import_module(f"{package}.{info.name}")
        if hasattr(mod, "NAME"):
            mods.append(mod)
    return mods


def _load_commands():
    return load_modules(_commands_path, "bluefoot_cli.commands")


def build_parser(mods):
    parser = argparse.ArgumentParser(
        prog="tools/bluefoot",
        description="BlueFoot quadruped: set-up, build, simulation, tests and tools.",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for mod in mods:
        p = sub.add_parser(mod.NAME, help=mod.HELP, description=mod.HELP)
        mod.add_arguments(p)
        p.set_defaults(_module=mod)
    return parser


def main(argv):
    """Runs one command; SIGTERM, SIGINT or SIGHUP stop it and what it started (procs.py): one
    line on stderr, exit status 128 + signal."""
    procs.install()
    try:
        return _main(argv)
    except procs.Interrupted as e:
        procs.finish()
        name = argv[0] if argv and not argv[0].startswith("-") else ""
        sys.stderr.write(e.line(name) + "\n")
        return e.exit_code


def _main(argv):
    mods = _load_commands()
    parser = build_parser(mods)
    if not argv:
        parser.print_help()
        return 2
    args = argv_parse_args(parser, argv)  # negative numbers in any notation are values
    mod = getattr(args, "_module", None)
    if mod is None:
        parser.print_help()
        return 2
    if getattr(mod, "NEEDS_VENV", False) and not paths.in_venv():
        from .commands import setup

        rc = setup.ensure(quiet=True)
        if rc != 0:
            return rc
        os.execv(paths.VENV_PYTHON, [paths.VENV_PYTHON, os.path.join(paths.TOOLS, "bluefoot")] + argv)
    try:
        return mod.run(args)
    except BrokenPipeError:
        # The reader went away (`... | head`): not an error of ours; silence the flush at exit.
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0
    except OSError as e:
        # A file or directory the user named cannot be read or written: say which, no traceback.
        where = f": {e.filename}" if e.filename else ""
        sys.stderr.write(f"tools/bluefoot {mod.NAME}: {e.strerror or e}{where}\n")
        return 1

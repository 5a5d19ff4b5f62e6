#!/usr/bin/env python3
"""Fails if an ELF defines or references a heap function (malloc & co., _sbrk, operator new/delete).

The one list of heap symbols: the chip images' budget check (firmware_report.py) and the per-library
`<name>.heap_free` ctest tests (cmake: bluefoot_add_heap_free_test) both use HEAP_SYMBOLS.
"""
import argparse
import subprocess
import sys

HEAP_SYMBOLS = frozenset({
    "malloc", "free", "calloc", "realloc", "memalign", "aligned_alloc", "posix_memalign",
    "_sbrk", "_sbrk_r", "_malloc_r", "_free_r", "_calloc_r", "_realloc_r", "__malloc_av_",
    "_Znwj", "_Znaj", "_Znwm", "_Znam", "_ZdlPv", "_ZdaPv", "_ZdlPvj", "_ZdlPvm",
})


def symbol_names(elf, nm="nm"):
    out = subprocess.run([nm, elf], capture_output=True, text=True, check=True).stdout
    return {ln.split()[-1].split("@")[0] for ln in out.splitlines() if ln.strip()}


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--nm", default="nm")
    ap.add_argument("elf")
    a = ap.parse_args()
    names = symbol_names(a.elf, a.nm)
    if len(names) < 10:
        print(f"{a.elf}: only {len(names)} symbols, not a real image?")
        return 1
    found = sorted(names & HEAP_SYMBOLS)
    if found:
        print(f"{a.elf}: heap symbols present: {', '.join(found)}")
        return 1
    print(f"{a.elf}: {len(names)} symbols, no heap symbol")
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Fails if an ELF defines or references a heap function (malloc & co., _sbrk, operator new)."""
import argparse
import subprocess
import sys

HEAP = {"malloc", "free", "calloc", "realloc", "_sbrk", "_sbrk_r", "_malloc_r", "_free_r",
        "memalign", "aligned_alloc", "posix_memalign", "_Znwj", "_Znaj", "_Znwm", "_Znam"}


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--nm", default="nm")
    ap.add_argument("elf")
    a = ap.parse_args()
    out = subprocess.run([a.nm, a.elf], capture_output=True, text=True, check=True).stdout
    names = {ln.split()[-1].split("@")[0] for ln in out.splitlines() if ln.strip()}
    if len(names) < 10:
        print(f"{a.elf}: only {len(names)} symbols, not a real image?")
        return 1
    found = sorted(names & HEAP)
    if found:
        print(f"{a.elf}: heap symbols present: {', '.join(found)}")
        return 1
    print(f"{a.elf}: {len(names)} symbols, no heap symbol")
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""Is this ELF an image for that chip? (`tools/bluefoot flash` refuses the other chip's image.)

Reads the ELF header and the ARM build attributes with binutils' readelf (arm-none-eabi-readelf,
installed with the cross toolchain) rather than by hand. Both chips are 32-bit little-endian ARM
EABI5 hard-float executables (the RM48 is little-endian, unlike the TMS570: docs/flashing.md); the
architecture profile tells them apart: the TM4C123 is a Cortex-M4F (v7E-M, profile
"Microcontroller"), the RM48 a Cortex-R4F (v7, profile "Realtime").
"""
import os
import shutil

from . import procs

READELF = ("arm-none-eabi-readelf", "readelf")

# chip -> (what it is, expected header and attribute values as readelf prints them)
EXPECT = {
    "tm4c": ("the TM4C123 (Cortex-M4F)",
             {"Class": "ELF32", "Data": "2's complement, little endian", "Machine": "ARM",
              "Type": "EXEC (Executable file)", "Tag_CPU_arch_profile": "Microcontroller",
              "Tag_CPU_arch": "v7E-M"}),
    "rm48": ("the RM48 (Cortex-R4F, little-endian)",
             {"Class": "ELF32", "Data": "2's complement, little endian", "Machine": "ARM",
              "Type": "EXEC (Executable file)", "Tag_CPU_arch_profile": "Realtime",
              "Tag_CPU_arch": "v7"}),
}
PROFILE_CHIP = {"Microcontroller": "the TM4C123", "Realtime": "the RM48"}


def _readelf():
    for name in READELF:
        if shutil.which(name):
            return shutil.which(name)
    return None


def fields(path):
    """{name: value} of `readelf -h -A path` (header lines and Tag_ attributes)."""
    exe = _readelf()
    if exe is None:
        raise ValueError("cannot check the image: no readelf (apt-get install binutils-arm-none-eabi)")
    r = procs.run([exe, "-h", "-A", path], capture_output=True, text=True, errors="replace")
    out = {}
    for line in r.stdout.splitlines():
        name, sep, value = line.partition(":")
        if sep:
            out[name.strip()] = value.strip()
    return out


def check(chip, path):
    """None if `path` is an ELF image for `chip`, else what is wrong (one sentence)."""
    if not os.path.isfile(path):
        return f"{path} is not a file"
    with open(path, "rb") as f:
        if f.read(4) != b"\x7fELF":
            return f"{path} is not an ELF file"
    what, expect = EXPECT[chip]
    got = fields(path)
    wrong = [k for k, v in expect.items() if got.get(k) != v]
    if not wrong:
        return None
    other = PROFILE_CHIP.get(got.get("Tag_CPU_arch_profile", ""))
    if got.get("Machine") == "ARM" and other and other not in what:
        return f"{path} is an image for {other}, not for {what}"
    found = ", ".join(f"{k} {got.get(k, 'missing')!r} (want {expect[k]!r})" for k in wrong)
    return f"{path} is not an image for {what}: {found}"

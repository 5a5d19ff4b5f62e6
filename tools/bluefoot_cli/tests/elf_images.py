"""Tiny but real chip images for the tests of `tools/bluefoot flash` (no firmware build needed):
one empty loop compiled and linked by the cross compiler with each chip's CPU flags (the same as
cmake/toolchain-*.cmake), so the ELF header and ARM build attributes are the real ones."""
import os
import subprocess

CPU_FLAGS = {
    "tm4c": ["-mcpu=cortex-m4", "-mthumb", "-mfpu=fpv4-sp-d16", "-mfloat-abi=hard"],
    "rm48": ["-mcpu=cortex-r4f", "-mthumb", "-mfpu=vfpv3-d16", "-mfloat-abi=hard"],
}


def tiny_image(directory, chip, name="app"):
    """Writes DIR/NAME.elf for `chip` (tm4c or rm48) and its raw DIR/NAME.bin; returns the ELF."""
    src = os.path.join(directory, name + ".c")
    with open(src, "w") as f:
        f.write("void _start(void) {\n  for (;;) {\n  }\n}\n")
    elf = os.path.join(directory, name + ".elf")
    subprocess.run(["arm-none-eabi-gcc", *CPU_FLAGS[chip], "-nostdlib", "-o", elf, src],
                   check=True)
    subprocess.run(["arm-none-eabi-objcopy", "-O", "binary", elf,
                    os.path.join(directory, name + ".bin")], check=True)
    return elf

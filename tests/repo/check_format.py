"""Fail if any tracked C/C++ file differs from what clang-format (with the root .clang-format) makes of it."""
import subprocess
import sys

clang_format = sys.argv[1]
files = subprocess.run(["git", "ls-files", "*.c", "*.cc", "*.cpp", "*.h", "*.hpp"],
                       capture_output=True, text=True, check=True).stdout.split()
if not files:
    print("no C/C++ files tracked")
    sys.exit(1)
bad = []
for i in range(0, len(files), 50):
    r = subprocess.run([clang_format, "--dry-run", "-Werror", "--style=file"] + files[i:i + 50],
                       capture_output=True, text=True)
    if r.returncode != 0:
        bad += sorted({ln.split(":")[0] for ln in r.stderr.splitlines() if ": error:" in ln})
if bad:
    print("not clang-formatted (run clang-format -i on them):\n  " + "\n  ".join(bad))
    sys.exit(1)
print(f"{len(files)} files formatted")

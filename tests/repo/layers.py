"""The layer rule of docs/architecture.md, as code: every include and every link points down.

Each top folder of the code is a layer with a rank; a file of one layer may include, and a CMake
target of one layer may link, only what belongs to its own layer or a lower one. Tests (files and
targets whose name says so) may in addition use the test runtimes (the on-target test runtime in
firmware/target_test and the host port's check handler), as every test uses GoogleTest. A
CMakeLists.txt may not name a path of a higher layer either (registering a test of tools/ from
exi_protocol/ is an upward dependency too).

Used by test_layers.py; `python3 tests/repo/layers.py` prints the violations of the checkout.
"""
import os
import re
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

# (folder prefix, rank, name), most specific first. The table of docs/architecture.md.
LAYERS = [
    ("exi_protocol/", 0, "protocol"),
    ("firmware/lib/", 1, "algorithms"),
    ("firmware/hal/", 2, "hardware interfaces"),
    ("firmware/ports/", 3, "ports"),
    ("firmware/target_test/", 3, "on-target test runtime"),
    ("firmware/apps/", 4, "applications"),
    ("sim/", 5, "simulator"),
    ("upper_brain/", 6, "upper brain"),
    ("tools/", 7, "tools"),
    ("tests/", 8, "repository tests"),
]
# What any test may use besides the lower layers.
TEST_RUNTIMES = ("firmware/target_test/",)
TEST_RUNTIME_TARGETS = {"bluefoot_target_test_rt", "bluefoot_host_check", "bluefoot_exi_stream"}
# Headers generated into the build tree, by the prefix of their include path.
GENERATED = [("bluefoot/exi/", "exi_protocol/"), ("bluefoot/lcmt_", "sim/"),
             ("bluefoot/params/", "firmware/lib/")]

INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"', re.M)


def layer_of(path):
    """(rank, name, prefix) of a repository path, or None for files outside the layers."""
    for prefix, rank, name in LAYERS:
        if path.startswith(prefix):
            return rank, name, prefix
    return None


def is_test_path(path):
    base = os.path.basename(path)
    parts = path.split("/")
    return ("_test." in base or base.startswith("test_") or "_benchmark." in base
            or any(p in ("tests", "test", "fuzz", "bench") for p in parts[:-1]))


def is_test_target(name):
    return ("test" in name or "bench" in name or "fuzz" in name)


def git_files():
    out = subprocess.run(["git", "ls-files"], cwd=REPO, capture_output=True, text=True,
                         check=True).stdout.split()
    return [f for f in out if os.path.exists(os.path.join(REPO, f))]


class HeaderIndex:
    """Finds the repository header an #include "x" names: relative to the including file first,
    then the one header whose path ends with /x (generated headers by their prefix)."""

    def __init__(self, files):
        self.files = set(files)
        self.by_suffix = {}
        for f in files:
            if f.endswith((".h", ".hpp")):
                parts = f.split("/")
                for i in range(1, len(parts)):
                    self.by_suffix.setdefault("/".join(parts[i:]), []).append(f)

    def resolve(self, including, name):
        rel = os.path.normpath(os.path.join(os.path.dirname(including), name))
        if rel in self.files:
            return rel
        cands = self.by_suffix.get(name, [])
        if len(cands) == 1:
            return cands[0]
        if cands:
            own = layer_of(including)
            same = [c for c in cands if layer_of(c) == own]
            return (same or cands)[0]
        for prefix, folder in GENERATED:
            if name.startswith(prefix):
                return folder + "<generated>/" + name
        return None


def allowed(src_path, dst_path, test):
    a, b = layer_of(src_path), layer_of(dst_path)
    if a is None or b is None:
        return True
    if b[0] <= a[0]:
        return True
    return test and dst_path.startswith(TEST_RUNTIMES)


def include_violations(path, text, index):
    """'file: includes x (layer) from layer' for every upward include of one source file."""
    out = []
    for name in INCLUDE.findall(text):
        dst = index.resolve(path, name)
        if dst is not None and not allowed(path, dst, is_test_path(path)):
            out.append(f"{path}: includes \"{name}\" ({dst}, {layer_of(dst)[1]}) from the "
                       f"{layer_of(path)[1]} layer")
    return out


_CALL = re.compile(r"\b(add_library|add_executable|bluefoot_firmware_library|bluefoot_add_gtest|"
                   r"bluefoot_add_target_test|bluefoot_chip_port|bluefoot_chip_app|"
                   r"target_link_libraries)\s*\(([^()]*(?:\([^()]*\)[^()]*)*)\)", re.S)
_KEYWORDS = {"PUBLIC", "PRIVATE", "INTERFACE", "STATIC", "OBJECT", "SHARED"}


def _strip_comments(text):
    return "\n".join(ln.split("#")[0] for ln in text.splitlines())


def cmake_targets(path, text):
    """{target: folder} defined by one CMakeLists.txt (the helpers' targets included)."""
    folder = os.path.dirname(path) + "/"
    out = {}
    for fn, args in _CALL.findall(_strip_comments(text)):
        words = args.split()
        if not words or fn == "target_link_libraries":
            continue
        if fn == "bluefoot_add_target_test":
            if "NAME" in words:
                out["target_test_" + words[words.index("NAME") + 1]] = folder
        elif fn == "bluefoot_chip_port":
            chip = words[0]
            for t in (f"bluefoot_{chip}_drivers", f"bluefoot_{chip}_drivers_sim",
                      f"bluefoot_port_{chip}", f"{chip}_drivers_test"):
                out[t] = folder
        else:
            out[words[0]] = folder
    return out


def cmake_links(text):
    """[(target, linked library)] of one CMakeLists.txt."""
    out = []
    for fn, args in _CALL.findall(_strip_comments(text)):
        words = args.split()
        if not words:
            continue
        if fn == "target_link_libraries":
            libs = [w for w in words[1:] if w not in _KEYWORDS]
        else:
            libs, take = [], False
            for w in words[1:]:
                if w in ("LIBS", "PUBLIC_LIBS"):
                    take = True
                elif re.fullmatch(r"[A-Z_]+", w):
                    take = False
                elif take:
                    libs.append(w)
        name = words[0]
        if fn == "bluefoot_add_target_test" and "NAME" in words:
            name = "target_test_" + words[words.index("NAME") + 1]
        out += [(name, lib) for lib in libs if not lib.startswith(("$", "-"))]
    return out


_SOURCE_PATH = re.compile(r"\$\{CMAKE_SOURCE_DIR\}/([A-Za-z0-9_./-]+)")


def cmake_path_violations(path, text):
    """Paths of a higher layer named in one CMakeLists.txt."""
    out = []
    for ref in _SOURCE_PATH.findall(_strip_comments(text)):
        dst = ref.rstrip("/") + ("/" if "." not in os.path.basename(ref) else "")
        if not allowed(path, dst, False):
            out.append(f"{path}: names ${{CMAKE_SOURCE_DIR}}/{ref} ({layer_of(dst)[1]}) from the "
                       f"{layer_of(path)[1]} layer")
    return out


def link_violations(cmake_files):
    """Upward links over a set of {path: text} CMakeLists files."""
    where = {}
    for path, text in cmake_files.items():
        where.update(cmake_targets(path, text))
    out = []
    for path, text in cmake_files.items():
        for target, lib in cmake_links(text):
            src = where.get(target, os.path.dirname(path) + "/")
            dst = where.get(lib)
            if dst is None:
                continue  # an imported package (Eigen, ODE, GTest::...)
            test = is_test_target(target)
            if test and lib in TEST_RUNTIME_TARGETS:
                continue
            if not allowed(src, dst, test):
                out.append(f"{path}: {target} ({layer_of(src)[1]}) links {lib} "
                           f"({layer_of(dst)[1]}, {dst})")
    return out


def repository_violations():
    files = git_files()
    index = HeaderIndex(files)
    out = []
    cmake = {}
    for f in files:
        if layer_of(f) is None:
            continue
        if f.endswith((".h", ".hpp", ".c", ".cpp", ".S")):
            with open(os.path.join(REPO, f), encoding="utf-8", errors="replace") as fh:
                out += include_violations(f, fh.read(), index)
        elif os.path.basename(f) == "CMakeLists.txt":
            with open(os.path.join(REPO, f), encoding="utf-8") as fh:
                cmake[f] = fh.read()
                out += cmake_path_violations(f, cmake[f])
    return out + link_violations(cmake)


if __name__ == "__main__":
    v = repository_violations()
    print("\n".join(v) if v else "no upward dependency")
    sys.exit(1 if v else 0)

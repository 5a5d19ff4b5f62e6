"""Size table, budgets, heap check and stack check of the chip images (docs/firmware.md).

A helper module, not a sub-command (no NAME): `tools/bluefoot build firmware` and
`tools/bluefoot test` call report(preset) after each chip build; ctest runs this file as a script,
`firmware_report.py check <image>.json`, as the test `image.<name>.budgets`.

Each image leaves <build>/images/<name>.json (cmake/BlueFootTarget.cmake) beside its ELF.
Budgets (issue 5): TM4C123 at most 50 % of flash and of RAM, RM48 at most 25 % of flash and 50 %
of RAM. No heap: none of HEAP_SYMBOLS may be in the image. Stacks: for every stack of the chip,
the deepest call path from its roots (from gcc's -fstack-usage/-fcallgraph-info files and the
image's vtables for virtual calls) plus what may preempt it must fit the stack's size.
"""
import glob
import json
import os
import re
import subprocess
import sys

# Run as a script by ctest and imported by tools/bluefoot: find heap_check.py either way.
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from heap_check import HEAP_SYMBOLS  # noqa: E402  (the one list of heap symbols)

TOOL_PREFIX = "arm-none-eabi-"
KIB = 1024

# Interrupt entry on the Cortex-M4F with the FPU in use: 26 words of context (ARMv7-M B1.5.7)
# plus up to 4 bytes of alignment.
M4_FP_FRAME_BYTES = 108
# Functions with no stack-usage record (newlib/libgcc, assembly): assumed leaf use.
UNKNOWN_FUNCTION_BYTES = 64

CHIPS = {
    "tm4c123": {
        "label": "TM4C123GH6PM",
        "flash": (0x00000000, 256 * KIB), "ram": (0x20000000, 32 * KIB),
        "flash_budget": 0.50, "ram_budget": 0.50,
        # One stack (MSP): thread mode plus one interrupt level (every IRQ at the same priority,
        # so they do not nest) plus a fault on top.
        "stacks": [
            {"name": "main", "size_symbol": "_main_stack_size", "roots": [r"^Reset_Handler$"],
             "preempt": [r"^(SysTick|UART\d|ADC0SS\d|GPIO[A-F]|TIMER0A|WTIMER0A)_Handler$",
                         r"^(Default_Handler|bluefoot_tm4c_fault)$"],
             "frame": M4_FP_FRAME_BYTES},
        ],
    },
    "rm48": {
        "label": "RM48L952",
        "flash": (0x00000000, 3 * KIB * KIB), "ram": (0x08000000, 256 * KIB),
        "flash_budget": 0.25, "ram_budget": 0.50,
        # One stack per processor mode (docs/hardware_facts.md 3); IRQs do not nest (IRQ mode, I bit set).
        "stacks": [
            {"name": "sys", "size_symbol": "_sys_stack_size", "roots": [r"^bluefoot_rm48_c_start$"],
             "preempt": [], "frame": 0},
            # The IRQ entry (startup_rm48.S) pushes r0-r3, r12, lr, FPSCR (+pad), d0-d7: 96 B.
            {"name": "irq", "size_symbol": "_irq_stack_size",
             "roots": [r"^bluefoot_rm48_irq_dispatch$"], "preempt": [], "frame": 0, "entry": 96},
            {"name": "abt/und/svc/fiq", "size_symbol": "_abt_stack_size",
             "roots": [r"^bluefoot_rm48_fault$"], "preempt": [], "frame": 0},
        ],
    },
}



def _tool(name):
    return TOOL_PREFIX + name


def _run(cmd):
    return subprocess.run(cmd, capture_output=True, text=True, check=True).stdout


def sections(elf):
    """[(name, size, addr)] of `size -A`."""
    out = []
    for ln in _run([_tool("size"), "-A", elf]).splitlines():
        parts = ln.split()
        if len(parts) == 3 and parts[0].startswith(".") and parts[1].isdigit():
            out.append((parts[0], int(parts[1]), int(parts[2])))
    return out


def sizes(elf, chip):
    """text (flash-only sections), data, bss, stack bytes."""
    f0, flen = CHIPS[chip]["flash"]
    text = data = bss = stack = 0
    for name, size, addr in sections(elf):
        if name.startswith((".debug", ".comment", ".ARM.attributes")):
            continue
        if name == ".data":
            data += size
        elif name.startswith(".stack"):
            stack += size
        elif name == ".bss":
            bss += size
        elif f0 <= addr < f0 + flen:
            text += size
        else:
            bss += size  # any other RAM section counts against RAM
    return {"text": text, "data": data, "bss": bss, "stack": stack,
            "flash": text + data, "ram": data + bss + stack}


def symbols(elf):
    """{name: (addr, size, type)} of every symbol (nm -S)."""
    syms = {}
    for ln in _run([_tool("nm"), "-S", elf]).splitlines():
        parts = ln.split()
        if len(parts) == 4:
            syms[parts[3]] = (int(parts[0], 16), int(parts[1], 16), parts[2])
        elif len(parts) == 3 and parts[1] in "AaTtWwDdBbRr":
            syms[parts[2]] = (int(parts[0], 16), 0, parts[1])
    return syms


def _section_table(elf):
    """[(addr, offset, size)] of allocated sections with file contents."""
    table = []
    for ln in _run([_tool("readelf"), "-SW", elf]).splitlines():
        m = re.match(r"\s*\[\s*\d+\]\s+(\S+)\s+(\S+)\s+([0-9a-f]{8})\s+([0-9a-f]{6,8})\s+([0-9a-f]{6,8})", ln)
        if m and m.group(2) == "PROGBITS":
            table.append((int(m.group(3), 16), int(m.group(4), 16), int(m.group(5), 16)))
    return table


def vtable_targets(elf, syms):
    """Functions whose address sits in a vtable (_ZTV*): the possible targets of a virtual call."""
    funcs = {a & ~1: n for n, (a, s, t) in syms.items() if t in "TtWw"}
    table = _section_table(elf)
    with open(elf, "rb") as f:
        blob = f.read()
    targets = set()
    for name, (addr, size, _t) in syms.items():
        if not name.startswith("_ZTV") or size == 0:
            continue
        for saddr, off, ssize in table:
            if saddr <= addr < saddr + ssize:
                start = off + addr - saddr
                for i in range(0, size, 4):
                    word = int.from_bytes(blob[start + i:start + i + 4], "little")
                    if word != 0 and (word & ~1) in funcs:
                        targets.add(funcs[word & ~1])
    return targets


def linked_ci_files(map_path, build_dir):
    """The -fcallgraph-info files of exactly the objects the linker map says went into the image
    (plain objects and archive members)."""
    with open(map_path) as f:
        text = f.read()
    objs = set(re.findall(r"^LOAD (\S+\.obj)$", text, re.M))
    members = set(re.findall(r"(\S+\.a)\(([^)]+\.obj)\)", text))
    out = set()
    for o in objs:
        o = o if os.path.isabs(o) else os.path.join(build_dir, o)
        out.add(o[:-len(".obj")] + ".ci")
    for archive, member in members:
        archive = archive if os.path.isabs(archive) else os.path.join(build_dir, archive)
        lib = os.path.basename(archive)[3:-2]  # libX.a -> X
        for cand in glob.glob(os.path.join(os.path.dirname(archive), "CMakeFiles", lib + ".dir",
                                           "**", member[:-len(".obj")] + ".ci"), recursive=True):
            out.add(cand)
    return sorted(p for p in out if os.path.exists(p))


def _fn(title):
    return title.rsplit(":", 1)[-1].lstrip("*")


def call_graph(ci_files):
    """{function: {"stack": bytes, "dynamic": bool, "calls": set, "indirect": bool}}."""
    graph = {}
    node_re = re.compile(r'node: \{ title: "([^"]+)" label: "([^"]*)"')
    edge_re = re.compile(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"')
    for path in ci_files:
        with open(path) as f:
            text = f.read()
        for title, label in node_re.findall(text):
            name = _fn(title)
            m = re.search(r"(\d+) bytes \(([a-z,]+)\)", label)
            if not m:
                continue
            node = graph.setdefault(name, {"stack": 0, "dynamic": False, "calls": set(),
                                            "indirect": False})
            node["stack"] = max(node["stack"], int(m.group(1)))
            node["dynamic"] = node["dynamic"] or m.group(2) != "static"
        for src, dst in edge_re.findall(text):
            s = graph.setdefault(_fn(src), {"stack": 0, "dynamic": False,
                                                          "calls": set(), "indirect": False})
            if dst == "__indirect_call":
                s["indirect"] = True
            else:
                s["calls"].add(_fn(dst))
    return graph


class StackAnalysis:
    def __init__(self, graph, virtual_targets, aliases):
        self.graph = graph
        self.aliases = aliases  # weak alias -> the function at the same address
        self.virtual = sorted(virtual_targets)
        self.unknown = set()
        self.dynamic = set()
        self.recursion = set()
        self.memo = {}

    def depth(self, fn, path=()):
        """(worst bytes, call path) from fn down."""
        if fn in self.memo:
            return self.memo[fn]
        if fn in path:
            self.recursion.add(" -> ".join(path + (fn,)))
            return 0, [fn]
        node = self.graph.get(fn)
        if node is None and fn in self.aliases:
            return self.depth(self.aliases[fn], path)
        if node is None:
            self.unknown.add(fn)
            return UNKNOWN_FUNCTION_BYTES, [fn + "(?)"]
        if node["dynamic"]:
            self.dynamic.add(fn)
        best, best_path = 0, []
        callees = set(node["calls"])
        if node["indirect"]:
            callees |= set(self.virtual)
        for c in sorted(callees):
            d, p = self.depth(c, path + (fn,))
            if d > best:
                best, best_path = d, p
        self.memo[fn] = (node["stack"] + best, [fn] + best_path)
        return self.memo[fn]


def _demangle(names):
    if not names:
        return []
    r = subprocess.run(["c++filt"], input="\n".join(names), capture_output=True, text=True)
    return r.stdout.splitlines() if r.returncode == 0 else names


def stack_report(image, syms):
    chip = CHIPS[image["chip"]]
    graph = call_graph(linked_ci_files(image["map"], image["build_dir"]))
    funcs = [n for n, (_a, _s, t) in syms.items() if t in "TtWw"]
    by_addr = {}
    for n in funcs:
        if n in graph:
            by_addr[syms[n][0]] = n
    aliases = {n: by_addr[syms[n][0]] for n in funcs
               if n not in graph and by_addr.get(syms[n][0], n) != n}
    sa = StackAnalysis(graph, vtable_targets(image["elf"], syms), aliases)
    results = []
    for st in chip["stacks"]:
        size = syms.get(st["size_symbol"], (0, 0, ""))[0]
        roots = [f for f in funcs if any(re.search(r, f) for r in st["roots"])]
        worst, path = 0, []
        for r in roots:
            d, p = sa.depth(r)
            if d > worst:
                worst, path = d, p
        worst += st.get("entry", 0)
        total, parts = worst, [f"{worst} thread ({' > '.join(_demangle(path[:6]))})"]
        for pre in st["preempt"]:
            cands = [f for f in funcs if re.search(pre, f)]
            if not cands:
                continue
            d, p = max(sa.depth(c) for c in cands)
            total += d + st["frame"]
            parts.append(f"+{d + st['frame']} preempting {_demangle([p[0]])[0]}")
        results.append({"name": st["name"], "size": size, "used": total, "roots": roots,
                        "detail": "; ".join(parts)})
    return results, sa


def check_image(image, verbose=True):
    """Prints the image's report; returns a list of violations (empty = within every budget)."""
    chip = CHIPS[image["chip"]]
    elf = image["elf"]
    problems = []
    if not os.path.exists(elf):
        return [f"{image['name']}: no image at {elf} (build the {image['chip']} preset)"]
    sz = sizes(elf, image["chip"])
    flash_len, ram_len = chip["flash"][1], chip["ram"][1]
    fpct, rpct = sz["flash"] / flash_len, sz["ram"] / ram_len
    if fpct > chip["flash_budget"]:
        problems.append(f"flash {sz['flash']} B = {100 * fpct:.1f} % > {100 * chip['flash_budget']:.0f} %")
    if rpct > chip["ram_budget"]:
        problems.append(f"RAM {sz['ram']} B = {100 * rpct:.1f} % > {100 * chip['ram_budget']:.0f} %")
    if not os.path.exists(image["bin"]):
        problems.append(f"no raw image {image['bin']}")
    elif not sz["flash"] <= os.path.getsize(image["bin"]) <= sz["flash"] + 64:
        # The raw image must be exactly flash contents from address 0 (no RAM-sized gap).
        problems.append(f"raw image {os.path.getsize(image['bin'])} B does not match flash use "
                        f"{sz['flash']} B")
    syms = symbols(elf)
    heap = sorted(HEAP_SYMBOLS & set(syms))
    if heap:
        problems.append("heap symbols in the image: " + ", ".join(heap))
    stacks, sa = stack_report(image, syms)
    for st in stacks:
        if not st["roots"]:
            problems.append(f"stack {st['name']}: no root function found")
        if st["size"] == 0:
            problems.append(f"stack {st['name']}: size symbol missing")
        elif st["used"] > st["size"]:
            problems.append(f"stack {st['name']}: worst path {st['used']} B > {st['size']} B")
    if sa.recursion:
        problems.append("recursion (unbounded stack): " + "; ".join(sorted(sa.recursion)))
    if sa.dynamic:
        problems.append("dynamic stack frames (alloca/VLA): " + ", ".join(sorted(sa.dynamic)))
    if verbose:
        print(f"{image['name']} ({chip['label']}): text {sz['text']} B, data {sz['data']} B, "
              f"bss {sz['bss']} B, stack {sz['stack']} B")
        print(f"  flash {sz['flash']} / {flash_len} B = {100 * fpct:.1f} % "
              f"(budget {100 * chip['flash_budget']:.0f} %); RAM {sz['ram']} / {ram_len} B = "
              f"{100 * rpct:.1f} % (budget {100 * chip['ram_budget']:.0f} %)")
        print(f"  heap symbols: {', '.join(heap) if heap else 'none'}")
        for st in stacks:
            print(f"  stack {st['name']}: worst {st['used']} of {st['size']} B: {st['detail']}")
        if sa.unknown:
            print(f"  assumed {UNKNOWN_FUNCTION_BYTES} B for functions without stack records: "
                  + ", ".join(sorted(sa.unknown)))
    return problems


def table_row(image):
    chip = CHIPS[image["chip"]]
    sz = sizes(image["elf"], image["chip"])
    return (f"{image['name']:22s} {image['chip']:8s} {sz['text']:8d} {sz['data']:6d} {sz['bss']:7d} "
            f"{sz['stack']:6d} {sz['flash']:9d} {100 * sz['flash'] / chip['flash'][1]:6.1f}% "
            f"{100 * chip['flash_budget']:4.0f}% {sz['ram']:8d} {100 * sz['ram'] / chip['ram'][1]:6.1f}% "
            f"{100 * chip['ram_budget']:4.0f}%")


TABLE_HEADER = (f"{'image':22s} {'chip':8s} {'text':>8s} {'data':>6s} {'bss':>7s} {'stack':>6s} "
                f"{'flash B':>9s} {'flash':>7s} {'max':>5s} {'RAM B':>8s} {'RAM':>7s} {'max':>5s}")


def images(build_dir):
    out = []
    for path in sorted(glob.glob(os.path.join(build_dir, "images", "*.json"))):
        with open(path) as f:
            out.append(json.load(f))
    return out


def report(preset):
    """Called by `tools/bluefoot build` after a chip build: the size table. Returns 0 (the
    budgets are enforced by the ctest `image.*.budgets`), 1 if no image was built."""
    from . import paths
    imgs = [i for i in images(paths.build_dir(preset)) if os.path.exists(i["elf"])]
    if not imgs:
        print(f"firmware: no images in {paths.build_dir(preset)}/images")
        return 1
    print(f"\nfirmware images ({preset}):")
    print(TABLE_HEADER)
    for img in imgs:
        print(table_row(img))
    for img in imgs:
        problems = check_image(img, verbose=True)
        for p in problems:
            print(f"  OVER BUDGET / CHECK FAILED: {p}")
    return 0


def main(argv):
    if len(argv) != 2 or argv[0] != "check":
        print("usage: firmware_report.py check <image>.json")
        return 2
    with open(argv[1]) as f:
        image = json.load(f)
    problems = check_image(image)
    for p in problems:
        print(f"FAILED: {p}")
    if not problems:
        print("within every budget")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

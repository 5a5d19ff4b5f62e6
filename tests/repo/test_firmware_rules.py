"""The firmware rules that a compiler flag cannot check: no heap containers, no operator new, no
throw in code that runs on the chips (firmware/, exi_protocol/; test files excepted). The chip images
are also checked for heap symbols after linking (tools/bluefoot_cli/heap_check.py)."""
import os
import re
import subprocess

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
FORBIDDEN = re.compile(r"\b(new\s+[A-Za-z_(]|malloc\s*\(|calloc\s*\(|realloc\s*\(|std::vector|"
                       r"std::string|std::map|std::unordered_map|std::list|std::deque|std::function|"
                       r"std::shared_ptr|std::make_unique|throw\b|try\s*\{|dynamic_cast|typeid)")
ROOTS = ["firmware/lib", "firmware/hal", "firmware/ports", "firmware/apps", "exi_protocol"]


def _code_lines(path):
    """Lines of a C/C++ file without comments and string literals (good enough for a lint)."""
    text = open(os.path.join(REPO, path), encoding="utf-8").read()
    text = re.sub(r"/\*.*?\*/", lambda m: "\n" * m.group(0).count("\n"), text, flags=re.S)
    for n, line in enumerate(text.splitlines(), 1):
        line = re.sub(r'"(\\.|[^"\\])*"', '""', line.split("//")[0])
        yield n, line


def _firmware_files():
    out = subprocess.run(["git", "ls-files", *ROOTS], cwd=REPO, capture_output=True, text=True,
                         check=True).stdout.split()
    return [f for f in out if f.endswith((".h", ".hpp", ".c", ".cpp")) and "_test." not in f
            and "/test/" not in f and "/tests/" not in f and "/bench/" not in f
            and "/fuzz/" not in f and "_benchmark." not in f]


def test_firmware_code_has_no_heap_no_exceptions_no_rtti():
    files = _firmware_files()
    assert len(files) > 30, files
    bad = [f"{f}:{n}: {line.strip()}" for f in files for n, line in _code_lines(f)
           if FORBIDDEN.search(line)]
    assert not bad, "firmware code that allocates, throws or uses RTTI:\n" + "\n".join(bad)


def test_the_lint_catches_what_it_should():
    for sample in ["auto* p = new Foo;", "std::vector<int> v;", "throw 1;", "x = malloc (4);"]:
        assert FORBIDDEN.search(sample), sample
    for sample in ["int renew = 0;", "uint8_t buf[8];", "// a new CRC"]:
        assert not FORBIDDEN.search(sample.split("//")[0]), sample

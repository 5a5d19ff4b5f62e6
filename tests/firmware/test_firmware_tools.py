"""tools/bluefoot flash and the on-target result comparison, without a board or QEMU."""
import os
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BLUEFOOT = os.path.join(REPO, "tools", "bluefoot")
sys.path.insert(0, os.path.join(REPO, "tools", "bluefoot_cli"))

import qemu  # noqa: E402

sys.path.insert(0, os.path.join(REPO, "tools", "bluefoot_cli", "tests"))
from elf_images import tiny_image  # noqa: E402


def _flash(*args):
    return subprocess.run([sys.executable, BLUEFOOT, "flash", *args], capture_output=True, text=True)


def test_tm4c_dry_run_prints_the_lm4flash_command_for_the_raw_image(tmp_path):
    elf = tiny_image(tmp_path, "tm4c")
    r = _flash("tm4c", "--dry-run", "--image-file", str(elf))
    assert r.returncode == 0, r.stderr
    assert r.stdout.splitlines()[0] == f"lm4flash -v {tmp_path / 'app.bin'}"


def test_tm4c_openocd_uses_the_ek_board_file_and_the_elf(tmp_path):
    elf = tiny_image(tmp_path, "tm4c")
    r = _flash("tm4c", "--dry-run", "--tool", "openocd", "--image-file", str(elf))
    assert r.returncode == 0, r.stderr
    assert "board/ti_ek-tm4c123gxl.cfg" in r.stdout
    assert f"program {elf} verify reset exit" in r.stdout


def test_missing_image_is_a_clear_error(tmp_path):
    r = _flash("tm4c", "--dry-run", "--image-file", str(tmp_path / "none.elf"))
    assert r.returncode == 1
    assert "image not found" in r.stderr and "tools/bluefoot build firmware" in r.stderr


def test_rm48_uses_dslite_and_refuses_openocd(tmp_path):
    elf = tiny_image(tmp_path, "rm48", "m")
    ccxml = tmp_path / "x.ccxml"
    ccxml.write_text("<configurations/>")
    r = _flash("rm48", "--dry-run", "--image-file", str(elf), "--ccxml", str(ccxml))
    assert r.returncode == 0, r.stderr
    assert f"--mode flash -c {ccxml} -e -f -v" in r.stdout
    r = _flash("rm48", "--dry-run", "--tool", "openocd", "--image-file", str(elf))
    assert r.returncode != 0
    assert "OpenOCD cannot program the RM48" in r.stderr


def test_compare_accepts_float32_rounding_and_rejects_real_differences():
    host = qemu.parse(["VALUE a 0x3f800000", "INT n 7", "RESULT checks=1 failures=0"])
    same = qemu.parse(["VALUE a 0x3f800001", "INT n 7"])  # 1 ulp
    assert qemu.compare(host, same, 1e-5) == []
    off = qemu.parse(["VALUE a 0x3f810000", "INT n 7"])  # 1.0 vs 1.0078
    assert len(qemu.compare(host, off, 1e-5)) == 1
    assert len(qemu.compare(host, qemu.parse(["VALUE a 0x3f800000", "INT n 8"]), 1e-5)) == 1
    assert len(qemu.compare(host, qemu.parse(["INT n 7"]), 1e-5)) == 1  # value missing
    nan = qemu.parse(["VALUE a 0x7fc00000", "INT n 7"])
    assert len(qemu.compare(host, nan, 1e-5)) == 1


def test_check_run_fails_on_failed_expectations_and_on_no_checks(capsys):
    assert qemu.check_run("t", 0, ["RESULT checks=3 failures=0"]) == 0
    assert qemu.check_run("t", 1, ["FAIL x", "RESULT checks=3 failures=1"]) == 1
    assert qemu.check_run("t", 0, ["RESULT checks=0 failures=0"]) == 1
    assert qemu.check_run("t", 134, ["qemu: fatal: Lockup"]) == 1


sys.path.insert(0, os.path.join(REPO, "tools", "bluefoot_cli"))
import firmware_report as fr  # noqa: E402


def _node(stack, calls=(), indirect=False, dynamic=False):
    return {"stack": stack, "dynamic": dynamic, "calls": set(calls), "indirect": indirect}


def test_stack_analysis_follows_direct_and_virtual_calls():
    graph = {"main": _node(16, ["step"]), "step": _node(32, indirect=True),
             "Uart_write": _node(48, ["memcpy"]), "Gpio_write": _node(8)}
    sa = fr.StackAnalysis(graph, {"Uart_write", "Gpio_write"}, {})
    depth, path = sa.depth("main")
    assert depth == 16 + 32 + 48 + fr.UNKNOWN_FUNCTION_BYTES  # memcpy has no record
    assert path[:3] == ["main", "step", "Uart_write"]
    assert sa.unknown == {"memcpy"}


def test_stack_analysis_reports_recursion_and_dynamic_frames():
    graph = {"a": _node(8, ["b"]), "b": _node(8, ["a"]), "c": _node(8, dynamic=True)}
    sa = fr.StackAnalysis(graph, set(), {})
    sa.depth("a")
    sa.depth("c")
    assert sa.recursion and sa.dynamic == {"c"}


def test_weak_aliases_resolve_to_the_function_at_their_address():
    graph = {"Default_Handler": _node(40)}
    sa = fr.StackAnalysis(graph, set(), {"UART3_Handler": "Default_Handler"})
    assert sa.depth("UART3_Handler")[0] == 40


def test_heap_symbol_list_covers_newlib_and_operator_new():
    assert {"malloc", "_sbrk", "_malloc_r", "_Znwj", "free"} <= fr.HEAP_SYMBOLS


def test_budgets_are_the_issue_figures():
    assert fr.CHIPS["tm4c123"]["flash_budget"] == 0.50 and fr.CHIPS["tm4c123"]["ram_budget"] == 0.50
    assert fr.CHIPS["rm48"]["flash_budget"] == 0.25 and fr.CHIPS["rm48"]["ram_budget"] == 0.50
    assert fr.CHIPS["tm4c123"]["flash"][1] == 256 * 1024 and fr.CHIPS["tm4c123"]["ram"][1] == 32 * 1024
    assert fr.CHIPS["rm48"]["flash"][1] == 3 * 1024 * 1024 and fr.CHIPS["rm48"]["ram"][1] == 256 * 1024


def test_heap_check_fails_on_an_elf_that_calls_malloc_and_passes_one_that_does_not(tmp_path):
    # The per-library `*.heap_free` tests and the image budgets use this checker: prove it can fail.
    import subprocess

    checker = os.path.join(REPO, "tools", "bluefoot_cli", "heap_check.py")
    for name, body, want in [("heap", "#include <stdlib.h>\nint main(void){return malloc(8)!=0;}", 1),
                             ("noheap", "int main(void){return 0;}", 0)]:
        src = tmp_path / f"{name}.c"
        src.write_text(body)
        elf = tmp_path / name
        subprocess.run(["gcc", "-O0", str(src), "-o", str(elf)], check=True)
        r = subprocess.run([sys.executable, checker, str(elf)], capture_output=True, text=True)
        assert r.returncode == want, r.stdout


def test_rm48_real_run_needs_a_ccxml_and_never_runs_the_placeholder(tmp_path):
    # A stand-in dslite.sh that records being run: without --ccxml (or with a missing one) the
    # command must refuse before calling it.
    elf = tiny_image(tmp_path, "rm48", "m")
    marker = tmp_path / "ran"
    fake = tmp_path / "bin" / "dslite.sh"
    fake.parent.mkdir()
    fake.write_text(f"#!/bin/sh\ntouch {marker}\n")
    fake.chmod(0o755)
    env = dict(os.environ, PATH=f"{fake.parent}:{os.environ['PATH']}")
    for extra in ([], ["--ccxml", str(tmp_path / "none.ccxml")]):
        r = subprocess.run([sys.executable, BLUEFOOT, "flash", "rm48", "--image-file", str(elf),
                            *extra], capture_output=True, text=True, env=env)
        assert r.returncode == 1 and "ccxml" in r.stderr, r.stderr
        assert not marker.exists()
    ccxml = tmp_path / "probe.ccxml"
    ccxml.write_text("<configurations/>")
    r = subprocess.run([sys.executable, BLUEFOOT, "flash", "rm48", "--image-file", str(elf),
                        "--ccxml", str(ccxml)], capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stderr
    assert marker.exists()


def test_the_size_report_runs_as_part_of_the_cli_package(tmp_path, monkeypatch):
    # `tools/bluefoot build tm4c123` imports firmware_report from the bluefoot_cli package (its
    # relative imports broke once when it moved): with no images it says so and returns 1.
    sys.path.insert(0, os.path.join(REPO, "tools"))
    import importlib

    rep = importlib.import_module("bluefoot_cli.firmware_report")
    paths = importlib.import_module("bluefoot_cli.paths")
    monkeypatch.setattr(paths, "build_dir", lambda preset: str(tmp_path / preset))
    assert rep.report("tm4c123") == 1


# Issue 13: a dry run checks everything but running the tool; the wrong chip's image, a non-ELF,
# a missing --ccxml and a tool that cannot program the chip are errors that say what is wrong.
def test_dry_run_refuses_the_other_chips_image_and_non_elf_files(tmp_path):
    tm4c = tiny_image(tmp_path, "tm4c", "t")
    rm48 = tiny_image(tmp_path, "rm48", "r")
    r = _flash("tm4c", "--dry-run", "--image-file", rm48)
    assert r.returncode == 2 and "image for the RM48" in r.stderr, r.stderr
    r = _flash("tm4c", "--dry-run", "--tool", "openocd", "--image-file", rm48)
    assert r.returncode == 2 and "image for the RM48" in r.stderr, r.stderr
    r = _flash("rm48", "--dry-run", "--image-file", tm4c)
    assert r.returncode == 2 and "image for the TM4C123" in r.stderr, r.stderr
    for junk in ("/etc/passwd", sys.executable):  # not an ELF; an ELF for another machine
        for chip in ("tm4c", "rm48"):
            r = _flash(chip, "--dry-run", "--tool", "openocd" if chip == "tm4c" else "dslite",
                       "--image-file", junk)
            assert r.returncode == 2 and junk in r.stderr, (chip, junk, r.stderr)
    assert _flash("tm4c", "--dry-run", "--image-file", tm4c).returncode == 0


def test_dry_run_refuses_a_missing_ccxml_and_names_the_wrong_tool(tmp_path):
    rm48 = tiny_image(tmp_path, "rm48")
    r = _flash("rm48", "--dry-run", "--image-file", rm48, "--ccxml", str(tmp_path / "no.ccxml"))
    assert r.returncode == 1 and "no.ccxml: no such file" in r.stderr, r.stderr
    r = _flash("rm48", "--dry-run", "--tool", "lm4flash", "--image-file", rm48)
    assert r.returncode == 2 and "lm4flash cannot program the RM48" in r.stderr, r.stderr
    assert "OpenOCD" not in r.stderr
    r = _flash("tm4c", "--dry-run", "--tool", "dslite", "--image-file", rm48)
    assert r.returncode == 2 and "dslite cannot program the TM4C123" in r.stderr, r.stderr
    r = _flash("tm4c", "--dry-run", "--ccxml", str(tmp_path / "app.c"))
    assert r.returncode == 2 and "--ccxml is for the RM48" in r.stderr, r.stderr


def test_empty_path_arguments_are_errors_not_left_out(tmp_path):
    for opt in ("--image-file", "--image", "--ccxml"):
        r = _flash("rm48", "--dry-run", opt, "")
        assert r.returncode == 2 and "empty path" in r.stderr, (opt, r.stderr)

"""Every `tools/bluefoot` command that starts a program stops it, and everything below it, on
SIGTERM, SIGINT and SIGHUP (issue 14): exit 128 + signal within 2 s, one line, no traceback, no
process of the tree left. The real children would take minutes (a build, ctest, a benchmark,
flashing a board), so stand-ins on PATH or in a stand-in build tree take their place; each starts
a grandchild in a session of its own, which only the /proc walk of procs.py reaches. The real
simulator is tested in sim/tests/test_sim_signals.py."""
import os
import signal
import subprocess
import sys
import time

import pytest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import proc_tree as pt  # noqa: E402
from elf_images import tiny_image  # noqa: E402

QEMU_PY = os.path.join(pt.TOOLS, "bluefoot_cli", "qemu.py")


@pytest.fixture(autouse=True)
def _subreaper():
    pt.become_subreaper()
    yield
    pt.kill_leftovers()


@pytest.fixture
def bindir(tmp_path):
    d = tmp_path / "bin"
    d.mkdir()
    return str(d)


def _ok_cmake(bindir, build=pt.SLOW):
    # configure succeeds at once; --build is the slow part
    pt.fake_program(bindir, "cmake", f'case "$1" in --build) {build} ;; *) exit 0 ;; esac\n'
                    .replace("\n", "\n  "))


def _run_and_stop(argv, env, tmp_path, signum, marker="sleep 300"):
    p = pt.start(argv, env=env, tmp=str(tmp_path))
    pt.wait_for_process(marker, timeout_s=30)
    return pt.stop_and_check(p, signum)


@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGINT, signal.SIGHUP])
def test_build_stops_cmake_and_its_tree(tmp_path, bindir, signum):
    _ok_cmake(bindir)
    err = _run_and_stop(pt.bluefoot("build", "host"), pt.env_with_path(bindir), tmp_path, signum)
    assert "tools/bluefoot build: stopped by" in err


def test_test_stops_ctest_and_its_tree(tmp_path, bindir):
    _ok_cmake(bindir, build="exit 0")
    pt.fake_program(bindir, "ctest", pt.SLOW)
    err = _run_and_stop(pt.bluefoot("test", "--preset", "host"), pt.env_with_path(bindir),
                        tmp_path, signal.SIGTERM)
    assert "bluefoot test:" not in open(os.path.join(tmp_path, "stdout")).read()  # no results


def test_bench_stops_the_benchmark_program(tmp_path, bindir):
    _ok_cmake(bindir, build="exit 0")
    root = tmp_path / "build"
    exe_dir = root / "host" / "firmware" / "lib" / "kinematics"
    exe_dir.mkdir(parents=True)
    pt.fake_program(str(exe_dir), "bluefoot_kinematics_benchmark", pt.SLOW)
    env = pt.env_with_path(bindir, BLUEFOOT_BUILD_ROOT=str(root))
    _run_and_stop(pt.bluefoot("bench", "kinematics"), env, tmp_path, signal.SIGINT)


def test_upper_stops_the_upper_brain_program(tmp_path, bindir):
    _ok_cmake(bindir, build="exit 0")
    root = tmp_path / "build"
    (root / "host" / "upper_brain").mkdir(parents=True)
    (root / "host" / "build.ninja").write_text("")
    pt.fake_program(str(root / "host" / "upper_brain"), "bluefoot_upper", pt.SLOW)
    env = pt.env_with_path(bindir, BLUEFOOT_BUILD_ROOT=str(root))
    _run_and_stop(pt.bluefoot("upper", "--sil", "--duration", "100"), env, tmp_path,
                  signal.SIGTERM)


def test_flash_kills_a_tool_that_ignores_the_signal(tmp_path, bindir):
    # lm4flash stand-in ignoring SIGTERM: the SIGKILL after the grace time must end it.
    pt.fake_program(bindir, "lm4flash", pt.STUBBORN)
    elf = tiny_image(str(tmp_path), "tm4c")
    _run_and_stop(pt.bluefoot("flash", "tm4c", "--image-file", elf), pt.env_with_path(bindir),
                  tmp_path, signal.SIGTERM)


def test_qemu_runner_script_stops_qemu(tmp_path, bindir):
    pt.fake_program(bindir, "qemu-system-arm", pt.SLOW)
    elf = tmp_path / "t.elf"
    elf.write_bytes(b"\x7fELF")
    err = _run_and_stop([sys.executable, QEMU_PY, "run", "--machine", "m4", str(elf)],
                        pt.env_with_path(bindir), tmp_path, signal.SIGTERM)
    assert "qemu.py: stopped by SIGTERM" in err


@pytest.mark.parametrize("command,tool", [
    (["kin", "fk", "--leg", "1", "--q", "0", "0", "0", "0"], "kinematics_cli/bluefoot_kin_tool"),
    (["model", "json"], "kinematics_cli/bluefoot_kin_tool"),
    (["cpg", "--gait", "trot"], "cpg_cli/bluefoot_cpg_tool"),
    (["ekf", "--csv", "in.csv", "--out", "out.csv"], "attitude_cli/bluefoot_attitude_tool")])
def test_kin_model_cpg_and_ekf_stop_their_host_tool(tmp_path, command, tool):
    build = tmp_path / "build"
    folder, name = tool.split("/")
    (build / "tools" / folder).mkdir(parents=True)
    pt.fake_program(str(build / "tools" / folder), name, pt.SLOW)
    env = dict(os.environ, BLUEFOOT_BUILD_DIR=str(build))
    _run_and_stop(pt.bluefoot(*command), env, tmp_path, signal.SIGHUP)


def test_setup_stops_the_package_queries(tmp_path, bindir):
    pt.fake_program(bindir, "dpkg-query", pt.SLOW)
    for never in ("apt-get", "sudo"):  # must not be reached; fail if they are
        pt.fake_program(bindir, never, "exit 1\n")
    _run_and_stop(pt.bluefoot("setup"), pt.env_with_path(bindir), tmp_path, signal.SIGTERM)


def test_a_second_signal_kills_at_once(tmp_path, bindir):
    pt.fake_program(bindir, "lm4flash", pt.STUBBORN)
    elf = tiny_image(str(tmp_path), "tm4c")
    p = pt.start(pt.bluefoot("flash", "tm4c", "--image-file", elf), env=pt.env_with_path(bindir),
                 tmp=str(tmp_path))
    pt.wait_for_process("sleep 300")
    os.kill(p.pid, signal.SIGINT)
    time.sleep(0.1)
    # Gone before the 1 s grace time; the first signal is the one reported.
    pt.stop_and_check(p, signal.SIGTERM, within_s=0.9, first=signal.SIGINT)


def test_procs_run_kills_the_tree_on_timeout(tmp_path, bindir):
    prog = pt.fake_program(bindir, "slow", pt.SLOW)
    t0 = time.monotonic()
    with pytest.raises(subprocess.TimeoutExpired):
        pt.procs.run([prog], timeout=0.5)
    assert time.monotonic() - t0 < 1.5
    pt.wait_for(lambda: not pt.live_tree(), 1.0, "the timed-out tree to end")

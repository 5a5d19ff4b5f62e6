"""Helpers of the stop-signal tests (issue 14): start a command, signal it, check its whole process
tree is gone.

The test process makes itself a child subreaper (prctl PR_SET_CHILD_SUBREAPER), so that every
process the command started, even one whose parent died or that made its own process group or
session, stays a descendant of the test: "no process of its tree remains" is then "the test has
no live descendant".
"""
import ctypes
import os
import signal
import stat
import subprocess
import sys
import textwrap
import time

TOOLS = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
REPO = os.path.dirname(TOOLS)
BLUEFOOT = os.path.join(TOOLS, "bluefoot")
sys.path.insert(0, TOOLS)

from bluefoot_cli import procs  # noqa: E402

_PR_SET_CHILD_SUBREAPER = 36


def become_subreaper():
    assert ctypes.CDLL(None, use_errno=True).prctl(_PR_SET_CHILD_SUBREAPER, 1, 0, 0, 0) == 0


def kill_leftovers():
    """SIGKILL whatever a failed test left running (so one failure does not leak processes)."""
    for pid in live_tree():
        try:
            os.kill(pid, signal.SIGKILL)
        except OSError:
            pass
    time.sleep(0.05)
    _reap_orphans()


def _cmdline(pid):
    try:
        with open(f"/proc/{pid}/cmdline", "rb") as f:
            return f.read().replace(b"\0", b" ").decode(errors="replace").strip()
    except OSError:
        return "?"


def live_tree():
    """{pid: command line} of every live (not zombie) descendant of this process."""
    _reap_orphans()
    return {pid: _cmdline(pid) for pid in procs.descendants(os.getpid())}


def _reap_orphans():
    # Orphans re-parented to us that ended: reap them (only those; never a Popen of the test).
    me = os.getpid()
    for name in os.listdir("/proc"):
        if not name.isdigit():
            continue
        try:
            with open(f"/proc/{name}/stat", "rb") as f:
                st = f.read()
        except OSError:
            continue
        fields = st[st.rfind(b")") + 2:].split()
        if fields[0] == b"Z" and int(fields[1]) == me and int(name) not in _ours:
            try:
                os.waitpid(int(name), os.WNOHANG)
            except ChildProcessError:
                pass


_ours = set()


def start(argv, env=None, cwd=REPO, tmp=None):
    """Starts `argv` (stdout, stderr to files in `tmp`); returns the Popen."""
    out = open(os.path.join(tmp, "stdout"), "wb")
    err = open(os.path.join(tmp, "stderr"), "wb")
    p = subprocess.Popen(argv, stdout=out, stderr=err, stdin=subprocess.DEVNULL, env=env, cwd=cwd)
    _ours.add(p.pid)
    p.out_path, p.err_path = out.name, err.name
    return p


def bluefoot(*args):
    """argv of `tools/bluefoot ARGS` under this (the venv's) interpreter: no set-up re-exec."""
    return [sys.executable, BLUEFOOT, *args]


def wait_for(pred, timeout_s, what):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        v = pred()
        if v:
            return v
        time.sleep(0.02)
    raise AssertionError(f"timed out after {timeout_s} s waiting for {what}")


def wait_for_process(word, timeout_s=60):
    """Waits until a descendant's command line contains `word`."""
    return wait_for(lambda: [c for c in live_tree().values() if word in c], timeout_s,
                    f"a process '{word}'; tree: {live_tree()}")


def stop_and_check(p, signum, expect_line=True, within_s=2.0, first=None):
    """Sends `signum` to `p`; asserts exit 128+signum (or 128+`first`, a signal sent before)
    within `within_s`, one stop line on stderr and no traceback, and that no process of its tree
    is alive `within_s` after the signal."""
    reported = first or signum
    t0 = time.monotonic()
    os.kill(p.pid, signum)
    try:
        rc = p.wait(within_s + 1.0)
    except subprocess.TimeoutExpired:
        p.kill()
        p.wait()
        raise AssertionError(f"still running {within_s + 1.0} s after {signum}: {live_tree()}")
    took = time.monotonic() - t0
    left = {}
    while time.monotonic() - t0 < within_s:
        left = live_tree()
        if not left:
            break
        time.sleep(0.05)
    err = open(p.err_path, errors="replace").read()
    assert not left, f"left running {within_s} s after the signal: {left}"
    assert rc == 128 + reported, (rc, err)
    assert took < within_s, f"exit took {took:.2f} s"
    assert "Traceback" not in err, err
    if expect_line:
        name = signal.Signals(reported).name
        lines = [ln for ln in err.splitlines() if "stopped by" in ln]
        assert len(lines) == 1 and name in lines[0], err
    return err


def fake_program(bindir, name, body):
    """Writes an executable sh script `bindir/name` (a stand-in for a slow real program)."""
    os.makedirs(bindir, exist_ok=True)
    path = os.path.join(bindir, name)
    with open(path, "w") as f:
        f.write("#!/bin/sh\n" + textwrap.dedent(body))
    os.chmod(path, os.stat(path).st_mode | stat.S_IXUSR | stat.S_IXGRP | stat.S_IXOTH)
    return path


# A slow stand-in that also starts a grandchild in a session of its own (so only the /proc walk,
# not the process group, reaches it), the case of a child that daemonises part of its work.
SLOW = """
setsid sleep 300 &
sleep 300 &
wait
"""
# One that ignores SIGTERM, SIGINT and SIGHUP: only the SIGKILL after the grace time ends it.
STUBBORN = """
trap '' TERM INT HUP
sleep 300 &
wait
wait
"""


def env_with_path(bindir, **extra):
    env = dict(os.environ, PATH=bindir + os.pathsep + os.environ.get("PATH", ""))
    env.update(extra)
    return env

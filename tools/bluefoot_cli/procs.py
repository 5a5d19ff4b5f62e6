"""Starting other programs so that stopping a command stops everything it started (issue 14).

Every `tools/bluefoot` command (and tools/bluefoot_cli/qemu.py run as a script) starts its
children through popen() / run() here. Each child runs in its own process group (unless the
command is in a terminal's foreground: see popen()) with the parent-death signal set (SIGHUP on
Linux), so nothing it started outlives it. install() makes
SIGTERM, SIGINT and SIGHUP to the command:
  1. forward the same signal to every process of every child's tree (its process group and every
     descendant found in /proc, so also grandchildren that made their own group);
  2. SIGKILL what is still alive GRACE_S later;
  3. raise Interrupted(signum) in the command, unless it is inside `with deferred():` (the
     simulator: the child stops at its next step, writes its interrupted summary, and the command
     reads it and then raises Interrupted itself with raise_if_stopped()).
main.py turns Interrupted into one line on stderr and exit status 128 + signal; `finally` blocks
remove temporary files on the way out. A second signal SIGKILLs the children at once.
"""
import contextlib
import ctypes
import itertools
import os
import signal
import subprocess
import sys
import threading
import time

SIGNALS = (signal.SIGTERM, signal.SIGINT, signal.SIGHUP)
GRACE_S = 1.0  # from the forwarded signal to SIGKILL
_PR_SET_PDEATHSIG = 1
try:  # loaded here, not between fork and exec
    _libc = ctypes.CDLL(None, use_errno=True)
except OSError:
    _libc = None

_children = {}  # pid -> Popen, the processes this command started and has not reaped
_groups = {}  # pid -> whether that child leads a process group of its own
_tree = {}  # pid -> start time (/proc/PID/stat field 22), every descendant seen at the signal
_state = {"signum": None, "defer": 0, "installed": False}
# Reentrant: a signal handler runs in the main thread, maybe while the main thread holds it.
_lock = threading.RLock()
_signals_seen = itertools.count()


class Interrupted(BaseException):
    """The command was stopped by `signum`; `detail` says where (shown after the one line). A
    BaseException, as KeyboardInterrupt, so that no `except Exception` swallows it."""

    def __init__(self, signum, detail=""):
        super().__init__(signum, detail)
        self.signum = signum
        self.detail = detail

    def line(self, command):
        what = f"tools/bluefoot {command}" if command else os.path.basename(sys.argv[0])
        tail = f"; {self.detail}" if self.detail else ""
        return f"{what}: stopped by {signal_name(self.signum)}{tail}"

    @property
    def exit_code(self):
        return 128 + self.signum


def signal_name(signum):
    return signal.Signals(signum).name


def stop_signal():
    """The signal that stopped this command, or None."""
    return _state["signum"]


def raise_if_stopped(detail=""):
    if _state["signum"] is not None:
        raise Interrupted(_state["signum"], detail)


def install():
    """Handles SIGTERM, SIGINT and SIGHUP as described above (idempotent)."""
    if _state["installed"] or threading.current_thread() is not threading.main_thread():
        return
    for s in SIGNALS:
        signal.signal(s, _on_signal)
    _state["installed"] = True


@contextlib.contextmanager
def deferred():
    """Inside: a signal is forwarded but not raised, so the command can collect what its child
    wrote when it stopped. Call raise_if_stopped() after."""
    _state["defer"] += 1
    try:
        yield
    finally:
        _state["defer"] -= 1


def _on_signal(signum, _frame):
    # next() is one call, so atomic even against a second signal's handler nested in this one.
    first = next(_signals_seen) == 0
    if first:
        _state["signum"] = signum
        _signal_trees(signum)
        threading.Thread(target=_kill_after, args=(GRACE_S,), daemon=True).start()
        if _state["defer"] == 0:
            raise Interrupted(signum)
    else:
        _signal_trees(signal.SIGKILL)


def _start_time(pid):
    """(start time, parent pid) of a live process, None if it is gone or a zombie."""
    try:
        with open(f"/proc/{pid}/stat", "rb") as f:
            stat = f.read()
    except OSError:
        return None
    # The command name (field 2) may hold spaces and parentheses: split after its last ')'.
    fields = stat[stat.rfind(b")") + 2:].split()
    if fields[0] in (b"Z", b"X"):  # ended, only not yet reaped
        return None
    return int(fields[19]), int(fields[1])  # (start time, parent pid)


def descendants(root):
    """{pid: start time} of every process below `root` (from /proc)."""
    parent = {}
    for name in os.listdir("/proc"):
        if name.isdigit():
            st = _start_time(int(name))
            if st is not None:
                parent[int(name)] = st
    out, todo = {}, [root]
    while todo:
        p = todo.pop()
        for pid, (start, ppid) in parent.items():
            if ppid == p and pid not in out:
                out[pid] = start
                todo.append(pid)
    return out


def _signal_trees(signum):
    found = descendants(os.getpid())
    with _lock:
        for pid, start in found.items():
            _tree.setdefault(pid, start)
        groups = [pid for pid in _children if _groups.get(pid)]
        tree = dict(_tree)
    for pid in groups:
        with contextlib.suppress(OSError):
            os.killpg(pid, signum)
    for pid, start in tree.items():
        st = _start_time(pid)
        if st is not None and st[0] == start:  # the same process, not a reused pid
            with contextlib.suppress(OSError):
                os.kill(pid, signum)


def _kill_after(delay_s):
    time.sleep(delay_s)
    _signal_trees(signal.SIGKILL)


def _child_setup():
    # In the child between fork and exec: start with no blocked signal, and be told (SIGHUP) if
    # this command dies without a chance to forward a signal (SIGKILL).
    signal.pthread_sigmask(signal.SIG_SETMASK, [])
    if _libc is not None:
        _libc.prctl(_PR_SET_PDEATHSIG, int(signal.SIGHUP), 0, 0, 0)


def _in_terminal_foreground():
    try:
        return os.isatty(0) and os.tcgetpgrp(0) == os.getpgrp()
    except OSError:
        return False


def popen(cmd, **kw):
    """subprocess.Popen known to the signal handlers, in a process group of its own, except when
    this command runs in the foreground of a terminal: there the child stays in the terminal's
    foreground group, so that Ctrl-C reaches it as usual and a password prompt (sudo apt-get in
    `setup`) can read the terminal instead of being stopped by SIGTTIN."""
    if _state["signum"] is not None:
        raise Interrupted(_state["signum"])
    if not _in_terminal_foreground():
        kw.setdefault("process_group", 0)
    # Blocked while the child is made and registered, so a signal in between reaches it too.
    old = signal.pthread_sigmask(signal.SIG_BLOCK, SIGNALS)
    try:
        proc = subprocess.Popen(cmd, preexec_fn=_child_setup, **kw)
        with _lock:
            _children[proc.pid] = proc
            _groups[proc.pid] = kw.get("process_group") == 0
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, old)
    return proc


def wait(proc, input=None, timeout=None):
    """(stdout, stderr) of `proc` once it ended; on timeout its tree is killed and
    subprocess.TimeoutExpired raised."""
    try:
        out, err = proc.communicate(input, timeout=timeout)
    except subprocess.TimeoutExpired:
        kill_tree(proc)
        proc.communicate()
        raise
    finally:
        if proc.returncode is not None:
            with _lock:
                _children.pop(proc.pid, None)
    return out, err


def run(cmd, input=None, timeout=None, capture_output=False, check=False, **kw):
    """subprocess.run() through popen(): same arguments and result."""
    if capture_output:
        kw["stdout"] = kw["stderr"] = subprocess.PIPE
    if input is not None:
        kw["stdin"] = subprocess.PIPE
    proc = popen(cmd, **kw)
    try:
        out, err = wait(proc, input, timeout)
    except Interrupted:
        finish()
        raise
    r = subprocess.CompletedProcess(proc.args, proc.returncode, out, err)
    if check:
        r.check_returncode()
    return r


def kill_tree(proc):
    """SIGKILL `proc`, its process group (if it leads one) and its descendants."""
    tree = descendants(proc.pid)
    with contextlib.suppress(OSError):
        if _groups.get(proc.pid):
            os.killpg(proc.pid, signal.SIGKILL)
        else:
            os.kill(proc.pid, signal.SIGKILL)
    for pid in tree:
        with contextlib.suppress(OSError):
            os.kill(pid, signal.SIGKILL)


def finish(timeout_s=GRACE_S + 0.5):
    """After a signal: wait until every child ended (SIGKILL at the deadline) and reap them."""
    deadline = time.monotonic() + timeout_s
    with _lock:
        procs = list(_children.values())
    for proc in procs:
        left = deadline - time.monotonic()
        try:
            proc.wait(max(left, 0.01))
        except subprocess.TimeoutExpired:
            kill_tree(proc)
            proc.wait()
        with _lock:
            _children.pop(proc.pid, None)
    # Descendants that another process group or a dead parent left behind.
    if _state["signum"] is not None:
        while time.monotonic() < deadline and _alive_tree():
            time.sleep(0.02)
        _signal_trees(signal.SIGKILL)


def _alive_tree():
    with _lock:
        tree = dict(_tree)
    for pid, start in tree.items():
        st = _start_time(pid)
        if st is not None and st[0] == start:
            return True
    return False

"""Runs the C++ simulator (build/host/sim/bluefoot_sim) and collects its summary."""
import hashlib
import json
import os
import re
import subprocess
import sys

from .. import cmake_build, paths, procs

SCENARIOS = os.path.join(paths.REPO, "sim", "scenarios")
DEFAULT_SCENARIO = "trot_flat"


def exe_path(scenario_file=None):
    """bluefoot_sim, or bluefoot_nav_sim (the upper brain in the loop) for a scenario with a goal."""
    if scenario_file and needs_upper_brain(scenario_file):
        return os.path.join(paths.build_dir("host"), "upper_brain", "bluefoot_nav_sim")
    return os.path.join(paths.build_dir("host"), "sim", "bluefoot_sim")


def needs_upper_brain(scenario_file):
    """True for a scenario with a top-level `goal:` key (the nav_* family, docs/simulator.md)."""
    try:
        with open(scenario_file, encoding="utf-8", errors="replace") as f:
            text = f.read(1 << 20)
    except OSError:
        return False
    return re.search(r'^(goal|"goal")\s*:', text, re.M) is not None


def lcmtypes_python_path():
    return os.path.join(paths.build_dir("host"), "sim", "lcmtypes", "gen", "python")


def ensure_built(quiet=True):
    """Configures the host preset if needed and builds the simulator; returns an error or None."""
    try:
        cmake_build.build("host", ["bluefoot_sim", "bluefoot_nav_sim", "bluefoot_lcmtypes_gen"],
                          quiet=quiet)
    except cmake_build.BuildError as e:
        return str(e)
    if not os.path.exists(exe_path()):
        return f"building the simulator did not make {exe_path()}"
    return None


def resolve_scenario(name_or_file):
    """A scenario name (sim/scenarios/NAME.yaml) or a file path; raises ValueError if neither."""
    if name_or_file is None:
        name_or_file = DEFAULT_SCENARIO
    if os.path.isfile(name_or_file):
        return os.path.abspath(name_or_file)
    for ext in (".yaml", ".yml", ".json"):
        p = os.path.join(SCENARIOS, name_or_file + ext)
        if os.path.isfile(p):
            return p
    known = sorted(os.path.splitext(f)[0] for f in os.listdir(SCENARIOS)
                   if f.endswith((".yaml", ".yml", ".json")))
    raise ValueError(f"no scenario '{name_or_file}': neither a file nor one of {', '.join(known)}")


# A private network namespace for a multi-process run (docs/simulator.md): nothing but lo, up,
# with the LCM multicast group routed to it, so the lockstep's UDP never leaves the process tree.
NETNS_SETUP = ("ip link set lo up && ip link set lo multicast on && "
               "ip route add 239.255.76.67/32 dev lo && exec \"$0\" \"$@\"")


def netns_available():
    """True if this machine lets us make a network namespace (unshare -n)."""
    try:
        return subprocess.run(["unshare", "-n", "true"], capture_output=True).returncode == 0
    except OSError:
        return False


def in_private_netns(cmd):
    """`cmd` started inside a new network namespace set up by NETNS_SETUP (same pid: exec)."""
    return ["unshare", "-n", "sh", "-c", NETNS_SETUP] + list(cmd)


def sha256_file(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def run_sim(scenario_file, log_path, extra_args=(), progress=None, pass_fds=(),
            multiprocess=False):
    """Runs one simulation; returns (returncode, summary dict or None, stderr text).

    progress(t, total) is called for each progress line when given. A run stopped by a signal
    (issue 14) returns its exit code (128 + signal) with the summary the simulator wrote, which
    has "interrupted": true. Call it inside procs.deferred() to get that summary back.
    """
    cmd = [exe_path(scenario_file), "--scenario", scenario_file, "--json"]
    if log_path:
        cmd += ["--log", log_path]
    if progress is not None:
        cmd.append("--progress")
    cmd += list(extra_args)
    if multiprocess:
        cmd = in_private_netns(cmd + ["--multiprocess"])
    # errors="replace": a scenario file of binary junk is echoed in the error message.
    proc = procs.popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                       errors="replace", pass_fds=pass_fds)
    err_lines = []
    for line in proc.stderr:
        if line.startswith("progress ") and progress is not None:
            parts = line.split()
            try:
                progress(float(parts[1]), float(parts[2]))
            except (IndexError, ValueError):
                err_lines.append(line)
        else:
            err_lines.append(in_our_terms(line))
    out, _ = procs.wait(proc)
    rc = proc.returncode
    summary = None
    try:
        summary = json.loads(out.strip().splitlines()[-1])
    except (ValueError, IndexError):
        if rc == 0:
            err_lines.append("sim: the simulator printed no summary\n")
            rc = 1
    if rc != 0 and not (isinstance(summary, dict) and summary.get("interrupted")):
        summary = None
    if summary is not None and log_path and os.path.exists(log_path):
        summary["log_sha256"] = sha256_file(log_path)
    return rc, summary, "".join(line for line in err_lines if line)


def in_our_terms(line):
    """A line of the simulator's stderr as `tools/bluefoot sim` reports it: its usage line (which
    lists the binary's private options) dropped, its name replaced by the command's (issue 13)."""
    if line.startswith("usage: bluefoot_sim"):
        return ""
    if line.startswith("bluefoot_sim: "):
        line = "sim: " + line[len("bluefoot_sim: "):]
    return line


def progress_printer(stream=sys.stderr):
    """A one-line progress bar for terminals (None when `stream` is not a terminal)."""
    if not stream.isatty():
        return None

    def show(t, total):
        frac = 0.0 if total <= 0 else min(1.0, t / total)
        bar = "#" * int(30 * frac)
        stream.write(f"\rsim: [{bar:30s}] {t:7.1f} / {total:.1f} s")
        if frac >= 1.0:
            stream.write("\n")
        stream.flush()

    return show

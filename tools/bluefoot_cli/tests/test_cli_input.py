"""Command-line input of `tools/bluefoot` (issue 13): an empty path is an error, not "not given";
`exi decode -` reads stdin; benchmark times must be finite and positive; errors of the inner
simulator are reported in the command's terms, never with the binary's private usage line."""
import json
import os
import subprocess
import sys

import pytest

TOOLS = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
REPO = os.path.dirname(TOOLS)
BLUEFOOT = os.path.join(TOOLS, "bluefoot")


def bluefoot(*args, stdin=None):
    return subprocess.run([sys.executable, BLUEFOOT, *args], capture_output=True, text=True,
                          input=stdin, cwd=REPO)


@pytest.mark.parametrize("args", [["sim", "--out", ""], ["sim", "--scenario", ""],
                                  ["model", "urdf", "--out", ""], ["exi", "decode", ""],
                                  ["upper", "--sil", "--out", ""],
                                  ["ekf", "--csv", "", "--out", "x.csv"],
                                  ["flash", "tm4c", "--dry-run", "--image-file", ""]])
def test_an_empty_path_is_an_error(args):
    r = bluefoot(*args)
    assert r.returncode == 2 and "empty path" in r.stderr, (args, r.stderr)
    assert r.stdout == ""


def test_exi_decode_dash_reads_stdin():
    frame = bluefoot("exi", "encode", "Tm4cToGs", "--seq", "3", "--feedback_toggles", "15")
    assert frame.returncode == 0, frame.stderr
    dash = bluefoot("exi", "decode", "--hex", "-", stdin=frame.stdout)
    plain = bluefoot("exi", "decode", "--hex", stdin=frame.stdout)
    assert dash.returncode == 0, dash.stderr
    assert dash.stdout == plain.stdout
    assert json.loads(dash.stdout.splitlines()[0])["seq"] == 3
    assert json.loads(dash.stdout.splitlines()[-1])["counters"]["delivered"] == 1


@pytest.mark.parametrize("bench", ["kinematics", "sim", "upper"])
@pytest.mark.parametrize("value", ["nan", "inf", "-1", "0"])
def test_benchmark_min_time_must_be_finite_and_positive(bench, value):
    r = bluefoot("bench", bench, "--min-time", value)
    assert r.returncode == 2 and "--min-time" in r.stderr, r.stderr


def test_errors_of_the_simulator_binary_are_in_the_commands_terms():
    for args, what in ((["--iterations", "0"], "--iterations"), (["--speed", "nan"], "--speed")):
        r = bluefoot("sim", "--duration", "1", *args)
        assert r.returncode == 2, r.stderr
        assert f"sim: {what}" in r.stderr, r.stderr
        for private in ("usage: bluefoot_sim", "--no-sensors", "--log", "bluefoot_sim:"):
            assert private not in r.stderr, r.stderr

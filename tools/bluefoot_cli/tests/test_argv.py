"""The command line's own rules: negative numbers in any notation are values (through argparse's
public behaviour only), and one build helper configures and builds for every command."""
import argparse
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(os.path.dirname(HERE)))

from bluefoot_cli import argv  # noqa: E402

CLI = os.path.dirname(HERE)


def _parser():
    p = argparse.ArgumentParser()
    p.add_argument("--x", type=float)
    p.add_argument("--n", type=lambda t: int(t, 0))
    p.add_argument("--v", type=float, nargs=3)
    p.add_argument("--text")
    p.add_argument("rest", nargs=argparse.REMAINDER)
    return p


def test_negative_numbers_in_every_notation_are_values():
    a = argv.parse_args(_parser(), ["--x", "-1e-3", "--n", "-0x10", "--v", "-inf", "-.5", "-7",
                                    "--text", "-1,-2.5e-3,-3"])
    assert a.x == -1e-3 and a.n == -16 and a.v[0] == float("-inf") and a.v[1:] == [-0.5, -7.0]
    assert a.text == "-1,-2.5e-3,-3"  # text keeps exactly what was typed
    a = argv.parse_args(_parser(), ["--x", "-INF"])
    assert a.x == float("-inf")


def test_what_is_not_a_number_is_still_an_option():
    p = _parser()
    assert argv.protect(["--x", "-e5", "-inf", "-1e"]) == ["--x", "-e5", " -inf", "-1e"]
    try:
        argv.parse_args(p, ["--x", "-y"])
    except SystemExit as e:
        assert e.code == 2
    else:
        raise AssertionError("-y taken as a value")


def test_remainder_values_come_back_unmarked():
    # As `exi encode TYPE --FIELD VALUE ...`: the rest is parsed again by a second parser.
    outer = argparse.ArgumentParser()
    outer.add_argument("type")
    outer.add_argument("rest", nargs=argparse.REMAINDER)
    a = argv.parse_args(outer, ["T", "--f", "-2e-1", "-inf"])
    assert a.rest == ["--f", "-2e-1", "-inf"]
    inner = argparse.ArgumentParser()
    inner.add_argument("--f", type=float, nargs=2)
    assert argv.parse_args(inner, a.rest).f == [-0.2, float("-inf")]


def _sources():
    for root, _, files in os.walk(CLI):
        for f in files:
            if f.endswith(".py") and "tests" not in root:
                p = os.path.join(root, f)
                yield p, open(p, encoding="utf-8").read()


def test_no_private_argparse_attribute_is_used():
    private = re.compile(r"\._(negative_number_matcher|actions|SubParsersAction|option_string_"
                         r"actions|registries|get_\w+)\b")
    bad = [p for p, text in _sources() if private.search(text)]
    assert not bad, bad


def test_one_build_helper_configures_and_builds():
    # Every `cmake --preset` / `cmake --build` of the tools is in cmake_build.py.
    bad = [p for p, text in _sources()
           if re.search(r'"cmake",\s*"--(preset|build)"', text) and not p.endswith("cmake_build.py")]
    assert not bad, bad

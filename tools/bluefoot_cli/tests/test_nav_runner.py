"""`tools/bluefoot sim` runs a scenario with a goal (the nav_* family) with the upper brain in the
loop (bluefoot_nav_sim), every other scenario with bluefoot_sim."""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(os.path.dirname(HERE)))

from bluefoot_cli.simtools import runner  # noqa: E402


def test_a_goal_picks_the_nav_binary(tmp_path):
    assert runner.exe_path(runner.resolve_scenario("nav_random")).endswith("bluefoot_nav_sim")
    assert runner.exe_path(runner.resolve_scenario("trot_flat")).endswith(
        os.path.join("sim", "bluefoot_sim"))
    f = tmp_path / "s.yaml"
    f.write_text("name: x\n# goal: not a key in a comment\nterrain: {type: flat}\n")
    assert not runner.needs_upper_brain(str(f))
    f.write_text("name: x\ngoal: {position_m: [1, 0]}\n")
    assert runner.needs_upper_brain(str(f))
    assert not runner.needs_upper_brain(str(tmp_path / "missing.yaml"))

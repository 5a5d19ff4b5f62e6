"""`tools/bluefoot bench sim --update-doc` rewrites only the measurements block of
docs/simulator.md, and the page has that block."""
import os
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(os.path.dirname(HERE)))

from bluefoot_cli.bench import sim  # noqa: E402


def test_the_block_is_replaced_and_nothing_else():
    text = f"# t\n\ndesign\n\n## Measurements\n{sim.BEGIN}\nold 1\nold 2\n{sim.END}\n\nnotes\n"
    out = sim.replace_block(text, ["row a", "row b"], "2026-01-02")
    assert out.startswith("# t\n\ndesign\n\n## Measurements\n" + sim.BEGIN)
    assert "old 1" not in out and "row a\nrow b\n```\n" + sim.END in out
    assert "Measured 2026-01-02" in out and out.endswith(sim.END + "\n\nnotes\n")
    assert sim.replace_block(out, ["row c"], "2026-01-03").count(sim.BEGIN) == 1


def test_a_page_without_the_block_is_an_error():
    with pytest.raises(ValueError):
        sim.replace_block("# no block\n", ["x"], "2026-01-02")


def test_simulator_md_has_the_measurements_block():
    with open(sim.DOC, encoding="utf-8") as f:
        text = f.read()
    assert text.count(sim.BEGIN) == 1 and text.count(sim.END) == 1
    assert text.index("## Measurements") < text.index(sim.BEGIN)

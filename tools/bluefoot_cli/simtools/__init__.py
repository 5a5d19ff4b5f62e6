"""Helpers of `tools/bluefoot sim` and `bench sim`: find/build the simulator, run it, read its log."""

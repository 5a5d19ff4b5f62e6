"""Benchmarks behind `tools/bluefoot bench` (one module each)."""

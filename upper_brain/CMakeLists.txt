# upper_brain: see docs/architecture.md

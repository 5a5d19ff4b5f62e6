# The ODE simulator and the software-in-the-loop harness: see docs/simulator.md (not started yet).

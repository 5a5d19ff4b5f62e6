# The EXI inter-processor packet protocol: see docs/protocol.md (not started yet).

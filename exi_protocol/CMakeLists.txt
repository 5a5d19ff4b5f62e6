# exi_protocol: see docs/architecture.md

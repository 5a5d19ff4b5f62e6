"""Command-line front end of the BlueFoot repository (tools/bluefoot)."""

"""Makes the EXI Python package (exi_protocol/python/bluefoot_exi) importable for the tools."""
import os
import sys

from . import paths

EXI_PYTHON = os.path.join(paths.REPO, "exi_protocol", "python")
if EXI_PYTHON not in sys.path:
    sys.path.insert(0, EXI_PYTHON)

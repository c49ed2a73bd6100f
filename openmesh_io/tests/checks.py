# SPDX-License-Identifier: BSD-3-Clause
"""What the OpenMesh module's scripted tests share: the project's check
tally (tests/checking.py) and a subprocess runner."""
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tests"))
from checking import Checks  # noqa: E402,F401  (re-exported)


def run(cmd, preload=None):
    """Run cmd (a list); LD_PRELOAD is exactly preload (unset when None)."""
    env = dict(os.environ)
    env.pop("LD_PRELOAD", None)
    if preload:
        env["LD_PRELOAD"] = preload
    # errors="replace": mconvert prints a latin-1 "µs"
    return subprocess.run(cmd, env=env, capture_output=True, text=True, errors="replace")

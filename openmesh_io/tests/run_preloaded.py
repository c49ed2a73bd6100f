# SPDX-License-Identifier: BSD-3-Clause
"""The OpenMesh module's scripted tests run their programs with LD_PRELOAD
set exactly as they ask (the module preloaded into mconvert, or nothing)."""
import os
import subprocess


def run(cmd, preload=None):
    """Run cmd (a list); LD_PRELOAD is exactly preload (unset when None)."""
    env = dict(os.environ)
    env.pop("LD_PRELOAD", None)
    if preload:
        env["LD_PRELOAD"] = preload
    # errors="replace": mconvert prints a latin-1 "µs"
    return subprocess.run(cmd, env=env, capture_output=True, text=True, errors="replace")

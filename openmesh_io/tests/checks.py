# SPDX-License-Identifier: BSD-3-Clause
"""What the OpenMesh module's scripted tests share: a check tally and a
subprocess runner."""
import os
import subprocess


class Checks:
    def __init__(self):
        self.failures = 0
        self.count = 0

    def __call__(self, cond, what):
        self.count += 1
        if not cond:
            self.failures += 1
            print("FAIL:", what)
        return cond

    def finish(self, label):
        """The exit status: 1 when a check failed or none ran."""
        if self.failures or not self.count:
            print("%s: %d of %d checks failed" % (label, self.failures, self.count))
            return 1
        print("%s: all %d checks passed" % (label, self.count))
        return 0


def run(cmd, preload=None):
    """Run cmd (a list); LD_PRELOAD is exactly preload (unset when None)."""
    env = dict(os.environ)
    env.pop("LD_PRELOAD", None)
    if preload:
        env["LD_PRELOAD"] = preload
    # errors="replace": mconvert prints a latin-1 "µs"
    return subprocess.run(cmd, env=env, capture_output=True, text=True, errors="replace")

# SPDX-License-Identifier: BSD-3-Clause
"""Counted checks, shared by the project's scripted tests (tests/check_*.py,
openmesh_io/tests through its checks.py)."""


class Checks:
    """check(cond, what): counts the check; prints FAIL: what when cond is
    false.  Returns cond."""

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

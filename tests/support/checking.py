# SPDX-License-Identifier: BSD-3-Clause
"""Counted checks, shared by every layer's scripted tests (CMake puts
tests/support on their PYTHONPATH).  A run fails when a check failed, and
when none ran: a test that checked nothing has not passed."""
import sys


class Checks:
    """check(cond, what, detail=""): counts the check; prints FAIL: what
    (and the detail) when cond is false.  Returns cond."""

    def __init__(self):
        self.failures = 0
        self.count = 0

    def __call__(self, cond, what, detail=""):
        self.count += 1
        if not cond:
            self.failures += 1
            print("FAIL:", what + (": " + detail if detail else ""), flush=True)
        return cond

    def require(self, cond, what, detail=""):
        """A check the rest of the run depends on: a failed one exits 1 at once."""
        if not self(cond, what, detail):
            sys.exit(1)
        return cond

    def finish(self, label):
        """The exit status: 1 when a check failed or none ran."""
        if not self.count:
            print("%s: no checks ran" % label)
            return 1
        if self.failures:
            print("%s: %d of %d checks failed" % (label, self.failures, self.count))
            return 1
        print("%s: all %d checks passed" % (label, self.count))
        return 0

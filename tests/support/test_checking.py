# SPDX-License-Identifier: BSD-3-Clause
"""The shared check tally's own rule: no checks or a failed one is exit
status 1, checks that all held are 0; require exits at its failure."""
import sys

from checking import Checks

outcomes = Checks()

empty = Checks()
outcomes(empty.finish("no checks") == 1, "a run without checks fails")

held = Checks()
held(True, "holds")
outcomes(held.finish("one check held") == 0, "a run whose checks held passes")
outcomes(held.count == 1 and held.failures == 0, "one check counted, none failed")

failed = Checks()
outcomes(failed(False, "fails on purpose", "a detail") is False, "a failed check returns false")
failed(True, "holds")
outcomes(failed.finish("one of two failed") == 1, "a run with a failed check fails")
outcomes(failed.count == 2 and failed.failures == 1, "two checks counted, one failed")

required = Checks()
try:
    required.require(False, "required, fails on purpose")
    outcomes(False, "require returned after a failure")
except SystemExit as stop:
    outcomes(stop.code == 1, "require exits 1 at a failure (exit %r)" % stop.code)

sys.exit(outcomes.finish("checking"))

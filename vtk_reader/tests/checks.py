"""The Python tests' assertion counter (vtk_reader/tests, vtk_importer/tests):
check(ok, what) counts one check and reports a failed one at once."""


class Checks:
    def __init__(self):
        self.count = 0
        self.failures = []

    def __call__(self, ok, what):
        self.count += 1
        if not ok:
            self.failures.append(what)
            print("FAIL:", what)

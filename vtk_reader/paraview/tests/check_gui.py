# python3 check_gui.py PARAVIEW PV_READ_ARGUMENTS...
# Starts the ParaView GUI under a private Xvfb with pv_gui_script.py, which runs pv_read.py with
# these arguments inside it, and passes when its report ends in "OK".
import os
import subprocess
import sys
import tempfile


def main(argv):
    here = os.path.dirname(os.path.abspath(__file__))
    with tempfile.TemporaryDirectory() as work:
        report = os.path.join(work, "report.txt")
        runtime = os.path.join(work, "xdg")  # Qt wants a private runtime directory
        os.mkdir(runtime, 0o700)
        env = dict(os.environ, LIB3DSC_PV_ARGS="\n".join(argv[2:]), LIB3DSC_PV_REPORT=report,
                   LIB3DSC_PV_SCRIPTS=here,
                   XDG_RUNTIME_DIR=runtime)
        status = subprocess.call([sys.executable, os.path.join(here, "with_xvfb.py"), argv[1],
                                  "--script=" + os.path.join(here, "pv_gui_script.py"), "--exit"], env=env)
        text = open(report).read() if os.path.exists(report) else ""
    print(text, end="")
    lines = text.strip().splitlines()
    if status != 0 or not lines or not lines[-1].startswith("OK "):
        sys.exit("FAIL: the GUI exited with %d and reported %r" % (status, lines[-1:] or "nothing"))


main(sys.argv)

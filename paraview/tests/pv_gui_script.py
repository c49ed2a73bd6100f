# paraview --script=pv_gui_script.py: runs the script LIB3DSC_PV_RUN (pv_read.py, say) inside the
# Qt GUI client. --script passes no arguments, defines no __file__, and the GUI's exit status
# ignores the script, so the arguments come in LIB3DSC_PV_ARGS (one per line), this directory in
# LIB3DSC_PV_SCRIPTS, and the report goes to the file LIB3DSC_PV_REPORT.
import os
import runpy
import sys

here = os.environ["LIB3DSC_PV_SCRIPTS"]
sys.path.insert(0, here)
sys.argv = [os.environ["LIB3DSC_PV_RUN"]] + os.environ["LIB3DSC_PV_ARGS"].split("\n")
with open(os.environ["LIB3DSC_PV_REPORT"], "w") as report:
    sys.stdout = report
    try:
        runpy.run_path(sys.argv[0], run_name="__main__")
    except SystemExit as stop:
        print("exit %s" % stop.code)
    finally:
        sys.stdout = sys.__stdout__

# python3 check_gui.py PARAVIEW [--run=SCRIPT.py] ARGUMENTS...
# Starts the ParaView GUI under a private Xvfb with pv_gui_script.py, which runs SCRIPT.py (this
# directory's pv_read.py unless --run names another) with these arguments inside it, and passes
# when the last line of its report starts with "OK".
import os
import subprocess
import sys
import tempfile

PARAVIEW_VERSION = "5.11.0"  # Debian 12's; it names the Qt settings file


def main(argv):
    here = os.path.dirname(os.path.abspath(__file__))
    with tempfile.TemporaryDirectory() as work:
        report = os.path.join(work, "report.txt")
        runtime = os.path.join(work, "xdg")  # Qt wants a private runtime directory
        os.mkdir(runtime, 0o700)
        # Private Qt settings without the Welcome dialog, which a script that lets the GUI
        # process events (a view put in a layout) would otherwise wait on.
        config = os.path.join(work, ".config")  # $HOME/.config/ParaView, ParaView's folder
        os.makedirs(os.path.join(config, "ParaView"))
        with open(os.path.join(config, "ParaView", "ParaView%s.ini" % PARAVIEW_VERSION), "w") as ini:
            ini.write("[General]\nGeneralSettings.ShowWelcomeDialog=false\n")
        args = argv[2:]
        run = os.path.join(here, "pv_read.py")
        if args and args[0].startswith("--run="):
            run, args = os.path.abspath(args[0][len("--run="):]), args[1:]
        env = dict(os.environ, LIB3DSC_PV_ARGS="\n".join(args), LIB3DSC_PV_REPORT=report,
                   LIB3DSC_PV_SCRIPTS=here, LIB3DSC_PV_RUN=run,
                   XDG_RUNTIME_DIR=runtime, XDG_CONFIG_HOME=config, HOME=work)
        status = subprocess.call([sys.executable, os.path.join(here, "with_xvfb.py"), argv[1],
                                  "--script=" + os.path.join(here, "pv_gui_script.py"), "--exit"], env=env)
        text = open(report).read() if os.path.exists(report) else ""
    print(text, end="")
    lines = text.strip().splitlines()
    if status != 0 or not lines or lines[-1].split()[0] != "OK":
        sys.exit("FAIL: the GUI exited with %d and reported %r" % (status, lines[-1:] or "nothing"))


main(sys.argv)

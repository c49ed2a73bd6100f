# SPDX-License-Identifier: BSD-3-Clause
# How long ParaView takes from nothing to ready on one file, run in pvbatch or in the GUI
# (paraview --script, which passes no arguments: they come in the environment).
#   LIB3DSC_PV_FILE    the .3ds file
#   LIB3DSC_PV_REPORT  where the JSON line goes
# pvbatch: OpenDataFile + UpdatePipeline, then GetDataInformation() (what the Information panel
# and every representation need).  GUI: the same, then Show + Render, and the time since the
# process started (GUI start-up included).
import json
import os
import time


def since_process_start():
    # /proc/self/stat field 22: start time in clock ticks after boot
    with open("/proc/self/stat") as f:
        start_ticks = int(f.read().rsplit(")", 1)[1].split()[19])
    with open("/proc/uptime") as f:
        uptime = float(f.read().split()[0])
    return uptime - start_ticks / os.sysconf("SC_CLK_TCK")


from paraview import simple  # noqa: E402  (timed from here)

t0 = time.perf_counter()
src = simple.OpenDataFile(os.environ["LIB3DSC_PV_FILE"])
src.UpdatePipeline()
t1 = time.perf_counter()
info = src.GetDataInformation()
points = info.GetNumberOfPoints()
t2 = time.perf_counter()
row = {"open_update_s": t1 - t0, "info_s": t2 - t1, "ready_s": t2 - t0, "points": points}
if not simple.servermanager.vtkProcessModule.GetProcessType() == \
        simple.servermanager.vtkProcessModule.PROCESS_BATCH:
    view = simple.GetActiveViewOrCreate("RenderView")
    simple.Show(src, view)
    simple.Render(view)
    t3 = time.perf_counter()
    row.update({"render_s": t3 - t2, "first_render_since_start_s": since_process_start()})
with open(os.environ["LIB3DSC_PV_REPORT"], "w") as out:
    out.write(json.dumps(row) + "\n")

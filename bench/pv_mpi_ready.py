# SPDX-License-Identifier: BSD-3-Clause
# ParaView in parallel, from open to ready, per rank: OpenDataFile + UpdatePipeline, then
# GetDataInformation(), and what each rank's reader read and kept.  Two ways to run it:
#   mpiexec -np N pvbatch pv_mpi_ready.py                   (rank 0 runs it, the others serve data)
#   pvpython pv_mpi_ready.py --connect HOST:PORT            (a client of an N-rank pvserver)
# Environment: LIB3DSC_PV_FILE (the .3ds), LIB3DSC_PV_OUT (a folder: the client or rank 0
# writes time.json; every server rank writes rank<R>.json).
import json
import os
import sys
import time

# pvpython (unpacked from python3-paraview, not installed) puts the system's dist-packages,
# where python3-vtk9's VTK 9.1 vtkmodules live, before PYTHONPATH: ParaView's must come first.
_first = [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p]
sys.path[:] = _first + [p for p in sys.path if p not in _first]

from paraview import simple  # noqa: E402

# Runs on every data-server rank (the programmable filter's script): what this rank's
# reader holds and read.  No import of this file there: the text is sent as it is.
RANK_REPORT = r'''
import json, os
from vtkmodules.vtkParallelCore import vtkMultiProcessController
c = vtkMultiProcessController.GetGlobalController()
rank = c.GetLocalProcessId() if c else 0
pdc = self.GetInputDataObject(0, 0)
points = cells = 0
it = pdc.NewIterator()
it.InitTraversal()
while not it.IsDoneWithTraversal():
    d = it.GetCurrentDataObject()
    points += d.GetNumberOfPoints()
    cells += d.GetNumberOfCells()
    it.GoToNextItem()
b = pdc.GetFieldData().GetArray("BytesRead")
with open(os.path.join(OUT, "rank%d.json" % rank), "w") as f:
    json.dump({"rank": rank, "bytes_read": int(b.GetValue(0)) if b else None,
               "points": points, "cells": cells}, f)
'''

out = os.environ["LIB3DSC_PV_OUT"]
if len(sys.argv) == 3 and sys.argv[1] == "--connect":
    host, port = sys.argv[2].rsplit(":", 1)
    simple.Connect(host, int(port))

t0 = time.perf_counter()
src = simple.OpenDataFile(os.environ["LIB3DSC_PV_FILE"])
src.UpdatePipeline()
t1 = time.perf_counter()
points = src.GetDataInformation().GetNumberOfPoints()
t2 = time.perf_counter()

report = simple.ProgrammableFilter(Input=src)
report.OutputDataSetType = "Same as Input"
report.Script = "OUT = %r\n" % out + RANK_REPORT
report.UpdatePipeline()

pm = simple.servermanager.vtkProcessModule.GetProcessModule()
if pm.GetPartitionId() == 0:
    with open(os.path.join(out, "time.json"), "w") as f:
        json.dump({"open_update_s": t1 - t0, "info_s": t2 - t1, "ready_s": t2 - t0, "points": points}, f)

# pvpython pv_client.py HOST:PORT MODEL OUT.3ds    (a client of a running pvserver)
# pvbatch pv_client.py builtin MODEL OUT.3ds       (the same, serial)
# Opens MODEL (the plugin autoloaded through PV_PLUGIN_PATH, on the server too), prints the
# data information's point and cell counts as JSON, and saves the scene as OUT.3ds (File >
# Save Data; on a server its rank 0 writes it).
import json
import os
import sys

# Debian's pvpython puts the system's dist-packages (python3-vtk9's VTK 9.1 vtkmodules)
# before PYTHONPATH, where the unpacked python3-paraview is: ParaView's must come first.
_first = [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p]
sys.path[:] = _first + [p for p in sys.path if p not in _first]

from paraview import simple  # noqa: E402

address, model, out = sys.argv[1:4]
if address != "builtin":
    host, port = address.rsplit(":", 1)
    simple.Connect(host, int(port))
reader = simple.OpenDataFile(model)
reader.UpdatePipeline()
info = reader.GetDataInformation()
simple.SaveData(out, proxy=reader)
print(json.dumps({"points": info.GetNumberOfPoints(), "cells": info.GetNumberOfCells(),
                  "reader": reader.GetXMLName()}), flush=True)

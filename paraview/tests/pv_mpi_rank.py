# mpiexec -np N pvbatch --symmetric pv_mpi_rank.py PLUGIN OUT_DIR FILE...
# Every rank reads each FILE (ComputeNormals off, Placement AsStored: the file's own vertices) and writes what its
# reader kept to OUT_DIR/rank<R>.json; check_mpi.py judges the union.
import json
import os
import sys

from paraview import servermanager

import pvtest

plugin, out_dir = sys.argv[1:3]
files = sys.argv[3:]
pvtest.load_plugin(plugin)
process = servermanager.vtkProcessModule.GetProcessModule()
rank, ranks = process.GetPartitionId(), process.GetNumberOfLocalPartitions()
report = {"rank": rank, "ranks": ranks, "files": {}}
for path in files:
    pdc = pvtest.local_output(pvtest.open_3ds(path, ComputeNormals=0, Placement="AsStored"))
    kept = []
    for index, name, parts in pvtest.partitions(pdc):
        for pd in parts:
            object_name = pd.GetFieldData().GetAbstractArray("ObjectName")
            tcoords = pd.GetPointData().GetTCoords()
            kept.append({"index": index, "name": name,
                         "object_name": object_name.GetValue(0) if object_name else None,
                         "points": pd.GetNumberOfPoints(), "cells": pd.GetNumberOfCells(),
                         "uvs": tcoords.GetNumberOfTuples() if tcoords else 0,
                         "bounds": list(pd.GetBounds()) if pd.GetNumberOfPoints() else None})
    bytes_read = pdc.GetFieldData().GetArray("BytesRead")
    report["files"][path] = {"names": [name for _, name, _ in pvtest.partitions(pdc)], "kept": kept,
                             "bytes_read": int(bytes_read.GetValue(0)) if bytes_read else None}
with open(os.path.join(out_dir, "rank%d.json" % rank), "w") as out:
    json.dump(report, out, indent=1)
print("rank %d/%d kept %s" % (rank, ranks, {os.path.basename(p): len(f["kept"])
                                             for p, f in report["files"].items()}), flush=True)

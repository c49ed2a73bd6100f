# pvbatch [--symmetric] pv_save_mpi.py save PLUGIN OUT_DIR FILE...
#   Every rank reads each FILE (AsStored, then Keyframer) and SaveData writes
#   OUT_DIR/<file>-<placement>-np<ranks>.3ds; each rank reports the objects its reader kept
#   (OUT_DIR/save-rank<R>-np<ranks>.json).
# pvbatch pv_save_mpi.py compare PLUGIN OUT_DIR RANKS FILE...
#   Reads back the serial (np1) and the RANKS-rank save of each: the same objects (names, each
#   once), and per name the same points (bit for bit), triangles, TCoords and face materials.
import json
import os
import sys

from paraview import servermanager, simple

import pvtest
from pvtest import check

PLACEMENTS = ("AsStored", "Keyframer")


def saved_name(out_dir, path, placement, ranks):
    return os.path.join(out_dir, "%s-%s-np%d.3ds" % (os.path.basename(path), placement, ranks))


def save(out_dir, files):
    process = servermanager.vtkProcessModule.GetProcessModule()
    rank, ranks = process.GetPartitionId(), process.GetNumberOfLocalPartitions()
    kept = {}
    for path in files:
        for placement in PLACEMENTS:
            out = saved_name(out_dir, path, placement, ranks)
            if rank == 0 and os.path.exists(out):
                os.remove(out)
            reader = pvtest.open_3ds(path, Placement=placement, ComputeNormals=0)
            pdc = pvtest.local_output(reader)
            kept["%s %s" % (path, placement)] = sum(
                1 for _, _, parts in pvtest.partitions(pdc) for pd in parts if pd.GetNumberOfPoints())
            simple.SaveData(out, proxy=reader)
            simple.Delete(reader)
    with open(os.path.join(out_dir, "save-rank%d-np%d.json" % (rank, ranks)), "w") as f:
        json.dump({"rank": rank, "ranks": ranks, "kept": kept}, f, indent=1)
    print("rank %d/%d saved, objects kept: %s" % (rank, ranks, sorted(kept.values())), flush=True)


def objects(path):
    """name -> (points, triangles, tcoords, face material names) of each object read back."""
    reader = pvtest.open_3ds(path, Placement="AsStored", ComputeNormals=0)
    pdc = pvtest.local_output(reader)
    rows = {}
    for _, name, parts in pvtest.partitions(pdc):
        for pd in parts:
            if not pd.GetNumberOfPoints():
                continue
            check(name not in rows, "%s: object %s twice" % (path, name))
            ids = pd.GetPolys().GetConnectivityArray()
            tc = pd.GetPointData().GetTCoords()
            materials = pvtest.face_materials(pdc, pd)
            rows[name] = ([pd.GetPoint(k) for k in range(pd.GetNumberOfPoints())],
                          [ids.GetValue(k) for k in range(ids.GetNumberOfValues())],
                          [tc.GetTuple2(k) for k in range(tc.GetNumberOfTuples())] if tc else None,
                          materials)
    simple.Delete(reader)
    return rows


def compare(out_dir, ranks, files):
    reports = [json.load(open(os.path.join(out_dir, "save-rank%d-np%d.json" % (r, ranks))))
               for r in range(ranks)]
    shared = materialled = 0
    for path in files:
        for placement in PLACEMENTS:
            key = "%s %s" % (path, placement)
            serial = objects(saved_name(out_dir, path, placement, 1))
            parallel = objects(saved_name(out_dir, path, placement, ranks))
            kept = [r["kept"][key] for r in reports]
            check(sum(kept) == len(serial),
                  "%s: the ranks kept %s objects, the serial save holds %d" % (key, kept, len(serial)))
            shared += all(kept)
            check(sorted(parallel) == sorted(serial),
                  "%s: %d ranks saved objects %s, serially %s" % (key, ranks, sorted(parallel), sorted(serial)))
            materialled += sum(1 for row in serial.values() if row[3] and any(row[3]))
            for name, want in serial.items():
                got = parallel[name]
                for what, a, b in zip(("points", "triangles", "TCoords", "face materials"), want, got):
                    check(a == b, "%s %s: %s differ from the serial save" % (key, name, what))
            print("%s: %d objects (per rank %s), as the serial save" % (key, len(serial), kept))
    check(shared > 0, "no file had objects on every rank: the gathering was not exercised")
    check(materialled > 0, "no saved object has face materials: the material tables were not compared")
    print("pv_save_mpi: %d saves on %d ranks read back as the serial ones" % (len(files) * len(PLACEMENTS), ranks))


def main(argv):
    mode, plugin, out_dir = argv[:3]
    pvtest.load_plugin(plugin)
    os.makedirs(out_dir, exist_ok=True)
    if mode == "save":
        save(out_dir, argv[3:])
    else:
        compare(out_dir, int(argv[3]), argv[4:])


main(sys.argv[1:])

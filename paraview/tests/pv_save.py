# pvbatch pv_save.py PLUGIN|- WORK_DIR FILE...
# File > Save Data as .3ds: the writer factory lists it, SaveData writes each FILE (read
# AsStored, then placed by the keyframer) through vtk3DSWriter, and the plugin's reader opens
# the result: the same objects, names, points (bit for bit, AsStored), triangles and TCoords,
# and the lights and cameras (names, positions).
import os
import sys

from paraview import servermanager, simple

import pvtest
from pvtest import check


def mesh_rows(pdc):
    """(name, polydata) of every non-empty partition."""
    return [(name, pd) for _, name, parts in pvtest.partitions(pdc) for pd in parts if pd.GetNumberOfPoints()]


def triangles(pd):
    ids = pd.GetPolys().GetConnectivityArray()
    return [ids.GetValue(k) for k in range(ids.GetNumberOfValues())]


def cameras_and_lights(pdc):
    """(names, positions) of the collection's lights and cameras (field data)."""
    fd = pdc.GetFieldData()
    rows = []
    for kind in ("Light", "Camera"):
        names, positions = fd.GetAbstractArray(kind + "Names"), fd.GetArray(kind + "Positions")
        n = names.GetNumberOfValues() if names else 0
        rows.append(([names.GetValue(k) for k in range(n)], [positions.GetTuple3(k) for k in range(n)]))
    return rows


def save_and_compare(path, work, placement):
    reader = pvtest.open_3ds(path, Placement=placement, ComputeNormals=0)
    out = os.path.join(work, "%s-%s.3ds" % (os.path.basename(path), placement))
    if os.path.exists(out):
        os.remove(out)
    factory = servermanager.vtkSMProxyManager.GetProxyManager().GetWriterFactory()
    factory.UpdateAvailableWriters()
    types = factory.GetSupportedFileTypes(reader.SMProxy, 0)
    check("3D Studio Files(*.3ds )" in types.split(";;"), "File > Save Data does not offer 3D Studio Files(*.3ds ): " + types)
    chosen = factory.CreateWriter(out, reader.SMProxy, 0)
    check(chosen is not None and chosen.GetXMLName() == "lib3dscWriter",
          "the writer factory chose %s for .3ds" % (chosen.GetXMLName() if chosen else None))
    simple.SaveData(out, proxy=reader)
    check(os.path.exists(out) and not os.path.exists(out + ".part"), "%s: SaveData wrote %s" % (path, out))
    back = pvtest.open_3ds(out, Placement="AsStored", ComputeNormals=0)
    a, b = mesh_rows(pvtest.local_output(reader)), mesh_rows(pvtest.local_output(back))
    check(len(a) == len(b), "%s (%s): %d objects written, %d read back" % (path, placement, len(a), len(b)))
    for (name, x), (got, y) in zip(a, b):
        what = "%s (%s) %s" % (path, placement, name)
        if len(name) <= 10 and placement == "AsStored":
            check(got == name, "%s: read back as %s" % (what, got))
        check(x.GetNumberOfPoints() == y.GetNumberOfPoints(), what + ": points")
        # float32 in both: the same values
        check(all(x.GetPoint(k) == y.GetPoint(k) for k in range(x.GetNumberOfPoints())), what + ": coordinates")
        check(triangles(x) == triangles(y), what + ": triangles")
        tx, ty = x.GetPointData().GetTCoords(), y.GetPointData().GetTCoords()
        check((tx is None) == (ty is None), what + ": TCoords present on both or neither")
        if tx is not None:
            check(all(tx.GetTuple2(k) == ty.GetTuple2(k) for k in range(tx.GetNumberOfTuples())), what + ": TCoords")
    # The lights and cameras the data carries are saved: as many, the same names, positions as read.
    for (names, positions), (got_names, got_positions) in zip(cameras_and_lights(pvtest.local_output(reader)),
                                                              cameras_and_lights(pvtest.local_output(back))):
        what = "%s (%s)" % (path, placement)
        check(len(names) == len(got_names), "%s: %d lights or cameras written, %d read back" % (what, len(names), len(got_names)))
        check(all(x == y for x, y in zip(names, got_names) if len(x) <= 10), "%s: names %s read back as %s" % (what, names, got_names))
        check(positions == got_positions, "%s: positions" % what)
    simple.Delete(back)
    simple.Delete(reader)
    return len(a)


def main(argv):
    pvtest.load_plugin(argv[0])
    work = argv[1]
    os.makedirs(work, exist_ok=True)
    objects = 0
    for path in argv[2:]:
        for placement in ("AsStored", "Keyframer"):
            objects += save_and_compare(path, work, placement)
    print("pv_save: %d files, %d objects written and read back" % (len(argv) - 2, objects))


main(sys.argv[1:])

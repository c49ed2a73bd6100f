# pvbatch pv_save.py PLUGIN|- WORK_DIR [--lib3ds PROBE --assimp PROBE] FILE...
# File > Save Data as .3ds: the writer factory lists it, SaveData writes each FILE (read
# AsStored, then placed by the keyframer) through vtk3DSWriter, and the plugin's reader opens
# the result: the same objects, names, points (bit for bit, AsStored), triangles and TCoords,
# and the lights and cameras (names, positions); with the peer probes (tests/peers), what lib3ds
# 1.3 and assimp read of each saved file: the meshes, faces, materials and their diffuse colours,
# lights and cameras written.
import json
import os
import subprocess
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


def check_peers(out, back, probes):
    """lib3ds and assimp read what was written: as many faces, the materials with their colours."""
    if not probes:
        return
    pdc = pvtest.local_output(back)
    rows = mesh_rows(pdc)
    faces = sum(pd.GetNumberOfCells() for _, pd in rows)
    fd = pdc.GetFieldData()
    names, diffuse = fd.GetAbstractArray("MaterialNames"), fd.GetArray("MaterialDiffuse")
    materials = {names.GetValue(k): diffuse.GetTuple3(k) for k in range(names.GetNumberOfValues())} if names else {}
    counts = {kind: (fd.GetAbstractArray(kind + "Names").GetNumberOfValues()
                     if fd.GetAbstractArray(kind + "Names") else 0) for kind in ("Light", "Camera")}
    for peer in ("lib3ds", "assimp"):
        got = json.loads(subprocess.run([probes[peer], out], check=True, capture_output=True, text=True).stdout)
        what = "%s, %s" % (out, peer)
        check(sum(m["faces"] for m in got["meshes"]) == faces, what + ": faces")
        if peer == "lib3ds":
            check(len(got["meshes"]) == len(rows), what + ": %d meshes, %d written" % (len(got["meshes"]), len(rows)))
        peer_materials = {m["name"]: m["diffuse"] for m in got["materials"]}
        for name, rgb in materials.items():
            check(name in peer_materials and all(abs(a - b) <= 1e-6 for a, b in zip(peer_materials[name], rgb)),
                  "%s: material %s's diffuse %s, written %s" % (what, name, peer_materials.get(name), rgb))
        check(len(got["lights"]) == counts["Light"] and len(got["cameras"]) == counts["Camera"],
              what + ": lights and cameras")


def save_and_compare(path, work, placement, probes):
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
    pa, pb = pvtest.local_output(reader), pvtest.local_output(back)
    a, b = mesh_rows(pa), mesh_rows(pb)
    check(len(a) == len(b), "%s (%s): %d objects written, %d read back" % (path, placement, len(a), len(b)))
    for (name, x), (got, y) in zip(a, b):
        what = "%s (%s) %s" % (path, placement, name)
        if len(name) <= 10 and placement == "AsStored":
            check(got == name, "%s: read back as %s" % (what, got))
        check(x.GetNumberOfPoints() == y.GetNumberOfPoints(), what + ": points")
        # float32 in both: the same values
        check(all(x.GetPoint(k) == y.GetPoint(k) for k in range(x.GetNumberOfPoints())), what + ": coordinates")
        check(triangles(x) == triangles(y), what + ": triangles")
        # the collection's material table (the plugin's default) reaches the file: each face's material
        check(pvtest.face_materials(pa, x) == pvtest.face_materials(pb, y), what + ": face materials")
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
    check_peers(out, back, probes)
    simple.Delete(back)
    simple.Delete(reader)
    return len(a)


def main(argv):
    pvtest.load_plugin(argv[0])
    work = argv[1]
    os.makedirs(work, exist_ok=True)
    files, probes = argv[2:], {}
    while files and files[0] in ("--lib3ds", "--assimp"):
        probes[files[0][2:]] = files[1]
        files = files[2:]
    objects = 0
    for path in files:
        for placement in ("AsStored", "Keyframer"):
            objects += save_and_compare(path, work, placement, probes)
    print("pv_save: %d files, %d objects written and read back%s" %
          (len(files), objects, ", checked with lib3ds and assimp" if probes else ""))


main(sys.argv[1:])

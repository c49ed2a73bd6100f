# SPDX-License-Identifier: BSD-3-Clause
"""The Blender add-on's import time against Blender's own OBJ importer on the
same geometry (bench/blender.sh runs it).

    python3 bench_blender.py obj PACKAGE IN.3ds OUT.obj [normals]
        # the drawn meshes as OBJ (v, vt, f; with "normals" also vn: the smoothing normals)
    blender -b --factory-startup --python bench_blender.py -- time PACKAGE ADDON FILE [SMOOTHING]
        # one import in this fresh Blender; prints "SECONDS <kind> <s>"
"""
import sys
import time

args = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else sys.argv[1:]
mode, package = args[0], args[1]
sys.path.insert(0, package)

if mode == "obj":
    import numpy as np

    import lib3dsc
    scene = lib3dsc.read(args[2])
    normals = args[4:5] == ["normals"]
    base = nbase = 1
    with open(args[3], "w") as out:
        for m in scene.meshes:
            out.write(f"o {m.name}\n")
            np.savetxt(out, m.points, fmt="v %.7g %.7g %.7g")
            uv = m.uv if m.uv is not None else np.zeros((len(m.points), 2), np.float32)
            np.savetxt(out, uv, fmt="vt %.7g %.7g")
            f = m.faces.astype(np.int64) + base
            if normals:
                sn = lib3dsc.smooth_normals(m)
                np.savetxt(out, sn.normals, fmt="vn %.6g %.6g %.6g")
                c = sn.corners.astype(np.int64) + nbase
                np.savetxt(out, np.stack([f, f, c], axis=2).reshape(-1, 9), fmt="f %d/%d/%d %d/%d/%d %d/%d/%d")
                nbase += len(sn.normals)
            else:
                np.savetxt(out, np.repeat(f, 2, axis=1), fmt="f %d/%d %d/%d %d/%d")
            base += len(m.points)
else:
    addon, path = args[2], args[3]
    sys.path.insert(0, addon)
    import bpy

    import io_scene_3ds_lib3dsc
    io_scene_3ds_lib3dsc.register()
    bpy.data.batch_remove(list(bpy.data.objects))
    t = time.perf_counter()
    if path.lower().endswith(".obj"):
        bpy.ops.wm.obj_import(filepath=path)
        kind = "obj-normals" if path.endswith("-normals.obj") else "obj"
    else:
        smoothing = args[4] if len(args) > 4 else "NORMALS"
        bpy.ops.import_scene.lib3dsc_3ds(filepath=path, smoothing=smoothing)
        kind = "3ds-" + smoothing.lower()
    print(f"SECONDS {kind} {time.perf_counter() - t:.3f} objects {len(bpy.data.objects)}", flush=True)

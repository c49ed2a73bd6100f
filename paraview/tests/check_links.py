# python3 check_links.py READELF LIBRARY...
# Each LIBRARY needs ParaView's VTK (libvtk*-pv5.11.so) directly, and nothing it loads, directly
# or through its dependencies (ldd), is a system VTK 9.1 library (libvtk*-9.1.so).
import re
import subprocess
import sys

SYSTEM_VTK = re.compile(r"libvtk[A-Za-z0-9_]*-9\.1\.so")
PARAVIEW_VTK = re.compile(r"libvtk[A-Za-z0-9_]*-pv5\.11\.so")


def main(argv):
    readelf, libraries = argv[1], argv[2:]
    for library in libraries:
        dynamic = subprocess.run([readelf, "-d", library], check=True, capture_output=True, text=True).stdout
        needed = re.findall(r"\(NEEDED\)\s+Shared library: \[([^\]]+)\]", dynamic)
        loaded = subprocess.run(["ldd", library], check=True, capture_output=True, text=True).stdout
        system = sorted(set(SYSTEM_VTK.findall(loaded)) | set(n for n in needed if SYSTEM_VTK.search(n)))
        paraview = [n for n in needed if PARAVIEW_VTK.search(n)]
        missing = [line.strip() for line in loaded.splitlines() if "not found" in line]
        print("%s: %d NEEDED, %d of ParaView's VTK, %d libraries loaded in all"
              % (library, len(needed), len(paraview), len(loaded.splitlines())))
        if system:
            sys.exit("FAIL: %s loads the system VTK 9.1: %s" % (library, " ".join(system)))
        if not paraview:
            sys.exit("FAIL: %s needs no libvtk*-pv5.11.so: %s" % (library, " ".join(needed)))
        if missing:
            sys.exit("FAIL: %s has unresolved libraries: %s" % (library, "; ".join(missing)))
    print("OK")


main(sys.argv)

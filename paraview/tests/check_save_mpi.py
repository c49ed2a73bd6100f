# python3 check_save_mpi.py N PLUGIN 3DSC OUT_DIR FILE... -- MPIEXEC... PVBATCH
# File > Save Data as .3ds on N ranks against the serial save: pv_save_mpi.py saves each FILE on
# N ranks (pvbatch --symmetric under MPIEXEC) and on one, `3dsc validate --strict` passes every
# N-rank file, the N-rank file is byte for byte the serial one (the objects gathered back into
# the serial order), and pv_save_mpi.py compare reads both back: every object once, the same
# geometry.
import glob
import os
import subprocess
import sys


def run(command):
    print(" ".join(command), flush=True)
    if subprocess.call(command) != 0:
        sys.exit("FAIL: " + " ".join(command))


def main(argv):
    split = argv.index("--")
    ranks, plugin, tool, out_dir = argv[1], argv[2], argv[3], argv[4]
    files, command = argv[5:split], argv[split + 1:]
    pvbatch = command[-1]
    script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "pv_save_mpi.py")
    os.makedirs(out_dir, exist_ok=True)
    for old in glob.glob(os.path.join(out_dir, "*")):
        os.remove(old)
    run(command + ["--symmetric", script, "save", plugin, out_dir] + files)
    run([pvbatch, script, "save", plugin, out_dir] + files)
    written = sorted(glob.glob(os.path.join(out_dir, "*-np%s.3ds" % ranks)))
    if len(written) != 2 * len(files):
        sys.exit("FAIL: %d files saved on %s ranks, expected %d" % (len(written), ranks, 2 * len(files)))
    for path in written:
        run([tool, "validate", "--strict", path])
        serial = path[:-len("-np%s.3ds" % ranks)] + "-np1.3ds"
        with open(path, "rb") as a, open(serial, "rb") as b:
            if a.read() != b.read():
                sys.exit("FAIL: %s differs from the serial save %s" % (path, serial))
    run([pvbatch, script, "compare", plugin, out_dir, ranks] + files)


main(sys.argv)

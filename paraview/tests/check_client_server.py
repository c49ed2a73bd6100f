# python3 check_client_server.py PVPYTHON PVBATCH 3DSC MODEL OUT_DIR -- MPIEXEC_PVSERVER...
# ParaView client/server: a 2-rank pvserver on the loopback address and a pvpython client.
# The client's data information must count the whole scene (points, cells), and its Save
# Data must write the same bytes as a serial pvbatch save of the same file, valid under
# `3dsc validate --strict`.
import json
import os
import socket
import subprocess
import sys
import time


def fail(message):
    sys.exit("FAIL: " + message)


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def main(argv):
    split = argv.index("--")
    pvpython, pvbatch, dsc, model, out_dir = argv[1:split]
    server_cmd = argv[split + 1:]
    os.makedirs(out_dir, exist_ok=True)
    here = os.path.dirname(os.path.abspath(__file__))
    serial, remote = os.path.join(out_dir, "serial.3ds"), os.path.join(out_dir, "client-server.3ds")
    for f in (serial, remote):
        if os.path.exists(f):
            os.remove(f)
    client = os.path.join(here, "pv_client.py")
    if subprocess.call([pvbatch, client, "builtin", model, serial]) != 0 or not os.path.exists(serial):
        fail("the serial save failed")

    port = free_port()
    log_path = os.path.join(out_dir, "server.log")
    with open(log_path, "w") as log:
        server = subprocess.Popen(server_cmd + ["--hostname=127.0.0.1", "--server-port=%d" % port, "--timeout=2"],
                                  stdout=log, stderr=subprocess.STDOUT)
    try:
        deadline = time.monotonic() + 60
        while "Accepting connection" not in open(log_path).read():
            if server.poll() is not None or time.monotonic() > deadline:
                fail("pvserver did not start:\n" + open(log_path).read())
            time.sleep(0.2)
        run = subprocess.run([pvpython, client, "127.0.0.1:%d" % port, model, remote],
                             capture_output=True, text=True, timeout=120)
        if run.returncode != 0:
            fail("the client failed (%d):\n%s%s" % (run.returncode, run.stdout, run.stderr))
        got = json.loads(run.stdout.strip().splitlines()[-1])
        server.wait(timeout=60)
    finally:
        if server.poll() is None:
            server.kill()
    if got["reader"] != "lib3dscReader":
        fail("the client opened %s with %s" % (model, got["reader"]))
    # the whole scene, counted by the serial file itself (3dsc info, as drawn)
    facts = json.loads(subprocess.run([dsc, "info", "--json", serial], capture_output=True, text=True,
                                      check=True).stdout)
    if (got["points"], got["cells"]) != (facts["vertices"], facts["faces"]):
        fail("the client counts %d points, %d cells; the scene has %d, %d"
             % (got["points"], got["cells"], facts["vertices"], facts["faces"]))
    if subprocess.call([dsc, "validate", "--strict", remote]) != 0:
        fail("%s is not strictly valid" % remote)
    if open(serial, "rb").read() != open(remote, "rb").read():
        fail("the client/server save differs from the serial one")
    print("client/server: %d points, %d cells over 2 ranks; Save Data wrote %d bytes, the serial save's"
          % (got["points"], got["cells"], os.path.getsize(remote)))


main(sys.argv)

# python3 with_xvfb.py COMMAND...
# Runs COMMAND with DISPLAY set to a private Xvfb. The server picks a free display itself
# (-displayfd), so parallel runs never race for a number the way `xvfb-run -a` can.
import os
import socket
import subprocess
import sys
import tempfile
import time


def main(argv):
    read_end, write_end = os.pipe()
    log = tempfile.TemporaryFile()
    server = subprocess.Popen(["Xvfb", "-displayfd", str(write_end), "-screen", "0", "1280x1024x24",
                               "-nolisten", "tcp"], pass_fds=(write_end,), stdout=log, stderr=log)
    os.close(write_end)
    number = b""
    deadline = time.monotonic() + 60
    while not number.endswith(b"\n") and time.monotonic() < deadline:
        chunk = os.read(read_end, 16)
        if not chunk:
            break
        number += chunk
    os.close(read_end)
    if not number.strip().isdigit():
        server.kill()
        server.wait()
        log.seek(0)
        sys.exit("with_xvfb: Xvfb did not start:\n" + log.read().decode(errors="replace"))
    display = number.decode().strip()
    # The number can come before the socket takes connections; a client that
    # is too early aborts ("bad X server connection"), so wait for it.
    path = "/tmp/.X11-unix/X" + display
    while time.monotonic() < deadline:
        try:
            with socket.socket(socket.AF_UNIX) as probe:
                probe.connect(path)
            break
        except OSError:
            time.sleep(0.05)
    env = dict(os.environ, DISPLAY=":" + display)
    try:
        status = subprocess.call(argv[1:], env=env)
    finally:
        server.terminate()
        server.wait()
    sys.exit(status)


main(sys.argv)

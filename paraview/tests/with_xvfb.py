# python3 with_xvfb.py COMMAND...
# Runs COMMAND with DISPLAY and XAUTHORITY set to a private Xvfb of its own:
# - the server picks a free display itself (-displayfd), so parallel runs never race for a
#   number the way `xvfb-run -a` can; it skips a display whose socket is taken, in this
#   /tmp or (abstract socket) in another one on the same machine, such as a chroot's;
# - -noreset: by default an X server resets when its last client disconnects and drops the
#   connections that arrive meanwhile; pvbatch opens three in a row, and Open MPI's hwloc
#   (any pvbatch's, another test's too) connects to every display :0-:9 and leaves, so a
#   client failed now and then with "bad X server connection";
# - a fresh cookie (-auth): no other client gets in, and the display is proved ours before
#   COMMAND starts (our cookie accepted, no cookie refused), over the socket Xlib uses.
import os
import secrets
import socket
import struct
import subprocess
import sys
import tempfile
import time

COOKIE_NAME = b"MIT-MAGIC-COOKIE-1"


def padded(data):
    return data + b"\0" * (-len(data) % 4)


def x_setup(display, name, cookie):
    """Opens an X connection as libxcb does (abstract socket first, then the path) and
    returns the server's answer: 1 accepted, 0 refused, 2 wants more auth."""
    path = "/tmp/.X11-unix/X" + display
    for address in ("\0" + path, path):
        try:
            with socket.socket(socket.AF_UNIX) as conn:
                conn.settimeout(10)
                conn.connect(address)
                conn.sendall(struct.pack("<cxHHHH2x", b"l", 11, 0, len(name), len(cookie))
                             + padded(name) + padded(cookie))
                answer = conn.recv(1)
            if answer:
                return answer[0]
        except OSError:
            continue
    return None


def wait_until_ours(display, cookie, deadline):
    """Retries the connection until our cookie is accepted and no cookie is refused."""
    while True:
        with_cookie = x_setup(display, COOKIE_NAME, cookie)
        without = x_setup(display, b"", b"") if with_cookie == 1 else None
        if with_cookie == 1 and without == 0:
            return None
        if time.monotonic() > deadline:
            return "display :%s answers %r with our cookie, %r without" % (display, with_cookie, without)
        time.sleep(0.05)


def main(argv):
    with tempfile.TemporaryDirectory(prefix="with_xvfb.") as work:
        cookie = secrets.token_bytes(16)
        server_auth = os.path.join(work, "server.auth")
        client_auth = os.path.join(work, "client.auth")
        for auth in (server_auth, client_auth):
            open(auth, "wb").close()  # xauth fills in an existing file without complaint
        # The server reads every cookie of its -auth file, whatever display it names.
        subprocess.check_call(["xauth", "-q", "-f", server_auth, "add", ":0", ".", cookie.hex()])
        read_end, write_end = os.pipe()
        log = tempfile.TemporaryFile()
        server = subprocess.Popen(["Xvfb", "-displayfd", str(write_end), "-screen", "0", "1280x1024x24",
                                   "-nolisten", "tcp", "-noreset", "-auth", server_auth],
                                  pass_fds=(write_end,), stdout=log, stderr=log)
        os.close(write_end)
        try:
            number = b""
            deadline = time.monotonic() + 60
            while not number.endswith(b"\n") and time.monotonic() < deadline:
                chunk = os.read(read_end, 16)
                if not chunk:
                    break
                number += chunk
            os.close(read_end)
            problem = None if number.strip().isdigit() else "Xvfb did not start"
            display = number.decode().strip()
            # The number can come before the server takes connections: retry until it does.
            problem = problem or wait_until_ours(display, cookie, deadline)
            if problem:
                server.kill()
                server.wait()
                log.seek(0)
                sys.exit("with_xvfb: %s:\n%s" % (problem, log.read().decode(errors="replace")))
            subprocess.check_call(["xauth", "-q", "-f", client_auth, "add", ":" + display, ".",
                                   cookie.hex()])
            env = dict(os.environ, DISPLAY=":" + display, XAUTHORITY=client_auth)
            status = subprocess.call(argv[1:], env=env)
        finally:
            server.terminate()
            server.wait()
    sys.exit(status)


main(sys.argv)

# python3 answer_dialog.py COMMAND...   (under with_xvfb.py: needs DISPLAY)
# Runs COMMAND while pressing Return at the middle of the screen every 0.2 s,
# through the XTEST extension: it answers the stock io_3ds plugin's modal
# "import each mesh as a separate layer?" with its default (No: one mesh), so
# the stock plugin can be timed on files with several meshes.  Only for
# measuring; our plugin never asks.
import ctypes
import subprocess
import sys
import threading

XK_RETURN = 0xFF0D


def press_return_until(done):
    x11 = ctypes.CDLL("libX11.so.6")
    xtst = ctypes.CDLL("libXtst.so.6")
    x11.XOpenDisplay.restype = ctypes.c_void_p
    x11.XOpenDisplay.argtypes = [ctypes.c_char_p]
    x11.XKeysymToKeycode.argtypes = [ctypes.c_void_p, ctypes.c_ulong]
    x11.XFlush.argtypes = [ctypes.c_void_p]
    x11.XCloseDisplay.argtypes = [ctypes.c_void_p]
    xtst.XTestFakeKeyEvent.argtypes = [ctypes.c_void_p, ctypes.c_uint, ctypes.c_int, ctypes.c_ulong]
    xtst.XTestFakeMotionEvent.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_int, ctypes.c_int, ctypes.c_ulong]
    display = x11.XOpenDisplay(None)
    if not display:
        sys.exit("answer_dialog: cannot open the display")
    keycode = x11.XKeysymToKeycode(display, XK_RETURN)
    while not done.wait(0.2):
        # No window manager: keys go to the window under the pointer, and a
        # dialog without a parent is centred on the screen.
        xtst.XTestFakeMotionEvent(display, -1, 640, 512, 0)
        xtst.XTestFakeKeyEvent(display, keycode, 1, 0)
        xtst.XTestFakeKeyEvent(display, keycode, 0, 0)
        x11.XFlush(display)
    x11.XCloseDisplay(display)


def main(argv):
    done = threading.Event()
    presser = threading.Thread(target=press_return_until, args=(done,))
    presser.start()
    try:
        status = subprocess.call(argv[1:])
    finally:
        done.set()
        presser.join()
    sys.exit(status)


main(sys.argv)

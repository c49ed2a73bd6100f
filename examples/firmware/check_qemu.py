#!/usr/bin/env python3
"""The firmware example run bare metal on an emulated board (Debian's
qemu-system-arm, -icount: deterministic, the virtual clock counts
instructions).  Each file goes over the emulated UART one byte at a time;
the counts and bounding box the device sends back must be those of
data/expected.jsonl, and with --reference (the host build's firmware_host)
the status and error offset those of the host, and for the full profile the
objects, chunks and warnings too.  Prints the instructions per input byte
spent in model_stats_byte (the decoder and the example's callback).

Usage: check_qemu.py --board netduinoplus2|microbit [--profile full|geometry]
                     [--reference FIRMWARE_HOST] [--json OUT] [--small BYTES]
                     ELF DATA_DIR [FILE...]
       check_qemu.py --board B --unaligned faults|loads ELF
FILE is relative to DATA_DIR; FILE@N sends its first N bytes only (a file
cut short).  Exits non-zero on any mismatch, a fault
(HardFault, which an unaligned load is on ARMv6-M), no answer, or when the
run passes --timeout seconds.  --unaligned asks the firmware for a 32-bit
load from an odd address and requires that it faults (the M0 board) or
gives the little-endian word (the M4): the control that makes a clean run
on the M0 evidence that the decoder never loads unaligned."""
import argparse
import json
import os
import struct
import subprocess
import sys
import tempfile
import threading
import time

# -icount shift per board: 2^shift ns of virtual time per instruction.  The
# STM32 timers run at 1 GHz in QEMU (a tick an instruction at shift 0); the
# nRF51 timer at 16 MHz, so the microbit runs at 64 ns an instruction to get
# about a tick each.
BOARDS = {"netduinoplus2": 0, "microbit": 6}
STATS = struct.Struct("<6I6fiI160s")  # model_stats.h
REPLY = 4 + STATS.size + 12


def close(a, b):
    return abs(a - b) <= 1e-6 * max(1.0, abs(b))


class Device:
    def __init__(self, board, elf, timeout):
        self.deadline = time.monotonic() + timeout
        self.proc = subprocess.Popen(
            ["qemu-system-arm", "-M", board, "-kernel", elf, "-icount", f"shift={BOARDS[board]},sleep=off",
             "-display", "none", "-monitor", "none", "-nodefaults",
             "-chardev", "stdio,id=uart,signal=off", "-serial", "chardev:uart"],
            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        self.shift = BOARDS[board]
        self.buf = b""
        self.lock = threading.Condition()
        self.eof = False
        threading.Thread(target=self._reader, daemon=True).start()
        hello = self.read(12)
        if hello[:4] != b"3DSC":
            raise RuntimeError(f"no ready message from the device: {hello!r}")
        self.tick_ps, self.empty64 = struct.unpack("<II", hello[4:])

    def _reader(self):
        while True:
            chunk = self.proc.stdout.read1(65536)
            with self.lock:
                if not chunk:
                    self.eof = True
                else:
                    self.buf += chunk
                self.lock.notify_all()
            if not chunk:
                return

    def read(self, n):
        with self.lock:
            while len(self.buf) < n:
                if self.buf[:4] == b"FALT":
                    raise RuntimeError("the device faulted (HardFault)")
                left = self.deadline - time.monotonic()
                if self.eof or left <= 0:
                    raise RuntimeError(f"no answer from the device (had {len(self.buf)} of {n} bytes)"
                                       + (": timeout" if left <= 0 else ": qemu exited"))
                self.lock.wait(min(left, 1.0))
            out, self.buf = self.buf[:n], self.buf[n:]
            return out

    def unaligned(self):
        """The probe: None when the device faulted, else the word it read."""
        self.proc.stdin.write(struct.pack("<II", 0xFFFFFFFF, 0))
        self.proc.stdin.flush()
        try:
            reply = self.read(8)
        except RuntimeError as e:
            if "faulted" in str(e):
                return None
            raise
        if reply[4:] != b"ALGN":
            raise RuntimeError(f"bad reply {reply!r}")
        return struct.unpack("<I", reply[:4])[0]

    def send_file(self, data):
        # the UART takes a byte when the guest has read the last one; the
        # pipe holds the rest, so write from a thread while the reply is read
        def write():
            try:
                self.proc.stdin.write(struct.pack("<I", len(data)) + data)
                self.proc.stdin.flush()
            except BrokenPipeError:
                pass
        t = threading.Thread(target=write, daemon=True)
        t.start()
        reply = self.read(REPLY)
        t.join()
        if reply[:4] != b"STAT":
            raise RuntimeError(f"bad reply {reply[:16]!r}")
        f = STATS.unpack(reply[4:4 + STATS.size])
        lo, hi, length = struct.unpack("<III", reply[4 + STATS.size:])
        if length != len(data):
            raise RuntimeError(f"device read {length} bytes of {len(data)}")
        ticks = lo | (hi << 32)
        # the measurement's own ticks, from 64 empty ones
        spent = ticks - self.empty64 * len(data) / 64.0
        instructions = spent * self.tick_ps / 1000.0 / (1 << self.shift)
        return {
            "objects": f[0], "meshes": f[1], "vertices": f[2], "faces": f[3], "chunks": f[4],
            "warning_count": f[5], "bbox": list(f[6:12]) if f[2] else None, "status": f[12],
            "ok": f[12] == 0, "error_offset": f[13], "error": f[14].split(b"\0")[0].decode("latin-1"),
            "instructions_per_byte": instructions / len(data) if data else 0.0,
        }

    def close(self):
        try:
            self.proc.stdin.close()
        except BrokenPipeError:
            pass
        self.proc.kill()
        self.proc.wait()


def host_reference(exe, data):
    with tempfile.NamedTemporaryFile(suffix=".3ds") as f:
        f.write(data)
        f.flush()
        out = subprocess.run([exe, f.name], capture_output=True, text=True)
    return json.loads(out.stdout)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--board", required=True, choices=sorted(BOARDS))
    ap.add_argument("--profile", default="full", choices=["full", "geometry"])
    ap.add_argument("--reference")
    ap.add_argument("--json")
    ap.add_argument("--timeout", type=float, default=170.0)
    ap.add_argument("--unaligned", choices=["faults", "loads"])
    ap.add_argument("--small", type=int, default=0, help="also every file of expected.jsonl up to this many bytes")
    ap.add_argument("elf")
    ap.add_argument("data", nargs="?")
    ap.add_argument("files", nargs="*")
    a = ap.parse_args()
    if a.unaligned:
        dev = Device(a.board, a.elf, a.timeout)
        try:
            word = dev.unaligned()
        finally:
            dev.close()
        want = None if a.unaligned == "faults" else 0x05040302
        print(f"{a.board}: a 32-bit load at an odd address "
              + ("faults" if word is None else f"reads 0x{word:08X}") + (" as it must" if word == want else ": FAIL"))
        return 0 if word == want else 1
    if not a.data or not (a.files or a.small):
        ap.error("ELF DATA_DIR FILE... needed")

    expected, small = {}, []
    for line in open(os.path.join(a.data, "expected.jsonl")):
        e = json.loads(line)
        expected[e["file"]] = e
        if os.path.getsize(os.path.join(a.data, e["file"])) <= a.small:
            small.append(e["file"])
    a.files = small + [f for f in a.files if f not in small]
    failures, results, done = [], {}, 0
    start = time.monotonic()
    dev = Device(a.board, a.elf, a.timeout)
    try:
        for name in a.files:
            path, _, cut = name.rpartition("@")
            if not cut.isdigit():
                path, cut = name, ""
            data = open(os.path.join(a.data, path), "rb").read()
            if cut:
                data = data[:int(cut)]
            t0 = time.monotonic()
            got = dev.send_file(data)
            bad = []
            exp = None if cut else expected.get(name)
            if exp is None and a.reference is None:
                bad.append("neither in expected.jsonl nor checked against the host")
            if exp is not None:
                bad += [f"{k}: {got[k]!r} != {exp[k]!r}" for k in ("ok", "meshes", "vertices", "faces")
                        if got[k] != exp[k]]
                gb, eb = got["bbox"], exp.get("bbox")
                if (gb is None) != (eb is None) or (gb and not all(close(x, y) for x, y in zip(gb, eb))):
                    bad.append(f"bbox: {gb} != {eb}")
            if a.reference:
                ref = host_reference(a.reference, data)
                keys = ["ok", "meshes", "vertices", "faces"]
                if a.profile == "full":  # the geometry profile does not open other chunks' sub-chunks
                    keys += ["objects", "chunks", "warning_count"]
                bad += [f"{k}: {got[k]!r} != host {ref[k]!r}" for k in keys if got[k] != ref[k]]
                gb, rb = got["bbox"], ref["bbox"]
                if (gb is None) != (rb is None) or (gb and not all(close(x, y) for x, y in zip(gb, rb))):
                    bad.append(f"bbox: {gb} != host {rb}")
                if not ref["ok"] and (got["status"], got["error_offset"]) != (ref["status"], ref["error_offset"]):
                    bad.append(f"error {got['status']} at {got['error_offset']} != host {ref['status']} "
                               f"at {ref['error_offset']}")
            results[name] = got
            status = "ok" if not bad else "FAIL " + "; ".join(bad)
            print(f"{a.board} {os.path.basename(a.elf)} {name}: {len(data)} bytes, "
                  f"{got['instructions_per_byte']:.1f} instructions/byte, {time.monotonic() - t0:.1f} s"
                  + ("" if got["ok"] else f", error {got['status']} at {got['error_offset']}") + f": {status}")
            if bad:
                failures.append(name)
            done += 1
    except RuntimeError as e:
        failures += a.files[done:]
        print(f"FAIL {a.board} {os.path.basename(a.elf)}: {e}")
    finally:
        dev.close()
    print(f"{a.board} {os.path.basename(a.elf)}: {len(a.files) - len(failures)} of {len(a.files)} files passed in "
          f"{time.monotonic() - start:.1f} s")
    if a.json:
        with open(a.json, "w") as f:
            json.dump(results, f, indent=1)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

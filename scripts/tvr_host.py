#!/usr/bin/env python3
"""tvr_host.py: drives a tvr board over its UART (rtl/board/tvr_uart_bridge.sv protocol).

  tvr_host.py --port DEV [--baud N] ping
  tvr_host.py --port DEV read ADDR
  tvr_host.py --port DEV write ADDR DATA
  tvr_host.py --port DEV load VOLUME [--dims NXxNYxNZ]
  tvr_host.py --port DEV frame --regs REGS [--volume VOLUME [--dims NXxNYxNZ]] --out FILE.png
  tvr_host.py --port DEV show --regs REGS [--image FILE.img] [--stats FILE]

`show` drives the ULX3S DVI system (rtl/board/tvr_board_sdram_system.sv): FILE.img is the
board's memory image written by `tvr board-image` (tvr's own readers and window/level; loaded
at SDRAM byte address 0), REGS one or more frames of register writes (each ending with CTRL
START, as `tvr board-image --regs` or `tvr-sim --dump-regs` writes them). The volume's
registers go first, then CTRL.SCAN builds the core's brick map from the SDRAM; then each frame
is written, started and waited for (STATUS.DONE); the board shows it on its screen.

VOLUME is raw 8-bit, x fastest (voxel (x,y,z) at x + nx*(y + ny*z)); its dims come from
--dims or from a NAME.NXxNYxNZ file name. REGS is the register dump of one frame written by
`tvr-sim ... --dump-regs REGS` (lines "0xADDR 0xDATA", the last one CTRL START). The volume is
laid out in the core's skewed P-bank order (ref/README.md section 6) and sent in the flat order
word * P + bank; P is read from the board's PARAMS register. The frame is read back as it
streams (6 bytes per pixel) and written as an RGBA PNG (and the depth as a 16-bit PNG next to
it with --depth FILE.png). Needs only the Python standard library (pyserial if installed).
"""
import argparse
import os
import re
import struct
import sys
import time
import zlib

OP_WRITE, OP_READ, OP_VOLUME, OP_PIXELS, OP_PING = 0x57, 0x52, 0x56, 0x50, 0x49
STATUS_BASE = 0xA0
REG_CTRL, REG_STATUS, REG_ID, REG_PARAMS = 0x000, 0x004, 0x008, 0x00C
REG_VOL_DIMS, REG_VOL_SY, REG_VOL_SZ, REG_OUT_SIZE, REG_CNT_CYCLES = 0x014, 0x018, 0x01C, 0x098, 0x100
REG_OP, REG_MODE, REG_FEATURES = 0x010, 0x04C, 0x0C4
REG_LUT_ADDR, REG_LUT_DATA = 0x0D0, 0x0D4
CTRL_START, CTRL_SCAN = 1 << 0, 1 << 1
STATUS_DONE, STATUS_ERROR, STATUS_BRICKS_VALID = 1 << 1, 1 << 2, 1 << 3
FEATURE_SHADE, FEATURE_SLICE, FEATURE_LEAP, FEATURE_BILINEAR = 1 << 0, 1 << 1, 1 << 2, 1 << 3
FEATURE_COMPOSITE = 1 << 5
MODE_COMPOSITE = 4
MODE_LEAP, MODE_SHADE, MODE_BILINEAR = 1 << 4, 1 << 5, 1 << 7
ID_VALUE = 0x54565201


class HostError(Exception):
    pass


class SerialPort:
    """A raw 8N1 serial port: pyserial when present, else termios (Linux)."""

    def __init__(self, dev, baud, timeout=5.0):
        self.timeout = timeout
        try:
            import serial  # type: ignore
            self.ser = serial.Serial(dev, baud, timeout=timeout)
            self.fd = None
            return
        except ImportError:
            self.ser = None
        import termios
        import tty
        try:
            self.fd = os.open(dev, os.O_RDWR | os.O_NOCTTY)
        except OSError as e:
            raise HostError("%s: cannot open the serial port (%s)" % (dev, e.strerror))
        tty.setraw(self.fd)
        attrs = termios.tcgetattr(self.fd)
        speed = getattr(termios, "B%d" % baud, None)
        if speed is None:
            raise HostError("--baud %d: not a speed this system's termios knows" % baud)
        attrs[4] = attrs[5] = speed
        attrs[2] &= ~(termios.CSTOPB | termios.PARENB | termios.CRTSCTS)
        attrs[2] |= termios.CS8 | termios.CLOCAL | termios.CREAD
        termios.tcsetattr(self.fd, termios.TCSANOW, attrs)
        termios.tcflush(self.fd, termios.TCIOFLUSH)

    def write(self, data):
        if self.ser is not None:
            self.ser.write(data)
            return
        view = memoryview(data)
        while view:
            n = os.write(self.fd, view)
            view = view[n:]

    def read(self, n):
        if self.ser is not None:
            data = self.ser.read(n)
        else:
            import select
            data = bytearray()
            deadline = time.monotonic() + self.timeout
            while len(data) < n:
                left = deadline - time.monotonic()
                if left <= 0:
                    break
                r, _, _ = select.select([self.fd], [], [], left)
                if r:
                    chunk = os.read(self.fd, n - len(data))
                    if chunk:
                        data += chunk
                        deadline = time.monotonic() + self.timeout
        if len(data) != n:
            raise HostError("serial: expected %d bytes, got %d (board not answering?)" % (n, len(data)))
        return bytes(data)


class Board:
    def __init__(self, port):
        self.port = port

    def _status(self, what, byte):
        if byte & 0xF0 != STATUS_BASE:
            raise HostError("%s: bad reply byte 0x%02x (is the bitstream loaded, the baud right?)" % (what, byte))
        if byte & 0x08:
            raise HostError("%s: the board lost a byte (framing error or overrun)" % what)
        if byte & 0x03:
            raise HostError("%s: AXI response %d" % (what, byte & 3))
        return byte

    def ping(self):
        self.port.write(bytes([OP_PING]))
        self._status("ping", self.port.read(1)[0])

    def write(self, addr, data):
        self.port.write(struct.pack("<BHI", OP_WRITE, addr, data & 0xFFFFFFFF))
        self._status("write 0x%03x" % addr, self.port.read(1)[0])

    def write_many(self, writes):
        """Writes streamed back to back (each answered by one status byte)."""
        msg = b"".join(struct.pack("<BHI", OP_WRITE, a, d & 0xFFFFFFFF) for a, d in writes)
        self.port.write(msg)
        acks = self.port.read(len(writes))
        for (a, _), b in zip(writes, acks):
            self._status("write 0x%03x" % a, b)

    def read(self, addr):
        self.port.write(struct.pack("<BH", OP_READ, addr))
        reply = self.port.read(5)
        self._status("read 0x%03x" % addr, reply[0])
        return struct.unpack("<I", reply[1:])[0]

    def load_flat(self, flat):
        self.port.write(struct.pack("<BII", OP_VOLUME, 0, len(flat)))
        for i in range(0, len(flat), 4096):
            self.port.write(flat[i:i + 4096])
        self._status("volume load", self.port.read(1)[0])

    def read_pixels(self, n):
        self.port.write(struct.pack("<BI", OP_PIXELS, n))
        data = self.port.read(6 * n + 1)
        st = data[-1]
        if st & 0x04:
            raise HostError("pixels: the stream's first-pixel flag was not where expected")
        self._status("pixels", st)
        return data[:-1]


def parse_dims(text, what):
    m = re.fullmatch(r"(\d+)x(\d+)x(\d+)", text)
    if not m:
        raise HostError("%s: dims must be NXxNYxNZ, not '%s'" % (what, text))
    dims = tuple(int(g) for g in m.groups())
    if not all(1 <= d <= 256 for d in dims):
        raise HostError("%s: each dim must be 1..256" % what)
    return dims


def read_volume(path, dims_arg):
    if dims_arg:
        dims = parse_dims(dims_arg, "--dims")
    else:
        m = re.search(r"\.(\d+x\d+x\d+)(\.raw)?$", os.path.basename(path))
        if not m:
            raise HostError("%s: no --dims and the name does not end in .NXxNYxNZ" % path)
        dims = parse_dims(m.group(1), path)
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError as e:
        raise HostError("%s: %s" % (path, e.strerror))
    if len(data) != dims[0] * dims[1] * dims[2]:
        raise HostError("%s: %d bytes, but %dx%dx%d 8-bit voxels are %d" %
                        (path, len(data), dims[0], dims[1], dims[2], dims[0] * dims[1] * dims[2]))
    return dims, data


def flat_layout(dims, data, lanes):
    """The skewed P-bank layout (bank = (x+y+z) mod P, word = x/P + SY*y + SZ*z) as the flat
    byte order word * P + bank that tvr_bram_volume and tvr_axi_read_master expect."""
    nx, ny, nz = dims
    sy = (nx + lanes - 1) // lanes
    sz = sy * ny
    flat = bytearray(sz * nz * lanes)
    shift = lanes.bit_length() - 1
    for z in range(nz):
        for y in range(ny):
            row = data[nx * (y + ny * z):nx * (y + ny * z) + nx]
            base = (sy * y + sz * z) * lanes
            for x in range(nx):
                flat[base + (x >> shift) * lanes + ((x + y + z) & (lanes - 1))] = row[x]
    return flat, sy, sz


def read_regs(path):
    writes = []
    try:
        with open(path) as f:
            for n, line in enumerate(f, 1):
                line = line.split("#", 1)[0].strip()
                if not line:
                    continue
                parts = line.split()
                if len(parts) != 2:
                    raise HostError("%s:%d: expected 'ADDR DATA'" % (path, n))
                try:
                    writes.append((int(parts[0], 0), int(parts[1], 0)))
                except ValueError:
                    raise HostError("%s:%d: not a number" % (path, n))
    except OSError as e:
        raise HostError("%s: %s" % (path, e.strerror))
    if not writes:
        raise HostError("%s: no register writes" % path)
    return writes


def png_chunk(tag, data):
    return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)


def write_png(path, w, h, rows, color_type, bit_depth):
    raw = b"".join(b"\x00" + r for r in rows)
    png = b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, bit_depth, color_type, 0, 0, 0))
    png += png_chunk(b"IDAT", zlib.compress(raw, 6)) + png_chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)


def board_lanes(board):
    ident = board.read(REG_ID)
    if ident != ID_VALUE:
        raise HostError("ID register reads 0x%08x, not 0x%08x: not a tvr core" % (ident, ID_VALUE))
    return board.read(REG_PARAMS) & 0xF


def cmd_load(board, path, dims_arg):
    lanes = board_lanes(board)
    dims, data = read_volume(path, dims_arg)
    flat, sy, sz = flat_layout(dims, data, lanes)
    # The geometry first: the core builds its brick map from the volume writes that follow.
    board.write(REG_VOL_DIMS, (dims[0] - 1) | (dims[1] - 1) << 8 | (dims[2] - 1) << 16)
    board.write(REG_VOL_SY, sy)
    board.write(REG_VOL_SZ, sz)
    t0 = time.monotonic()
    board.load_flat(flat)
    print("tvr_host: loaded %s (%dx%dx%d, P=%d, %d bytes) in %.1f s" %
          (path, dims[0], dims[1], dims[2], lanes, len(flat), time.monotonic() - t0))
    return dims, sy, sz


def check_frame(board, writes, path):
    """Refuses a frame the board's core cannot render; clears MODE.leap where it has no leaping."""
    regs = dict(writes)
    if REG_OUT_SIZE not in regs:
        raise HostError("%s: no OUT_SIZE write" % path)
    features = board.read(REG_FEATURES)
    if regs.get(REG_OP, 0) & 1 and not features & FEATURE_SLICE:
        raise HostError("%s: a slice, but this board's core is built without slices (FEATURES 0x%x)" %
                        (path, features))
    render = regs.get(REG_OP, 0) & 1 == 0
    mode = regs.get(REG_MODE, 0)
    if mode & MODE_SHADE and not features & FEATURE_SHADE:
        raise HostError("%s: a shaded frame, but this board's core is built without shading (FEATURES 0x%x)" %
                        (path, features))
    if render and mode & MODE_BILINEAR and not features & FEATURE_BILINEAR:
        raise HostError("%s: a bilinear warp, but this board's core has only the nearest warp (FEATURES 0x%x); "
                        "dump the registers with --warp nearest" % (path, features))
    if render and (mode & 7) == MODE_COMPOSITE and not features & FEATURE_COMPOSITE:
        raise HostError("%s: a composite frame, but this board's core is built without compositing (FEATURES 0x%x); "
                        "use firsthit, average, mip or minip" % (path, features))
    if render and mode & MODE_LEAP and not features & FEATURE_LEAP:
        # Leaping changes no pixel, only the number of samples: render without it.
        writes = [(a, d & ~MODE_LEAP if a == REG_MODE else d) for a, d in writes]
        print("tvr_host: this board's core has no space leaping: MODE.leap cleared (the same image)")
    return writes


def cmd_frame(board, args):
    writes = read_regs(args.regs)
    regs = dict(writes)
    lanes = board_lanes(board)
    if args.volume:
        dims, sy, sz = cmd_load(board, args.volume, args.dims)
        if REG_VOL_DIMS in regs:
            rd = regs[REG_VOL_DIMS]
            rdims = (1 + (rd & 0xFF), 1 + ((rd >> 8) & 0xFF), 1 + ((rd >> 16) & 0xFF))
            if rdims != tuple(dims):
                raise HostError("%s: registers are for a %dx%dx%d volume, %s is %dx%dx%d" %
                                ((args.regs,) + rdims + (args.volume,) + tuple(dims)))
        if regs.get(REG_VOL_SY, sy) != sy:
            raise HostError("%s: VOL_SY is %d, the board's P=%d needs %d (dump with --lanes %d)" %
                            (args.regs, regs[REG_VOL_SY], lanes, sy, lanes))
    writes = check_frame(board, writes, args.regs)
    w, h = regs[REG_OUT_SIZE] & 0xFFFF, regs[REG_OUT_SIZE] >> 16
    board.write_many(writes)  # the last write is CTRL START
    t0 = time.monotonic()
    data = board.read_pixels(w * h)
    secs = time.monotonic() - t0
    status = board.read(REG_STATUS)
    if status & 0x4:
        raise HostError("the core reports error code %d (STATUS 0x%08x)" % ((status >> 8) & 0xFF, status))
    cycles = board.read(REG_CNT_CYCLES)
    rows = [bytes(data[6 * (y * w + x) + c] for x in range(w) for c in range(4)) for y in range(h)]
    write_png(args.out, w, h, rows, 6, 8)
    if args.depth:
        drows = [b"".join(struct.pack(">H", data[6 * (y * w + x) + 4] | data[6 * (y * w + x) + 5] << 8)
                          for x in range(w)) for y in range(h)]
        write_png(args.depth, w, h, drows, 0, 16)
    print("tvr_host: %dx%d frame -> %s (%d core cycles, %.1f s over the UART)" % (w, h, args.out, cycles, secs))


def read_frames(path):
    """The frames of a register file: runs of writes, each ending with CTRL START."""
    frames, cur = [], []
    for a, d in read_regs(path):
        cur.append((a, d))
        if a == REG_CTRL and d & CTRL_START:
            frames.append(cur)
            cur = []
    if cur:
        raise HostError("%s: the last %d writes are not followed by CTRL START" % (path, len(cur)))
    return frames


def frame_delta(prev, writes):
    """The writes of a frame that change something after the frame `prev` (None: all of them):
    a plain register only when its value differs from the last one written, the LUT block
    (LUT_ADDR with its LUT_DATA runs) only when it differs from the last frame's; CTRL always."""
    def split(ws):
        regs, luts = [], []
        for a, d in ws:
            (luts if a in (REG_LUT_ADDR, REG_LUT_DATA) else regs).append((a, d))
        return regs, luts
    regs, luts = split(writes)
    if prev is None:
        return writes
    prev_regs, prev_luts = split(prev)
    last = dict(prev_regs)
    out = [(a, d) for a, d in regs[:-1] if a == REG_CTRL or last.get(a) != d]
    if luts != prev_luts:
        out += luts
    return out + regs[-1:]  # CTRL START last


def wait_status(board, bit, what, timeout):
    t0 = time.monotonic()
    while True:
        status = board.read(REG_STATUS)
        if status & STATUS_ERROR:
            raise HostError("%s: the core reports error code %d (STATUS 0x%08x)" % (what, (status >> 8) & 0xFF, status))
        if status & bit:
            return status
        if time.monotonic() - t0 > timeout:
            raise HostError("%s: no answer from the core in %.0f s (STATUS 0x%08x)" % (what, timeout, status))


def cmd_show(board, args):
    frames = read_frames(args.regs)
    if board_lanes(board) == 0:
        raise HostError("PARAMS reads P = 0")
    frames = [check_frame(board, f, args.regs) for f in frames]
    if args.image:
        try:
            with open(args.image, "rb") as f:
                image = f.read()
        except OSError as e:
            raise HostError("%s: %s" % (args.image, e.strerror))
        t0 = time.monotonic()
        board.load_flat(image)
        print("tvr_host: loaded %s (%d bytes) in %.1f s" % (args.image, len(image), time.monotonic() - t0))
    geometry = [(a, d) for a, d in frames[0] if a in (REG_VOL_DIMS, REG_VOL_SY, REG_VOL_SZ)]
    if len(geometry) != 3:
        raise HostError("%s: the first frame does not write VOL_DIMS, VOL_SY and VOL_SZ" % args.regs)
    board.write_many(geometry)
    board.write(REG_CTRL, CTRL_SCAN)
    wait_status(board, STATUS_BRICKS_VALID, "brick scan", args.wait)
    lines = []
    prev = None
    for n, writes in enumerate(frames):
        t0 = time.monotonic()
        delta = frame_delta(prev, writes)
        prev = writes
        board.write_many(delta)  # the last write is CTRL START
        wait_status(board, STATUS_DONE, "frame %d" % n, args.wait)
        cycles = board.read(REG_CNT_CYCLES)
        lines.append("frame %d: %d core cycles, %d register writes" % (n, cycles, len(delta)))
        print("tvr_host: frame %d on screen: %d core cycles, %d register writes (%.2f s here)" %
              (n, cycles, len(delta), time.monotonic() - t0))
    if args.stats:
        with open(args.stats, "w") as f:
            f.write("\n".join(lines) + "\n")


def main(argv):
    ap = argparse.ArgumentParser(description="drive a tvr board over its UART")
    ap.add_argument("--port", required=True, help="serial device, e.g. /dev/ttyUSB1")
    ap.add_argument("--baud", type=int, default=1000000)
    ap.add_argument("--timeout", type=float, default=5.0, help="seconds without a byte that count as no answer")
    sub = ap.add_subparsers(dest="cmd", required=True)
    sub.add_parser("ping")
    p = sub.add_parser("read"); p.add_argument("addr")
    p = sub.add_parser("write"); p.add_argument("addr"); p.add_argument("data")
    p = sub.add_parser("load"); p.add_argument("volume"); p.add_argument("--dims")
    p = sub.add_parser("frame")
    p.add_argument("--regs", required=True)
    p.add_argument("--volume")
    p.add_argument("--dims")
    p.add_argument("--out", required=True)
    p.add_argument("--depth")
    p = sub.add_parser("show")
    p.add_argument("--regs", required=True)
    p.add_argument("--image")
    p.add_argument("--stats")
    p.add_argument("--wait", type=float, default=60.0, help="seconds a scan or a frame may take")
    args = ap.parse_args(argv)
    try:
        board = Board(SerialPort(args.port, args.baud, args.timeout))
        if args.cmd == "ping":
            board.ping()
            print("tvr_host: board answers")
        elif args.cmd == "read":
            print("0x%08x" % board.read(int(args.addr, 0)))
        elif args.cmd == "write":
            board.write(int(args.addr, 0), int(args.data, 0))
        elif args.cmd == "load":
            cmd_load(board, args.volume, args.dims)
        elif args.cmd == "frame":
            cmd_frame(board, args)
        elif args.cmd == "show":
            cmd_show(board, args)
    except HostError as e:
        print("tvr_host: %s" % e, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

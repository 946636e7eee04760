"""Minimal PNG reading for the plot and report tests (no third-party modules).

read_png(path) -> (width, height, rows) with rows a list of bytes objects holding
RGB triplets, for 8-bit non-interlaced greyscale, RGB, palette and RGBA images (what
cairo and Chromium write). png_size(path) reads only the IHDR chunk.
"""
import struct
import zlib

SIGNATURE = b"\x89PNG\r\n\x1a\n"


def chunks(data):
    if data[:8] != SIGNATURE:
        raise ValueError("not a PNG file (bad signature)")
    pos = 8
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + length]
        (crc,) = struct.unpack(">I", data[pos + 8 + length:pos + 12 + length])
        if zlib.crc32(kind + body) & 0xFFFFFFFF != crc:
            raise ValueError("bad CRC in chunk %r" % kind)
        yield kind, body
        pos += 12 + length
        if kind == b"IEND":
            return
    raise ValueError("PNG without IEND")


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(33)
    if head[:8] != SIGNATURE or head[12:16] != b"IHDR":
        raise ValueError("%s: not a PNG file" % path)
    return struct.unpack(">II", head[16:24])


def read_png(path):
    with open(path, "rb") as f:
        data = f.read()
    ihdr, idat, palette = None, [], None
    for kind, body in chunks(data):
        if kind == b"IHDR":
            ihdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"PLTE":
            palette = body
    width, height, depth, color, _, _, interlace = ihdr
    if depth != 8 or interlace:
        raise ValueError("only 8-bit non-interlaced PNG supported (depth %d, interlace %d)" % (depth, interlace))
    channels = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}[color]
    raw = zlib.decompress(b"".join(idat))
    stride = width * channels
    rows, prev = [], bytearray(stride)
    pos = 0
    for _ in range(height):
        kind = raw[pos]
        line = bytearray(raw[pos + 1:pos + 1 + stride])
        pos += 1 + stride
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b = prev[i]
            c = prev[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + a) & 255
            elif kind == 2:
                line[i] = (line[i] + b) & 255
            elif kind == 3:
                line[i] = (line[i] + ((a + b) >> 1)) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                line[i] = (line[i] + pred) & 255
        prev = line
        if color == 2:
            rgb = bytes(line)
        elif color == 6:
            rgb = bytes(v for k, v in enumerate(line) if k % 4 != 3)
        elif color == 0:
            rgb = bytes(v for v in line for _ in range(3))
        elif color == 4:
            rgb = bytes(line[k] for k in range(0, stride, 2) for _ in range(3))
        else:
            rgb = b"".join(palette[3 * v:3 * v + 3] for v in line)
        rows.append(rgb)
    return width, height, rows


def write_png(path, width, height, rows):
    """RGB rows -> PNG (filter 0), for looking at crops."""
    raw = b"".join(b"\x00" + r for r in rows)
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)
    with open(path, "wb") as f:
        f.write(SIGNATURE + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(raw, 6)) + chunk(b"IEND", b""))


if __name__ == "__main__":
    import sys
    # pngtool.py crop IN OUT X Y W H
    if sys.argv[1] == "crop":
        w, h, rows = read_png(sys.argv[2])
        x, y, cw, chh = map(int, sys.argv[4:8])
        out = [r[3 * x:3 * (x + cw)] for r in rows[y:y + chh]]
        write_png(sys.argv[3], cw, chh, out)

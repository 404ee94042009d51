#!/usr/bin/env python3
"""Pictures of the two planes a Utah-layout memory dump holds during a band, for the docs.

usage: docs/plane_pictures.py DUMP.fb DEPTH.png INTENSITY.png
(make the dump with: fb76 render SCENE -o PICTURE --dump DUMP.fb --dump-band N)
Standard library only: the dump is 131,072 little-endian words, the depth plane first.
"""
import struct
import sys
import zlib

WIDTH, LINES = 512, 128


def write_grey_png(path, rows):
    raw = b"".join(b"\x00" + bytes(row) for row in rows)
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    header = struct.pack(">IIBBBBB", WIDTH, len(rows), 8, 0, 0, 0, 0)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def main():
    dump, depth_png, intensity_png = sys.argv[1:4]
    words = struct.unpack("<131072H", open(dump, "rb").read())
    depth, intensity = words[:65536], words[65536:]
    used = [d for d in depth if d != 0xFFFF] or [0]
    near, far = min(used), max(used)
    def shade_depth(d):  # nearest white, farthest dark grey, empty (65535) black
        return 0 if d == 0xFFFF else 255 - (d - near) * 190 // max(1, far - near)
    write_grey_png(depth_png, [[shade_depth(d) for d in depth[y * WIDTH:(y + 1) * WIDTH]] for y in range(LINES)])
    write_grey_png(intensity_png, [[(i * 255 + 32767) // 65535 for i in intensity[y * WIDTH:(y + 1) * WIDTH]]
                                   for y in range(LINES)])


if __name__ == "__main__":
    main()

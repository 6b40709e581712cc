#!/usr/bin/env python3
"""Writes the PNG seed corpus of fuzz_map_png (tests/fuzz/corpus/png/): tiny maps of every
colour type and bit depth the loader accepts, and headers it must reject (0x0, 100000x100000,
truncated, bad CRC, bad IHDR, not a PNG). Deterministic: rerunning gives the same bytes.
Usage: /usr/bin/python3 tests/fuzz/make_png_seeds.py [out-dir]"""
import os
import struct
import sys
import zlib

SIG = b"\x89PNG\r\n\x1a\n"


def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


def ihdr(w, h, depth, ctype, interlace=0):
    return chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, depth, ctype, 0, 0, interlace))


def png(w, h, depth, ctype, rows, extra=b""):
    raw = b"".join(b"\0" + r for r in rows)
    return SIG + ihdr(w, h, depth, ctype) + extra + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")


def dark(x, y):
    return (x + y) % 3 == 0


def packbits(values, depth):
    bits = "".join(format(v, "0%db" % depth) for v in values)
    bits += "0" * (-len(bits) % 8)
    return bytes(int(bits[i:i + 8], 2) for i in range(0, len(bits), 8))


def adam7(w, h, pixel):
    """Raw scanlines of an 8-bit gray image in Adam7 pass order."""
    passes = [(0, 0, 8, 8), (4, 0, 8, 8), (0, 4, 4, 8), (2, 0, 4, 4), (0, 2, 2, 4), (1, 0, 2, 2), (0, 1, 1, 2)]
    raw = b""
    for x0, y0, dx, dy in passes:
        xs, ys = range(x0, w, dx), range(y0, h, dy)
        if xs and ys:
            for y in ys:
                raw += b"\0" + bytes(pixel(x, y) for x in xs)
    return raw


def valid_maps():
    w, h = 6, 4
    grid = lambda f: [f(y) for y in range(h)]  # noqa: E731
    out = {
        "gray8.png": png(w, h, 8, 0, grid(lambda y: bytes(0 if dark(x, y) else 255 for x in range(w)))),
        "gray8_threshold.png": png(4, 1, 8, 0, [bytes([127, 128, 0, 255])]),
        "gray16.png": png(w, h, 16, 0, grid(lambda y: b"".join(
            struct.pack(">H", 0 if dark(x, y) else 65535) for x in range(w)))),
        "gray_alpha.png": png(w, h, 8, 4, grid(lambda y: b"".join(
            bytes([0 if dark(x, y) else 255, 7]) for x in range(w)))),
        "rgb.png": png(w, h, 8, 2, grid(lambda y: b"".join(
            bytes([255, 0, 0]) if dark(x, y) else bytes([0, 255, 0]) for x in range(w)))),
        "rgba.png": png(w, h, 8, 6, grid(lambda y: b"".join(
            bytes([10, 20, 30, 0]) if dark(x, y) else bytes([200, 200, 200, 255]) for x in range(w)))),
        "rgb16.png": png(2, 2, 16, 2, [b"\0\0\xff\xff\0\0" * 2, b"\xff\xff" * 6]),
        "one_pixel.png": png(1, 1, 8, 0, [b"\xff"]),
        "all_dark.png": png(3, 3, 8, 0, [b"\0\0\0"] * 3),
    }
    for d in (1, 2, 4):
        top = (1 << d) - 1
        out["gray%d.png" % d] = png(w, h, d, 0, grid(lambda y: packbits([0 if dark(x, y) else top for x in range(w)], d)))
    plte = chunk(b"PLTE", bytes([0, 0, 0, 255, 255, 255, 0, 0, 255]))
    out["palette.png"] = png(w, h, 8, 3, grid(lambda y: bytes(0 if dark(x, y) else 1 for x in range(w))), plte)
    out["palette2.png"] = png(w, h, 2, 3, grid(lambda y: packbits([2 if dark(x, y) else 1 for x in range(w)], 2)), plte)
    out["interlaced.png"] = (SIG + ihdr(9, 9, 8, 0, 1) +
                             chunk(b"IDAT", zlib.compress(adam7(9, 9, lambda x, y: 0 if dark(x, y) else 255))) +
                             chunk(b"IEND", b""))
    return out


def invalid_maps(good):
    flipped = bytearray(good)
    flipped[40] ^= 0x55
    idat = chunk(b"IDAT", zlib.compress(b"\0" * 64))
    return {
        "zero_by_zero.png": SIG + ihdr(0, 0, 8, 0) + chunk(b"IEND", b""),
        "huge_header.png": SIG + ihdr(100000, 100000, 8, 2) + idat + chunk(b"IEND", b""),
        "max_side_truncated.png": SIG + ihdr(8192, 8192, 8, 0) + chunk(b"IDAT", zlib.compress(b"\0" * 100)) +
                                  chunk(b"IEND", b""),
        "truncated.png": good[:len(good) - 20],
        "truncated_header.png": good[:20],
        "bad_crc.png": bytes(flipped),
        "bad_ihdr.png": SIG + ihdr(4, 4, 3, 2) + chunk(b"IEND", b""),
        "not_png.png": b"GIF89a\x01\0\x01\0",
        "empty.png": b"",
    }


def main():
    out_dir = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "corpus", "png")
    seeds = valid_maps()
    seeds.update(invalid_maps(seeds["rgb.png"]))
    os.makedirs(out_dir, exist_ok=True)
    for name, data in sorted(seeds.items()):
        with open(os.path.join(out_dir, name), "wb") as f:
            f.write(data)
    print("wrote %d seeds, %d bytes, to %s" % (len(seeds), sum(map(len, seeds.values())), out_dir))


if __name__ == "__main__":
    main()

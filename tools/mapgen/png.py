"""A minimal 8-bit grayscale PNG writer (zlib + struct, no third-party packages)."""

import struct
import zlib


def _chunk(kind, data):
    body = kind + data
    return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)


def encode_gray(width, height, pixels):
    """PNG bytes of a width x height 8-bit gray image; `pixels` is row-major, one byte each.

    Every row uses filter 0 and the stream is compressed at level 9, so equal pixels give
    byte-identical files (for a given zlib version).
    """
    raw = bytearray()
    for y in range(height):
        raw.append(0)
        raw.extend(pixels[y * width:(y + 1) * width])
    header = struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + _chunk(b"IHDR", header)
            + _chunk(b"IDAT", zlib.compress(bytes(raw), 9)) + _chunk(b"IEND", b""))


def grid_to_png(grid):
    """PNG bytes of an occupancy grid: rock 0 (black), free 255 (white)."""
    pixels = bytes(0 if v else 255 for v in grid.cells)
    return encode_gray(grid.width, grid.height, pixels)

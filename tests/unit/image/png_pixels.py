#!/usr/bin/env python3
"""An independent PNG decoder for the tests (python3's zlib; no libpng, no stb): reads an 8-bit
RGBA, non-interlaced PNG, checks its signature, every chunk's CRC, the zlib stream's Adler-32
and the row filters (all five kinds), and writes the pixels as raw RGBA bytes.

Usage: png_pixels.py IN.png OUT.rgba   (prints WIDTHxHEIGHT; exit 1 with a reason otherwise)"""
import struct
import sys
import zlib


def fail(reason):
    sys.exit(f"png_pixels: {reason}")


def chunks(data):
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail("no PNG signature")
    at = 8
    while at < len(data):
        if at + 12 > len(data):
            fail("a chunk is cut short")
        length, kind = struct.unpack(">I4s", data[at:at + 8])
        body = data[at + 8:at + 8 + length]
        (crc,) = struct.unpack(">I", data[at + 8 + length:at + 12 + length])
        if zlib.crc32(kind + body) != crc:
            fail(f"bad CRC in {kind!r}")
        yield kind, body
        at += 12 + length


def paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    return a if pa <= pb and pa <= pc else (b if pb <= pc else c)


def unfilter(raw, width, height, bpp=4):
    stride = width * bpp
    if len(raw) != height * (stride + 1):
        fail(f"{len(raw)} bytes of image data, {height * (stride + 1)} expected")
    out = bytearray()
    prior = bytearray(stride)
    for y in range(height):
        kind = raw[y * (stride + 1)]
        row = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = row[i - bpp] if i >= bpp else 0
            b = prior[i]
            c = prior[i - bpp] if i >= bpp else 0
            if kind == 0:
                predictor = 0
            elif kind == 1:
                predictor = a
            elif kind == 2:
                predictor = b
            elif kind == 3:
                predictor = (a + b) // 2
            elif kind == 4:
                predictor = paeth(a, b, c)
            else:
                fail(f"row {y} has filter type {kind}")
            row[i] = (row[i] + predictor) & 0xFF
        out += row
        prior = row
    return bytes(out)


def main():
    if len(sys.argv) != 3:
        fail("usage: png_pixels.py IN.png OUT.rgba")
    with open(sys.argv[1], "rb") as f:
        data = f.read()
    header, idat, ended = None, b"", False
    for kind, body in chunks(data):
        if ended:
            fail("data after IEND")
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        elif kind == b"IEND":
            ended = True
    if header is None or not ended:
        fail("no IHDR or no IEND")
    width, height, depth, colour, compression, filtering, interlace = header
    if (depth, colour, compression, filtering, interlace) != (8, 6, 0, 0, 0):
        fail(f"not 8-bit RGBA non-interlaced: {header}")
    pixels = unfilter(zlib.decompress(idat), width, height)  # checks the Adler-32
    with open(sys.argv[2], "wb") as f:
        f.write(pixels)
    print(f"{width}x{height}")


main()

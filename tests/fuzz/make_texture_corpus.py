#!/usr/bin/env python3
"""Writes the seed corpus of fuzz_texture (tests/fuzz/corpus_texture/): tiny images of each
kind stb_image decoded, so the fuzzer started from every decoder's happy path (the loader now
reads PNG only, with libspng: the other kinds are seeds of files it must refuse). Run once by
hand; the files are checked in (the build and the tests never run this script)."""
import os
import struct
import sys
import zlib

out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "corpus_texture")
os.makedirs(out, exist_ok=True)


def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def png(w, h, depth, colour, rows, interlace=0, extra=b""):
    ihdr = struct.pack(">IIBBBBB", w, h, depth, colour, 0, 0, interlace)
    raw = b"".join(b"\x00" + r for r in rows)  # filter 0 on every row
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + extra +
            chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def write(name, data):
    with open(os.path.join(out, name), "wb") as f:
        f.write(data)


write("rgba_1x1.png", png(1, 1, 8, 6, [bytes([255, 0, 0, 128])]))
rgb = png(3, 2, 8, 2, [bytes(range(9)), bytes(range(100, 109))])
write("rgb_3x2.png", rgb)
write("grey_4x4.png", png(4, 4, 8, 0, [bytes([i * 16 + j for j in range(4)]) for i in range(4)]))
write("palette_2x2.png", png(2, 2, 8, 3, [b"\x00\x01", b"\x01\x00"],
                             extra=chunk(b"PLTE", b"\xff\x00\x00\x00\x00\xff") + chunk(b"tRNS", b"\x80")))
write("grey_alpha16_2x2.png",
      png(2, 2, 16, 4, [b"\x12\x34\xff\xff\x56\x78\x00\x00", b"\x9a\xbc\x80\x00\xde\xf0\x40\x00"]))
# Adam7 needs its seven passes; a 1x1 image has only the first (one row of one pixel).
write("adam7_1x1.png", png(1, 1, 8, 2, [b"\x10\x20\x30"], interlace=1))
write("truncated.png", rgb[:45])
# BMP: 2x2, 24 bits, bottom-up rows padded to 4 bytes.
pixels = b"\x00\x00\xff\x00\xff\x00\x00\x00" + b"\xff\x00\x00\xff\xff\xff\x00\x00"
write("bgr_2x2.bmp", b"BM" + struct.pack("<IHHI", 54 + len(pixels), 0, 0, 54) +
      struct.pack("<IiiHHIIiiII", 40, 2, 2, 1, 24, 0, len(pixels), 2835, 2835, 0, 0) + pixels)
# TGA: 2x2 uncompressed true colour, and the same run-length encoded.
write("rgb_2x2.tga", struct.pack("<BBBHHBHHHHBB", 0, 0, 2, 0, 0, 0, 0, 0, 2, 2, 24, 0) +
      b"\x00\x00\xff\x00\xff\x00\xff\x00\x00\xff\xff\xff")
write("rle_2x2.tga", struct.pack("<BBBHHBHHHHBB", 0, 0, 10, 0, 0, 0, 0, 0, 2, 2, 24, 0) +
      b"\x83\x10\x20\x30")
write("rgb_2x2.ppm", b"P6\n2 2\n255\n" + bytes(range(12)))
write("grey_2x1.pgm", b"P5 2 1 255 \x00\xff")
# GIF89a, 1x1, a two-colour global palette, one LZW-coded pixel.
write("one_1x1.gif", b"GIF89a\x01\x00\x01\x00\x80\x00\x00\xff\x00\x00\x00\x00\xff"
      b",\x00\x00\x00\x00\x01\x00\x01\x00\x00\x02\x02D\x01\x00;")
write("header_only_16384.png", b"\x89PNG\r\n\x1a\n" +
      chunk(b"IHDR", struct.pack(">IIBBBBB", 16384, 16384, 8, 6, 0, 0, 0)))

#!/usr/bin/python3
"""Writes the binary files of pbrcheck's bad-input corpus (tests/corpus/): broken images, the
glTF buffers and a truncated GLB. The text files (scenes, sweeps, glTF JSON, GLSL, results) are
written by hand and committed as they are; corpus.json says what each file must make pbrcheck say
(tests/bad_input_corpus_test.cpp checks it).

Run from anywhere with the Python standard library alone (the outputs are committed; rerunning
rewrites them byte for byte):

    /usr/bin/python3 tests/corpus/make_corpus.py
"""

import math
import os
import random
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))


def write(relative, data):
    path = os.path.join(HERE, relative)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        f.write(data)
    assert len(data) < 64 * 1024, relative


# --- Radiance RGBE (.hdr) ----------------------------------------------------------------------


def rgbe(r, g, b):
    m = max(r, g, b)
    if m < 1e-32:
        return bytes(4)
    mantissa, exponent = math.frexp(m)
    scale = mantissa * 256.0 / m
    return bytes([int(r * scale), int(g * scale), int(b * scale), exponent + 128])


def hdr_header(width, height):
    return b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y %d +X %d\n" % (height, width)


def hdr_pixels(width, height):
    # Flat (not run-length encoded) scanlines: a smooth gradient, never starting with 2, 2.
    out = bytearray()
    for y in range(height):
        for x in range(width):
            out += rgbe(0.2 + 0.1 * x, 0.5, 0.3 + 0.2 * y)
    return bytes(out)


# --- OpenEXR, uncompressed scanlines ------------------------------------------------------------

HALF, FLOAT = 1, 2


def exr_attribute(name, type_name, value):
    return name.encode() + b"\0" + type_name.encode() + b"\0" + struct.pack("<i", len(value)) + value


def exr_header(width, height, names, pixel_type, compression, window, extra=()):
    """The attributes of one header, each channel in `names` (sorted) of `pixel_type`."""
    chlist = b"".join(n.encode() + b"\0" + struct.pack("<iB3xii", pixel_type, 0, 1, 1)
                      for n in names) + b"\0"
    display = struct.pack("<iiii", 0, 0, width - 1, height - 1)
    return b"".join([
        exr_attribute("channels", "chlist", chlist),
        exr_attribute("compression", "compression", bytes([compression])),
        exr_attribute("dataWindow", "box2i", struct.pack("<iiii", *window)),
        exr_attribute("displayWindow", "box2i", display),
        exr_attribute("lineOrder", "lineOrder", b"\0"),
        exr_attribute("pixelAspectRatio", "float", struct.pack("<f", 1.0)),
        exr_attribute("screenWindowCenter", "v2f", struct.pack("<ff", 0.0, 0.0)),
        exr_attribute("screenWindowWidth", "float", struct.pack("<f", 1.0)),
    ] + list(extra)) + b"\0"


def exr(width, height, texels, pixel_type=FLOAT, compression=0, lines_per_block=1,
        data_window=None, names=None, extra=(), flags=0):
    """texels[y][x] = (r, g, b), stored uncompressed (compression 0); channels sorted by name:
    B, G, R. texels None: the header and an offset table of zeros, no pixels (for a header that
    claims a size; DWAB, compression 9, has 256 lines a block, so the table stays small). Other
    `names` (sorted) each hold the texel's first value."""
    window = data_window or (0, 0, width - 1, height - 1)
    header = exr_header(width, height, names or ["B", "G", "R"], pixel_type, compression, window,
                        extra)
    start = b"\x76\x2f\x31\x01" + struct.pack("<i", 2 | flags) + header
    if texels is None:
        blocks = max(0, (window[3] - window[1] + lines_per_block) // lines_per_block)
        return start + bytes(8 * blocks)
    assert compression == 0 and lines_per_block == 1
    fmt = "<%d%s" % (width, "e" if pixel_type == HALF else "f")
    lines = []
    for y in range(height):
        data = b"".join(struct.pack(fmt, *[texels[y][x][c] for x in range(width)])
                        for c in ((2, 1, 0) if names is None else [0] * len(names)))  # B, G, R
        lines.append(struct.pack("<ii", y, len(data)) + data)
    offsets_table, position = b"", len(start) + 8 * height
    for line in lines:
        offsets_table += struct.pack("<Q", position)
        position += len(line)
    return start + offsets_table + b"".join(lines)


def exr_multipart(width, height, parts, value=0.5):
    """A multi-part OpenEXR (version flag bit 12): parts = [(name, channel names)], each of float
    scanlines, uncompressed, every texel `value`. Each header adds name, type and chunkCount; the
    headers end with an empty one; then each part's offset table; each chunk starts with its part
    number."""
    window = (0, 0, width - 1, height - 1)
    headers = b"".join(exr_header(width, height, names, FLOAT, 0, window, extra=[
        exr_attribute("chunkCount", "int", struct.pack("<i", height)),
        exr_attribute("name", "string", name.encode()),
        exr_attribute("type", "string", b"scanlineimage")]) for name, names in parts) + b"\0"
    start = b"\x76\x2f\x31\x01" + struct.pack("<i", 2 | 0x1000) + headers
    chunks = []
    for part, (_, names) in enumerate(parts):
        data = struct.pack("<%df" % (width * len(names)), *([value] * (width * len(names))))
        chunks.append([struct.pack("<iii", part, y, len(data)) + data for y in range(height)])
    position = len(start) + 8 * height * len(parts)
    tables = b""
    for part_chunks in chunks:
        for chunk in part_chunks:
            tables += struct.pack("<Q", position)
            position += len(chunk)
    return start + tables + b"".join(b"".join(c) for c in chunks)


def grey_texels(width, height, value=0.5):
    return [[(value, value, value) for _ in range(width)] for _ in range(height)]


def with_texel(texels, x, y, channel, value):
    rgb = list(texels[y][x])
    rgb[channel] = value
    texels[y][x] = tuple(rgb)
    return texels


# --- PNG ---------------------------------------------------------------------------------------


def png_chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def png(width, height, rows=None, idat=None):
    ihdr = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)  # 8-bit RGB
    if idat is None:
        idat = zlib.compress(b"".join(b"\0" + row for row in rows), 9)
    return (b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", ihdr) + png_chunk(b"IDAT", idat) +
            png_chunk(b"IEND", b""))


def noise_rows(width, height):
    rng = random.Random(20261213)  # noise compresses badly, so a cut lands inside the pixels
    return [bytes(rng.randrange(256) for _ in range(3 * width)) for _ in range(height)]


def main():
    # .hdr
    good_hdr = hdr_header(8, 4) + hdr_pixels(8, 4)
    write("images/hdr_truncated.hdr", good_hdr[:len(hdr_header(8, 4)) + 4 * 8 + 10])
    write("images/hdr_no_resolution.hdr", b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n" +
          b"this line should say -Y 4 +X 8\n" + hdr_pixels(8, 4))
    # A run-length encoded scanline (2, 2, width) whose first run overflows the row.
    write("images/hdr_bad_rle.hdr", hdr_header(16, 8) + bytes([2, 2, 0, 16]) +
          bytes([128 + 100, 7]) * 4 + bytes(64))
    write("images/hdr_huge.hdr", hdr_header(200000, 100000) + hdr_pixels(8, 1))
    write("images/hdr_zero_height.hdr", hdr_header(8, 0))

    # .exr
    nan = float("nan")
    inf = float("inf")
    write("images/exr_nan.exr", exr(8, 4, with_texel(grey_texels(8, 4), 3, 1, 1, nan)))
    write("images/exr_positive_inf.exr", exr(8, 4, with_texel(grey_texels(8, 4), 5, 2, 0, inf)))
    write("images/exr_negative_inf.exr",
          exr(8, 4, with_texel(grey_texels(8, 4), 0, 3, 2, -inf), pixel_type=HALF))
    write("images/exr_negative.exr", exr(8, 4, with_texel(grey_texels(8, 4), 6, 0, 0, -0.5)))
    good_exr = exr(8, 4, grey_texels(8, 4))
    write("images/exr_truncated.exr", good_exr[:len(good_exr) - 150])
    write("images/exr_corrupt_header.exr", good_exr[:8] + b"\xff" * 40 + good_exr[48:])
    # 40000 x 20000 in the header, no pixels behind it.
    write("images/exr_huge.exr", exr(40000, 20000, None, pixel_type=HALF, compression=9,
                                     lines_per_block=256))
    # A data window with xMax < xMin: no pixels at all.
    write("images/exr_empty_data_window.exr", exr(8, 4, None, data_window=(5, 0, 4, 3)))
    # Windows and tiles that OpenEXR sizes its buffers by before any pixel: a data window 2^24
    # pixels wide in a file of a few hundred bytes (found by fuzz_environment_million: over 10 s
    # under ASan), and 2^17 x 2^17 tiles (version flag bit 9: a single-part tiled file).
    write("images/exr_wide_data_window.exr", exr(8, 4, None, data_window=(0, 0, 16777222, 0)))
    write("images/exr_huge_tiles.exr", exr(8, 4, None, flags=0x200, extra=[
        exr_attribute("tiles", "tiledesc", struct.pack("<IIB", 131072, 131072, 0))]))
    # A channel list (55 bytes) declared 8 bytes longer: OpenEXR reads the list by its entries and
    # the next attribute from where it ended, so the two readings of the header part there (found
    # by fuzz_environment_million: the attribute OpenEXR then read claimed gigabytes).
    at = good_exr.index(b"channels\0chlist\0") + len(b"channels\0chlist\0")
    write("images/exr_channel_list_size.exr", good_exr[:at] + struct.pack("<i", 63) +
          good_exr[at + 4:at + 4 + 55] + bytes(8) + good_exr[at + 4 + 55:])
    # A float attribute declared as 12 bytes: OpenEXR reads 4 and the next attribute after them.
    at = good_exr.index(b"pixelAspectRatio\0float\0") + len(b"pixelAspectRatio\0float\0")
    write("images/exr_float_of_12_bytes.exr", good_exr[:at] + struct.pack("<i", 12) +
          good_exr[at + 4:at + 8] + bytes(8) + good_exr[at + 8:])
    # CIE XYZ, two colour layers and no unnamed one, two parts: which RGB is meant is not known.
    write("images/exr_xyz.exr", exr(8, 4, grey_texels(8, 4), names=["X", "Y", "Z"]))
    write("images/exr_two_layers.exr", exr(8, 4, grey_texels(8, 4), names=[
        "diffuse.B", "diffuse.G", "diffuse.R", "specular.B", "specular.G", "specular.R"]))
    write("images/exr_multipart.exr", exr_multipart(8, 4, [("beauty", ["B", "G", "R"]),
                                                           ("depth", ["Z"])]))

    # .png
    rows = noise_rows(64, 32)
    good_png = png(64, 32, rows)
    write("images/png_truncated.png", good_png[:len(good_png) // 2])
    # One byte of the compressed pixels changed: the chunk's CRC no longer matches.
    idat_at = good_png.index(b"IDAT") + 4
    broken = bytearray(good_png)
    broken[idat_at + 100] ^= 0xFF
    write("images/png_bad_crc.png", bytes(broken))
    # A valid chunk (its CRC matches) whose content is not zlib data.
    write("images/png_bad_zlib.png", png(64, 32, idat=b"this is not zlib data" * 8))
    write("images/png_not_an_image.png", b"Not a PNG: a text file with an image's name.\n")
    write("images/png_empty.png", b"")
    # Headers only: 40000 pixels a side, and 32768 x 16384 (2^29 pixels).
    write("images/png_huge_side.png", png(40000, 20000, idat=zlib.compress(b"\0" * 64)))
    write("images/png_huge_area.png", png(32768, 16384, idat=zlib.compress(b"\0" * 64)))
    write("images/png_16k_environment.png", png(16384, 8192, idat=zlib.compress(b"\0" * 64)))
    write("images/png_zero_width.png", png(0, 32, idat=zlib.compress(b"\0" * 32)))

    # glTF buffers: a triangle's positions (3 x VEC3 FLOAT, 36 bytes), then its indices (3 x
    # UNSIGNED_SHORT, 6 bytes) and 2 bytes of padding: 44 bytes.
    positions = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
    write("gltf/triangle.bin", positions + struct.pack("<3H", 0, 1, 2) + b"\0\0")
    # Declared as 44 bytes by short_bin.gltf, but only 20 there.
    write("gltf/short.bin", positions[:20])
    # A GLB whose JSON chunk claims more bytes than the file holds.
    json_chunk = b'{"asset": {"version": "2.0"}, "scenes": [{"nodes": []}]}    '
    glb = (b"glTF" + struct.pack("<II", 2, 12 + 8 + len(json_chunk)) +
           struct.pack("<I", len(json_chunk)) + b"JSON" + json_chunk)
    write("gltf/truncated.glb", glb[:40])


if __name__ == "__main__":
    main()

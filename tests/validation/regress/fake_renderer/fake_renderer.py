#!/usr/bin/env python3
"""A stand-in for a user's renderer in the tests of `warpbench regress --renderer`.

It renders the scene file it is given with our own `warpbench render` (which
reads the sample count and seed that regress wrote into the scene copy), can
make the image wrong on purpose, and can fail in each way a real renderer
fails:

  fake_renderer.py --warpbench PATH [--scale F] [--block-scale F] [--fail MODE]
                   [--spp N --seed S] (--out OUT.exr | --beside) SCENE

  --scale F        every pixel times F (a renderer F - 1 too bright)
  --block-scale F  the 16x16 pixels at (8, 8) times F (a local defect)
  --beside         write SCENE's stem + .exr beside it (as Nori does)
  --mitsuba VARIANT  render with Mitsuba 3's `mitsuba -m VARIANT` instead of
                   warpbench (for docs/validation.md's power measurement:
                   Mitsuba made wrong on purpose)
  --fail MODE      exit3 (a message on stderr, status 3), segv (killed by
                   SIGSEGV), hang (sleeps), nofile (exits 0, writes nothing),
                   wrongsize (one column short), nan (one NaN pixel),
                   same-seed (ignores the seed: every render identical)

Reading the ZIP-compressed EXR that warpbench writes and writing an
uncompressed one take the OpenEXR file layout (openexr.com, "OpenEXR File
Layout"): magic, version, header attributes, a chunk offset table, chunks.
"""
import argparse
import os
import signal
import struct
import subprocess
import sys
import tempfile
import time
import zlib

HALF, FLOAT = 1, 2


def read_header(data, pos):
    attributes = {}
    while data[pos] != 0:
        end = data.index(b"\0", pos)
        name = data[pos:end].decode()
        type_end = data.index(b"\0", end + 1)
        kind = data[end + 1:type_end].decode()
        size = struct.unpack_from("<i", data, type_end + 1)[0]
        attributes[name] = (kind, data[type_end + 5:type_end + 5 + size])
        pos = type_end + 5 + size
    return attributes, pos + 1


def parse_channels(value):
    channels, pos = [], 0
    while value[pos] != 0:
        end = value.index(b"\0", pos)
        pixel_type = struct.unpack_from("<i", value, end + 1)[0]
        channels.append((value[pos:end].decode(), pixel_type))
        pos = end + 1 + 16
    return channels


def unzip_chunk(packed):
    """EXR ZIP: zlib, then undo the byte predictor and the two-half interleave."""
    t = bytearray(zlib.decompress(packed))
    for i in range(1, len(t)):
        t[i] = (t[i - 1] + t[i] - 128) & 0xFF
    half = (len(t) + 1) // 2
    out = bytearray(len(t))
    out[0::2] = t[:half]
    out[1::2] = t[half:]
    return bytes(out)


def read_exr(path):
    """{channel name: list of rows of floats}, width, height."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:4] != b"\x76\x2f\x31\x01":
        sys.exit(f"fake_renderer: {path} is not an EXR")
    attributes, pos = read_header(data, 8)
    channels = parse_channels(attributes["channels"][1])
    x0, y0, x1, y1 = struct.unpack("<iiii", attributes["dataWindow"][1])
    width, height = x1 - x0 + 1, y1 - y0 + 1
    compression = attributes["compression"][1][0]
    lines_per_chunk = {0: 1, 2: 1, 3: 16}[compression]
    chunks = (height + lines_per_chunk - 1) // lines_per_chunk
    offsets = struct.unpack_from(f"<{chunks}Q", data, pos)
    image = {name: [] for name, _ in channels}
    for offset in offsets:
        y, size = struct.unpack_from("<ii", data, offset)
        raw = data[offset + 8:offset + 8 + size]
        lines = min(lines_per_chunk, y1 + 1 - y)
        line_bytes = sum(width * (2 if t == HALF else 4) for _, t in channels)
        if compression != 0 and size < lines * line_bytes:
            raw = unzip_chunk(raw)
        pos = 0
        for _ in range(lines):
            for name, pixel_type in channels:
                if pixel_type not in (HALF, FLOAT):
                    sys.exit("fake_renderer: only half and float channels")
                code, bytes_per = ("e", 2) if pixel_type == HALF else ("f", 4)
                image[name].append(list(struct.unpack_from(f"<{width}{code}", raw, pos)))
                pos += bytes_per * width
    return image, width, height


def attribute(name, kind, value):
    return name.encode() + b"\0" + kind.encode() + b"\0" + struct.pack("<i", len(value)) + value


def write_exr(path, image, width, height):
    """Uncompressed scanline EXR of float channels, written to a temporary file and renamed."""
    names = sorted(image)
    chlist = b"".join(n.encode() + b"\0" + struct.pack("<iB3xii", FLOAT, 0, 1, 1) for n in names) + b"\0"
    window = struct.pack("<iiii", 0, 0, width - 1, height - 1)
    header = (b"\x76\x2f\x31\x01" + struct.pack("<i", 2) + attribute("channels", "chlist", chlist)
              + attribute("compression", "compression", b"\0") + attribute("dataWindow", "box2i", window)
              + attribute("displayWindow", "box2i", window) + attribute("lineOrder", "lineOrder", b"\0")
              + attribute("pixelAspectRatio", "float", struct.pack("<f", 1))
              + attribute("screenWindowCenter", "v2f", struct.pack("<ff", 0, 0))
              + attribute("screenWindowWidth", "float", struct.pack("<f", 1)) + b"\0")
    line_bytes = 8 + 4 * width * len(names)
    table = struct.pack(f"<{height}Q", *(len(header) + 8 * height + y * line_bytes for y in range(height)))
    lines = b"".join(struct.pack("<ii", y, 4 * width * len(names))
                     + b"".join(struct.pack(f"<{width}f", *image[n][y]) for n in names) for y in range(height))
    with open(path + ".tmp", "wb") as f:
        f.write(header + table + lines)
    os.replace(path + ".tmp", path)


def scale_with_mitsuba(rendered, out, args):
    """Mitsuba writes PIZ-compressed half floats: read and write them with its own Bitmap."""
    import mitsuba as mi
    import numpy as np

    mi.set_variant("scalar_rgb")
    pixels = np.array(mi.Bitmap(rendered), dtype=np.float32)[:, :, :3] * args.scale
    pixels[8:24, 8:24, :] *= args.block_scale
    mi.Bitmap(pixels, mi.Bitmap.PixelFormat.RGB).write(out)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--warpbench", required=True)
    parser.add_argument("--scale", type=float, default=1.0)
    parser.add_argument("--block-scale", type=float, default=1.0)
    parser.add_argument("--fail", default="")
    parser.add_argument("--spp")
    parser.add_argument("--seed")
    parser.add_argument("--out")
    parser.add_argument("--beside", action="store_true")
    parser.add_argument("--mitsuba")
    parser.add_argument("scene")
    args = parser.parse_args()

    if args.fail == "exit3":
        print("fake renderer: line one of the complaint", file=sys.stderr)
        print("fake renderer: cannot parse the scene (on purpose)", file=sys.stderr)
        sys.exit(3)
    if args.fail == "segv":
        print("fake renderer: about to crash", file=sys.stderr, flush=True)
        os.kill(os.getpid(), signal.SIGSEGV)
    if args.fail == "hang":
        time.sleep(3600)
    if args.fail == "nofile":
        return

    out = os.path.splitext(args.scene)[0] + ".exr" if args.beside else args.out
    with tempfile.TemporaryDirectory() as tmp:
        rendered = os.path.join(tmp, "render.exr")
        command = [args.warpbench, "render", args.scene, "--threads", "1", "-o", rendered]
        if args.mitsuba:
            # The scene copy holds spp and seed already.
            command = ["mitsuba", "-m", args.mitsuba, "-o", rendered, args.scene]
        elif args.spp:
            command += ["--spp", args.spp]
        if args.seed and args.fail != "same-seed" and not args.mitsuba:
            command += ["--seed", args.seed]
        if args.fail == "same-seed":
            command += ["--seed", "7"]
        subprocess.run(command, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL if args.mitsuba else None)
        if args.mitsuba:
            return scale_with_mitsuba(rendered, out, args)
        image, width, height = read_exr(rendered)
    image = {c: image[c] for c in ("R", "G", "B")}
    for c in image:
        for y in range(height):
            for x in range(width):
                block = 8 <= x < 24 and 8 <= y < 24
                image[c][y][x] *= args.scale * (args.block_scale if block else 1.0)
    if args.fail == "nan":
        image["G"][0][0] = float("nan")
    if args.fail == "wrongsize":
        image = {c: [row[:-1] for row in rows] for c, rows in image.items()}
        width -= 1
    write_exr(out, image, width, height)


if __name__ == "__main__":
    main()

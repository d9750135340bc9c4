#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz targets: small valid files of every reader (raw and
compressed, attached and detached, both byte orders, 8 and 16 bit), the transfer functions of
ref/tf/, and valid command lines. Usage: make_seeds.py OUT_DIR (one folder per target)."""
import gzip
import os
import struct
import sys
import zlib

out = sys.argv[1]
here = os.path.dirname(os.path.abspath(__file__))


def put(target, name, data):
    d = os.path.join(out, target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def voxels(n, bytes_per=1):
    return bytes((i * 37 + 11) & 255 for i in range(n * bytes_per))


nx, ny, nz = 5, 4, 3
v8, v16 = voxels(nx * ny * nz), voxels(nx * ny * nz, 2)

# NRRD, attached (.nrrd) and detached (.nhdr naming in.raw, which the target fills with the same input).
for enc, payload in (("raw", v8), ("gzip", gzip.compress(v8))):
    hdr = f"NRRD0004\ntype: uchar\ndimension: 3\nsizes: {nx} {ny} {nz}\nspacings: 1 2 3\nencoding: {enc}\n"
    put("nrrd", f"u8_{enc}.nrrd", hdr.encode() + b"\n" + payload)
hdr = f"NRRD0005\ntype: short\ndimension: 3\nsizes: {nx} {ny} {nz}\nendian: big\nencoding: raw\nspace directions: (1,0,0) (0,1.5,0) (0,0,2)\n"
put("nrrd", "s16_be.nrrd", hdr.encode() + b"\n" + v16)
hdr = f"NRRD0004\ntype: ushort\ndimension: 3\nsizes: {nx} {ny} {nz}\nendian: little\nencoding: gz\nbyte skip: 0\n"
put("nrrd", "u16_gz.nrrd", hdr.encode() + b"\n" + gzip.compress(v16))
put("nhdr", "detached.nhdr",
    f"NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 4 4\nencoding: raw\nbyte skip: -1\ndata file: in.raw\n")
put("nhdr", "lineskip.nhdr",
    f"NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\nline skip: 1\ndata file: in.raw\n")

# MetaImage: .mha with the data inline, .mhd naming in.raw.
for comp, payload in (("False", v8), ("True", zlib.compress(v8))):
    hdr = (f"ObjectType = Image\nNDims = 3\nDimSize = {nx} {ny} {nz}\nElementSpacing = 1 1 2\n"
           f"ElementType = MET_UCHAR\nCompressedData = {comp}\nElementDataFile = LOCAL\n")
    put("mha", f"u8_{comp}.mha", hdr.encode() + payload)
hdr = (f"NDims = 3\nDimSize = {nx} {ny} {nz}\nElementType = MET_SHORT\nBinaryDataByteOrderMSB = True\n"
       f"ElementDataFile = LOCAL\n")
put("mha", "s16_msb.mha", hdr.encode() + v16)
put("mhd", "detached.mhd", "NDims = 3\nDimSize = 4 4 4\nElementType = MET_UCHAR\nHeaderSize = -1\nElementDataFile = in.raw\n")

# VolPack .den, both byte orders.
for big in (False, True):
    words = [1]
    for _ in range(3):
        words += [0, 0, 0, nx - 1, ny - 1, nz - 1, nx, ny, nz]
    words.append(0)
    e = ">" if big else "<"
    put("den", f"{'be' if big else 'le'}.den", struct.pack(e + "%dh" % len(words), *words) + struct.pack(e + "I", nx * ny * nz) + v8)

# Raw: 4 option bytes (see fuzz_raw.cpp), then the samples.
put("raw", "u8_5x4x3", bytes([(nx - 1) | (ny - 1) << 4, (nz - 1), 0, 0]) + v8)
put("raw", "u16_be_auto", bytes([(nx - 1) | (ny - 1) << 4, (nz - 1) | 2 << 4 | 1 << 6, 7, 0]) + v16)
put("raw", "s16_wl", bytes([(nx - 1) | (ny - 1) << 4, (nz - 1) | 3 << 4, 1, 40]) + v16)

# Transfer functions.
for name in ("ct-bone.tf", "mri.tf"):
    with open(os.path.join(here, "..", "ref", "tf", name), "rb") as f:
        put("tf", name, f.read())
put("tf", "ramp.tf", "# ramp\n0 0 0 0 0\n\n100 200 100 50 255  # end\n")

# Command lines (one argument per line).
cli = [
    "render --phantom sphere:16 --viewport 24x20 --azimuth 30 --elevation 20 --shading phong --out x.png",
    "render --phantom shepp-logan:12 --mode composite --tf ct-bone --opacity-limit 0.9 --viewport 16x16 --out x.png",
    "render --phantom torus:10 --mode mip --vpn 1,-2,0.5 --vup 0,0,1 --no-leap --lanes 1 --viewport 12x9 --out x.png",
    "render --phantom box:8 --mode average --template projections --warp nearest --window -4,4,-3,3 --viewport 8x8 --stats",
    "render --phantom slab:12 --mode firsthit --threshold 90 --shading phong --normals gradient --smooth 5,30 "
    "--light 1,1,1 --ka 0.1 --kd 0.7 --ks 0.5 --shininess 40 --max-jump 3 --spacing 1,1.5,2 --viewport 20x10 --out x.png",
    "render --phantom sphere:9 --mode minip --lanes 8 --vrp 4,4,4 --viewport 10x10 --out x.png",
    "slice --phantom shepp-logan:16 --preset coronal --position 0.3 --trilinear --viewport 16x16 --out x.png",
    "slice --phantom torus:12 --origin 5,6,5 --axes 1,0.2,0,0,0.5,1 --viewport 12x12 --out x.png",
]
for i, line in enumerate(cli):
    put("cli", f"line{i}", "\n".join(line.split(" ")))

#!/usr/bin/env python3
"""Writes NIfTI files (nibabel) and DICOM series (GDCM's gdcmimg, DCMTK's dcmodify) for the
reader tests, each with its expected 8-bit volume in tvr's canonical RAS+ frame, computed here
with numpy and nibabel's own orientation code (never with tvr's readers).

  make_fixtures.py OUTDIR [ENGINE_CT BRAIN_MRI]
      ENGINE_CT (data/engine.256x256x110): also the engine CT as a DICOM series of 110 files;
      BRAIN_MRI (data/brain.256x256x109): also the MRI head as a gzipped NIfTI file.

OUTDIR/manifest.txt, one case a line:
  ok   SOURCE WINDOW NX NY NZ SX SY SZ EXPECTED.raw     (WINDOW: W,L or '-' for none)
  fail SOURCE WINDOW MESSAGE...                        (the load must fail, naming MESSAGE)
Expected volumes are x fastest (tvr's data[x + nx*(y + ny*z)]). Needs Debian's python3 with
python3-nibabel, python3-numpy, libgdcm-tools and dcmtk (scripts/setup-deps.sh).
"""
import os
import random
import shutil
import subprocess
import sys

import nibabel as nib
import numpy as np
from nibabel.orientations import apply_orientation, io_orientation

out = os.path.abspath(sys.argv[1])
engine_path = sys.argv[2] if len(sys.argv) > 2 else None
brain_path = sys.argv[3] if len(sys.argv) > 3 else None
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
manifest = []


def asym(shape, seed):
    """An asymmetric volume of values 1..250: no flip or permutation maps it onto itself."""
    x, y, z = np.meshgrid(*[np.arange(n) for n in shape], indexing="ij")
    return ((x * 7 + y * 13 + z * 29 + seed) % 250 + 1).astype(np.int64)


def canonical(arr, affine):
    """arr (index order i, j, k) and its RAS+ affine -> the array on the closest RAS+ axes,
    and the spacing along them (the affine's column lengths, permuted)."""
    ornt = io_orientation(affine)
    can = apply_orientation(arr, ornt)
    lengths = np.sqrt((affine[:3, :3] ** 2).sum(axis=0))
    spacing = [0.0, 0.0, 0.0]
    for i, (axis, _) in enumerate(ornt):
        spacing[int(axis)] = lengths[i]
    return can, spacing


def expect_ok(source, window, can8, spacing, name):
    raw = os.path.join(out, name + ".expected.raw")
    np.asarray(can8, dtype=np.uint8).ravel(order="F").tofile(raw)
    nx, ny, nz = can8.shape
    manifest.append("ok %s %s %d %d %d %.9g %.9g %.9g %s" % (source, window, nx, ny, nz, *spacing, raw))


def rot_z(deg):
    a = np.radians(deg)
    r = np.eye(4)
    r[:2, :2] = [[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]]
    return r


def affine_from_columns(cols, origin=(0, 0, 0)):
    a = np.eye(4)
    a[:3, :3] = np.array(cols, dtype=float).T
    a[:3, 3] = origin
    return a


# ---- NIfTI (nibabel) --------------------------------------------------------------------
# uint8, sform and qform: i -> posterior 0.8 mm, j -> superior 1.2 mm, k -> left 2 mm.
s = asym((20, 16, 12), 0)
aff = affine_from_columns([(0, -0.8, 0), (0, 0, 1.2), (-2.0, 0, 0)], (10, 20, 30))
img = nib.Nifti1Image(s.astype(np.uint8), aff)
img.set_sform(aff, code=1)
img.set_qform(aff, code=1)
nib.save(img, os.path.join(out, "asym_u8.nii"))
can, sp = canonical(s, aff)
expect_ok(os.path.join(out, "asym_u8.nii"), "-", can, sp, "asym_u8")

# int16 with scl_slope 2, scl_inter -100, gzip, qform only (the sform is set but code 0, so
# ignored), 10 degrees oblique about z, axes permuted: value 2s-100 and window 510,155 -> s.
s = asym((18, 14, 10), 3)
aff = rot_z(10) @ affine_from_columns([(0, 0, -1.5), (0.9, 0, 0), (0, 1.1, 0)])
img = nib.Nifti1Image(s.astype(np.int16), aff)
img.set_qform(aff, code=1)
img.set_sform(np.diag([5, 5, 5, 1]), code=0)
img.header.set_slope_inter(2.0, -100.0)
nib.save(img, os.path.join(out, "asym_i16.nii.gz"))
can, sp = canonical(s, aff)
expect_ok(os.path.join(out, "asym_i16.nii.gz"), "510,155", can, sp, "asym_i16")

# float32 in a .hdr/.img pair, sform only (code 2, aligned): i -> right, j -> inferior 0.5 mm,
# k -> anterior 3 mm; value s/4 and window 63.75,31.875 -> s.
s = asym((16, 12, 8), 5)
aff = affine_from_columns([(1.0, 0, 0), (0, 0, -0.5), (0, 3.0, 0)])
img = nib.Nifti1Pair(s.astype(np.float32) * np.float32(0.25), aff)
img.set_sform(aff, code=2)
img.set_qform(None, code=0)
nib.save(img, os.path.join(out, "asym_f32.hdr"))
can, sp = canonical(s, aff)
expect_ok(os.path.join(out, "asym_f32.img"), "63.75,31.875", can, sp, "asym_f32")

# No orientation (qform and sform codes 0): the file's own axes, spacing from pixdim.
s = asym((10, 9, 8), 7)
hdr = nib.Nifti1Header()
hdr.set_data_shape(s.shape)
hdr.set_data_dtype(np.uint8)
hdr.set_zooms((0.5, 1.5, 2.5))
img = nib.Nifti1Image(s.astype(np.uint8), None, hdr)  # no affine: both codes stay 0
nib.save(img, os.path.join(out, "noorient.nii"))
check = nib.load(os.path.join(out, "noorient.nii")).header
assert check["qform_code"] == 0 and check["sform_code"] == 0, "nibabel wrote an orientation"

expect_ok(os.path.join(out, "noorient.nii"), "-", s, [0.5, 1.5, 2.5], "noorient")

# NIfTI errors: a 4-D series, a truncated file, a hostile header (dims beyond the core).
img = nib.Nifti1Image(np.zeros((4, 4, 4, 3), np.uint8), np.eye(4))
nib.save(img, os.path.join(out, "four_d.nii"))
manifest.append("fail %s - only one 3-D volume is read" % os.path.join(out, "four_d.nii"))
nib.save(nib.Nifti1Image(np.zeros((8, 8, 8), np.int16), np.eye(4)), os.path.join(out, "short.nii"))
with open(os.path.join(out, "short.nii"), "r+b") as f:
    f.truncate(352 + 8 * 8 * 8 * 2 - 100)
manifest.append("fail %s - cannot read the NIfTI data" % os.path.join(out, "short.nii"))
hdr = nib.Nifti1Header()
hdr.set_data_shape((30000, 30000, 30000))
hdr.set_data_dtype(np.int16)
with open(os.path.join(out, "huge.nii"), "wb") as f:
    f.write(hdr.binaryblock + b"\0\0\0\0" + b"\0" * 64)
manifest.append("fail %s - the core addresses at most 256" % os.path.join(out, "huge.nii"))


# ---- DICOM (gdcmimg writes each slice, dcmodify sets the geometry) ----------------------
def run(*cmd):
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if r.returncode != 0:
        sys.exit("make_fixtures: %s failed: %s" % (" ".join(cmd), r.stdout))


def ds(v):
    return "\\".join("%.6f" % x for x in v)


def write_series(folder, stored, row, col, origin, step, pixel_spacing, slope, intercept, series_uid,
                 names=None, bits=16, shuffle_seed=1):
    """stored[x, y, k] int values; slice k at origin + k*step; row/col the LPS directions of
    increasing x (column index) and y (row index). Returns the file names, in slice order."""
    os.makedirs(folder, exist_ok=True)
    nx, ny, nk = stored.shape
    order = list(range(nk))
    random.Random(shuffle_seed).shuffle(order)
    files = []
    for k in range(nk):
        name = names[k] if names else "IM%04d" % order[k]  # names unrelated to position
        path = os.path.join(folder, name)
        raw = path + ".raw"
        dtype = np.int16 if bits == 16 else np.uint8
        stored[:, :, k].T.astype(dtype).tofile(raw)  # rows of x, y slowest
        run("gdcmimg", "-i", raw, "-o", path, "--size", "%d,%d" % (nx, ny), "--depth", str(bits),
            "--sign", "1" if bits == 16 else "0", "-C", "1.2.840.10008.5.1.4.1.1.2", "-S", series_uid)
        os.remove(raw)
        pos = np.array(origin, float) + k * np.array(step, float)
        run("dcmodify", "-nb", "-i", "(0008,0060)=CT", "-i", "(0020,0032)=" + ds(pos),
            "-i", "(0020,0037)=" + ds(list(row) + list(col)), "-i", "(0028,0030)=" + ds(pixel_spacing),
            "-i", "(0028,1053)=%g" % slope, "-i", "(0028,1052)=%g" % intercept, path)
        files.append(path)
    return files


def dicom_expected(stored, row, col, normal_sign, slope, intercept, w, l, pixel_spacing, step):
    """The expected 8-bit RAS+ volume: index x along row, y along col, z along the sorted
    slices (the normal row x col, so slices at decreasing positions along it come reversed)."""
    values = stored * slope + intercept
    v8 = np.clip(np.floor((values - (l - w / 2)) * 255.0 / w + 0.5), 0, 255)
    normal = np.cross(row, col)
    if normal_sign < 0:
        v8 = v8[:, :, ::-1]
    lps_to_ras = np.array([-1, -1, 1.0])
    slice_gap = abs(float(np.dot(step, normal)))
    cols = [np.array(row) * lps_to_ras * pixel_spacing[1], np.array(col) * lps_to_ras * pixel_spacing[0],
            normal * lps_to_ras * slice_gap]
    return canonical(v8, affine_from_columns(cols))


# A small sagittal series: rows along posterior, columns along inferior, slices at decreasing
# positions along the normal, file names shuffled.
row, col = (0, 1, 0), (0, 0, -1)
normal = np.cross(row, col)
s = asym((24, 20, 10), 11)
step = -2.5 * normal  # slice k further along -normal: the sorted order is the reverse
sag = os.path.join(out, "dicom_sag")
write_series(sag, s, row, col, (5, -3, 7), step, (0.6, 0.8), 1, -50, "1.2.826.0.1.3680043.10.999.1")
can, sp = dicom_expected(s, row, col, -1, 1, -50, 255, 77.5, (0.6, 0.8), step)
expect_ok(sag, "255,77.5", can, sp, "dicom_sag")
first = sorted(os.listdir(sag))[0]
expect_ok(os.path.join(sag, first), "255,77.5", can, sp, "dicom_sag_file")

# A second series in the same directory: a directory read fails, one file of each reads.
two = os.path.join(out, "dicom_two")
shutil.copytree(sag, two)
write_series(two, asym((24, 20, 3), 2), row, col, (0, 0, 0), 2.5 * normal, (0.6, 0.8), 1, 0,
             "1.2.826.0.1.3680043.10.999.2", names=["OTHER%d" % k for k in range(3)])
manifest.append("fail %s - 2 series in one directory" % two)
expect_ok(os.path.join(two, first), "255,77.5", can, sp, "dicom_two_first")


def broken(name, edit):
    d = os.path.join(out, name)
    shutil.copytree(sag, d)
    return d, edit(d)


def slice_file(d, k):  # the file of slice k (in the order written)
    for f in sorted(os.listdir(d)):
        r = subprocess.run(["dcmdump", "+P", "0020,0032", os.path.join(d, f)], stdout=subprocess.PIPE, text=True)
        pos = np.array(r.stdout.split("[")[1].split("]")[0].split("\\"), float)
        if np.allclose(pos, np.array((5, -3, 7)) + k * step, atol=1e-3):
            return os.path.join(d, f)
    sys.exit("make_fixtures: slice %d not found in %s" % (k, d))


d, f = broken("dicom_missing", lambda d: slice_file(d, 4))
os.remove(f)
manifest.append("fail %s - missing slice(s) between" % d)

d, f = broken("dicom_uneven", lambda d: slice_file(d, 6))
run("dcmodify", "-nb", "-m", "(0020,0032)=" + ds(np.array((5, -3, 7)) + 6.4 * step), f)
manifest.append("fail %s - uneven spacing between" % d)

d, f = broken("dicom_sizes", lambda d: slice_file(d, 3))
os.remove(f)
write_series(d, asym((24, 18, 1), 0), row, col, np.array((5, -3, 7)) + 3 * step, step, (0.6, 0.8), 1, -50,
             "1.2.826.0.1.3680043.10.999.1", names=[os.path.basename(f)])
manifest.append("fail %s - %s: mixed sizes" % (d, os.path.basename(f)))

# Pixel data GDCM cannot decode: a slice compressed to JPEG 2000 (gdcmconv), then its
# transfer syntax relabelled JPIP Referenced (1.2.840.10008.1.2.4.94, same length), which
# has no pixel data GDCM can decode.
d, f = broken("dicom_undecodable", lambda d: slice_file(d, 2))
run("gdcmconv", "--j2k", f, f + ".j2k")
with open(f + ".j2k", "rb") as fh:
    blob = fh.read()
assert blob.count(b"1.2.840.10008.1.2.4.90") == 1, "JPEG 2000 transfer syntax not found once"
with open(f, "wb") as fh:
    fh.write(blob.replace(b"1.2.840.10008.1.2.4.90", b"1.2.840.10008.1.2.4.94"))
os.remove(f + ".j2k")
manifest.append("fail %s - %s" % (d, os.path.basename(f)))

# Hostile: Rows 60000 in a file of the series (checked before any pixel is read).
d, f = broken("dicom_hostile", lambda d: slice_file(d, 1))
run("dcmodify", "-nb", "-m", "(0028,0010)=60000", f)
manifest.append("fail %s - the core addresses at most 256" % d)

# ---- The engine CT as a real series: 110 slices of 256x256, int16 stored v (the CT's own
# 8-bit value), slope 2, intercept -1024 (so -1024..-514 HU); window 510,-769 maps back to v.
if engine_path:
    e = np.fromfile(engine_path, np.uint8).reshape(110, 256, 256).transpose(2, 1, 0).astype(np.int64)  # [x,y,z]
    row, col = (1, 0, 0), (0, 1, 0)
    step = (0, 0, 1.5)
    eng = os.path.join(out, "dicom_engine")
    write_series(eng, e, row, col, (-90, -90, 40), step, (0.9, 0.7), 2, -1024, "1.2.826.0.1.3680043.10.999.3")
    can, sp = dicom_expected(e, row, col, 1, 2, -1024, 510, -769, (0.9, 0.7), np.array(step))
    assert (can == e[::-1, ::-1, :]).all()  # LPS rows/columns: x and y reversed into RAS+
    expect_ok(eng, "510,-769", can, sp, "dicom_engine")

# ---- The MRI head as NIfTI: its raw file's axes run x -> posterior, y -> inferior, z -> one
# side (taken as right), 1 mm; so the RAS+ volume has the face towards +y and the crown at +z.
if brain_path:
    b = np.fromfile(brain_path, np.uint8).reshape(109, 256, 256).transpose(2, 1, 0)  # [x,y,z]
    aff = affine_from_columns([(0, -1, 0), (0, 0, -1), (1, 0, 0)])
    img = nib.Nifti1Image(b, aff)
    img.set_qform(aff, code=1)
    img.set_sform(aff, code=1)
    nib.save(img, os.path.join(out, "brain.nii.gz"))
    can, sp = canonical(b, aff)
    expect_ok(os.path.join(out, "brain.nii.gz"), "-", can, sp, "brain")

with open(os.path.join(out, "manifest.txt"), "w") as fh:
    fh.write("\n".join(manifest) + "\n")
print("make_fixtures: %d cases in %s" % (len(manifest), out))

// NIfTI-1 (and NIfTI-2, Analyze 7.5) reader through Debian's libnifti2: .nii, .nii.gz,
// .hdr/.img pairs. Integer and float datatypes, scl_slope/scl_inter, pixdim, and the
// orientation: the sform when sform_code > 0, else the qform when qform_code > 0, else none.
// Twin: none (host side).
#include <nifti2_io.h>

#include <cmath>
#include <memory>

#include "tvr/error.h"
#include "volume_formats.h"

namespace tvr::detail {
namespace {

struct NiftiFree {
  void operator()(nifti_image* p) const { nifti_image_free(p); }
};

const char* datatype_name(int dt) {
  const char* n = nifti_datatype_string(dt);
  return n ? n : "unknown";
}

// Sample i of the loaded data as a double, before scaling.
double sample(const nifti_image& nim, size_t i) {
  const void* d = nim.data;
  switch (nim.datatype) {
    case DT_UINT8: return static_cast<const uint8_t*>(d)[i];
    case DT_INT8: return static_cast<const int8_t*>(d)[i];
    case DT_UINT16: return static_cast<const uint16_t*>(d)[i];
    case DT_INT16: return static_cast<const int16_t*>(d)[i];
    case DT_UINT32: return static_cast<const uint32_t*>(d)[i];
    case DT_INT32: return static_cast<const int32_t*>(d)[i];
    case DT_FLOAT32: return static_cast<const float*>(d)[i];
    case DT_FLOAT64: return static_cast<const double*>(d)[i];
  }
  return 0;
}

}  // namespace

RawSamples read_nifti(const std::string& path) {
  nifti_set_debug_level(0);  // the library's own messages stay quiet; ours name the file
  // Header only: sizes are checked before the data is allocated.
  std::unique_ptr<nifti_image, NiftiFree> nim(nifti_image_read(path.c_str(), 0));
  if (!nim) throw Error(path + ": not a readable NIfTI-1/NIfTI-2/Analyze header (or its .hdr/.img partner is missing)");

  const int64_t* dim = nim->dim;
  if (dim[0] < 1 || dim[0] > 7) throw Error(path + ": NIfTI dim[0] " + std::to_string(dim[0]) + " is outside 1..7");
  for (int a = 4; a <= dim[0]; ++a)
    if (dim[a] != 1)
      throw Error(path + ": " + std::to_string(dim[0]) + "-D image with dim[" + std::to_string(a) + "] = " +
                  std::to_string(dim[a]) + ": only one 3-D volume is read");
  RawSamples rs;
  rs.dims = checked_dims(path, {dim[0] >= 1 ? dim[1] : 1, dim[0] >= 2 ? dim[2] : 1, dim[0] >= 3 ? dim[3] : 1});

  switch (nim->datatype) {
    case DT_UINT8: case DT_INT8: case DT_UINT16: case DT_INT16:
    case DT_UINT32: case DT_INT32: case DT_FLOAT32: case DT_FLOAT64: break;
    default:
      throw Error(path + ": NIfTI datatype " + datatype_name(nim->datatype) + " (" + std::to_string(nim->datatype) +
                  ") is not read (uint8, int8, uint16, int16, uint32, int32, float32, float64)");
  }

  // Spacing: pixdim, or the lengths of the transform's columns when one is used.
  const nifti_dmat44* xform = nim->sform_code > 0 ? &nim->sto_xyz : nim->qform_code > 0 ? &nim->qto_xyz : nullptr;
  if (xform) {
    std::array<std::array<double, 3>, 3> d{};
    std::array<double, 3> len{};
    for (int c = 0; c < 3; ++c) {
      for (int w = 0; w < 3; ++w) d[c][w] = xform->m[w][c];
      len[c] = std::sqrt(d[c][0] * d[c][0] + d[c][1] * d[c][1] + d[c][2] * d[c][2]);
    }
    rs.directions = d;  // NIfTI's world is RAS+ already
    rs.spacing = len;
  } else {
    rs.spacing = std::array<double, 3>{std::abs(nim->pixdim[1]), std::abs(nim->pixdim[2]), std::abs(nim->pixdim[3])};
  }

  if (nifti_image_load(nim.get()) != 0 || !nim->data)
    throw Error(path + ": cannot read the NIfTI data (truncated or missing image file: " +
                std::to_string(uint64_t(rs.dims[0]) * rs.dims[1] * rs.dims[2] * uint64_t(nim->nbyper)) +
                " bytes expected)");

  // scl_slope 0 means no scaling (the standard); a plain uint8 volume stays 8-bit.
  const double slope = nim->scl_slope, inter = nim->scl_inter;
  const bool scaled = std::isfinite(slope) && slope != 0 && (slope != 1 || inter != 0);
  if (scaled && !std::isfinite(inter)) throw Error(path + ": scl_inter is not finite");
  const size_t n = size_t(rs.dims[0]) * rs.dims[1] * rs.dims[2];
  if (nim->datatype == DT_UINT8 && !scaled) {
    rs.type = SampleType::UInt8;
    const auto* b = static_cast<const uint8_t*>(nim->data);
    rs.bytes.assign(b, b + n);
    return rs;
  }
  rs.type = SampleType::Real;
  rs.reals.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const double v = sample(*nim, i);
    rs.reals[i] = float(scaled ? v * slope + inter : v);
  }
  return rs;
}

}  // namespace tvr::detail

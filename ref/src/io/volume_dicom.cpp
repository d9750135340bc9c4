// DICOM series reader through GDCM: the files of one series (a directory, or the directory of
// one file given, same Series Instance UID), sorted by Image Position along the slice normal
// (never by file name), spacing from Pixel Spacing and the slice positions, Rescale Slope and
// Intercept applied (CT: Hounsfield units). Missing slices, mixed sizes or orientations, uneven
// spacing and pixel data GDCM cannot decode are errors naming the file.
// Twin: none (host side).
#include <gdcmImage.h>
#include <gdcmImageReader.h>
#include <gdcmReader.h>
#include <gdcmStringFilter.h>
#include <gdcmTag.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>

#include "tvr/error.h"
#include "volume_formats.h"

namespace tvr::detail {
namespace {

namespace fs = std::filesystem;

constexpr size_t kMaxFiles = 100000;  // a directory with more entries is not a series

const gdcm::Tag kPixelData(0x7fe0, 0x0010);

struct Slice {
  std::string file;
  std::string series;
  int rows = 0, cols = 0, bits = 0, samples = 1, frames = 1;
  bool is_signed = false;
  std::array<double, 2> pixel_spacing{1, 1};  // between rows, between columns
  std::array<double, 3> position{0, 0, 0};
  std::array<double, 6> orientation{1, 0, 0, 0, 1, 0};
  double slope = 1, intercept = 0;
  double along = 0;  // position along the slice normal
  std::string transfer_syntax;
};

std::string fmt(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

std::vector<double> numbers(const std::string& file, const std::string& what, const std::string& value) {
  std::vector<double> out;
  std::string v = value;
  for (char& c : v)
    if (c == '\\') c = ' ';
  for (const auto& p : split_ws(v)) out.push_back(parse_double(p, file + ": " + what));
  return out;
}

// Reads the header of one file (up to the pixel data). Returns false for a file that is not
// DICOM at all (no preamble and GDCM cannot parse it) or, when `only_series` is given, of
// another series; throws for a broken DICOM file of the series.
bool read_header(const std::string& file, Slice& s, const std::string* only_series = nullptr) {
  gdcm::Reader r;
  r.SetFileName(file.c_str());
  if (!r.ReadUpToTag(kPixelData)) {
    if (is_dicom_file(file)) throw Error(file + ": GDCM cannot parse this DICOM file");
    return false;
  }
  s.file = file;
  const gdcm::File& f = r.GetFile();
  const gdcm::DataSet& ds = f.GetDataSet();
  gdcm::StringFilter sf;
  sf.SetFile(f);
  auto get = [&](uint16_t g, uint16_t e) -> std::string {
    const gdcm::Tag t(g, e);
    return ds.FindDataElement(t) ? trim(sf.ToString(t)) : std::string();
  };
  auto need = [&](uint16_t g, uint16_t e, const char* name) {
    std::string v = get(g, e);
    if (v.empty()) throw Error(file + ": missing " + name);
    return v;
  };
  s.series = get(0x0020, 0x000e);
  if (only_series && s.series != *only_series) return false;
  s.rows = int(parse_int(need(0x0028, 0x0010, "Rows (0028,0010)"), file + ": Rows"));
  s.cols = int(parse_int(need(0x0028, 0x0011, "Columns (0028,0011)"), file + ": Columns"));
  s.bits = int(parse_int(need(0x0028, 0x0100, "Bits Allocated (0028,0100)"), file + ": Bits Allocated"));
  const std::string spp = get(0x0028, 0x0002);
  if (!spp.empty()) s.samples = int(parse_int(spp, file + ": Samples per Pixel"));
  const std::string rep = get(0x0028, 0x0103);
  s.is_signed = !rep.empty() && parse_int(rep, file + ": Pixel Representation") == 1;
  const std::string frames = get(0x0028, 0x0008);
  if (!frames.empty()) s.frames = int(parse_int(frames, file + ": Number of Frames"));
  const std::string ps = get(0x0028, 0x0030);
  if (!ps.empty()) {
    auto v = numbers(file, "Pixel Spacing", ps);
    if (v.size() != 2) throw Error(file + ": Pixel Spacing '" + ps + "' needs 2 numbers");
    s.pixel_spacing = {v[0], v[1]};
  }
  auto ipp = numbers(file, "Image Position (Patient)", need(0x0020, 0x0032, "Image Position (Patient) (0020,0032)"));
  if (ipp.size() != 3) throw Error(file + ": Image Position (Patient) needs 3 numbers");
  s.position = {ipp[0], ipp[1], ipp[2]};
  auto iop = numbers(file, "Image Orientation (Patient)", need(0x0020, 0x0037, "Image Orientation (Patient) (0020,0037)"));
  if (iop.size() != 6) throw Error(file + ": Image Orientation (Patient) needs 6 numbers");
  std::copy(iop.begin(), iop.end(), s.orientation.begin());
  const std::string slope = get(0x0028, 0x1053), inter = get(0x0028, 0x1052);
  if (!slope.empty()) s.slope = parse_double(slope, file + ": Rescale Slope");
  if (!inter.empty()) s.intercept = parse_double(inter, file + ": Rescale Intercept");
  if (!std::isfinite(s.slope) || s.slope == 0 || !std::isfinite(s.intercept))
    throw Error(file + ": Rescale Slope " + slope + " / Intercept " + inter + " is not a usable scaling");
  const gdcm::TransferSyntax& ts = f.GetHeader().GetDataSetTransferSyntax();
  const char* tsn = ts.GetString();
  s.transfer_syntax = tsn ? tsn : "unknown";
  return true;
}

std::array<double, 3> cross(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

}  // namespace

bool is_dicom_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char buf[132];
  if (!in.read(buf, sizeof buf)) return false;
  return std::memcmp(buf + 128, "DICM", 4) == 0;
}

RawSamples read_dicom_series(const std::string& path) {
  std::error_code ec;
  const bool directory = fs::is_directory(path, ec);
  const fs::path dir = directory ? fs::path(path) : fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();

  // The series: every DICOM file of the directory (sorted names, only for stable messages).
  std::vector<std::string> files;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->is_regular_file(ec)) files.push_back(it->path().string());
    if (files.size() > kMaxFiles)
      throw Error(dir.string() + ": more than " + std::to_string(kMaxFiles) + " files: not one DICOM series");
  }
  if (ec) throw Error(dir.string() + ": cannot list the directory (" + ec.message() + ")");
  std::sort(files.begin(), files.end());

  std::string want_series;
  if (!directory) {
    gdcm::Reader r;
    r.SetFileName(path.c_str());
    if (!r.ReadUpToTag(kPixelData)) throw Error(path + ": not a DICOM file GDCM can parse");
    gdcm::StringFilter sf;
    sf.SetFile(r.GetFile());
    want_series = trim(sf.ToString(gdcm::Tag(0x0020, 0x000e)));
  }
  std::vector<Slice> slices;
  std::map<std::string, int> series_count;
  for (const auto& f : files) {
    Slice s;
    // Skipped: files that are not DICOM (a README, a DICOMDIR index, ...), other series.
    if (!read_header(f, s, directory ? nullptr : &want_series)) continue;
    ++series_count[s.series];
    slices.push_back(std::move(s));
    if (slices.size() > size_t(kMaxDim))
      throw Error(path + ": more than " + std::to_string(kMaxDim) + " slices: the core addresses at most " +
                  std::to_string(kMaxDim) + " voxels per axis");
  }
  if (slices.empty()) throw Error(path + ": no DICOM files");
  if (series_count.size() > 1) {
    std::string list;
    for (const auto& [uid, n] : series_count) list += (list.empty() ? "" : ", ") + uid + " (" + std::to_string(n) + " files)";
    throw Error(path + ": " + std::to_string(series_count.size()) + " series in one directory (" + list +
                "): give one file of the series to read");
  }

  // Every slice like the first: size, pixel format, orientation.
  const Slice& ref = slices.front();
  for (const auto& s : slices) checked_dims(s.file, {s.cols, s.rows, 1});
  for (const auto& s : slices) {
    if (s.frames != 1) throw Error(s.file + ": " + std::to_string(s.frames) + " frames in one file: multi-frame DICOM is not read");
    if (s.samples != 1) throw Error(s.file + ": " + std::to_string(s.samples) + " samples per pixel: only grey images are read");
    if (s.bits != 8 && s.bits != 16) throw Error(s.file + ": Bits Allocated " + std::to_string(s.bits) + ": 8 or 16 are read");
    if (s.rows != ref.rows || s.cols != ref.cols)
      throw Error(s.file + ": mixed sizes: " + std::to_string(s.cols) + "x" + std::to_string(s.rows) + ", but " + ref.file +
                  " is " + std::to_string(ref.cols) + "x" + std::to_string(ref.rows));
    if (s.bits != ref.bits || s.is_signed != ref.is_signed)
      throw Error(s.file + ": pixel format differs from " + ref.file);
    if (s.pixel_spacing != ref.pixel_spacing)
      throw Error(s.file + ": Pixel Spacing " + fmt(s.pixel_spacing[0]) + "\\" + fmt(s.pixel_spacing[1]) + " differs from " +
                  ref.file + " (" + fmt(ref.pixel_spacing[0]) + "\\" + fmt(ref.pixel_spacing[1]) + ")");
    for (int i = 0; i < 6; ++i)
      if (std::abs(s.orientation[i] - ref.orientation[i]) > 1e-4)
        throw Error(s.file + ": Image Orientation differs from " + ref.file + ": not one stack of parallel slices");
  }
  const std::array<double, 3> row{ref.orientation[0], ref.orientation[1], ref.orientation[2]};
  const std::array<double, 3> col{ref.orientation[3], ref.orientation[4], ref.orientation[5]};
  const std::array<double, 3> normal = cross(row, col);
  const double nlen = std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
  if (!(nlen > 0.5)) throw Error(ref.file + ": Image Orientation (Patient) has parallel or zero row and column directions");

  // Sorted along the normal; then the gaps must be one even spacing.
  for (auto& s : slices)
    s.along = (s.position[0] * normal[0] + s.position[1] * normal[1] + s.position[2] * normal[2]) / nlen;
  std::sort(slices.begin(), slices.end(), [](const Slice& a, const Slice& b) { return a.along < b.along; });
  double spacing = 1;
  if (slices.size() > 1) {
    std::vector<double> gaps;
    for (size_t i = 1; i < slices.size(); ++i) gaps.push_back(slices[i].along - slices[i - 1].along);
    std::vector<double> sorted = gaps;
    std::nth_element(sorted.begin(), sorted.begin() + long(sorted.size() / 2), sorted.end());
    spacing = sorted[sorted.size() / 2];
    const double tol = 1e-3 + 1e-2 * spacing;
    for (size_t i = 0; i < gaps.size(); ++i) {
      const Slice& a = slices[i];
      const Slice& b = slices[i + 1];
      const std::string pair = a.file + " (at " + fmt(a.along) + " mm) and " + b.file + " (at " + fmt(b.along) + " mm)";
      if (gaps[i] < tol) throw Error("DICOM series " + path + ": " + pair + " are at the same position");
      if (std::abs(gaps[i] - spacing) <= tol) continue;
      const double ratio = gaps[i] / spacing;
      if (std::abs(ratio - std::round(ratio)) * spacing <= tol && ratio > 1.5)
        throw Error("DICOM series " + path + ": missing slice(s) between " + pair + ": gap " + fmt(gaps[i]) +
                    " mm, the spacing is " + fmt(spacing) + " mm");
      throw Error("DICOM series " + path + ": uneven spacing between " + pair + ": gap " + fmt(gaps[i]) +
                  " mm, the others " + fmt(spacing) + " mm");
    }
  } else {
    spacing = std::min(ref.pixel_spacing[0], ref.pixel_spacing[1]);
  }

  RawSamples rs;
  rs.dims = checked_dims(path, {ref.cols, ref.rows, (long long)slices.size()});
  rs.spacing = std::array<double, 3>{ref.pixel_spacing[1], ref.pixel_spacing[0], spacing};
  // Index x runs along the row direction, y along the column direction, z along the normal;
  // DICOM's patient frame is LPS+, so the first two components change sign for RAS+.
  rs.directions = std::array<std::array<double, 3>, 3>{
      std::array<double, 3>{-row[0], -row[1], row[2]}, std::array<double, 3>{-col[0], -col[1], col[2]},
      std::array<double, 3>{-normal[0], -normal[1], normal[2]}};
  rs.type = SampleType::Real;
  const size_t per_slice = size_t(ref.rows) * ref.cols;
  const size_t bytes = per_slice * size_t(ref.bits / 8);
  rs.reals.resize(per_slice * slices.size());
  std::vector<char> buf(bytes);
  for (size_t k = 0; k < slices.size(); ++k) {
    const Slice& s = slices[k];
    gdcm::ImageReader ir;
    ir.SetFileName(s.file.c_str());
    if (!ir.Read())
      throw Error(s.file + ": GDCM cannot read the image (transfer syntax " + s.transfer_syntax + ")");
    const gdcm::Image& img = ir.GetImage();
    if (img.GetDimension(0) != unsigned(ref.cols) || img.GetDimension(1) != unsigned(ref.rows) ||
        img.GetBufferLength() != bytes)
      throw Error(s.file + ": the pixel data's size does not match its Rows/Columns/Bits Allocated");
    if (!img.GetBuffer(buf.data()))
      throw Error(s.file + ": GDCM cannot decode the pixel data (transfer syntax " + s.transfer_syntax + ")");
    float* out = rs.reals.data() + k * per_slice;
    const auto* b = reinterpret_cast<const uint8_t*>(buf.data());
    for (size_t i = 0; i < per_slice; ++i) {
      double v;
      if (ref.bits == 8) {
        v = ref.is_signed ? double(int8_t(b[i])) : double(b[i]);
      } else {
        const uint16_t u = uint16_t(b[2 * i] | (b[2 * i + 1] << 8));  // GDCM decodes to native little endian
        v = ref.is_signed ? double(int16_t(u)) : double(u);
      }
      out[i] = float(v * s.slope + s.intercept);
    }
  }
  return rs;
}

}  // namespace tvr::detail

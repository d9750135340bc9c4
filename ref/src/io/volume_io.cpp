// load_volume(): picks the reader by extension (NRRD, MetaImage, .den) or reads raw samples
// (--dims/--type, or the NAME.XxYxZ naming), then maps the samples to 8 bits by window/level.
// Also the helpers the format readers share (checked sizes, payload reading, zlib).
// Twin: none; the result is what the testbench loads into the core's voxel memory.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <regex>
#include <sstream>

#include "tvr/error.h"
#include "tvr/volume.h"
#include "volume_formats.h"

namespace tvr {
namespace detail {

int bytes_per_sample(SampleType type) {
  switch (type) {
    case SampleType::UInt8:
    case SampleType::Int8: return 1;
    case SampleType::UInt16:
    case SampleType::Int16: return 2;
    case SampleType::Real: return 4;
  }
  return 1;
}

std::array<int, 3> checked_dims(const std::string& file, const std::array<long long, 3>& dims) {
  static const char* kAxis = "xyz";
  std::array<int, 3> out{};
  for (int i = 0; i < 3; ++i) {
    if (dims[i] < 1)
      throw Error(file + ": dims " + std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" +
                  std::to_string(dims[2]) + ": axis " + kAxis[i] + " is " + std::to_string(dims[i]) +
                  ", must be at least 1");
    if (dims[i] > kMaxDim)
      throw Error(file + ": dims " + std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" +
                  std::to_string(dims[2]) + ": axis " + kAxis[i] + " is " + std::to_string(dims[i]) +
                  ", the core addresses at most " + std::to_string(kMaxDim) + " voxels per axis");
    out[i] = int(dims[i]);
  }
  return out;
}

void check_spacing(const std::string& file, const std::array<double, 3>& spacing, const std::string& what) {
  for (double s : spacing)
    if (!std::isfinite(s) || s <= 0) {
      std::ostringstream os;
      os << file << ": " << what << " " << spacing[0] << "," << spacing[1] << "," << spacing[2]
         << ": every spacing must be a finite number > 0";
      throw Error(os.str());
    }
}

uint64_t file_size(const std::string& path, const std::string& what) {
  std::error_code ec;
  auto st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st)) throw Error(what + ": no such file");
  if (std::filesystem::is_directory(st)) throw Error(what + ": is a directory, not a volume file");
  // A FIFO would block and a device may never end: only regular files are volumes.
  if (!std::filesystem::is_regular_file(st)) throw Error(what + ": is not a regular file (a FIFO, device or socket)");
  uint64_t size = std::filesystem::file_size(path, ec);
  if (ec) throw Error(what + ": cannot read its size (" + ec.message() + ")");
  return size;
}

std::ifstream open_binary(const std::string& path, const std::string& what) {
  // The reason comes from open(2), which sets errno when it fails; an ifstream need not.
  // O_NONBLOCK: a FIFO put in place of the file cannot block the open.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw Error(what + ": cannot open (" + std::strerror(errno) + ")");
  struct stat st {};
  const bool regular = ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode);
  ::close(fd);
  if (!regular) throw Error(what + ": is not a regular file (a FIFO, device or socket)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(what + ": cannot open");
  return in;
}

static std::string count_bytes(uint64_t n) { return std::to_string(n) + (n == 1 ? " byte" : " bytes"); }

// Inflates the stream at [offset, end); drops the first `skip` output bytes, keeps `expected`.
static std::vector<uint8_t> inflate_payload(std::ifstream& in, uint64_t offset, uint64_t end, uint64_t skip,
                                            uint64_t expected, const std::string& what) {
  z_stream zs{};
  // 15 + 32: a zlib or a gzip header, detected automatically.
  if (inflateInit2(&zs, 15 + 32) != Z_OK) throw Error(what + ": cannot start zlib");
  std::vector<uint8_t> out(expected);
  std::vector<uint8_t> scratch(1 << 16), chunk(1 << 16);
  uint64_t total = 0;
  uint64_t left = end > offset ? end - offset : 0;
  in.seekg(std::streamoff(offset));
  bool done = false;
  int ret = Z_OK;
  while (!done) {
    if (zs.avail_in == 0) {
      if (left == 0) break;
      size_t n = size_t(std::min<uint64_t>(left, chunk.size()));
      in.read(reinterpret_cast<char*>(chunk.data()), std::streamsize(n));
      if (size_t(in.gcount()) != n) {
        inflateEnd(&zs);
        throw Error(what + ": read error in the compressed data");
      }
      left -= n;
      zs.next_in = chunk.data();
      zs.avail_in = uInt(n);
    }
    // Skipped bytes go to scratch; one byte past `expected` is enough to refuse the stream
    // (a small file may inflate to gigabytes: never inflate more than the header promised).
    if (total > skip + expected) break;
    if (total < skip) {
      zs.next_out = scratch.data();
      zs.avail_out = uInt(std::min<uint64_t>(skip - total, scratch.size()));
    } else if (total < skip + expected) {
      zs.next_out = out.data() + (total - skip);
      zs.avail_out = uInt(std::min<uint64_t>(skip + expected - total, 1u << 30));
    } else {
      zs.next_out = scratch.data();
      zs.avail_out = 1;
    }
    uInt before = zs.avail_out;
    ret = inflate(&zs, Z_NO_FLUSH);
    total += before - zs.avail_out;
    if (ret == Z_STREAM_END) {
      done = true;
    } else if (ret == Z_DATA_ERROR || ret == Z_NEED_DICT || ret == Z_MEM_ERROR || ret == Z_STREAM_ERROR) {
      std::string msg = zs.msg ? zs.msg : "corrupt data";
      inflateEnd(&zs);
      throw Error(what + ": bad gzip/zlib stream (zlib: " + msg + ")");
    } else if (ret == Z_BUF_ERROR && zs.avail_in != 0) {
      inflateEnd(&zs);
      throw Error(what + ": bad gzip/zlib stream (no progress)");
    }
  }
  inflateEnd(&zs);
  const uint64_t want = skip + expected;
  if (total > want)
    throw Error(what + ": data larger than dims: expected " + count_bytes(want) +
                " after decompression, the stream holds more");
  if (!done)
    throw Error(what + ": truncated gzip/zlib stream: expected " + count_bytes(want) +
                " after decompression, the stream ends after " + count_bytes(total));
  if (total < want)
    throw Error(what + ": truncated data: expected " + count_bytes(want) + " after decompression, got " +
                count_bytes(total));
  return out;
}

std::vector<uint8_t> read_payload(std::ifstream& in, uint64_t offset, uint64_t end, uint64_t expected,
                                  bool compressed, const std::string& what, uint64_t skip) {
  if (compressed) return inflate_payload(in, offset, end, skip, expected, what);
  offset += skip;
  uint64_t have = end > offset ? end - offset : 0;
  if (have < expected)
    throw Error(what + ": truncated data: expected " + count_bytes(expected) + ", got " + count_bytes(have));
  if (have > expected)
    throw Error(what + ": data larger than dims: expected " + count_bytes(expected) + ", got " + count_bytes(have));
  std::vector<uint8_t> out(expected);
  in.seekg(std::streamoff(offset));
  in.read(reinterpret_cast<char*>(out.data()), std::streamsize(expected));
  if (uint64_t(in.gcount()) != expected)
    throw Error(what + ": read error: expected " + count_bytes(expected) + ", read " +
                count_bytes(uint64_t(in.gcount())));
  return out;
}

std::vector<std::string> split_ws(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream is(s);
  std::string w;
  while (is >> w) out.push_back(w);
  return out;
}

std::string trim(const std::string& s) {
  size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

long long parse_int(const std::string& s, const std::string& where) {
  errno = 0;
  char* end = nullptr;
  long long v = std::strtoll(s.c_str(), &end, 10);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE) throw Error(where + ": bad integer '" + s + "'");
  return v;
}

double parse_double(const std::string& s, const std::string& where) {
  errno = 0;
  char* end = nullptr;
  double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE) throw Error(where + ": bad number '" + s + "'");
  return v;
}

}  // namespace detail

using namespace detail;

uint8_t window_level_map(double value, double window, double level) {
  if (std::isnan(value)) return 0;
  if (!(window > 0)) return value >= level ? 255 : 0;
  double x = std::floor((value - (level - window / 2)) * 255.0 / window + 0.5);
  return uint8_t(std::clamp(x, 0.0, 255.0));
}

namespace {

std::string extension_of(const std::string& path) {
  return lower(std::filesystem::path(path).extension().string());
}

RawSamples read_raw(const std::string& path, const std::array<long long, 3>& dims, SampleType type, bool big) {
  RawSamples rs;
  rs.dims = checked_dims(path, dims);
  rs.type = type;
  rs.big_endian = big;
  uint64_t size = file_size(path, path);
  uint64_t expected = uint64_t(rs.dims[0]) * rs.dims[1] * rs.dims[2] * bytes_per_sample(type);
  std::ifstream in = open_binary(path, path);
  rs.bytes = read_payload(in, 0, size, expected, false, path);
  return rs;
}

// NAME.XxYxZ: dims from the last extension, e.g. engine.256x256x110.
std::optional<std::array<long long, 3>> dims_from_name(const std::string& path) {
  static const std::regex kDims(R"(.*\.([0-9]{1,9})x([0-9]{1,9})x([0-9]{1,9}))");
  std::smatch m;
  std::string name = std::filesystem::path(path).filename().string();
  if (!std::regex_match(name, m, kDims)) return std::nullopt;
  return std::array<long long, 3>{std::stoll(m[1]), std::stoll(m[2]), std::stoll(m[3])};
}

struct WindowLevel {
  bool automatic = false;
  double window = 0, level = 0;
};

// The window/level to use, or nullopt to keep 8-bit samples as they are.
std::optional<WindowLevel> choose_window(const std::string& src, const VolumeOptions& o, SampleType type) {
  if (o.window_level && o.preset) throw Error(src + ": give either a window/level W,L or a preset, not both");
  if (o.window_level) {
    double w = (*o.window_level)[0], l = (*o.window_level)[1];
    if (!std::isfinite(w) || !std::isfinite(l) || w <= 0)
      throw Error(src + ": window/level " + std::to_string(w) + "," + std::to_string(l) +
                  ": the window must be a finite number > 0");
    return WindowLevel{false, w, l};
  }
  if (o.preset) {
    const std::string& p = *o.preset;
    if (p == "ct-bone") return WindowLevel{false, 2000, 500};
    if (p == "ct-soft") return WindowLevel{false, 400, 40};
    if (p == "ct-lung") return WindowLevel{false, 1500, -600};
    if (p == "mr" || p == "auto") return WindowLevel{true, 0, 0};
    throw Error(src + ": unknown window/level preset '" + p + "' (ct-bone, ct-soft, ct-lung, mr, auto)");
  }
  if (type == SampleType::UInt8) return std::nullopt;
  return WindowLevel{true, 0, 0};
}

std::vector<int32_t> decode_samples(const RawSamples& rs) {
  size_t n = size_t(rs.dims[0]) * rs.dims[1] * rs.dims[2];
  std::vector<int32_t> v(n);
  const uint8_t* b = rs.bytes.data();
  for (size_t i = 0; i < n; ++i) {
    switch (rs.type) {
      case SampleType::UInt8: v[i] = b[i]; break;
      case SampleType::Int8: v[i] = int8_t(b[i]); break;
      case SampleType::UInt16:
      case SampleType::Int16: {
        uint16_t u = rs.big_endian ? uint16_t((b[2 * i] << 8) | b[2 * i + 1]) : uint16_t(b[2 * i] | (b[2 * i + 1] << 8));
        v[i] = rs.type == SampleType::Int16 ? int32_t(int16_t(u)) : int32_t(u);
        break;
      }
      case SampleType::Real: break;  // in rs.reals, never decoded here
    }
  }
  return v;
}

// The value of rank r (0-based) of the sorted samples, by a histogram over -32768..65535.
int32_t value_at_rank(const std::vector<uint64_t>& hist, uint64_t r) {
  uint64_t cum = 0;
  for (size_t i = 0; i < hist.size(); ++i) {
    cum += hist[i];
    if (cum > r) return int32_t(i) - 32768;
  }
  return int32_t(hist.size()) - 1 - 32768;
}

}  // namespace

std::array<double, 2> auto_window_level(const std::vector<int32_t>& samples) {
  if (samples.empty()) return {1, 0};
  std::vector<uint64_t> hist(65536 + 32768, 0);
  for (int32_t v : samples) ++hist[size_t(v + 32768)];
  uint64_t n = samples.size();
  double lo = value_at_rank(hist, (n - 1) / 100);
  double hi = value_at_rank(hist, (n - 1) * 99 / 100);
  return {std::max(hi - lo, 1.0), (lo + hi) / 2};
}

std::array<double, 2> auto_window_level(const std::vector<float>& samples) {
  std::vector<float> s;
  s.reserve(samples.size());
  for (float v : samples)
    if (!std::isnan(v)) s.push_back(v);
  if (s.empty()) return {1, 0};
  const size_t n = s.size();
  std::nth_element(s.begin(), s.begin() + long((n - 1) / 100), s.end());
  const double lo = s[(n - 1) / 100];
  std::nth_element(s.begin(), s.begin() + long((n - 1) * 99 / 100), s.end());
  const double hi = s[(n - 1) * 99 / 100];
  return {hi > lo ? hi - lo : 1.0, (lo + hi) / 2};
}

Volume load_volume(const std::string& source, const VolumeOptions& options) {
  Volume vol;
  if (options.phantom) {
    vol = make_phantom(source);
  } else {
    std::error_code ec;
    const bool directory = std::filesystem::is_directory(source, ec);
    if (!directory) file_size(source, source);  // "no such file" before anything else
    std::string ext = extension_of(source);
    const std::string name = lower(std::filesystem::path(source).filename().string());
    const bool gz_nifti = name.size() > 7 && name.compare(name.size() - 7, 7, ".nii.gz") == 0;
    RawSamples rs;
    if (directory || ext == ".dcm" || ext == ".ima" || (!options.dims && is_dicom_file(source))) {
      rs = read_dicom_series(source);
    } else if (ext == ".nii" || gz_nifti || ext == ".hdr" || (ext == ".img" && !options.dims)) {
      rs = read_nifti(source);
    } else if (ext == ".nrrd" || ext == ".nhdr") {
      rs = read_nrrd(source);
    } else if (ext == ".mhd" || ext == ".mha") {
      rs = read_metaimage(source);
    } else if (ext == ".den") {
      rs = read_den(source);
    } else if (options.dims) {
      const auto& d = *options.dims;
      rs = read_raw(source, {d[0], d[1], d[2]}, options.type.value_or(SampleType::UInt8), options.big_endian);
    } else if (auto d = dims_from_name(source)) {
      rs = read_raw(source, *d, options.type.value_or(SampleType::UInt8), options.big_endian);
    } else {
      throw Error(source + ": unknown format '" + (ext.empty() ? std::string("(no extension)") : ext) +
                  "': use .nrrd, .nhdr, .mhd, .mha, .den, .nii, .nii.gz, .hdr/.img, a DICOM file or directory, "
                  "the NAME.XxYxZ naming, or --dims for raw data");
    }
    vol.dims = rs.dims;
    if (rs.spacing && !options.spacing) {
      check_spacing(source, *rs.spacing, "spacing in the header");
      vol.spacing = *rs.spacing;
    }
    // Checked before any sample is mapped, so a degenerate header fails early.
    std::optional<AxisMap> axis_map;
    if (rs.directions) axis_map = ras_axis_map(*rs.directions, source);
    auto wl = choose_window(source, options, rs.type);
    if (rs.type == SampleType::Real) {
      double w = wl ? wl->window : 0, l = wl ? wl->level : 0;
      if (!wl || wl->automatic) {
        auto a = auto_window_level(rs.reals);
        w = a[0];
        l = a[1];
      }
      vol.data.resize(rs.reals.size());
      for (size_t i = 0; i < rs.reals.size(); ++i) vol.data[i] = window_level_map(rs.reals[i], w, l);
      rs.reals = {};
    } else if (!wl) {
      vol.data = std::move(rs.bytes);
    } else {
      std::vector<int32_t> samples = decode_samples(rs);
      rs.bytes = {};
      double w = wl->window, l = wl->level;
      if (wl->automatic) {
        auto a = auto_window_level(samples);
        w = a[0];
        l = a[1];
      }
      vol.data.resize(samples.size());
      for (size_t i = 0; i < samples.size(); ++i) vol.data[i] = window_level_map(samples[i], w, l);
    }
    if (axis_map) {
      const std::array<double, 3> file_spacing = vol.spacing;
      for (int w = 0; w < 3; ++w) vol.spacing[w] = file_spacing[axis_map->file_axis[w]];
      vol.data = reorient(vol.data, rs.dims, *axis_map, vol.dims);
      vol.axis_map = axis_map;
    }
  }
  if (options.spacing) {
    check_spacing(source, *options.spacing, "--spacing");
    vol.spacing = *options.spacing;
  }
  vol.name = source;
  return downsample(vol, options.downsample);
}

Volume downsample(const Volume& v, int n) {
  if (n < 1) throw Error(v.name + ": downsampling factor " + std::to_string(n) + " is below 1");
  if (n == 1) return v;
  Volume out;
  out.name = v.name;
  for (int a = 0; a < 3; ++a) {
    out.dims[a] = (v.dims[a] + n - 1) / n;
    out.spacing[a] = v.spacing[a] * n;
  }
  out.data.resize(out.size());
  for (int z = 0; z < out.nz(); ++z)
    for (int y = 0; y < out.ny(); ++y)
      for (int x = 0; x < out.nx(); ++x) {
        uint32_t sum = 0, count = 0;
        for (int zz = z * n; zz < std::min((z + 1) * n, v.nz()); ++zz)
          for (int yy = y * n; yy < std::min((y + 1) * n, v.ny()); ++yy)
            for (int xx = x * n; xx < std::min((x + 1) * n, v.nx()); ++xx) {
              sum += v.at(xx, yy, zz);
              ++count;
            }
        out.data[size_t(x) + size_t(out.nx()) * (size_t(y) + size_t(out.ny()) * z)] = uint8_t((sum + count / 2) / count);
      }
  return out;
}

}  // namespace tvr

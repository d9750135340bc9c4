// MetaImage reader (.mhd with ElementDataFile, .mha with LOCAL data): 3-D MET_UCHAR, MET_CHAR,
// MET_USHORT, MET_SHORT; ElementSpacing; byte order; CompressedData (zlib); HeaderSize.
// Twin: none (host side).
#include <filesystem>

#include "tvr/error.h"
#include "volume_formats.h"

namespace tvr::detail {
namespace {

constexpr size_t kMaxHeader = 1 << 20;

bool parse_bool(const std::string& v, const std::string& where) {
  std::string l = lower(v);
  if (l == "true" || l == "1") return true;
  if (l == "false" || l == "0") return false;
  throw Error(where + ": expected True or False, got '" + v + "'");
}

std::array<double, 3> three_doubles(const std::string& v, const std::string& where) {
  auto p = split_ws(v);
  if (p.size() != 3) throw Error(where + ": expected 3 numbers, got '" + v + "'");
  return {parse_double(p[0], where), parse_double(p[1], where), parse_double(p[2], where)};
}

}  // namespace

RawSamples read_metaimage(const std::string& path) {
  const uint64_t size = file_size(path, path);
  std::ifstream in = open_binary(path, path);
  std::string head(size_t(std::min<uint64_t>(size, kMaxHeader)), '\0');
  in.read(head.data(), std::streamsize(head.size()));
  head.resize(size_t(in.gcount()));

  std::optional<int> ndims;
  std::optional<std::array<long long, 3>> dim_size;
  std::optional<SampleType> type;
  std::optional<std::string> data_file;
  std::optional<std::array<double, 3>> spacing, element_size;
  std::optional<std::array<double, 9>> transform;
  bool big = false, compressed = false;
  long long header_size = 0;

  size_t pos = 0;
  int line_no = 0;
  while (!data_file) {
    if (pos >= head.size()) {
      if (head.size() < size) throw Error(path + ": header longer than " + std::to_string(kMaxHeader) + " bytes");
      throw Error(path + ": missing field 'ElementDataFile' (it ends a MetaImage header)");
    }
    size_t e = head.find('\n', pos);
    if (e == std::string::npos) e = head.size();
    std::string line = head.substr(pos, e - pos);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    pos = std::min(e + 1, head.size());
    ++line_no;
    const std::string where = path + ": line " + std::to_string(line_no);
    if (trim(line).empty()) continue;
    size_t eq = line.find('=');
    if (eq == std::string::npos || trim(line.substr(0, eq)).empty())
      throw Error(where + ": malformed header line '" + line.substr(0, 80) + "' (expected 'Key = Value')");
    const std::string key = lower(trim(line.substr(0, eq)));
    const std::string value = trim(line.substr(eq + 1));
    const std::string kwhere = where + ": " + trim(line.substr(0, eq));
    if (key == "objecttype") {
      if (lower(value) != "image") throw Error(kwhere + ": object type '" + value + "' is not an Image");
    } else if (key == "ndims") {
      ndims = int(parse_int(value, kwhere));
      if (*ndims != 3) throw Error(kwhere + ": NDims " + value + ": only 3-D volumes are read");
    } else if (key == "dimsize") {
      auto p = split_ws(value);
      if (p.size() != 3) throw Error(kwhere + ": expected 3 sizes, got '" + value + "'");
      dim_size = std::array<long long, 3>{parse_int(p[0], kwhere), parse_int(p[1], kwhere), parse_int(p[2], kwhere)};
    } else if (key == "elementtype") {
      if (value == "MET_UCHAR") type = SampleType::UInt8;
      else if (value == "MET_CHAR") type = SampleType::Int8;
      else if (value == "MET_USHORT") type = SampleType::UInt16;
      else if (value == "MET_SHORT") type = SampleType::Int16;
      else throw Error(kwhere + ": unknown element type '" + value + "' (MET_UCHAR, MET_CHAR, MET_USHORT, MET_SHORT are read)");
    } else if (key == "elementspacing") {
      spacing = three_doubles(value, kwhere);
    } else if (key == "transformmatrix" || key == "rotation" || key == "orientation") {
      auto p = split_ws(value);
      if (p.size() != 9) throw Error(kwhere + ": expected 9 numbers, got '" + value + "'");
      std::array<double, 9> m{};
      for (int i = 0; i < 9; ++i) m[i] = parse_double(p[i], kwhere);
      transform = m;
    } else if (key == "elementsize") {
      element_size = three_doubles(value, kwhere);
    } else if (key == "binarydatabyteordermsb" || key == "elementbyteordermsb") {
      big = parse_bool(value, kwhere);
    } else if (key == "compresseddata") {
      compressed = parse_bool(value, kwhere);
    } else if (key == "binarydata") {
      if (!parse_bool(value, kwhere)) throw Error(kwhere + ": ASCII data (BinaryData = False) is not supported");
    } else if (key == "elementnumberofchannels") {
      if (parse_int(value, kwhere) != 1) throw Error(kwhere + ": only one channel per voxel is read");
    } else if (key == "headersize") {
      header_size = parse_int(value, kwhere);
      if (header_size < -1) throw Error(kwhere + ": must be >= -1");
    } else if (key == "elementdatafile") {
      if (value.empty()) throw Error(kwhere + ": empty file name");
      if (value.rfind("LIST", 0) == 0 || value.find('%') != std::string::npos)
        throw Error(kwhere + ": data file lists and patterns are not supported, give one file or LOCAL");
      data_file = value;
    }
    // Other keys (Offset, AnatomicalOrientation, ...) do not change the voxels.
  }

  if (!ndims) throw Error(path + ": missing field 'NDims'");
  if (!dim_size) throw Error(path + ": missing field 'DimSize'");
  if (!type) throw Error(path + ": missing field 'ElementType'");

  RawSamples rs;
  rs.dims = checked_dims(path, *dim_size);
  rs.type = *type;
  rs.big_endian = big;
  rs.spacing = spacing ? spacing : element_size;
  if (transform) {
    // ITK's convention: numbers 3c..3c+2 are the direction of index axis c, in LPS.
    std::array<std::array<double, 3>, 3> d{};
    for (int c = 0; c < 3; ++c)
      for (int w = 0; w < 3; ++w) d[c][w] = (*transform)[size_t(3 * c + w)] * (w < 2 ? -1 : 1);
    rs.directions = d;
  }
  const uint64_t expected = uint64_t(rs.dims[0]) * rs.dims[1] * rs.dims[2] * bytes_per_sample(rs.type);

  if (*data_file == "LOCAL") {
    if (header_size == -1 && !compressed) {
      if (size - pos < expected)
        throw Error(path + ": truncated data: expected " + std::to_string(expected) + " bytes, got " +
                    std::to_string(size - pos) + " bytes");
      rs.bytes = read_payload(in, size - expected, size, expected, false, path);
    } else {
      rs.bytes = read_payload(in, pos + uint64_t(std::max(0LL, header_size)), size, expected, compressed, path);
    }
    return rs;
  }
  std::filesystem::path p(*data_file);
  if (p.is_relative()) p = std::filesystem::path(path).parent_path() / p;
  const std::string data_path = p.string(), what = path + ": data file " + data_path;
  std::error_code ec;
  if (!std::filesystem::exists(p, ec)) throw Error(path + ": data file '" + data_path + "' is missing");
  const uint64_t dsize = file_size(data_path, what);
  std::ifstream din = open_binary(data_path, what);
  uint64_t offset = header_size == -1 ? (dsize >= expected ? dsize - expected : 0) : uint64_t(header_size);
  if (header_size == -1 && compressed) throw Error(path + ": HeaderSize -1 cannot be used with compressed data");
  rs.bytes = read_payload(din, offset, dsize, expected, compressed, what);
  return rs;
}

}  // namespace tvr::detail

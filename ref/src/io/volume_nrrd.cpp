// NRRD reader (.nrrd attached, .nhdr detached): 3-D uchar/signed char/ushort/short volumes,
// encodings raw and gzip, endian, spacings or space directions, line skip and byte skip.
// Twin: none (host side).
#include <cmath>
#include <filesystem>
#include <limits>
#include <regex>

#include "tvr/error.h"
#include "volume_formats.h"

namespace tvr::detail {
namespace {

constexpr size_t kMaxHeader = 1 << 20;  // a header longer than this is not a volume header

std::optional<SampleType> nrrd_type(const std::string& t) {
  static const char* kU8[] = {"uchar", "unsigned char", "uint8", "uint8_t"};
  static const char* kS8[] = {"signed char", "int8", "int8_t"};
  static const char* kU16[] = {"ushort", "unsigned short", "unsigned short int", "uint16", "uint16_t"};
  static const char* kS16[] = {"short", "short int", "signed short", "signed short int", "int16", "int16_t"};
  for (const char* s : kU8) if (t == s) return SampleType::UInt8;
  for (const char* s : kS8) if (t == s) return SampleType::Int8;
  for (const char* s : kU16) if (t == s) return SampleType::UInt16;
  for (const char* s : kS16) if (t == s) return SampleType::Int16;
  return std::nullopt;
}

// "(1,0,0) (0,1,0) (0,0,2.5)" -> the three vectors.
std::array<std::array<double, 3>, 3> parse_directions(const std::string& value, const std::string& where) {
  static const std::regex kVec(R"(\(([^)]*)\))");
  std::array<std::array<double, 3>, 3> out{};
  int n = 0;
  for (auto it = std::sregex_iterator(value.begin(), value.end(), kVec); it != std::sregex_iterator(); ++it, ++n) {
    if (n >= 3) throw Error(where + ": more than 3 vectors in '" + value + "'");
    std::string inner = (*it)[1];
    for (char& c : inner) if (c == ',') c = ' ';
    auto parts = split_ws(inner);
    if (parts.size() != 3) throw Error(where + ": vector '(" + std::string((*it)[1]) + ")' needs 3 components");
    for (int w = 0; w < 3; ++w) out[n][w] = parse_double(parts[w], where);
  }
  if (n != 3) throw Error(where + ": expected 3 vectors like (1,0,0), got '" + value + "'");
  return out;
}

std::array<double, 3> lengths(const std::array<std::array<double, 3>, 3>& d) {
  std::array<double, 3> out{};
  for (int c = 0; c < 3; ++c) out[c] = std::sqrt(d[c][0] * d[c][0] + d[c][1] * d[c][1] + d[c][2] * d[c][2]);
  return out;
}

// The signs that take a NRRD anatomical space to RAS+, or nullopt for a space without anatomy
// (scanner-xyz, 3D-right-handed, ...), whose directions give spacing only.
std::optional<std::array<double, 3>> to_ras(const std::string& space) {
  const std::string s = lower(space);
  if (s == "right-anterior-superior" || s == "ras") return std::array<double, 3>{1, 1, 1};
  if (s == "left-anterior-superior" || s == "las") return std::array<double, 3>{-1, 1, 1};
  if (s == "left-posterior-superior" || s == "lps") return std::array<double, 3>{-1, -1, 1};
  return std::nullopt;
}

}  // namespace

RawSamples read_nrrd(const std::string& path) {
  const uint64_t size = file_size(path, path);
  std::ifstream in = open_binary(path, path);
  const bool detached_name = lower(std::filesystem::path(path).extension().string()) == ".nhdr";

  std::string head(size_t(std::min<uint64_t>(size, kMaxHeader)), '\0');
  in.read(head.data(), std::streamsize(head.size()));
  head.resize(size_t(in.gcount()));

  // Magic.
  size_t eol = head.find('\n');
  std::string magic = trim(head.substr(0, eol));
  if (magic.size() != 8 || magic.compare(0, 7, "NRRD000") != 0 || magic[7] < '1' || magic[7] > '5')
    throw Error(path + ": not a NRRD file (first line '" + magic.substr(0, 40) + "', expected NRRD0001..NRRD0005)");

  std::optional<SampleType> type;
  std::optional<int> dimension;
  std::optional<std::array<long long, 3>> sizes;
  std::optional<std::string> encoding, data_file;
  std::optional<std::array<double, 3>> spacing;
  std::optional<std::array<std::array<double, 3>, 3>> directions;
  std::optional<std::string> space;
  bool big = false;
  long long line_skip = 0, byte_skip = 0;

  size_t pos = eol == std::string::npos ? head.size() : eol + 1;
  int line_no = 1;
  bool header_ended = false;  // by a blank line
  while (pos < head.size()) {
    size_t e = head.find('\n', pos);
    if (e == std::string::npos) {
      if (head.size() == size) e = head.size();  // last line without newline
      else throw Error(path + ": header longer than " + std::to_string(kMaxHeader) + " bytes");
    }
    std::string line = head.substr(pos, e - pos);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    pos = std::min(e + 1, head.size());
    ++line_no;
    const std::string where = path + ": line " + std::to_string(line_no);
    if (line.empty()) {
      header_ended = true;
      break;
    }
    if (line[0] == '#') continue;
    if (line.find(":=") != std::string::npos && line.find(": ") > line.find(":=")) continue;  // key/value pair
    size_t colon = line.find(": ");
    if (colon == std::string::npos || colon == 0)
      throw Error(where + ": malformed header line '" + line.substr(0, 80) + "' (expected 'field: value')");
    const std::string field = lower(trim(line.substr(0, colon)));
    const std::string value = trim(line.substr(colon + 2));
    const std::string fwhere = where + ": " + field;
    if (field == "type") {
      type = nrrd_type(lower(value));
      if (!type) throw Error(fwhere + ": unknown type '" + value + "' (uchar, signed char, ushort, short and their (u)int8/16 spellings are read)");
    } else if (field == "dimension") {
      dimension = int(parse_int(value, fwhere));
      if (*dimension != 3) throw Error(fwhere + ": dimension " + value + ": only 3-D volumes are read");
    } else if (field == "sizes") {
      auto p = split_ws(value);
      if (p.size() != 3) throw Error(fwhere + ": expected 3 sizes, got '" + value + "'");
      sizes = std::array<long long, 3>{parse_int(p[0], fwhere), parse_int(p[1], fwhere), parse_int(p[2], fwhere)};
    } else if (field == "encoding") {
      std::string enc = lower(value);
      if (enc == "gz") enc = "gzip";
      if (enc != "raw" && enc != "gzip")
        throw Error(fwhere + ": unknown encoding '" + value + "' (raw and gzip are read)");
      encoding = enc;
    } else if (field == "endian") {
      std::string v = lower(value);
      if (v != "little" && v != "big") throw Error(fwhere + ": unknown endian '" + value + "' (little or big)");
      big = v == "big";
    } else if (field == "spacings") {
      auto p = split_ws(value);
      if (p.size() != 3) throw Error(fwhere + ": expected 3 spacings, got '" + value + "'");
      spacing = std::array<double, 3>{parse_double(p[0], fwhere), parse_double(p[1], fwhere), parse_double(p[2], fwhere)};
    } else if (field == "space directions") {
      directions = parse_directions(value, fwhere);
      spacing = lengths(*directions);
    } else if (field == "space") {
      space = value;
    } else if (field == "data file" || field == "datafile") {
      if (value.rfind("LIST", 0) == 0 || value.find('%') != std::string::npos)
        throw Error(fwhere + ": data file lists and patterns are not supported, give one file");
      data_file = value;
    } else if (field == "line skip" || field == "lineskip") {
      line_skip = parse_int(value, fwhere);
      if (line_skip < 0) throw Error(fwhere + ": must be >= 0");
    } else if (field == "byte skip" || field == "byteskip") {
      byte_skip = parse_int(value, fwhere);
      if (byte_skip < -1) throw Error(fwhere + ": must be >= -1");
    }
    // Other fields (space origin, kinds, centers, content, ...) do not change the voxels.
  }

  if (!dimension) throw Error(path + ": missing field 'dimension'");
  if (!type) throw Error(path + ": missing field 'type'");
  if (!sizes) throw Error(path + ": missing field 'sizes'");
  if (!encoding) throw Error(path + ": missing field 'encoding'");

  RawSamples rs;
  rs.dims = checked_dims(path, *sizes);
  rs.type = *type;
  rs.big_endian = big;
  rs.spacing = spacing;
  if (directions && space) {
    if (auto sign = to_ras(*space)) {
      rs.directions = directions;
      for (auto& d : *rs.directions)
        for (int w = 0; w < 3; ++w) d[w] *= (*sign)[w];
    }
  }
  const uint64_t expected = uint64_t(rs.dims[0]) * rs.dims[1] * rs.dims[2] * bytes_per_sample(rs.type);
  const bool gz = *encoding == "gzip";
  if (gz && byte_skip < 0) throw Error(path + ": byte skip -1 cannot be used with gzip encoding");

  // Where the data is.
  std::string data_path = path, what = path;
  uint64_t offset = pos, end = size;
  std::ifstream data_in;
  if (data_file) {
    std::filesystem::path p(*data_file);
    if (p.is_relative()) p = std::filesystem::path(path).parent_path() / p;
    data_path = p.string();
    what = path + ": data file " + data_path;
    std::error_code ec;
    if (!std::filesystem::exists(p, ec)) throw Error(path + ": data file '" + data_path + "' is missing");
    end = file_size(data_path, what);
    data_in = open_binary(data_path, what);
    offset = 0;
  } else {
    if (detached_name) throw Error(path + ": a detached header (.nhdr) needs a 'data file' field");
    if (!header_ended) throw Error(path + ": no data: the header is not ended by a blank line");
  }
  std::ifstream& src = data_file ? data_in : in;
  src.clear();

  // line skip: whole lines before the data.
  if (line_skip > 0) {
    src.seekg(std::streamoff(offset));
    for (long long i = 0; i < line_skip; ++i) {
      src.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
      if (!src || uint64_t(src.tellg()) > end) throw Error(what + ": line skip " + std::to_string(line_skip) + " goes past the end");
    }
    offset = uint64_t(src.tellg());
    src.clear();
  }
  if (!gz) {
    if (byte_skip == -1) {
      if (end - offset < expected)
        throw Error(what + ": truncated data: expected " + std::to_string(expected) + " bytes, got " +
                    std::to_string(end - offset) + " bytes");
      offset = end - expected;
      rs.bytes = read_payload(src, offset, end, expected, false, what);
    } else {
      rs.bytes = read_payload(src, offset, end, expected, false, what, uint64_t(byte_skip));
    }
  } else {
    // gzip: byte skip counts decompressed bytes.
    rs.bytes = read_payload(src, offset, end, expected, true, what, uint64_t(byte_skip));
  }
  return rs;
}

}  // namespace tvr::detail

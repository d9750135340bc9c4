// Internals of the volume readers (volume_io.cpp and the volume_<format>.cpp files): the
// samples of a file before window/level, and the checked file and zlib helpers they share.
// Twin: none (host side; the RTL sees the 8-bit memory image only).
#pragma once
#include <array>
#include <cstdint>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "tvr/volume.h"

namespace tvr::detail {

// What a reader found: dims, sample type and the samples' bytes (x fastest), not yet 8-bit.
struct RawSamples {
  std::array<int, 3> dims{0, 0, 0};
  SampleType type = SampleType::UInt8;
  bool big_endian = false;
  std::optional<std::array<double, 3>> spacing;  // when the header gives one
  std::vector<uint8_t> bytes;                    // dims product * bytes_per_sample(type)
  std::vector<float> reals;                      // type Real: the values, x fastest
  // When the file says where its index axes point: directions[c] = RAS+ world direction of
  // index axis c (any length). LPS files negate the first two components.
  std::optional<std::array<std::array<double, 3>, 3>> directions;
};

// The samples of dims, reordered by `map` (volume axis w = file axis map.file_axis[w]).
std::vector<uint8_t> reorient(const std::vector<uint8_t>& data, const std::array<int, 3>& dims, const AxisMap& map,
                              std::array<int, 3>& out_dims);

int bytes_per_sample(SampleType type);

// Dims from a header: each in 1..kMaxDim, else tvr::Error "FILE: ..." (checked before any
// allocation, so a hostile header cannot ask for absurd memory).
std::array<int, 3> checked_dims(const std::string& file, const std::array<long long, 3>& dims);

// Spacing from a header or option: finite and > 0, else tvr::Error.
void check_spacing(const std::string& file, const std::array<double, 3>& spacing, const std::string& what);

// Opens `path` for binary reading; tvr::Error "FILE: cannot open ..." on failure.
std::ifstream open_binary(const std::string& path, const std::string& what);
// Size of a regular file; tvr::Error "FILE: no such file" when it is missing.
uint64_t file_size(const std::string& path, const std::string& what);

// Reads exactly `expected` sample bytes from `in`, whose data part starts at `offset` and ends
// at `end` (the file size), after `skip` bytes. raw: the remaining size must be exactly
// skip + expected; compressed (zlib or gzip stream): the inflated size must be exactly
// skip + expected (the skipped bytes are inflated, never stored).
// Errors name `what` (the file) and say how many bytes were expected and found.
std::vector<uint8_t> read_payload(std::ifstream& in, uint64_t offset, uint64_t end, uint64_t expected,
                                  bool compressed, const std::string& what, uint64_t skip = 0);

// Splits on whitespace.
std::vector<std::string> split_ws(const std::string& s);
std::string trim(const std::string& s);
std::string lower(std::string s);
// Strict number parsing; tvr::Error "FILE: line N: <field>: bad number 'x'" on failure.
long long parse_int(const std::string& s, const std::string& where);
double parse_double(const std::string& s, const std::string& where);

RawSamples read_nrrd(const std::string& path);
RawSamples read_metaimage(const std::string& path);
RawSamples read_den(const std::string& path);
RawSamples read_nifti(const std::string& path);
// A DICOM series: `path` a directory, or one file of the series (the series is then the files
// of its directory with the same Series Instance UID).
RawSamples read_dicom_series(const std::string& path);
// True when `path` is a file with the DICOM preamble ("DICM" at byte 128).
bool is_dicom_file(const std::string& path);

}  // namespace tvr::detail

// libFuzzer target for one volume reader, chosen at build time by TVR_FUZZ_EXT (".nrrd",
// ".nhdr", ".mha", ".mhd", ".den"): the input is written to in<EXT> and loaded with
// load_volume(). The same bytes are also written to in.raw, so a detached header naming
// "in.raw" (NRRD "data file", MetaImage ElementDataFile) reads them as its payload.
#include <cstdint>

#include "fuzz_common.h"
#include "tvr/error.h"
#include "tvr/volume.h"

#ifndef TVR_FUZZ_EXT
#error "TVR_FUZZ_EXT must name the reader's file extension"
#endif

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = tvr_fuzz::write_file(std::string("in") + TVR_FUZZ_EXT, data, size);
  tvr_fuzz::write_file("in.raw", data, size);
  try {
    const tvr::Volume v = tvr::load_volume(path, {});
    // A volume that loads is whole: its voxels and dims agree.
    if (v.data.size() != size_t(v.nx()) * v.ny() * v.nz()) __builtin_trap();
  } catch (const tvr::Error&) {
  }
  return 0;
}

// Transfer functions: the --tf text format and the built-in presets (see tf.h).
#include "tvr/tf.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <sstream>

#include "tvr/error.h"

namespace tvr {

namespace {

struct Point {
  int value;
  int c[4];
};

const char* const kGray =
    "0 0 0 0 0\n"
    "30 30 30 30 0\n"
    "255 255 255 255 96\n";
// The same text as ref/tf/ct-bone.tf and ref/tf/mri.tf.
const char* const kCtBone =
    "0 0 0 0 0\n90 0 0 0 0\n110 180 90 60 6\n140 230 190 150 60\n200 250 240 220 180\n255 255 255 250 230\n";
const char* const kMri = "0 0 0 0 0\n25 0 0 0 0\n60 170 80 60 8\n120 230 180 140 50\n255 255 255 255 160\n";

TransferFunction build(const std::vector<Point>& pts) {
  TransferFunction tf{};
  for (int v = 0; v < 256; ++v) {
    int c[4];
    if (v <= pts.front().value) {
      for (int i = 0; i < 4; ++i) c[i] = pts.front().c[i];
    } else if (v >= pts.back().value) {
      for (int i = 0; i < 4; ++i) c[i] = pts.back().c[i];
    } else {
      size_t k = 1;
      while (pts[k].value < v) ++k;
      const Point& p0 = pts[k - 1];
      const Point& p1 = pts[k];
      const int span = p1.value - p0.value;
      for (int i = 0; i < 4; ++i) {
        // Rounded, half away from zero, in integers.
        const int num = (p1.c[i] - p0.c[i]) * (v - p0.value) * 2;
        const int d = num >= 0 ? (num + span) / (2 * span) : -((-num + span) / (2 * span));
        c[i] = p0.c[i] + d;
      }
    }
    tf[size_t(v)] = uint32_t(c[0]) | uint32_t(c[1]) << 8 | uint32_t(c[2]) << 16 | uint32_t(c[3]) << 24;
  }
  return tf;
}

}  // namespace

TransferFunction parse_tf(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  std::string line;
  std::vector<Point> pts;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string where = name + ":" + std::to_string(line_no) + ": ";
    if (const size_t h = line.find('#'); h != std::string::npos) line.erase(h);
    std::istringstream ls(line);
    std::vector<long> f;
    std::string tok;
    while (ls >> tok) {
      size_t used = 0;
      long v = 0;
      try {
        v = std::stol(tok, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != tok.size()) throw Error("transfer function " + where + "'" + tok + "' is not an integer");
      if (v < 0 || v > 255) throw Error("transfer function " + where + tok + " is outside 0..255");
      f.push_back(v);
    }
    if (f.empty()) continue;
    if (f.size() != 5)
      throw Error("transfer function " + where + "expected 5 numbers 'value r g b a', got " + std::to_string(f.size()));
    if (!pts.empty() && f[0] <= pts.back().value)
      throw Error("transfer function " + where + "value " + std::to_string(f[0]) + " does not increase (previous " +
                  std::to_string(pts.back().value) + ")");
    pts.push_back({int(f[0]), {int(f[1]), int(f[2]), int(f[3]), int(f[4])}});
  }
  if (pts.empty()) throw Error("transfer function " + name + ": no control points");
  return build(pts);
}

TransferFunction load_tf(const std::string& path) {
  const std::string what = "transfer function " + path;
  // O_NONBLOCK: a FIFO cannot block the open; then only a regular file of bounded size is read.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw Error(what + ": cannot open the file (" + std::strerror(errno) + ")");
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw Error(what + ": is not a regular file");
  }
  if (uint64_t(st.st_size) > kMaxTfFileBytes) {
    ::close(fd);
    throw Error(what + ": " + std::to_string(st.st_size) + " bytes, more than a transfer function's " +
                std::to_string(kMaxTfFileBytes));
  }
  // Read at most one byte more than the limit, so a file that grows meanwhile is caught too.
  std::string text(kMaxTfFileBytes + 1, '\0');
  size_t have = 0;
  for (;;) {
    const ssize_t n = ::read(fd, text.data() + have, text.size() - have);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int e = errno;
      ::close(fd);
      throw Error(what + ": read error (" + std::strerror(e) + ")");
    }
    if (n == 0 || (have += size_t(n)) == text.size()) break;
  }
  ::close(fd);
  if (have > kMaxTfFileBytes)
    throw Error(what + ": more than a transfer function's " + std::to_string(kMaxTfFileBytes) + " bytes");
  text.resize(have);
  return parse_tf(text, path);
}

std::vector<std::string> tf_preset_names() { return {"gray", "ct-bone", "mri"}; }

bool is_tf_preset(const std::string& name) { return name == "gray" || name == "ct-bone" || name == "mri"; }

TransferFunction tf_preset(const std::string& name) {
  if (name == "gray") return parse_tf(kGray, "preset gray");
  if (name == "ct-bone") return parse_tf(kCtBone, "preset ct-bone");
  if (name == "mri") return parse_tf(kMri, "preset mri");
  throw Error("transfer function: unknown preset '" + name + "' (gray, ct-bone, mri)");
}

TransferFunction resolve_tf(const std::string& preset_or_file) {
  return is_tf_preset(preset_or_file) ? tf_preset(preset_or_file) : load_tf(preset_or_file);
}

TransferFunction correct_opacity(const TransferFunction& tf, double step) {
  if (!(step >= 1.0 && step <= 1e3)) throw Error("transfer function: step length " + std::to_string(step) + " is outside 1..1000");
  TransferFunction out = tf;
  for (uint32_t& e : out) {
    const double alpha = double(e >> 24) / 255.0;
    const long a = std::lround(255.0 * (1.0 - std::pow(1.0 - alpha, step)));
    e = (e & 0x00FFFFFFu) | (uint32_t(std::clamp(a, 0L, 255L)) << 24);
  }
  return out;
}

TransferFunction default_tf() { return tf_preset("gray"); }

}  // namespace tvr

#include "allgrasp/io/Checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "allgrasp/system/InputError.hpp"
#include "allgrasp/system/MinibexWriter.hpp"

namespace allgrasp {

namespace {

constexpr const char* kFormat = "allgrasp-checkpoint";
// Version 2 adds "checksum"; version 1 files (without it) are still read.
constexpr int kVersion = 2;

// FNV-1a, 64 bits: a fingerprint, not a defence against forgery.
std::uint64_t fnv1a(const std::string& text, std::uint64_t hash = 0xcbf29ce484222325ull) {
  for (unsigned char c : text) {
    hash ^= c;
    hash *= 0x100000001b3ull;
  }
  return hash;
}

// The checksum of a checkpoint: FNV-1a of the compact dump of every other member (keys sorted,
// numbers printed to round trip, so the dump of the parsed file is the dump that was written).
// A flipped digit in a bound leaves valid JSON; this catches it.
std::string checksum_of(nlohmann::json json) {
  json.erase("checksum");
  char out[20];
  std::snprintf(out, sizeof out, "%016" PRIx64, fnv1a(json.dump()));
  return out;
}

std::string hex_double(double x) {
  char text[40];
  std::snprintf(text, sizeof text, "%a", x);
  return text;
}

nlohmann::json box_json(const Box& box) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& x : box) {
    out.push_back(hex_double(x.lo()));
    out.push_back(hex_double(x.hi()));
  }
  return out;
}

// Reading, with the field path in every error.
class Reader {
 public:
  Reader(const std::string& file, std::size_t box_size) : file_(file), box_size_(box_size) {}

  [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
    throw InputError(file_, "field '" + field + "': " + problem);
  }

  const nlohmann::json& member(const nlohmann::json& j, const std::string& key,
                               const std::string& field) const {
    if (!j.is_object() || !j.contains(key)) fail(field + key, "missing");
    return j.at(key);
  }

  double bound(const nlohmann::json& j, const std::string& field) const {
    if (!j.is_string()) fail(field, "expected a hexadecimal floating-point string");
    const std::string text = j.get<std::string>();
    char* end = nullptr;
    errno = 0;
    const double x = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || std::isnan(x)) fail(field, "not a number: '" + text + "'");
    return x;
  }

  Box box(const nlohmann::json& j, const std::string& field, std::size_t size) const {
    if (!j.is_array() || j.size() != 2 * size)
      fail(field, "expected " + std::to_string(2 * size) + " bounds");
    std::vector<Interval> intervals;
    for (std::size_t i = 0; i < size; ++i) {
      const double lo = bound(j[2 * i], field + "[" + std::to_string(2 * i) + "]");
      const double hi = bound(j[2 * i + 1], field + "[" + std::to_string(2 * i + 1) + "]");
      if (!(lo <= hi)) fail(field, "empty interval at variable " + std::to_string(i));
      intervals.emplace_back(lo, hi);
    }
    return Box(std::move(intervals));
  }

  std::vector<Box> boxes(const nlohmann::json& parent, const std::string& key,
                         std::size_t size) const {
    const auto& j = member(parent, key, "");
    if (!j.is_array()) fail(key, "expected an array of boxes");
    std::vector<Box> out;
    for (std::size_t i = 0; i < j.size(); ++i)
      out.push_back(box(j[i], key + "[" + std::to_string(i) + "]", size));
    return out;
  }

  long count(const nlohmann::json& stats, const std::string& key) const {
    const auto& j = member(stats, key, "stats.");
    if (!j.is_number_integer() || j.get<long>() < 0)
      fail("stats." + key, "expected a count (non-negative integer)");
    return j.get<long>();
  }

  double number(const nlohmann::json& stats, const std::string& key) const {
    const auto& j = member(stats, key, "stats.");
    if (!j.is_number() || !(j.get<double>() >= 0)) fail("stats." + key, "expected a number >= 0");
    return j.get<double>();
  }

  std::size_t box_size() const { return box_size_; }

 private:
  std::string file_;
  std::size_t box_size_;
};

}  // namespace

std::string search_fingerprint(const LiftedSystem& system, double sigma) {
  std::string text = to_minibex(system.form.system);
  text += "\nlifted " + std::to_string(system.size) + " " + std::to_string(system.form_count) +
          " " + std::to_string(system.original_count) + " " + std::to_string(system.rows.size());
  for (const auto& name : system.names) text += " " + name;
  text += "\nsigma " + hex_double(sigma);
  char out[20];
  std::snprintf(out, sizeof out, "%016" PRIx64, fnv1a(text));
  return out;
}

nlohmann::json checkpoint_json(const SearchState& state, const std::string& fingerprint,
                               std::size_t box_size) {
  nlohmann::json out;
  out["format"] = kFormat;
  out["version"] = kVersion;
  out["fingerprint"] = fingerprint;
  out["box_size"] = box_size;
  auto boxes = [](const std::vector<Box>& list) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& b : list) a.push_back(box_json(b));
    return a;
  };
  out["open_boxes"] = boxes(state.open_boxes);
  nlohmann::json certificates = nlohmann::json::array();
  for (const auto& c : state.certificates)
    certificates.push_back({{"region", box_json(c.region)}, {"enclosure", box_json(c.enclosure)}});
  out["certificates"] = certificates;
  out["certified_regions"] = boxes(state.certified_regions);
  out["uncertified"] = boxes(state.uncertified);
  const auto& s = state.statistics;
  out["stats"] = {{"boxes_processed", s.boxes_processed},
                  {"boxes_split", s.boxes_split},
                  {"boxes_as_graphs", s.boxes_as_graphs},
                  {"lp_solved", s.lp_solved},
                  {"lp_pivots", s.lp_pivots},
                  {"lp_infeasible_uncertified", s.infeasible_uncertified},
                  {"lp_bounds_dropped", s.bounds_dropped},
                  {"peak_open_boxes", s.peak_open_boxes},
                  {"peak_memory_mb", s.peak_memory_mb},
                  {"wall_seconds", s.seconds}};
  out["checksum"] = checksum_of(out);
  return out;
}

SearchState checkpoint_from_json(const nlohmann::json& json, const std::string& fingerprint,
                                 std::size_t box_size, const std::string& file) {
  const Reader r(file, box_size);
  const auto& format = r.member(json, "format", "");
  if (!format.is_string() || format.get<std::string>() != kFormat)
    r.fail("format", std::string("not an allgrasp checkpoint (expected \"") + kFormat + "\")");
  const auto& version = r.member(json, "version", "");
  if (!version.is_number_integer() || (version.get<int>() != kVersion && version.get<int>() != 1))
    r.fail("version", "expected 1 or " + std::to_string(kVersion));
  const auto& print = r.member(json, "fingerprint", "");
  if (!print.is_string()) r.fail("fingerprint", "expected a string");
  if (print.get<std::string>() != fingerprint)
    throw InputError(file, "written for a different system or solution width (fingerprint " +
                               print.get<std::string>() + ", this search " + fingerprint + ")");
  const auto& size = r.member(json, "box_size", "");
  if (!size.is_number_unsigned() || size.get<std::size_t>() != box_size)
    r.fail("box_size", "expected " + std::to_string(box_size));
  // The form's variables: the head of a lifted box (uncertified boxes, certificates).
  SearchState state;
  state.open_boxes = r.boxes(json, "open_boxes", box_size);
  const auto& certificates = r.member(json, "certificates", "");
  if (!certificates.is_array()) r.fail("certificates", "expected an array");
  for (std::size_t i = 0; i < certificates.size(); ++i) {
    const std::string field = "certificates[" + std::to_string(i) + "]";
    const auto& c = certificates[i];
    const auto& region = r.member(c, "region", field + ".");
    const auto& enclosure = r.member(c, "enclosure", field + ".");
    if (!region.is_array() || region.size() % 2 != 0 || region.size() != enclosure.size())
      r.fail(field, "region and enclosure must be boxes of one size");
    const std::size_t n = region.size() / 2;
    if (n > box_size) r.fail(field, "larger than the system");
    state.certificates.push_back(
        {r.box(region, field + ".region", n), r.box(enclosure, field + ".enclosure", n)});
  }
  const auto& regions = r.member(json, "certified_regions", "");
  const auto& loose = r.member(json, "uncertified", "");
  auto head_boxes = [&](const nlohmann::json& list, const std::string& key) {
    if (!list.is_array()) r.fail(key, "expected an array of boxes");
    std::vector<Box> out;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string field = key + "[" + std::to_string(i) + "]";
      if (!list[i].is_array() || list[i].size() % 2 != 0 || list[i].size() / 2 > box_size)
        r.fail(field, "expected a box over the system's variables");
      out.push_back(r.box(list[i], field, list[i].size() / 2));
    }
    return out;
  };
  state.certified_regions = head_boxes(regions, "certified_regions");
  state.uncertified = head_boxes(loose, "uncertified");
  const auto& stats = r.member(json, "stats", "");
  auto& s = state.statistics;
  s.boxes_processed = r.count(stats, "boxes_processed");
  s.boxes_split = r.count(stats, "boxes_split");
  // Absent from checkpoints written before it was counted.
  if (stats.contains("boxes_as_graphs")) s.boxes_as_graphs = r.count(stats, "boxes_as_graphs");
  s.lp_solved = r.count(stats, "lp_solved");
  if (stats.contains("lp_pivots")) s.lp_pivots = r.count(stats, "lp_pivots");
  s.infeasible_uncertified = r.count(stats, "lp_infeasible_uncertified");
  s.bounds_dropped = r.count(stats, "lp_bounds_dropped");
  s.peak_open_boxes = r.count(stats, "peak_open_boxes");
  s.peak_memory_mb = r.number(stats, "peak_memory_mb");
  s.seconds = r.number(stats, "wall_seconds");
  return state;
}

void write_checkpoint(const std::string& path, const SearchState& state,
                      const std::string& fingerprint, std::size_t box_size) {
  const std::string text = checkpoint_json(state, fingerprint, box_size).dump() + "\n";
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const fs::path temporary =
      folder / ("." + target.filename().string() + ".tmp." + std::to_string(::getpid()));
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0)
    throw InputError(path, std::string("cannot write the checkpoint: ") + std::strerror(errno));
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = errno;
      ::close(fd);
      ::unlink(temporary.c_str());
      throw InputError(path, std::string("cannot write the checkpoint: ") + std::strerror(error));
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    throw InputError(path, std::string("cannot write the checkpoint: ") + std::strerror(error));
  }
  if (::rename(temporary.c_str(), target.c_str()) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    throw InputError(path, std::string("cannot write the checkpoint: ") + std::strerror(error));
  }
  // The rename itself reaches the disk with the folder.
  const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

SearchState read_checkpoint(const std::string& path, const std::string& fingerprint,
                            std::size_t box_size) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot read the checkpoint");
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    // Not only parse_error: a number beyond the double range is an out_of_range (fuzzing,
    // fuzz/regressions/checkpoint).
    throw InputError(path, std::string("malformed checkpoint (not JSON): ") + e.what());
  }
  // Version 2 carries a checksum (version 1 none): a file changed since it was written, or
  // damaged on disk, is refused before any of it is used.
  // (What is not an allgrasp checkpoint at all is checkpoint_from_json's to say.)
  const bool ours = json.is_object() && json.contains("format") && json["format"].is_string() &&
                    json["format"].get<std::string>() == kFormat;
  const bool version_1 = ours && json.contains("version") && json["version"].is_number_integer() &&
                         json["version"].get<int>() == 1;
  if (ours && !version_1) {
    if (!json.contains("checksum") || !json["checksum"].is_string())
      throw InputError(path, "field 'checksum': missing (a damaged checkpoint)");
    if (json["checksum"].get<std::string>() != checksum_of(json))
      throw InputError(path,
                       "field 'checksum': does not match the content (the checkpoint is damaged "
                       "or was changed since it was written)");
  } else if (version_1 && json.contains("checksum")) {
    throw InputError(path, "field 'version': 1 has no checksum (a damaged checkpoint)");
  }
  return checkpoint_from_json(json, fingerprint, box_size, path);
}

}  // namespace allgrasp

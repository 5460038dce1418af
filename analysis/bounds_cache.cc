#include "analysis/bounds_cache.h"

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <system_error>

#include <nlohmann/json.hpp>

#include "models/input_error.h"
#include "models/text_file.h"

namespace robocert::analysis {

namespace {

using nlohmann::json;

/// Bumped whenever the file layout or the algorithms change what a key's result would be.
constexpr int kFormatVersion = 6;  // 6: last-column caps on |M_in|; 5: rotational-energy floor under λ_min; 4: gravity relaxation caps g and ∂g/∂q; 3: k_c over (q, unit x)

/// A double as an exact hexadecimal float ("0x1.8p+1", "inf", "-inf"): exact in both directions
/// whatever the rounding mode.
std::string Hex(double x) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%a", x);
  return buffer;
}

/// Parses what Hex wrote; throws std::runtime_error on anything else (including NaN).
double Unhex(const json& j) {
  const std::string& s = j.get_ref<const std::string&>();
  char* end = nullptr;
  const double x = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || std::isnan(x))
    throw std::runtime_error("not a hex float: " + s);
  return x;
}

json HexVector(const Eigen::VectorXd& v) {
  json out = json::array();
  for (int i = 0; i < v.size(); ++i) out.push_back(Hex(v[i]));
  return out;
}

Eigen::VectorXd UnhexVector(const json& j) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(j.size()));
  for (size_t i = 0; i < j.size(); ++i) v[static_cast<Eigen::Index>(i)] = Unhex(j.at(i));
  return v;
}

json ToJson(const Enclosure& e) {
  return {{"lower", Hex(e.lower)},
          {"upper", Hex(e.upper)},
          {"extreme", e.extreme == Extreme::kMaximum ? "maximum" : "minimum"},
          {"witness", HexVector(e.witness)},
          {"method", e.method},
          {"status", e.status},
          {"gap", Hex(e.gap)},
          {"reached_gap", e.reached_gap},
          {"boxes", e.boxes},
          {"seconds", Hex(e.seconds)}};
}

/// An enclosure read back; throws when it is malformed or not an enclosure (lower > upper).
Enclosure EnclosureFromJson(const json& j, int n) {
  Enclosure e;
  e.lower = Unhex(j.at("lower"));
  e.upper = Unhex(j.at("upper"));
  const std::string extreme = j.at("extreme").get<std::string>();
  if (extreme != "maximum" && extreme != "minimum") throw std::runtime_error("bad extreme");
  e.extreme = extreme == "maximum" ? Extreme::kMaximum : Extreme::kMinimum;
  e.witness = UnhexVector(j.at("witness"));
  e.method = j.at("method").get<std::string>();
  e.status = j.at("status").get<std::string>();
  e.gap = Unhex(j.at("gap"));
  e.reached_gap = j.at("reached_gap").get<bool>();
  e.boxes = j.at("boxes").get<long>();
  e.seconds = Unhex(j.at("seconds"));
  if (!(e.lower <= e.upper)) throw std::runtime_error("lower > upper");
  if (e.witness.size() != 0 && e.witness.size() != n) throw std::runtime_error("witness size");
  return e;
}

json ToJson(const std::vector<Enclosure>& v) {
  json out = json::array();
  for (const Enclosure& e : v) out.push_back(ToJson(e));
  return out;
}

std::vector<Enclosure> VectorFromJson(const json& j, int n) {
  if (!j.is_array() || static_cast<int>(j.size()) != n) throw std::runtime_error("vector size");
  std::vector<Enclosure> out;
  for (const json& e : j) out.push_back(EnclosureFromJson(e, n));
  return out;
}

json ToJson(const std::vector<std::vector<Enclosure>>& m) {
  json out = json::array();
  for (const auto& row : m) out.push_back(ToJson(row));
  return out;
}

std::vector<std::vector<Enclosure>> MatrixFromJson(const json& j, int n) {
  if (!j.is_array() || static_cast<int>(j.size()) != n) throw std::runtime_error("matrix size");
  std::vector<std::vector<Enclosure>> out;
  for (const json& row : j) out.push_back(VectorFromJson(row, n));
  return out;
}

uint64_t Fnv1a(const std::string& text) {
  uint64_t h = 14695981039346656037ull;
  for (const unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

/// Writes `text` to `path` atomically: a unique temporary file in the same directory, then
/// rename(2), which replaces the target in one step. "" on success, else the reason.
std::string WriteAtomically(const std::filesystem::path& path, const std::string& text) {
  static std::atomic<unsigned> counter{0};
  std::error_code error;
  std::filesystem::create_directories(path.parent_path(), error);
  if (error) return error.message();
  const std::filesystem::path temporary =
      path.parent_path() / (path.filename().string() + ".tmp." + std::to_string(::getpid()) + "." +
                            std::to_string(counter++));
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) {
      std::filesystem::remove(temporary, error);
      return "cannot write " + temporary.string();
    }
  }
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    return error.message();
  }
  return "";
}

}  // namespace

std::filesystem::path DefaultCacheDirectory() {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  if (xdg != nullptr && xdg[0] == '/') return std::filesystem::path(xdg) / "robocert";
  const char* home = std::getenv("HOME");
  if (home != nullptr && home[0] == '/') return std::filesystem::path(home) / ".cache" / "robocert";
  return {};
}

std::string BoundsCacheKey(const models::RobotModel<double>& robot, const models::JointBox& box,
                           const BoundsOptions& options) {
  std::ostringstream key;
  key << "robocert-bounds v" << kFormatVersion << "; model " << models::ModelHash(robot) << "; box";
  for (int j = 0; j < box.lower.size(); ++j) key << " [" << Hex(box.lower[j]) << "," << Hex(box.upper[j]) << "]";
  key << "; rel_gap " << Hex(options.rel_gap) << "; time_limit " << Hex(options.time_limit)
      << "; starts " << options.starts << "; screening_points " << options.screening_points
      << "; polish " << (options.polish ? 1 : 0);
  return key.str();
}

std::filesystem::path BoundsCachePath(const std::filesystem::path& directory, const std::string& key) {
  char name[64];
  std::snprintf(name, sizeof name, "bounds-%016llx.json", static_cast<unsigned long long>(Fnv1a(key)));
  return directory / name;
}

std::string SerializeBounds(const JointSpaceBounds& b, const std::string& key) {
  json j;
  j["key"] = key;
  j["robot_name"] = b.robot_name;
  j["model_hash"] = b.model_hash;
  j["box_lower"] = HexVector(b.box.lower);
  j["box_upper"] = HexVector(b.box.upper);
  j["options"] = {{"rel_gap", Hex(b.options.rel_gap)},
                  {"time_limit", Hex(b.options.time_limit)},
                  {"starts", b.options.starts},
                  {"screening_points", b.options.screening_points},
                  {"threads", b.options.threads},
                  {"polish", b.options.polish}};
  j["gravity_jacobian_abs_max"] = ToJson(b.gravity_jacobian_abs_max);
  j["gravity_jacobian_row_sum"] = ToJson(b.gravity_jacobian_row_sum);
  j["gravity_lipschitz"] = ToJson(b.gravity_lipschitz);
  j["inertia_abs_max"] = ToJson(b.inertia_abs_max);
  j["inertia_row_sum"] = ToJson(b.inertia_row_sum);
  j["inertia_eigen_min"] = ToJson(b.inertia_eigen_min);
  j["inertia_eigen_max"] = ToJson(b.inertia_eigen_max);
  j["coriolis_constant"] = ToJson(b.coriolis_constant);
  j["gravity_abs_max"] = ToJson(b.gravity_abs_max);
  j["time_limit_hit"] = b.time_limit_hit;
  j["seconds"] = Hex(b.seconds);
  return j.dump(1) + "\n";
}

std::optional<JointSpaceBounds> DeserializeBounds(const std::string& text, const std::string& key) {
  try {
    const json j = json::parse(text);
    if (j.at("key").get<std::string>() != key) return std::nullopt;
    JointSpaceBounds b;
    b.robot_name = j.at("robot_name").get<std::string>();
    b.model_hash = j.at("model_hash").get<std::string>();
    b.box.lower = UnhexVector(j.at("box_lower"));
    b.box.upper = UnhexVector(j.at("box_upper"));
    const int n = static_cast<int>(b.box.lower.size());
    if (n < 1 || b.box.upper.size() != n) return std::nullopt;
    const json& o = j.at("options");
    b.options.rel_gap = Unhex(o.at("rel_gap"));
    b.options.time_limit = Unhex(o.at("time_limit"));
    b.options.starts = o.at("starts").get<int>();
    b.options.screening_points = o.at("screening_points").get<int>();
    b.options.threads = o.at("threads").get<int>();
    b.options.polish = o.at("polish").get<bool>();
    b.gravity_jacobian_abs_max = MatrixFromJson(j.at("gravity_jacobian_abs_max"), n);
    b.gravity_jacobian_row_sum = VectorFromJson(j.at("gravity_jacobian_row_sum"), n);
    b.gravity_lipschitz = EnclosureFromJson(j.at("gravity_lipschitz"), n);
    b.inertia_abs_max = MatrixFromJson(j.at("inertia_abs_max"), n);
    b.inertia_row_sum = VectorFromJson(j.at("inertia_row_sum"), n);
    b.inertia_eigen_min = EnclosureFromJson(j.at("inertia_eigen_min"), n);
    b.inertia_eigen_max = EnclosureFromJson(j.at("inertia_eigen_max"), n);
    b.coriolis_constant = EnclosureFromJson(j.at("coriolis_constant"), n);
    b.gravity_abs_max = VectorFromJson(j.at("gravity_abs_max"), n);
    b.time_limit_hit = j.at("time_limit_hit").get<bool>();
    b.seconds = Unhex(j.at("seconds"));
    b.from_cache = true;
    return b;
  } catch (const std::exception&) {
    return std::nullopt;  // corrupt, truncated or of another layout: recompute
  }
}

JointSpaceBounds CachedJointSpaceBounds(const models::RobotModel<double>& robot,
                                        const models::JointBox& box, const BoundsOptions& options,
                                        const CacheOptions& cache, const BoundsProgress& progress) {
  // Validate before touching the disk, so a bad box is reported the same way with or without a cache.
  if (const std::string message = Validate(options); !message.empty())
    throw InputError("bounds options", message.substr(0, message.find(' ')), message);
  ValidateJointBox(robot, box, "bounds box");
  const std::filesystem::path directory = cache.directory.empty() ? DefaultCacheDirectory() : cache.directory;
  if (directory.empty() || (!cache.read && !cache.write)) {
    JointSpaceBounds b = ComputeJointSpaceBounds(robot, box, options, progress);
    b.cache_message = directory.empty() ? "cache: no directory (set XDG_CACHE_HOME or HOME)" : "cache: not used";
    return b;
  }
  const std::string key = BoundsCacheKey(robot, box, options);
  const std::filesystem::path path = BoundsCachePath(directory, key);
  std::string why = "no entry";
  if (cache.read) {
    // The shared reader refuses a FIFO or a device planted at the entry's path, unopened.
    std::error_code missing;
    if (std::filesystem::exists(path, missing)) {
      try {
        const std::string text = models::ReadTextFile(path.string(), "a cache entry");
        if (std::optional<JointSpaceBounds> hit = DeserializeBounds(text, key)) {
          hit->cache_message = "cache: hit " + path.string();
          return *std::move(hit);
        }
        why = "invalid or stale entry replaced";
      } catch (const InputError& e) {
        why = "unreadable entry (" + e.found() + ") replaced";
      }
    }
  }
  JointSpaceBounds b = ComputeJointSpaceBounds(robot, box, options, progress);
  if (!cache.write) {
    b.cache_message = "cache: read only, " + why;
    return b;
  }
  const std::string error = WriteAtomically(path, SerializeBounds(b, key));
  b.cache_message = error.empty() ? "cache: wrote " + path.string() + " (" + why + ")"
                                  : "cache: could not write " + path.string() + ": " + error;
  return b;
}

}  // namespace robocert::analysis

#pragma once
/// @file
/// An on-disk cache of JointSpaceBounds (issue 3), so certification and sweeps reuse bounds that
/// cost seconds to minutes. One JSON file per (model, box, result-changing options, format
/// version), under `$XDG_CACHE_HOME/robocert` or `~/.cache/robocert`.
///
/// Soundness of a cached result rests on the file being the one written for this key: the full
/// key text is stored inside the file and compared on read, every number is stored as an exact
/// hexadecimal float, and a file that does not parse, has the wrong key or an inconsistent
/// shape is recomputed and overwritten, never trusted. Files are written to a temporary name
/// and renamed into place, so a concurrent reader sees either the old file or the new one.

#include <filesystem>
#include <optional>
#include <string>

#include "analysis/joint_space_bounds.h"

namespace robocert::analysis {

/// How CachedJointSpaceBounds uses the cache.
struct CacheOptions {
  bool read{true};   ///< look for a cached result first
  bool write{true};  ///< store a freshly computed result
  /// Where the files live; empty: DefaultCacheDirectory().
  std::filesystem::path directory{};
};

/// `$XDG_CACHE_HOME/robocert` when XDG_CACHE_HOME is set and absolute, else
/// `$HOME/.cache/robocert`; empty when neither variable is usable (then nothing is cached).
std::filesystem::path DefaultCacheDirectory();

/// The canonical key text: format version, models::ModelHash, the box and the options that
/// change results (rel_gap, time_limit, starts, screening_points; not threads), numbers as hex
/// floats. Two runs with equal keys compute the same quantities to the same targets.
std::string BoundsCacheKey(const models::RobotModel<double>& robot, const models::JointBox& box,
                           const BoundsOptions& options);

/// The cache file for `key` in `directory`: "bounds-<16 hex digits of FNV-1a(key)>.json".
std::filesystem::path BoundsCachePath(const std::filesystem::path& directory, const std::string& key);

/// The bounds as the cache's JSON text (with `key` inside; numbers as exact hex floats).
std::string SerializeBounds(const JointSpaceBounds& bounds, const std::string& key);

/// The bounds stored in `text` when it parses, carries exactly `key` and has the shape of an
/// n-joint result (n from the key's box); std::nullopt otherwise. from_cache is set.
std::optional<JointSpaceBounds> DeserializeBounds(const std::string& text, const std::string& key);

/// ComputeJointSpaceBounds through the cache: a valid cached entry is returned with
/// `from_cache` true; otherwise the bounds are computed and (when cache.write) stored
/// atomically, replacing any corrupt or stale file. What happened is in `cache_message`
/// ("cache: hit PATH", "cache: wrote PATH", "cache: could not write PATH: REASON", ...);
/// a cache that cannot be written never fails the computation.
/// @throws InputError as ComputeJointSpaceBounds does (bad box or options).
JointSpaceBounds CachedJointSpaceBounds(const models::RobotModel<double>& robot,
                                        const models::JointBox& box, const BoundsOptions& options,
                                        const CacheOptions& cache = {},
                                        const BoundsProgress& progress = {});

}  // namespace robocert::analysis

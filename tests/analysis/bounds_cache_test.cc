/// Tests of analysis/bounds_cache.h: exact round trip, hits, and recomputation of corrupt,
/// truncated and stale entries. Every test uses its own temporary cache directory.

#include "analysis/bounds_cache.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "models/input_error.h"
#include "tests/support/test_robots.h"

namespace robocert::analysis {
namespace {

using ::testing::HasSubstr;

/// A fresh directory under the system's temporary directory, removed afterwards; the test
/// also points XDG_CACHE_HOME at it so nothing can reach the real home.
class BoundsCacheTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("robocert_cache_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    ::setenv("XDG_CACHE_HOME", dir_.c_str(), 1);
    options_.rel_gap = 1e-2;
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::filesystem::path Entry() const {
    return BoundsCachePath(DefaultCacheDirectory(), BoundsCacheKey(robot_, box_, options_));
  }
  static std::string Read(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
  static void Write(const std::filesystem::path& path, const std::string& text) {
    std::ofstream(path, std::ios::trunc) << text;
  }

  std::filesystem::path dir_;
  models::RobotModel<double> robot_{testing::CiceseArm()};
  models::JointBox box_{models::DefaultJointBox(robot_)};
  BoundsOptions options_;
};

void ExpectSameBounds(const JointSpaceBounds& a, const JointSpaceBounds& b) {
  const int n = static_cast<int>(a.gravity_abs_max.size());
  ASSERT_EQ(static_cast<int>(b.gravity_abs_max.size()), n);
  auto same = [](const Enclosure& x, const Enclosure& y) {
    EXPECT_EQ(x.lower, y.lower);  // bit for bit: the cache stores hex floats
    EXPECT_EQ(x.upper, y.upper);
    EXPECT_EQ(x.witness, y.witness);
    EXPECT_EQ(x.method, y.method);
    EXPECT_EQ(x.gap, y.gap);
    EXPECT_EQ(x.extreme, y.extreme);
  };
  for (int i = 0; i < n; ++i) {
    same(a.gravity_abs_max[i], b.gravity_abs_max[i]);
    same(a.gravity_jacobian_row_sum[i], b.gravity_jacobian_row_sum[i]);
    same(a.inertia_row_sum[i], b.inertia_row_sum[i]);
    for (int j = 0; j < n; ++j) {
      same(a.gravity_jacobian_abs_max[i][j], b.gravity_jacobian_abs_max[i][j]);
      same(a.inertia_abs_max[i][j], b.inertia_abs_max[i][j]);
    }
  }
  same(a.gravity_lipschitz, b.gravity_lipschitz);
  same(a.inertia_eigen_min, b.inertia_eigen_min);
  same(a.inertia_eigen_max, b.inertia_eigen_max);
  same(a.coriolis_constant, b.coriolis_constant);
  EXPECT_EQ(a.model_hash, b.model_hash);
  EXPECT_EQ(a.box.lower, b.box.lower);
  EXPECT_EQ(a.box.upper, b.box.upper);
}

TEST_F(BoundsCacheTest, DirectoryFollowsXdgCacheHome) {
  EXPECT_EQ(DefaultCacheDirectory(), dir_ / "robocert");
}

TEST_F(BoundsCacheTest, SecondCallIsAHitWithBitIdenticalBounds) {
  const JointSpaceBounds first = CachedJointSpaceBounds(robot_, box_, options_);
  EXPECT_FALSE(first.from_cache);
  EXPECT_THAT(first.cache_message, HasSubstr("wrote"));
  ASSERT_TRUE(std::filesystem::exists(Entry()));
  const JointSpaceBounds second = CachedJointSpaceBounds(robot_, box_, options_);
  EXPECT_TRUE(second.from_cache);
  EXPECT_THAT(second.cache_message, HasSubstr("hit"));
  ExpectSameBounds(first, second);
  // No temporary files are left behind.
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir_ / "robocert")) {
    EXPECT_THAT(entry.path().filename().string(), ::testing::Not(HasSubstr(".tmp")));
    ++files;
  }
  EXPECT_EQ(files, 1);
}

TEST_F(BoundsCacheTest, KeyChangesWithTheResultChangingOptionsOnly) {
  const std::string key = BoundsCacheKey(robot_, box_, options_);
  BoundsOptions other = options_;
  other.threads = 2;
  EXPECT_EQ(BoundsCacheKey(robot_, box_, other), key);
  other = options_;
  other.rel_gap = 1e-3;
  EXPECT_NE(BoundsCacheKey(robot_, box_, other), key);
  other = options_;
  other.starts = 4;
  EXPECT_NE(BoundsCacheKey(robot_, box_, other), key);
  models::JointBox box = box_;
  box.upper[1] = std::nextafter(box.upper[1], 0.0);  // one ulp
  EXPECT_NE(BoundsCacheKey(robot_, box, options_), key);
  testing::CiceseParameters heavier;
  heavier.m2 = 4.0;
  EXPECT_NE(BoundsCacheKey(testing::CiceseArm(heavier), box_, options_), key);
}

TEST_F(BoundsCacheTest, CorruptTruncatedOrStaleEntriesAreRecomputedAndOverwritten) {
  const JointSpaceBounds truth = CachedJointSpaceBounds(robot_, box_, options_);
  const std::string good = Read(Entry());
  const std::string key = BoundsCacheKey(robot_, box_, options_);
  // A sign flipped by a stray edit still parses and the key matches: the shape check
  // (lower ≤ upper) catches it.
  std::string lowered = good;
  const std::string upper = "\"upper\": \"";
  const size_t at = lowered.find(upper);
  ASSERT_NE(at, std::string::npos);
  lowered.insert(at + upper.size(), "-");  // a negative upper bound, below its lower
  const std::string another_key = SerializeBounds(truth, key + " (another version)");
  for (const std::string& bad :
       {std::string("garbage"), good.substr(0, good.size() / 2), std::string(""), lowered, another_key}) {
    Write(Entry(), bad);
    const JointSpaceBounds again = CachedJointSpaceBounds(robot_, box_, options_);
    EXPECT_FALSE(again.from_cache) << bad.substr(0, 40);
    EXPECT_THAT(again.cache_message, HasSubstr("replaced"));
    ExpectSameBounds(truth, again);
    EXPECT_TRUE(DeserializeBounds(Read(Entry()), key).has_value()) << "not overwritten";
  }
}

TEST_F(BoundsCacheTest, NoReadNoWriteBypassesTheCache) {
  CacheOptions off;
  off.read = off.write = false;
  const JointSpaceBounds b = CachedJointSpaceBounds(robot_, box_, options_, off);
  EXPECT_FALSE(b.from_cache);
  EXPECT_FALSE(std::filesystem::exists(Entry()));
  CachedJointSpaceBounds(robot_, box_, options_);  // now written
  EXPECT_FALSE(CachedJointSpaceBounds(robot_, box_, options_, off).from_cache);
}

TEST_F(BoundsCacheTest, HexFloatsRoundTripExactly) {
  JointSpaceBounds b = CachedJointSpaceBounds(robot_, box_, options_);
  const double lower = std::nextafter(b.inertia_eigen_min.upper, 0.0);
  b.inertia_eigen_min.lower = lower;
  b.coriolis_constant.upper = std::numeric_limits<double>::infinity();
  b.gravity_abs_max[0].lower = std::numeric_limits<double>::denorm_min();
  const std::optional<JointSpaceBounds> back = DeserializeBounds(SerializeBounds(b, "k"), "k");
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->inertia_eigen_min.lower, lower);
  EXPECT_EQ(back->coriolis_constant.upper, std::numeric_limits<double>::infinity());
  EXPECT_EQ(back->gravity_abs_max[0].lower, std::numeric_limits<double>::denorm_min());
  EXPECT_FALSE(DeserializeBounds(SerializeBounds(b, "k"), "other key").has_value());
}

TEST_F(BoundsCacheTest, BadBoxIsRejectedBeforeTheCache) {
  models::JointBox box = box_;
  box.lower[0] = box.upper[0];
  EXPECT_THROW(CachedJointSpaceBounds(robot_, box, options_), InputError);
}

// A FIFO at the entry's path would block a reader that opened it: it is refused unopened,
// computed afresh and replaced by a real entry.
TEST_F(BoundsCacheTest, FifoAtTheEntrysPathIsReplacedWithoutBlocking) {
  std::filesystem::create_directories(Entry().parent_path());
  ASSERT_EQ(::mkfifo(Entry().c_str(), 0600), 0);
  const JointSpaceBounds b = CachedJointSpaceBounds(robot_, box_, options_);
  EXPECT_FALSE(b.from_cache);
  EXPECT_THAT(b.cache_message, HasSubstr("unreadable entry (a FIFO"));
  EXPECT_TRUE(std::filesystem::is_regular_file(Entry()));
}

}  // namespace
}  // namespace robocert::analysis

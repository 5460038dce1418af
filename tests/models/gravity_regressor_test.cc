// The gravity regressor against the gravity algorithm it factors: Y(q) π = g(q) on every catalog
// robot and on random chains, and its interval evaluation encloses the double one.

#include "models/gravity_regressor.h"

#include <random>

#include <gtest/gtest.h>

#include "models/catalog.h"
#include "models/gravity.h"
#include "tests/support/test_robots.h"

namespace robocert::models {
namespace {

using testing::RandomChain;
using testing::RandomState;

// |Y π − g| ≤ 1e-12 · (1 + ‖g‖∞) [N·m]: both sum the same products in a different order.
void ExpectRegressorReproducesGravity(const RobotModel<double>& robot, std::mt19937& rng) {
  const Eigen::VectorXd pi = GravityParameters(robot);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = RandomState(robot.dof(), rng);
    const Eigen::VectorXd g = Gravity(robot, q);
    const Eigen::MatrixXd Y = GravityRegressor(robot, q);
    ASSERT_EQ(Y.rows(), robot.dof());
    ASSERT_EQ(Y.cols(), kGravityParametersPerLink * robot.dof());
    EXPECT_LE((Y * pi - g).lpNorm<Eigen::Infinity>(), 1e-12 * (1.0 + g.lpNorm<Eigen::Infinity>()))
        << robot.name << " trial " << trial;
  }
}

TEST(GravityRegressor, ReproducesGravityOnEveryCatalogRobot) {
  std::mt19937 rng(11);
  for (const std::string& name : CatalogNames())
    ExpectRegressorReproducesGravity(CatalogRobot(name), rng);
}

TEST(GravityRegressor, ReproducesGravityOnRandomRevoluteAndPrismaticChains) {
  std::mt19937 rng(12);
  for (int n = 1; n <= 7; ++n) {
    ExpectRegressorReproducesGravity(RandomChain(n, rng), rng);
    ExpectRegressorReproducesGravity(RandomChain(n, rng, /*prismatic_index=*/n / 2), rng);
  }
}

TEST(GravityRegressor, ProximalLinksHaveNoEntryInDistalRows) {
  std::mt19937 rng(13);
  const RobotModel<double> robot = RandomChain(5, rng);
  const Eigen::MatrixXd Y = GravityRegressor(robot, RandomState(5, rng));
  for (int j = 0; j < 5; ++j) {
    for (int k = 0; k < j; ++k) {
      EXPECT_EQ(Y.row(j).segment<kGravityParametersPerLink>(kGravityParametersPerLink * k).norm(),
                0.0);
    }
  }
}

TEST(GravityRegressor, IntervalEvaluationEnclosesThePointValue) {
  std::mt19937 rng(14);
  const RobotModel<double> robot = CatalogRobot("iiwa14");
  const RobotModel<Interval> boxed = robot.Cast<Interval>();
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = RandomState(robot.dof(), rng);
    VectorX<Interval> q_box(robot.dof());
    for (int i = 0; i < robot.dof(); ++i) q_box[i] = Interval(q[i] - 1e-3, q[i] + 1e-3);
    const MatrixX<Interval> Y_box = GravityRegressor(boxed, q_box);
    const Eigen::MatrixXd Y = GravityRegressor(robot, q);
    for (int r = 0; r < Y.rows(); ++r) {
      for (int c = 0; c < Y.cols(); ++c) {
        EXPECT_LE(Y_box(r, c).lower(), Y(r, c));
        EXPECT_GE(Y_box(r, c).upper(), Y(r, c));
      }
    }
  }
}

TEST(GravityRegressor, NamesFollowTheParameterOrder) {
  const RobotModel<double> robot = CatalogRobot("cicese-2dof");
  const std::vector<std::string> names = GravityParameterNames(robot);
  ASSERT_EQ(names.size(), 8u);
  EXPECT_EQ(names[3], "m[" + robot.links[0].name + "]");
  EXPECT_EQ(names[4], "m*c_x[" + robot.links[1].name + "]");
}

}  // namespace
}  // namespace robocert::models

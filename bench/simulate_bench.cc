/// Simulated seconds per wall second of the closed-loop simulator: cicese-2dof on the 6 s Meza
/// task with the fuzzy self-tuning PID at 1 kHz (goal >= 1000x real time), and iiwa14 holding a
/// pose against gravity with PD + gravity compensation at 1 kHz (goal >= 100x real time).
/// The "realtime_factor" counter is simulated seconds per wall second.

#include <benchmark/benchmark.h>

#include <numbers>

#include "analysis/simulator.h"
#include "analysis/task.h"
#include "controllers/fuzzy_pid.h"
#include "controllers/pd_gravity.h"
#include "models/catalog.h"
#include "models/inertia.h"
#include "tests/analysis/meza_gains.h"

namespace {

using namespace robocert;

void Run(benchmark::State& state, const models::RobotModel<double>& robot,
         const controllers::Controller& controller, const analysis::Task& task,
         const analysis::SimulatorOptions& options) {
  for (auto _ : state) {
    analysis::SimulationTrace trace = analysis::Simulate(robot, controller, task, options);
    benchmark::DoNotOptimize(trace.q.data());
  }
  state.counters["realtime_factor"] = benchmark::Counter(
      task.duration * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

analysis::SimulatorOptions Sampled(analysis::Integrator integrator) {
  analysis::SimulatorOptions options;
  options.control_period = 1e-3;
  options.integrator = integrator;
  options.rk4_step = 1e-3;
  return options;
}

void BM_CiceseMezaFuzzyPid(benchmark::State& state) {
  const auto robot = models::LoadRobot("cicese-2dof");
  const controllers::FuzzyPid controller(testing::MezaFuzzyPid(), 2);
  Run(state, robot, controller, analysis::MezaTask(),
      Sampled(static_cast<analysis::Integrator>(state.range(0))));
}
BENCHMARK(BM_CiceseMezaFuzzyPid)
    ->Arg(static_cast<int>(analysis::Integrator::kDopri5))
    ->Arg(static_cast<int>(analysis::Integrator::kRk4))
    ->Unit(benchmark::kMillisecond);

void BM_Iiwa14HoldPose(benchmark::State& state) {
  const auto robot = models::LoadRobot("iiwa14");
  const int n = robot.dof();
  Eigen::VectorXd q(n);
  for (int i = 0; i < n; ++i) q[i] = (i % 2 == 0 ? 0.3 : 0.8);  // arm held away from vertical
  // Gains for a 20 rad/s, critically damped response of each joint's diagonal inertia.
  const Eigen::VectorXd m = models::Inertia(robot, q).diagonal();
  controllers::PdParameters gains{400.0 * m, 40.0 * m};
  const controllers::PdGravity controller(gains, robot, n);
  Run(state, robot, controller, analysis::SetpointTask(q, 2.0, q),
      Sampled(static_cast<analysis::Integrator>(state.range(0))));
}
BENCHMARK(BM_Iiwa14HoldPose)
    ->Arg(static_cast<int>(analysis::Integrator::kDopri5))
    ->Arg(static_cast<int>(analysis::Integrator::kRk4))
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

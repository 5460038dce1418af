/// `robocert simulate CONFIG [--csv FILE] [--json]`: runs a config's task in closed loop and
/// reports the step-response metrics (docs/config.md). Exit 0 when every joint converged on
/// every step, 1 when not, 2 on bad input.

#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "analysis/config.h"
#include "analysis/metrics.h"
#include "analysis/simulator.h"
#include "analysis/trace_csv.h"
#include "cli/arguments.h"
#include "cli/commands.h"
#include "models/input_error.h"
#include "reports/json_values.h"
#include "reports/output_file.h"
#include "reports/provenance.h"

namespace robocert::cli {
namespace {

nlohmann::json Optional(const std::optional<double>& x) {
  return x ? nlohmann::json(*x) : nlohmann::json(nullptr);
}

nlohmann::json List(const Eigen::VectorXd& v) {
  nlohmann::json list = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) list.push_back(v[i]);
  return list;
}

nlohmann::json MetricsJson(const analysis::StepMetrics& s) {
  return {{"step", s.step},
          {"joint", s.joint},
          {"start_time", s.start_time},
          {"end_time", s.end_time},
          {"setpoint", s.setpoint},
          {"step_size", s.step_size},
          {"band", s.band},
          {"rise_time", Optional(s.rise_time)},
          {"settling_time", Optional(s.settling_time)},
          {"overshoot_percent", Optional(s.overshoot)},
          {"steady_state_error", s.steady_state_error},
          {"iae", s.iae},
          {"ise", s.ise},
          {"l2", s.l2},
          {"max_abs_torque", s.max_abs_torque},
          {"time_in_saturation", s.time_in_saturation},
          {"converged", s.converged}};
}

std::string Format(const std::optional<double>& x, int precision = 4) {
  if (!x) return "-";
  std::ostringstream out;
  out << std::setprecision(precision) << *x;
  return out.str();
}

void PrintTable(const analysis::Config& config, const analysis::SimulationMetrics& metrics,
                std::ostream& out) {
  out << "robot " << config.robot.name << ", controller " << config.controller.type << ", "
      << config.task.steps() << " step(s), " << config.task.duration << " s\n";
  out << "(angles in rad, times in s, torques in N·m)\n";
  out << std::left << std::setw(5) << "step" << std::setw(6) << "joint" << std::setw(11) << "rise"
      << std::setw(11) << "settling" << std::setw(11) << "overshoot%" << std::setw(12)
      << "e_final" << std::setw(11) << "L2" << std::setw(11) << "max|tau|" << std::setw(10)
      << "t_sat" << "converged\n";
  for (const analysis::StepMetrics& s : metrics.steps) {
    out << std::left << std::setw(5) << s.step << std::setw(6) << s.joint << std::setw(11)
        << Format(s.rise_time) << std::setw(11) << Format(s.settling_time) << std::setw(11)
        << Format(s.overshoot) << std::setw(12) << Format(s.steady_state_error, 3)
        << std::setw(11) << Format(s.l2) << std::setw(11) << Format(s.max_abs_torque)
        << std::setw(10) << Format(s.time_in_saturation) << (s.converged ? "yes" : "no") << "\n";
  }
  out << "L2 over the run: " << metrics.l2_norm << " rad (per joint:";
  for (Eigen::Index i = 0; i < metrics.l2.size(); ++i) out << " " << metrics.l2[i];
  out << ")\n" << (metrics.converged ? "converged" : "NOT converged") << "\n";
}

}  // namespace

void AddSimulateCommand(CLI::App& app, int* exit_code) {
  struct Options {
    std::string config;
    std::string csv;
    bool json{false};
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "simulate", "Run a config's task in closed loop; print step-response metrics");
  command->add_option("CONFIG", options->config, "config file (docs/config.md)")->required();
  command->add_option("--csv", options->csv, "write the trace (t, q, qd, q_d, tau) as CSV here")->check(NonEmpty());
  command->add_flag("--json", options->json, "print the metrics as JSON");
  command->callback([options, exit_code] {
    if (!options->csv.empty()) reports::CheckOutputFile(options->csv, "--csv");
    const analysis::Config config = analysis::LoadConfig(options->config);
    const auto controller = controllers::MakeController(config.controller, config.robot);
    const analysis::SimulationTrace trace =
        analysis::Simulate(config.robot, *controller, config.task, config.simulation);
    const analysis::SimulationMetrics metrics =
        analysis::ComputeMetrics(trace, config.task, config.metrics);
    if (!options->csv.empty()) {
      std::ostringstream csv;
      analysis::WriteTraceCsv(trace, csv);
      reports::WriteFileAtomically(options->csv, csv.str(), "--csv");
    }
    if (options->json) {
      nlohmann::json steps = nlohmann::json::array();
      for (const analysis::StepMetrics& s : metrics.steps) steps.push_back(MetricsJson(s));
      nlohmann::json record = reports::ToJson(reports::MakeProvenance(options->config));
      record.update(nlohmann::json{
          {"robot", config.robot.name},
          {"controller", controller->Name()},
          {"units", "SI: rad, s, N·m"},
          {"control_period", config.simulation.control_period},
          {"integrator", analysis::ToString(config.simulation.integrator)},
          {"samples", trace.samples()},
          {"converged", metrics.converged},
          {"l2_norm", metrics.l2_norm},
          {"l2", List(metrics.l2)},
          {"max_abs_torque", List(metrics.max_abs_torque)},
          {"metrics", steps}});
      std::cout << reports::JsonText(record);
    } else {
      PrintTable(config, metrics, std::cout);
    }
    *exit_code = metrics.converged ? kOk : kRejected;
  });
}

}  // namespace robocert::cli

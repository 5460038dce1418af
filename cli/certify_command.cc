/// `robocert certify CONFIG [--json FILE] [--junit FILE] [--rel-gap G] [--time-limit S]
/// [--no-cache]`: the verdict of the stability theorem that covers the config's controller
/// (proofs/certificate.h). Exit 0 certified, 1 rejected or refuted, 2 bad input, 3 inconclusive.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "analysis/bounds_cache.h"
#include "analysis/config.h"
#include "analysis/joint_space_bounds.h"
#include "cli/commands.h"
#include "models/input_error.h"
#include "models/version.h"
#include "proofs/certificate.h"
#include "reports/junit.h"

namespace robocert::cli {
namespace {

// Infinite and NaN numbers have no JSON form: null.
nlohmann::json Number(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

nlohmann::json List(const Eigen::VectorXd& v) {
  nlohmann::json list = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) list.push_back(Number(v[i]));
  return list;
}

std::string FileHash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  std::uint64_t h = 1469598103934665603ULL;
  for (const unsigned char c : text.str()) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(h));
  return buffer;
}

nlohmann::json ObligationJson(const proofs::Obligation& o) {
  return {{"id", o.equation},
          {"name", o.id},
          {"equation", o.equation},
          {"joint", o.joint >= 0 ? nlohmann::json(o.joint + 1) : nlohmann::json(nullptr)},
          {"reading", o.reading.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.reading)},
          {"decides", o.decides},
          {"status", proofs::ToString(o.status)},
          {"statement", o.statement},
          {"lhs", {Number(o.lhs.lower), Number(o.lhs.upper)}},
          {"rhs", {Number(o.rhs.lower), Number(o.rhs.upper)}},
          {"margin", Number(o.margin)},
          {"uses", o.uses},
          {"message", o.message}};
}

nlohmann::json EnclosureJson(const analysis::Enclosure& e) {
  return {{"lower", Number(e.lower)}, {"upper", Number(e.upper)}, {"gap", Number(e.gap)},
          {"reached_gap", e.reached_gap}, {"method", e.method}};
}

nlohmann::json EnclosuresJson(const std::vector<analysis::Enclosure>& v) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& e : v) j.push_back(EnclosureJson(e));
  return j;
}

nlohmann::json BoundsJson(const analysis::JointSpaceBounds& b) {
  return {{"robot", b.robot_name},
          {"model_hash", b.model_hash},
          {"rel_gap", b.options.rel_gap},
          {"time_limit", b.options.time_limit},
          {"time_limit_hit", b.time_limit_hit},
          {"seconds", b.seconds},
          {"from_cache", b.from_cache},
          {"gravity_jacobian_row_sum", EnclosuresJson(b.gravity_jacobian_row_sum)},
          {"inertia_row_sum", EnclosuresJson(b.inertia_row_sum)},
          {"coriolis_constant", EnclosureJson(b.coriolis_constant)},
          {"gravity_lipschitz", EnclosureJson(b.gravity_lipschitz)},
          {"gravity_abs_max", EnclosuresJson(b.gravity_abs_max)},
          {"inertia_eigen_min", EnclosureJson(b.inertia_eigen_min)},
          {"inertia_eigen_max", EnclosureJson(b.inertia_eigen_max)}};
}

constexpr double kDeg = 180.0 / M_PI;

nlohmann::json RecordJson(const std::string& path, const analysis::Config& config,
                          const std::optional<analysis::JointSpaceBounds>& bounds,
                          const proofs::Certificate& c, double seconds) {
  nlohmann::json obligations = nlohmann::json::array();
  for (const auto& o : c.theorem.obligations) obligations.push_back(ObligationJson(o));
  nlohmann::json j = {{"robocert_version", Version()},
                      {"git_commit", GitCommit()},
                      {"config", path},
                      {"config_hash", FileHash(path)},
                      {"robot", config.robot.name},
                      {"controller", config.controller.type},
                      {"verdict", proofs::ToString(c.verdict)},
                      {"reason", c.reason},
                      {"theorem", c.theorem.theorem},
                      {"notes", c.theorem.notes},
                      {"obligations", obligations},
                      {"seconds", seconds}};
  j["alpha"] = nullptr;
  j["eta"] = nullptr;
  j["region_of_attraction"] = nullptr;
  if (const auto& m = c.theorem.meza) {
    j["alpha"] = {{"lower", Number(m->alpha_sound.lower)},
                  {"upper", Number(m->alpha_sound.upper)},
                  {"chosen", Number(m->alpha)},
                  {"choice", m->alpha_choice},
                  {"literal", {{"lower", Number(m->alpha_literal.lower)},
                               {"upper", Number(m->alpha_literal.upper)}}}};
    j["eta"] = Number(m->eta);
    j["epsilon"] = Number(m->epsilon);
  }
  if (const auto& r = c.region; r && r->valid) {
    nlohmann::json steps = nlohmann::json::array();
    for (const auto& s : r->steps)
      steps.push_back({{"setpoint_deg", List(s.setpoint * kDeg)},
                       {"omega_shift", List(s.omega_shift)},
                       {"zero_integral_start_covered", s.zero_integral_start_covered}});
    j["region_of_attraction"] = {
        {"level", r->level},
        {"ball_radius", r->ball_radius},
        {"eta", Number(r->eta)},
        {"epsilon", Number(r->epsilon)},
        {"coordinates", "x = (q̃ [rad], q̇ [rad/s], ω [rad·s]), ω = α∫q̃ + q̃ − K'_il⁻¹ g(q_d)"},
        {"guaranteed_initial_error_deg", {{"per_joint_axis", List(r->q_tilde_axis * kDeg)},
                                          {"all_joints_at_once", r->q_tilde_cube * kDeg}}},
        {"qd_axis", List(r->qd_axis)},
        {"omega_axis", List(r->omega_axis)},
        {"steps", steps}};
  }
  if (const auto& p = c.theorem.pd; p && p->steady_state_error_bound)
    j["steady_state_error_bound_deg"] = List(*p->steady_state_error_bound * kDeg);
  if (const auto& f = c.falsification) {
    nlohmann::json ce = nullptr;
    if (f->counterexample)
      ce = {{"kind", f->counterexample->kind}, {"step", f->counterexample->step},
            {"state", List(f->counterexample->state)}, {"value", Number(f->counterexample->value)},
            {"message", f->counterexample->message}};
    j["falsification"] = {{"samples", f->samples}, {"converged", f->converged},
                          {"vdot_samples", f->vdot_samples},
                          {"vdot_max_normalized", Number(f->vdot_max_normalized)},
                          {"counterexample", ce}, {"method", f->method}, {"seconds", f->seconds}};
  } else {
    j["falsification"] = {{"samples", 0}, {"converged", 0}, {"counterexample", nullptr}};
  }
  j["bounds"] = bounds ? BoundsJson(*bounds) : nlohmann::json(nullptr);
  return j;
}

void PrintSummary(const proofs::Certificate& c, std::ostream& out) {
  std::string verdict = proofs::ToString(c.verdict);
  for (char& ch : verdict) ch = static_cast<char>(std::toupper(ch));
  out << verdict << ": " << c.reason << "\n";
  out << "theorem: " << c.theorem.theorem << "\n";
  int holds = 0, total = 0;
  for (const auto& o : c.theorem.obligations) {
    if (!o.decides) {
      if (o.status != proofs::Status::kHolds) out << "  note: " << o.id << " joint " << o.joint + 1
                                                  << ": " << o.message << " (margin " << o.margin << ")\n";
      continue;
    }
    ++total;
    if (o.status == proofs::Status::kHolds) {
      ++holds;
    } else {
      out << "  " << proofs::ToString(o.status) << ": " << o.id << " " << o.equation
          << (o.joint >= 0 ? " joint " + std::to_string(o.joint + 1) : "")
          << (o.reading.empty() ? "" : " (" + o.reading + ")") << ", margin " << o.margin << "\n";
    }
  }
  out << "obligations: " << holds << "/" << total << " hold\n";
  if (const auto& m = c.theorem.meza) {
    out << "alpha: sound (" << m->alpha_sound.lower << ", " << m->alpha_sound.upper << ") 1/s, literal ("
        << m->alpha_literal.lower << ", " << m->alpha_literal.upper << "); chosen " << m->alpha << " ("
        << m->alpha_choice << ")\n";
    out << "eta: " << m->eta << ", epsilon: " << m->epsilon << "\n";
  }
  if (const auto& r = c.region; r && r->valid) {
    out << "region: V <= c = " << r->level << ", ball radius " << r->ball_radius
        << ", initial error per joint (deg):";
    for (Eigen::Index i = 0; i < r->q_tilde_axis.size(); ++i) out << " " << r->q_tilde_axis[i] * kDeg;
    out << ", all joints at once " << r->q_tilde_cube * kDeg << " deg\n";
  }
  if (const auto& f = c.falsification)
    out << "falsification: " << f->converged << "/" << f->samples << " starts converged, "
        << f->vdot_samples << " V̇ evaluations"
        << (f->counterexample ? ", COUNTEREXAMPLE: " + f->counterexample->message : ", no counterexample")
        << "\n";
}

}  // namespace

void AddCertifyCommand(CLI::App& app, int* exit_code) {
  struct Options {
    std::string config, json, junit;
    std::optional<double> rel_gap, time_limit;
    bool no_cache{false};
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "certify", "Certify a config's gains: obligations, domain of attraction, falsification");
  command->add_option("CONFIG", options->config, "config file (docs/config.md)")->required();
  command->add_option("--json", options->json, "write the full record as JSON here");
  command->add_option("--junit", options->junit, "write one JUnit testcase per obligation here");
  command->add_option("--rel-gap", options->rel_gap, "target relative gap of the bounds (overrides certify.rel_gap)");
  command->add_option("--time-limit", options->time_limit, "time budget of the bounds [s] (overrides certify.time_limit)");
  command->add_flag("--no-cache", options->no_cache, "compute the bounds even when a cached result exists");
  command->callback([options, exit_code] {
    const auto start = std::chrono::steady_clock::now();
    const analysis::Config config = analysis::LoadConfig(options->config);
    analysis::BoundsOptions bounds_options;
    bounds_options.rel_gap = options->rel_gap.value_or(config.certify.rel_gap);
    bounds_options.time_limit = options->time_limit.value_or(config.certify.time_limit);
    if (const std::string m = analysis::Validate(bounds_options); !m.empty())
      throw InputError("command line", m.substr(0, m.find(' ')), m);
    std::optional<analysis::JointSpaceBounds> bounds;
    proofs::Certificate certificate;
    try {
      analysis::CacheOptions cache;
      cache.read = cache.write = !options->no_cache;
      bounds = analysis::CachedJointSpaceBounds(config.robot, models::DefaultJointBox(config.robot),
                                                bounds_options, cache);
    } catch (const std::exception& e) {  // a robot the bounds cannot handle: no verdict
      certificate.verdict = proofs::Verdict::kInconclusive;
      certificate.reason = std::string("the joint-space bounds could not be computed: ") + e.what();
    }
    if (bounds) certificate = proofs::Certify(config, *bounds);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    PrintSummary(certificate, std::cout);
    if (!options->json.empty()) {
      std::ofstream out(options->json);
      if (!out) throw InputError("--json", "", "a writable file", options->json);
      out << RecordJson(options->config, config, bounds, certificate, seconds).dump(2) << "\n";
    }
    if (!options->junit.empty()) {
      std::ofstream out(options->junit);
      if (!out) throw InputError("--junit", "", "a writable file", options->junit);
      std::vector<proofs::Obligation> cases = certificate.theorem.obligations;
      proofs::Obligation verdict;
      verdict.id = "robocert.verdict";
      verdict.equation = proofs::ToString(certificate.verdict);
      verdict.statement = certificate.reason;
      verdict.status = certificate.verdict == proofs::Verdict::kCertified ? proofs::Status::kHolds
                       : certificate.verdict == proofs::Verdict::kInconclusive
                           ? proofs::Status::kInconclusive
                           : proofs::Status::kFails;
      verdict.message = certificate.reason;
      cases.push_back(verdict);
      out << reports::JUnitXml(options->config, cases);
    }
    switch (certificate.verdict) {
      case proofs::Verdict::kCertified:
        *exit_code = kOk;
        break;
      case proofs::Verdict::kRejected:
      case proofs::Verdict::kRefuted:
        *exit_code = kRejected;
        break;
      case proofs::Verdict::kInconclusive:
        *exit_code = kInconclusive;
        break;
    }
  });
}

}  // namespace robocert::cli

#include "proofs/certificate.h"

namespace robocert::proofs {
namespace {

const Obligation* FirstNotHolding(const std::vector<Obligation>& obligations, Status status) {
  for (const Obligation& o : obligations)
    if (o.decides && o.status == status) return &o;
  return nullptr;
}

std::string Describe(const Obligation& o) {
  std::string s = o.id + " " + o.equation;
  if (o.joint >= 0) s += " joint " + std::to_string(o.joint + 1);
  if (!o.reading.empty()) s += " (" + o.reading + " reading)";
  return s;
}

}  // namespace

std::string ToString(Verdict verdict) {
  switch (verdict) {
    case Verdict::kCertified:
      return "certified";
    case Verdict::kRejected:
      return "rejected";
    case Verdict::kRefuted:
      return "refuted";
    case Verdict::kInconclusive:
      return "inconclusive";
  }
  return "inconclusive";
}

Certificate Certify(const analysis::Config& config, const analysis::JointSpaceBounds& bounds) {
  Certificate certificate;
  TheoremOptions theorem_options;
  theorem_options.alpha = config.certify.alpha;
  theorem_options.kv_rho_share = config.certify.kv_rho_share;
  certificate.theorem = CheckControllerTheorem(config.controller, config.robot, bounds, theorem_options);
  const ControllerTheorem& theorem = certificate.theorem;
  if (theorem.kind == TheoremKind::kNone) {
    certificate.verdict = Verdict::kInconclusive;
    certificate.reason = theorem.message;
    return certificate;
  }
  if (const Obligation* o = FirstNotHolding(theorem.obligations, Status::kFails)) {
    certificate.verdict = Verdict::kRejected;
    certificate.reason = Describe(*o) + " fails" + (o->message.empty() ? "" : ": " + o->message);
    return certificate;
  }
  if (const Obligation* o = FirstNotHolding(theorem.obligations, Status::kInconclusive)) {
    certificate.verdict = Verdict::kInconclusive;
    certificate.reason = Describe(*o) + " is inconclusive: " + o->message +
                         (bounds.time_limit_hit ? " (the bounds stopped at the time limit)" : "");
    return certificate;
  }
  FalsificationOptions falsify;
  falsify.samples = config.certify.samples;
  falsify.vdot_samples = config.certify.vdot_samples;
  falsify.horizon = config.certify.horizon;
  falsify.first_horizon = config.certify.first_horizon;
  falsify.convergence_ratio = config.certify.convergence_ratio;
  falsify.pd_error_box = config.certify.initial_error;
  const std::vector<Eigen::VectorXd>& setpoints = config.task.setpoints;
  if (theorem.kind == TheoremKind::kMeza) {
    certificate.region = ComputeMezaRegion(*theorem.meza_law, *theorem.meza, bounds, config.robot, setpoints);
    if (!certificate.region->valid) {
      certificate.verdict = Verdict::kInconclusive;
      certificate.reason = "the obligations hold but no domain of attraction could be certified: " +
                           certificate.region->message;
      return certificate;
    }
    certificate.falsification = FalsifyMeza(*theorem.meza_law, *certificate.region, config.controller,
                                            config.robot, setpoints, falsify);
  } else {
    certificate.falsification = FalsifyPdFamily(theorem, config.controller, config.robot, setpoints, falsify);
  }
  if (const auto& c = certificate.falsification->counterexample; c && c->kind == "step limit") {
    certificate.verdict = Verdict::kInconclusive;
    certificate.reason = "the falsification could not simulate a start within the step limit "
                         "(step " + std::to_string(c->step) + "): " + c->message;
    return certificate;
  }
  if (const auto& c = certificate.falsification->counterexample) {
    certificate.verdict = Verdict::kRefuted;
    certificate.reason = "counterexample (" + c->kind + ", step " + std::to_string(c->step) + "): " + c->message;
    return certificate;
  }
  certificate.verdict = Verdict::kCertified;
  certificate.reason = "every deciding obligation holds soundly; " +
                       std::to_string(certificate.falsification->converged) + "/" +
                       std::to_string(certificate.falsification->samples) +
                       " sampled starts converged with V non-increasing";
  return certificate;
}

}  // namespace robocert::proofs

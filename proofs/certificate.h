#pragma once
/// @file
/// The certification pipeline of `robocert certify` (issue 5): the theorem for the controller,
/// its obligations, the domain of attraction and the falsification, combined into one verdict.

#include <optional>
#include <string>
#include <vector>

#include "analysis/config.h"
#include "analysis/joint_space_bounds.h"
#include "proofs/controller_theorems.h"
#include "proofs/falsification.h"
#include "proofs/meza_region.h"

namespace robocert::proofs {

/// What a person and a CI gate may rely on.
enum class Verdict {
  kCertified,     ///< every deciding obligation holds soundly and no counterexample was found
  kRejected,      ///< a deciding obligation fails: the theorem does not apply to these gains
  kRefuted,       ///< the obligations hold but a simulated or sampled state breaks the claim
  kInconclusive,  ///< an enclosure straddles a threshold, or no theorem covers the law
};

/// "certified", "rejected", "refuted" or "inconclusive".
std::string ToString(Verdict verdict);

struct Certificate {
  Verdict verdict{Verdict::kInconclusive};
  ControllerTheorem theorem;
  std::optional<MezaRegion> region;  ///< Meza only, when the obligations hold
  std::optional<FalsificationResult> falsification;
  std::string reason;  ///< one sentence: why this verdict
};

/// Runs the pipeline on a parsed config with bounds over the box the robot moves in. The task's
/// set-points are the regulation problems (each step its own).
Certificate Certify(const analysis::Config& config, const analysis::JointSpaceBounds& bounds);

}  // namespace robocert::proofs

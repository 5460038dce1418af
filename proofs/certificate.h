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
#include "proofs/loop_hypotheses.h"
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

/// What the theorem's own loop (continuous, exact q and q̇, no friction, the plant = the model,
/// unsaturated) gets, kept beside the verdict of a config whose loop differs.
struct IdealLoopVerdict {
  Verdict verdict{Verdict::kInconclusive};
  std::string reason;
};

struct Certificate {
  /// About the config's loop (`loop`): a deciding loop hypothesis that fails rejects it, a
  /// necessary condition of the loop that fails refutes it.
  Verdict verdict{Verdict::kInconclusive};
  LoopDescription loop;         ///< the loop the verdict is about
  LoopCheck loop_check;         ///< the theorem's loop hypotheses on that loop
  bool decided_by_loop{false};  ///< the verdict is a loop check's, the theorem's obligations held
  ControllerTheorem theorem;
  std::optional<MezaRegion> region;  ///< Meza only, when the obligations hold
  std::optional<FalsificationResult> falsification;
  std::string reason;  ///< one sentence: why this verdict
  /// The ideal loop's verdict when the config's loop is not the ideal one (its falsification
  /// simulated only when the config's loop is not certified).
  std::optional<IdealLoopVerdict> ideal_loop;
};

/// Runs the pipeline on a parsed config with bounds over the box the robot moves in, for the loop
/// the config describes (simulation:). The task's set-points are the regulation problems (each
/// step its own).
Certificate Certify(const analysis::Config& config, const analysis::JointSpaceBounds& bounds);

}  // namespace robocert::proofs

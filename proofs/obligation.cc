#include "proofs/obligation.h"

#include <cfenv>

namespace robocert::proofs {

std::string ToString(Status status) {
  switch (status) {
    case Status::kHolds:
      return "holds";
    case Status::kFails:
      return "fails";
    case Status::kInconclusive:
      return "inconclusive";
  }
  return "inconclusive";
}

Obligation Decide(Obligation obligation) {
  const int previous = std::fegetround();
  std::fesetround(FE_DOWNWARD);
  obligation.margin = obligation.lhs.lower - obligation.rhs.upper;
  std::fesetround(previous);
  if (obligation.lhs.lower > obligation.rhs.upper) {
    obligation.status = Status::kHolds;
  } else if (obligation.lhs.upper <= obligation.rhs.lower) {
    obligation.status = Status::kFails;
  } else {
    obligation.status = Status::kInconclusive;
    if (obligation.message.empty())
      obligation.message = "the enclosures of the two sides overlap: tighten the bounds (smaller --rel-gap)";
  }
  return obligation;
}

Status Combine(const std::vector<Obligation>& obligations) {
  Status worst = Status::kHolds;
  for (const Obligation& o : obligations) {
    if (!o.decides) continue;
    if (o.status == Status::kFails) return Status::kFails;
    if (o.status == Status::kInconclusive) worst = Status::kInconclusive;
  }
  return worst;
}

}  // namespace robocert::proofs

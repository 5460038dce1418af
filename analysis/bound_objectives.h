#pragma once
/// @file
/// The interval evaluations behind the joint-space bounds: one BoxObjectives per family of
/// quantities that share a box evaluation (see joint_space_bounds.h for the quantities).
/// Every family encloses its functions over a box in the mean-value (centred) form
/// f(B) ⊂ f(c) + Σ_k ∂f/∂q_k(B) · (B_k − c_k), intersected with the natural enclosure where it
/// comes for free; the interval derivatives come from closed forms (GravityJacobian,
/// InertiaDerivatives) or from forward-mode Jets over intervals.

#include <memory>
#include <utility>
#include <vector>

#include "analysis/interval_branch_and_bound.h"
#include "models/robot_model.h"

namespace robocert::analysis {

/// The entries (i, j) with i ≤ j of a symmetric n × n matrix, row by row.
std::vector<std::pair<int, int>> UpperTriangle(int n);

/// |g_i(q)| for i = 0…n−1 [N·m or N]; derivatives from GravityJacobian.
std::unique_ptr<BoxObjectives> MakeGravityObjectives(const models::RobotModel<double>& robot);

/// |∂g_i/∂q_j| for (i, j) in UpperTriangle(n) (∂g/∂q is symmetric: the Hessian of U), then
/// ‖∂g/∂q‖₂ [N·m/rad]; derivatives of ∂g/∂q from Jets over intervals.
std::unique_ptr<BoxObjectives> MakeGravityJacobianObjectives(const models::RobotModel<double>& robot);

/// |M_ij| for (i, j) in UpperTriangle(n), then λ_max(M), then −λ_min(M) [kg·m²];
/// derivatives from InertiaDerivatives.
std::unique_ptr<BoxObjectives> MakeInertiaObjectives(const models::RobotModel<double>& robot);

/// One objective: φ(q) = sqrt(Σ_k ‖Γ[k](q)‖₂²) [kg·m²], an upper bound of the Coriolis
/// constant at q, ‖C(q, x) y‖ ≤ φ(q) ‖x‖ ‖y‖ (Cauchy–Schwarz on (C(q,x)y)_k = xᵀ Γ[k] y).
std::unique_ptr<BoxObjectives> MakeCoriolisObjectives(const models::RobotModel<double>& robot);

/// A guaranteed lower bound of k_c(q) = max ‖C(q, x) y‖ / (‖x‖ ‖y‖) at one configuration:
/// ‖(xᵀ Γ[k] x)_k‖ / ‖x‖² for the given x, or when x is empty for the best x of a few power
/// iterations from deterministic starts. @pre inside an UpwardRounding scope.
double CoriolisConstantAttained(const models::RobotModel<double>& robot, const Eigen::VectorXd& q,
                                const Eigen::VectorXd& x = Eigen::VectorXd());

}  // namespace robocert::analysis

// Joint friction F(q') of docs/theory.md section 2, the same for every plant: viscous ν_i q'_i
// plus Coulomb κ_i sign(q'_i) (or its smooth form), per joint.
#pragma once

#include <cmath>
#include <cstdint>

namespace neurocore {

enum class FrictionModel : std::uint8_t {
  sign,    // κ sign(q'), the paper's exact model (sign(0) = 0)
  smooth,  // κ tanh(q'/ε), for variable-step integrators that stall on the discontinuity
};

namespace detail {

// F(q') into out, for any Eigen vectors of qd.size() entries (nu, kappa and out too): the one
// definition TwoLinkArm and RobotArm share. Inline: RK4 evaluates it four times per step.
template <class Params, class Velocity, class Out>
[[gnu::always_inline]] inline void friction_into(FrictionModel model, double epsilon,
                                                 const Params& nu, const Params& kappa,
                                                 const Velocity& qd, Out& out) noexcept {
  const auto n = qd.size();
  if (model == FrictionModel::sign) {
    // sign(0) = 0; bool arithmetic instead of branches, which mispredict at reversals
    for (decltype(qd.size()) i = 0; i < n; ++i) {
      const double v = qd[i];
      out[i] = nu[i] * v + kappa[i] * static_cast<double>((v > 0) - (v < 0));
    }
  } else {
    for (decltype(qd.size()) i = 0; i < n; ++i)
      out[i] = nu[i] * qd[i] + kappa[i] * std::tanh(qd[i] / epsilon);
  }
}

}  // namespace detail
}  // namespace neurocore

// Helpers shared by the GoogleTest files: independent re-statements of formulas of docs/theory.md.
#pragma once

#include <cmath>
#include <limits>

#include "neurocore/neurocore.hpp"

namespace nc_test {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// σ_i(z) = a_i / (1 + exp(-b_i z_i)) - c_i, eq. (6), written out again
inline neurocore::Vector2 sigma_ref(const neurocore::IdentifierConfig& c,
                                    const neurocore::Vector2& z) {
  neurocore::Vector2 s;
  for (int i = 0; i < 2; ++i)
    s[i] = c.sigma_a[i] / (1.0 + std::exp(-c.sigma_b[i] * z[i])) - c.sigma_c[i];
  return s;
}

}  // namespace nc_test

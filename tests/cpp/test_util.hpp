// Helpers shared by the GoogleTest files: independent re-statements of formulas of docs/theory.md.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>

#include "alloc_counter.hpp"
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

// The real-time rule for one controller: 1000 ticks of step_into, every 97th on a NaN
// measurement (the fault path) and the reference at `scale` times the measurement (a larger
// error reaches the torque limit: the clipped path), allocate nothing, and the torque stays
// finite.
template <int N>
void expect_no_allocation(neurocore::ControllerT<N>& c, Eigen::Index n, double scale) {
  using Vec = neurocore::Vector<N>;
  neurocore::ControlOutputT<N> out(n);
  neurocore::ReferenceSampleT<N> r(n);
  Vec q = Vec::Zero(n), qd = Vec::Zero(n);
  Vec nan_q = q;
  nan_q[0] = kNaN;
  c.step_into(q, qd, r, 1e-3, out);  // warm up
  std::int64_t allocations;
  {
    CountAllocations count;
    for (int k = 0; k < 1000; ++k) {
      const double t = 1e-3 * k;
      for (Eigen::Index i = 0; i < n; ++i) {
        q[i] = std::sin(t + static_cast<double>(i));
        qd[i] = std::cos(t + static_cast<double>(i));
        r.q[i] = scale * q[i];
        r.qd[i] = scale * qd[i];
        r.qdd[i] = -scale * q[i];
      }
      c.step_into(k % 97 == 5 ? nan_q : q, qd, r, 1e-3, out);
    }
    allocations = count.stop().total();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_TRUE(out.tau.allFinite());
}

// make() throws a ConfigError whose message names field (the configuration-time rule).
inline void expect_config_error(const std::function<void()>& make, const std::string& field) {
  try {
    make();
    ADD_FAILURE() << "no ConfigError for " << field;
  } catch (const neurocore::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos)
        << "message '" << e.what() << "' does not name " << field;
  }
}

}  // namespace nc_test

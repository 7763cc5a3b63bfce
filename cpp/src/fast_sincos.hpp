// sin and cos of one angle, inline, for the per-tick path. glibc's sincos costs ~20 ns, most of
// it call overhead, rounding-mode save/restore and the branches of a general-argument routine;
// the plant needs two per tick on its critical path. Not installed.
#pragma once

#include <cmath>

namespace neurocore::detail {

struct SinCos {
  double s, c;
};

// Always inlined: the references call it once per distinct joint frequency, and GCC's
// heuristics left the template instantiations an out-of-line call (+40 % on the two-link
// reference sample).
#if defined(__GNUC__)
#define NEUROCORE_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define NEUROCORE_ALWAYS_INLINE inline
#endif

// Cody-Waite reduction by π/2 (fdlibm's 33 + 53-bit split: for |x| ≤ 1e5 the reduced argument
// is off by < 1e-21) and fdlibm's kernel polynomials on [-π/4, π/4]: within 2 ulp of glibc.
// Larger or non-finite arguments go to libm.
NEUROCORE_ALWAYS_INLINE SinCos sin_cos(double x) noexcept {
  if (!(std::abs(x) <= 1e5)) return {std::sin(x), std::cos(x)};
  constexpr double two_over_pi = 6.36619772367581382433e-01;
  constexpr double pio2_1 = 1.57079632673412561417e+00;   // first 33 bits of π/2
  constexpr double pio2_1t = 6.07710050650619224932e-11;  // π/2 - pio2_1
  // round to nearest by the 1.5·2^52 trick (no SSE4.1 round instruction on baseline x86-64)
  constexpr double shifter = 6755399441055744.0;
  const double k = (x * two_over_pi + shifter) - shifter;
  const double r = (x - k * pio2_1) - k * pio2_1t;  // k pio2_1 and the first difference are exact
  const double z = r * r;
  const double sr =
      r + r * z *
              (-1.66666666666666324348e-01 +
               z * (8.33333333332248946124e-03 +
                    z * (-1.98412698298579493134e-04 +
                         z * (2.75573137070700676789e-06 + z * (-2.50507602534068634195e-08 +
                                                                z * 1.58969099521155010221e-10)))));
  const double cr =
      1.0 -
      (0.5 * z -
       z * z *
           (4.16666666666666019037e-02 +
            z * (-1.38888888888741095749e-03 +
                 z * (2.48015872894767294178e-05 +
                      z * (-2.75573143513906633035e-07 +
                           z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11))))));
  switch (static_cast<long>(k) & 3) {  // quadrant
    case 0:
      return {sr, cr};
    case 1:
      return {cr, -sr};
    case 2:
      return {-sr, -cr};
    default:
      return {-cr, sr};
  }
}

}  // namespace neurocore::detail

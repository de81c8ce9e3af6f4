// SPDX-License-Identifier: Apache-2.0
#pragma once
// sin and cos of one angle together, by our own polynomials: the chain's
// kinematics needs one pair per link per step (at 20 links a libm pair is a
// quarter of the step), and the same arithmetic on every platform keeps the
// simulation's results identical across C libraries, whose sin and cos
// differ in the last bit.
//
// Range reduction x = k pi/2 + r, |r| <= pi/4, with pi/2 in two parts
// (fdlibm's PIO2_1, PIO2_1T: exact for |x| < 2^20 pi/2, far beyond any
// joint angle), then Cephes' minimax polynomials on [-pi/4, pi/4]; error
// within 2 ulp of the true values (the tests hold it to 1e-15 against libm).

#include <cmath>

namespace celfx::linkage {

struct SinCos {
  double s, c;
};

inline SinCos sincos_of(double x) {
  constexpr double kTwoOverPi = 6.36619772367581382433e-01;
  constexpr double kPio2Hi = 1.57079632673412561417e+00;
  constexpr double kPio2Lo = 6.07710050650619224932e-11;
  const double k = std::nearbyint(x * kTwoOverPi);
  const double r = (x - k * kPio2Hi) - k * kPio2Lo;
  const double z = r * r;
  const double s = r + r * z *
                           (-1.66666666666666307295e-1 +
                            z * (8.33333333332211858878e-3 +
                                 z * (-1.98412698295895385996e-4 +
                                      z * (2.75573136213857245213e-6 +
                                           z * (-2.50507477628578072866e-8 + z * 1.58962301576546568060e-10)))));
  const double c = 1.0 - 0.5 * z +
                   z * z *
                       (4.16666666666665929218e-2 +
                        z * (-1.38888888888730564116e-3 +
                             z * (2.48015872888517045348e-5 +
                                  z * (-2.75573141792967388112e-7 +
                                       z * (2.08757008419747316778e-9 + z * -1.13585365213876817300e-11)))));
  switch (static_cast<long long>(k) & 3) {
    case 0: return {s, c};
    case 1: return {c, -s};
    case 2: return {-s, -c};
    default: return {-c, s};
  }
}

}  // namespace celfx::linkage

#pragma once
// The standard normal distribution's CDF and quantile function, written out rather than taken
// from <random>, whose distributions differ between standard libraries.
//
//   NormalCdf(x)      = Phi(x) = erfc(-x / sqrt(2)) / 2
//   NormalQuantile(p) = Phi^-1(p): Wichura's algorithm AS 241 (PPND16, Applied Statistics 37,
//                       1988), rational approximations of relative accuracy about 1e-16:
//     |p - 1/2| <= 0.425:  q = p - 1/2, r = 0.180625 - q^2,  Phi^-1 = q A(r) / B(r)
//     otherwise:           r = sqrt(-log(min(p, 1 - p))),
//                          r <= 5:  Phi^-1 = +-C(r - 1.6) / D(r - 1.6)
//                          r > 5:   Phi^-1 = +-E(r - 5) / F(r - 5)   (sign of p - 1/2)
//   with A..F polynomials of degree 7 whose coefficients are Wichura's.
//
// erfc and log come from the platform's C library, which may differ from another's in the last
// bit; everything else is the same arithmetic everywhere.

namespace blocksim {

double NormalCdf(double x);

// -infinity at p <= 0 and +infinity at p >= 1.
double NormalQuantile(double p);

}  // namespace blocksim

#pragma once
// Bond potentials between two bonded beads at distance r (the force on bead i from its partner j is
// F = -dU/dr r_ij/r, r_ij = r_i - r_j; j receives -F):
//   FENE      U = -K R0^2/2 ln[1 - (r/R0)^2],   F = -K r_ij / (1 - (r/R0)^2)   for r < R0
//             (Warner 1972; with the WCA pair between beads it is the Kremer-Grest chain, J Chem Phys 92,
//             5057, 1990: K = 30 eps/sigma^2, R0 = 1.5 sigma)
//   harmonic  U = K/2 (r - r0)^2,                F = -K (r - r0) r_ij / r
// Both are defined up to maxLength (FENE: R0, where U diverges; harmonic: the longest bond the case
// allows); at or beyond it the bond has no value (valid() is false) and the run stops.
#include <cmath>

#include "sdpd/config/enums.hpp"
#include "sdpd/core/vec3.hpp"

namespace sdpd {

struct BondPotential {
  BondStyle style = BondStyle::Fene;
  Real stiffness = 0;   // K
  Real maxLength = 0;   // FENE: R0
  Real restLength = 0;  // harmonic: r0

  bool valid(Real r2) const { return r2 < maxLength * maxLength; }
  // -dU/dr / r: the force on i is forceOverR(r2) r_ij. For valid(r2) only.
  Real forceOverR(Real r2) const {
    if (style == BondStyle::Fene) return -stiffness / (1 - r2 / (maxLength * maxLength));
    const Real r = std::sqrt(r2);
    return -stiffness * (r - restLength) / r;
  }
  Real energy(Real r2) const {
    if (style == BondStyle::Fene)
      return -0.5 * stiffness * maxLength * maxLength * std::log1p(-r2 / (maxLength * maxLength));
    const Real d = std::sqrt(r2) - restLength;
    return 0.5 * stiffness * d * d;
  }
};

}  // namespace sdpd

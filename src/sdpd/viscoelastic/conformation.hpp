#pragma once
// The conformation tensor c of the Hookean dumbbells a particle carries, and the formulas of its
// evolution, written once (docs/viscoelastic.md):
//   Vazquez-Quesada, Ellero & Espanol, Phys Rev E 79, 056707 (2009) (fluctuating: N_p dumbbells per particle),
//   Ellero & Tanner, J Non-Newtonian Fluid Mech 132, 61 (2005) (Oldroyd-B, its deterministic limit).
//   dc = R(c, kappa) dt + dC~,   R(c, kappa) = kappa c + c kappa^T + (1 - c)/tau           (upper-convected)
//   <dC~_ab dC~_a'b'> = dt/(N_p tau) [d_aa' c_bb' + d_ab' c_ba' + d_ba' c_ab' + d_bb' c_aa']   (Ito)
//   dC~ = (N_p tau)^(-1/2) (dW L^T + L dW^T),  L L^T = c (Cholesky),  dW_ab iid N(0, dt)
// with kappa_ab = d v_a / d x_b. In the Ito sense, with the drift R, <c> relaxes to 1 exactly: this is
// the Wishart process of N_p dumbbells dq = -q dt/(2 tau) + tau^(-1/2) dW, c = (1/N_p) sum q q^T, whose
// stationary law has <c> = 1, Var c_xx = 2/N_p, Var c_xy = 1/N_p.
// The elastic (polymer) stress of particle i is tau_p = g d_i (c_i - 1), g = N_p kT per particle (the
// modulus G = n_p kT = g d_i with n_p = N_p d_i dumbbells per unit volume), and the particle's pressure
// tensor Pi_i = P_i 1 - tau_p (interactions/pressure_tensor.hpp). In 2D the tensors are in-plane: the z
// row and column of kappa are zero, c_zz stays 1 and the noise has no z component.
#include <cmath>

#include "sdpd/core/tensor.hpp"

namespace sdpd {

// R(c, kappa) = kappa c + c kappa^T + (1 - c)/tau.
inline SymTensor3 upperConvectedRate(const SymTensor3& c, const Mat3& kappa, Real tau) {
  const Mat3 kc = kappa * toMat3(c);
  SymTensor3 r = symmetricPart(kc) * 2;  // kappa c + (kappa c)^T, and (kappa c)^T = c kappa^T
  return r + (SymTensor3::identity() - c) * (1 / tau);
}

// The lower-triangular Cholesky factor L of c (L L^T = c) over the first `dim` axes; false if c is not
// positive-definite there.
inline bool cholesky(const SymTensor3& c, int dim, Mat3& L) {
  L = Mat3{};
  for (int a = 0; a < dim; ++a) {
    for (int b = 0; b <= a; ++b) {
      Real s = c(a, b);
      for (int k = 0; k < b; ++k) s -= L(a, k) * L(b, k);
      if (a == b) {
        if (!(s > 0)) return false;
        L(a, a) = std::sqrt(s);
      } else {
        L(a, b) = s / L(b, b);
      }
    }
  }
  return true;
}

// dC~ = scale (dW L^T + L dW^T) for a D x D matrix dW (zero outside the first dim axes), scale = (N_p tau)^(-1/2).
inline SymTensor3 wishartIncrement(const Mat3& L, const Mat3& dW, Real scale) {
  return symmetricPart(dW * transpose(L)) * (2 * scale);
}

// tau_p = g d (c - 1): the elastic stress of a particle of number density d.
inline SymTensor3 elasticStress(const SymTensor3& c, Real g, Real d) { return (c - SymTensor3::identity()) * (g * d); }

}  // namespace sdpd

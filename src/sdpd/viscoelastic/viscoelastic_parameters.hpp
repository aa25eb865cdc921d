#pragma once
// What the conformation parts derive from [viscoelastic] (viscoelastic/conformation.hpp):
//   n0 = 1/Delta^D      particles per unit volume of the fluid at rest (one per lattice cell)
//   G  = eta_p/tau      the modulus (n_p kT of the fluctuating model)
//   g  = G/n0           the modulus per particle: tau_p,i = g d_i (c_i - 1), so tau_p = G (c - 1) at rest
//   N_p = g/kT          dumbbells per particle of the fluctuating model (n_p = N_p d_i per unit volume)
// so that a fluid of given eta_p and tau is the same at every resolution and N_p scales with the particle
// volume (Vazquez-Quesada, Ellero & Espanol 2009).
#include <cmath>

#include "sdpd/config/case_config.hpp"

namespace sdpd {

struct ViscoelasticParameters {
  Real tau = 1;              // relaxation time
  Real numberDensity = 1;    // n0
  Real modulus = 0;          // G
  Real particleModulus = 0;  // g
  Real dumbbells = 0;        // N_p (fluctuating; 0 for Oldroyd-B)
  bool noise = false;

  static ViscoelasticParameters of(const CaseConfig& c) {
    const ViscoelasticConfig& v = c.viscoelastic;
    ViscoelasticParameters p;
    p.tau = v.relaxationTime;
    p.numberDensity = 1 / std::pow(c.spacing, c.dim);
    p.modulus = v.polymerViscosity / v.relaxationTime;
    p.particleModulus = p.modulus / p.numberDensity;
    p.noise = v.model == ViscoelasticModel::Fluctuating;
    p.dumbbells = p.noise && c.kT > 0 ? p.particleModulus / c.kT : 0;
    return p;
  }
};

}  // namespace sdpd

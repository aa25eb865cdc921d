#pragma once
// The SDPD pair force of Espanol & Revenga, Phys Rev E 67, 026705 (2003), isothermal form:
//   m_i dv_i = sum_j (P_i/d_i^2 + P_j/d_j^2) F_ij r_ij dt                       pressure (or tensor Pi)
//            - sum_j F_ij/(d_i d_j) [a v_ij + b e_ij (e_ij . v_ij)] dt            viscous
//            + sum_j [A_ij dWbar_ij + B_ij (1/D) tr(dW_ij) 1] . e_ij             random
// with a = (D+2) eta/D - zeta, b = (D+2) [zeta + (D-2) eta/D]            (docs/physics_notes.md, Conventions)
//      A^2 = 4 kT a F/(d_i d_j),  B^2 = 2 kT [D b - (D-2) a] F/(d_i d_j)   (fluctuation-dissipation theorem)
// Only the symmetric part S of dW enters: S_mm ~ N(0, dt), S_mn ~ N(0, dt/2) (m != n).
// Fluid-wall pairs use Morris et al. (1997) no-slip: the wall particle carries the extrapolated
// velocity v_w - (d_w/d_f)(v_f - v_w), i.e. v_ij -> beta v_ij with beta = min(beta_max, 1 + d_w/d_f);
// the friction grows by beta, so the noise amplitudes grow by sqrt(beta) to keep the FDT.
// The pressure term takes a scalar P or a pressure tensor Pi (pressure_tensor.hpp).
#include <cmath>
#include <cstdint>
#include <vector>

#include "sdpd/core/pair_noise.hpp"
#include "sdpd/core/vec3.hpp"
#include "sdpd/interactions/pair_result.hpp"
#include "sdpd/interactions/pressure_tensor.hpp"

namespace sdpd {

// Viscous coefficients a, b (Espanol & Revenga 2003; docs/physics_notes.md, Conventions) for dimension D.
struct ViscousCoefficients {
  Real a = 0, b = 0;
  static ViscousCoefficients of(int dim, Real eta, Real zeta) {
    const Real D = dim;
    return {(D + 2) * eta / D - zeta, (D + 2) * (zeta + (D - 2) * eta / D)};
  }
};

struct SdpdPairParams {
  int dim = 3;
  Real a = 0, b = 0;      // viscous coefficients
  Real kT = 0;            // k_B T; 0 switches the noise off (deterministic SPH)
  Real dt = 1;            // time step (the random force is X/dt)
  bool gaussian = false;  // Gaussian variates (Box-Muller) instead of unit-variance uniform ones
};

// The per-pair formula, written once. Inputs are the pair's data; it does not touch the store.
template <class K>
struct SdpdPair {
  K kernel;
  SdpdPairParams p;
  PairNoise noise;
  Real ampA = 0, ampB = 0;  // A and B divided by sqrt(F/(d_i d_j) dt)
  Real on3 = 1;             // 1 in 3D, 0 in 2D

  SdpdPair(const K& k, const SdpdPairParams& params, const PairNoise& n) : kernel(k), p(params), noise(n) {
    ampA = std::sqrt(4 * p.kT * p.a / p.dt);
    ampB = std::sqrt(2 * p.kT * (p.dim * p.b - (p.dim - 2) * p.a) / p.dt);
    on3 = p.dim == 3 ? 1 : 0;
  }

  NoiseMode noiseMode() const {
    if (p.kT <= 0) return NoiseMode::off;
    return p.gaussian ? NoiseMode::gaussian : NoiseMode::uniform;
  }

  // rij = r_i - r_j, r2 = |rij|^2, vij = beta (v_i - v_j) (beta = 1 except for fluid-wall pairs);
  // per particle 1/d and P/d^2 (precomputed once per step, so a pair needs no division but 1/r), P a
  // scalar (Real) or a PressureTensor. M must be noiseMode(). With Split, the result also holds the
  // pressure, viscous and random terms.
  template <NoiseMode M, bool Split = false, class P = Real>
  [[gnu::always_inline]] PairResultOf<Split> eval(const Vec3& rij, Real r2, const Vec3& vij, Real invDi, Real invDj,
                                                  const P& pOverD2i, const P& pOverD2j, std::uint64_t idi,
                                                  std::uint64_t idj, Real beta) const {
    const Real invR = 1 / std::sqrt(r2);
    const Real F = kernel.f(r2 * invR);
    const Vec3 e = rij * invR;
    const Real ev = dot(e, vij);
    const Real coef = F * (invDi * invDj);  // grouped so that (i, j) and (j, i) round alike
    const Vec3 pressure = pressureForce(rij, pOverD2i, pOverD2j, F);
    const Vec3 friction = (vij * p.a + e * (p.b * ev)) * coef;
    Vec3 force = pressure, random;
    force -= friction;
    if constexpr (M != NoiseMode::off) {
      random = randomForce<M>(e, coef * beta, idi, idj);
      force += random;
    }
    PairResultOf<Split> out;
    out.force = force;
    out.virial = dot(rij, force);
    if constexpr (Split) out.parts = {pressure, Vec3{} - friction, random, {}};
    return out;
  }

  // eval in the run-time noise mode (tests and reference sums).
  template <class P>
  PairResult operator()(const Vec3& rij, Real r2, const Vec3& vij, Real invDi, Real invDj, const P& pOverD2i,
                        const P& pOverD2j, std::uint64_t idi, std::uint64_t idj, Real beta) const {
    return withNoiseMode(noiseMode(), [&](auto m) -> PairResult {
      return eval<decltype(m)::value>(rij, r2, vij, invDi, invDj, pOverD2i, pOverD2j, idi, idj, beta);
    });
  }

  Vec3 randomForce(const Vec3& e, Real coef, std::uint64_t idi, std::uint64_t idj) const {
    return p.gaussian ? randomForce<NoiseMode::gaussian>(e, coef, idi, idj)
                      : randomForce<NoiseMode::uniform>(e, coef, idi, idj);
  }

  // X_ij / dt = [A (S - tr S/D) + B tr S / D] . e / dt, S = sqrt(dt) Z, Z of unit variance.
  template <NoiseMode M>
  [[gnu::always_inline]] Vec3 randomForce(const Vec3& e, Real coef, std::uint64_t idi, std::uint64_t idj) const {
    const Real sq = std::sqrt(coef);
    const Real A = ampA * sq, B = ampB * sq;
    Real z0, z1, z2, z3, z4 = 0, z5 = 0;
    if constexpr (M == NoiseMode::gaussian) {  // two blocks of four normals
      const auto n0 = noise.normals(idi, idj, 0);
      z0 = n0[0], z1 = n0[1], z2 = n0[2], z3 = n0[3];
      if (p.dim == 3) {
        const auto n1 = noise.normals(idi, idj, 1);
        z4 = n1[0], z5 = n1[1];
      }
    } else {  // one block of eight uniforms (six used)
      const auto w = noise.words(idi, idj, 0);
      z0 = PairNoise::unitUniform(w[0] & 0xffffu), z1 = PairNoise::unitUniform(w[0] >> 16);
      z2 = PairNoise::unitUniform(w[1] & 0xffffu), z3 = PairNoise::unitUniform(w[1] >> 16);
      z4 = PairNoise::unitUniform(w[2] & 0xffffu), z5 = PairNoise::unitUniform(w[2] >> 16);
    }
    // Diagonal z0, z1 (and z2 in 3D), off-diagonal xy = z3 / sqrt(2) (and xz, yz = z4, z5 / sqrt(2)
    // in 3D). The 3D-only terms are multiplied by on3 = 1 (3D) or 0 (2D): no branch in the pair loop.
    constexpr Real halfRoot = 0.70710678118654752440;
    const Real szz = z2 * on3, sxy = z3 * halfRoot;
    const Real sxz = z4 * on3 * halfRoot, syz = z5 * on3 * halfRoot;
    const Vec3 Se = {z0 * e.x + sxy * e.y + sxz * e.z, sxy * e.x + z1 * e.y + syz * e.z,
                     sxz * e.x + syz * e.y + szz * e.z};
    const Real tr = z0 + z1 + szz;
    return Se * A + e * ((B - A) * tr / p.dim);
  }
};

}  // namespace sdpd

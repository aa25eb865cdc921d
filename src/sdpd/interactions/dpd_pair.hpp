#pragma once
// The pair force of dissipative particle dynamics, Groot & Warren, J Chem Phys 107, 4423 (1997)
// (docs/physics_notes.md, DPD), along e_ij = r_ij/r for r < r_c:
//   F_ij = [ a_ij w(r) - gamma_ij w(r)^2 (e_ij . v_ij) + sigma_ij w(r) theta_ij dt^(-1/2) ] e_ij
//   w(r) = 1 - r/r_c,   sigma_ij^2 = 2 gamma_ij kT
// The dissipative weight is the square of the random one (w_D = w_R^2), which with sigma^2 = 2 gamma kT
// is the fluctuation-dissipation theorem of Espanol & Warren, Europhys Lett 30, 191 (1995).
// theta_ij is symmetric in (i, j), of zero mean and unit variance, independent between pairs and steps:
// one 16-bit uniform variate (default) or one Box-Muller normal from the counter-based pair noise.
// The conservative part derives from the pair potential U(r) = a r_c w(r)^2 / 2, which eval returns too.
// a_ij and gamma_ij are per pair of particle types; a wall-wall pair has a = gamma = 0 (frozen walls).
#include <cmath>
#include <cstdint>

#include "sdpd/core/pair_noise.hpp"
#include "sdpd/core/type_pair_table.hpp"
#include "sdpd/core/vec3.hpp"
#include "sdpd/interactions/pair_result.hpp"
#include "sdpd/particles/particle_store.hpp"

namespace sdpd {

struct DpdCoefficients {
  Real a = 0;      // conservative amplitude a_ij
  Real gamma = 0;  // friction gamma_ij
};

struct DpdParams {
  Real cutoff = 1;
  Real kT = 1;  // 0 switches the noise off
  Real dt = 0.04;
  bool gaussian = false;  // Gaussian variates (Box-Muller) instead of unit-variance uniform ones
  // a_ij, gamma_ij by type pair (TypeIds); set() keeps the table symmetric.
  TypePairTable<DpdCoefficients> pairs;

  void set(TypeId s, TypeId t, DpdCoefficients c) { pairs.set(s, t, c); }
  const DpdCoefficients& of(TypeId s, TypeId t) const { return pairs(s, t); }
};

// The per-pair formula, written once. Inputs are the pair's data; it does not touch the store.
struct DpdPair {
  // The coefficients of one type pair as the formula uses them.
  struct Coefficients {
    Real a = 0, gamma = 0;
    Real sigma = 0;  // sigma_ij dt^(-1/2) = sqrt(2 gamma_ij kT / dt)
  };

  Real invCutoff = 1, halfCutoff = 0.5;
  PairNoise noise;
  NoiseMode mode = NoiseMode::off;
  TypePairTable<Coefficients> coefficients;

  DpdPair(const DpdParams& p, const PairNoise& n) : invCutoff(1 / p.cutoff), halfCutoff(0.5 * p.cutoff), noise(n) {
    mode = p.kT <= 0 ? NoiseMode::off : (p.gaussian ? NoiseMode::gaussian : NoiseMode::uniform);
    coefficients = p.pairs.map([&p](const DpdCoefficients& c) {
      return Coefficients{c.a, c.gamma, std::sqrt(2 * c.gamma * p.kT / p.dt)};
    });
  }

  NoiseMode noiseMode() const { return mode; }
  const Coefficients& of(TypeId s, TypeId t) const { return coefficients(s, t); }

  // rij = r_i - r_j, r2 = |rij|^2 < r_c^2, vij = v_i - v_j. M must be noiseMode(). With Split, the result
  // also holds the conservative, dissipative and random terms.
  // Every term is the scalar magnitude (even under i <-> j) times rij, so (j, i) gives exactly -force.
  template <NoiseMode M, bool Split = false>
  [[gnu::always_inline]] PairResultOf<Split> eval(const Vec3& rij, Real r2, const Vec3& vij, const Coefficients& c,
                                                  std::uint64_t idi, std::uint64_t idj) const {
    const Real r = std::sqrt(r2);
    const Real invR = 1 / r;
    const Real w = 1 - r * invCutoff;
    const Real ev = dot(rij, vij) * invR;  // e_ij . v_ij
    const Real conservative = c.a * w, friction = c.gamma * (w * w) * ev;
    Real magnitude = conservative - friction, random = 0;
    if constexpr (M != NoiseMode::off) {
      random = c.sigma * w * theta<M>(idi, idj);
      magnitude += random;
    }
    PairResultOf<Split> out;
    out.force = rij * (magnitude * invR);
    out.virial = r * magnitude;
    // U = a r_c w^2/2, not from `conservative`: a second use of it would keep GCC from contracting
    // a w - friction into one fused multiply-add, and the forces would round otherwise than before.
    out.energy = halfCutoff * c.a * (w * w);
    if constexpr (Split) out.parts = {rij * (conservative * invR), rij * (-friction * invR), rij * (random * invR), {}};
    return out;
  }

  // eval in the run-time noise mode (tests and reference sums).
  PairResult operator()(const Vec3& rij, Real r2, const Vec3& vij, const Coefficients& c, std::uint64_t idi,
                        std::uint64_t idj) const {
    return withNoiseMode(mode,
                         [&](auto m) -> PairResult { return eval<decltype(m)::value>(rij, r2, vij, c, idi, idj); });
  }

  // theta_ij: zero mean, unit variance, the same for (i, j) and (j, i).
  template <NoiseMode M>
  [[gnu::always_inline]] Real theta(std::uint64_t idi, std::uint64_t idj) const {
    if constexpr (M == NoiseMode::gaussian) return noise.normals(idi, idj, 0)[0];
    return PairNoise::unitUniform(noise.words(idi, idj, 0)[0] & 0xffffu);
  }
  Real theta(std::uint64_t idi, std::uint64_t idj) const {
    return mode == NoiseMode::gaussian ? theta<NoiseMode::gaussian>(idi, idj) : theta<NoiseMode::uniform>(idi, idj);
  }
};

}  // namespace sdpd

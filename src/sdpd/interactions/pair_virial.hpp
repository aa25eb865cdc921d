#pragma once
// The per-particle pair virial tensors, split by force part, that a force pass fills when a step needs
// the stress (analysis/stress.hpp turns them into the stress tensor):
//   W_i^{(s)}_ab = 1/2 sum_j f^{(s)}_ij,a r_ij,b      s = conservative (SDPD: pressure), dissipative, random,
//                                                   elastic (a viscoelastic fluid's tau_p), bond
// with f_ij the force on i from j and r_ij = r_i - r_j (a: force component, b: separation component).
// A local-local pair gives half to each particle; a local-ghost pair gives half to the local one, and
// its mirror pair (visited from the owner of the ghost's source) gives the other half to that owner.
// So sum_i W_i over the local particles is the pair virial sum_pairs f_ij (x) r_ij of the system, and
// the sum over the particles of a bin is the virial of the bin; trace sum_i W_i is the scalar virial
// sum_pairs r_ij . f_ij that the force passes return.
// The tensor is kept whole (9 components): the SDPD viscous force a v_ij and random force A dW e_ij are
// not along r_ij, so W is not symmetric (docs/physics_notes.md, "Stress tensor").
#include <array>
#include <cstddef>
#include <vector>

#include "sdpd/core/vec3.hpp"

namespace sdpd {

// The parts of the stress: the four of a pair force (pair passes split their force into these; elastic:
// the conformation stress of a viscoelastic fluid) and the bonds of chains (forcefield/bonds.hpp), whose
// virial is the polymer stress of a solution.
enum class ForcePart : int { conservative = 0, dissipative = 1, random = 2, elastic = 3, bond = 4 };
inline constexpr int kForceParts = 5;
inline constexpr int kPairForceParts = 4;  // conservative, dissipative, random, elastic

// A 3x3 tensor T_ab stored row-major: T[3 a + b].
using Tensor3 = std::array<Real, 9>;

inline Tensor3& operator+=(Tensor3& t, const Tensor3& o) {
  for (std::size_t k = 0; k < 9; ++k) t[k] += o[k];
  return t;
}
inline Real trace(const Tensor3& t) { return t[0] + t[4] + t[8]; }

class PairVirial {
 public:
  static constexpr std::size_t kPerParticle = kForceParts * 9;  // W_i^{(s)}_ab at [45 i + 9 s + 3 a + b]

  // Zeroes the tensors of n local particles.
  void reset(std::size_t n) { w_.assign(n * kPerParticle, 0.0); }
  std::size_t particles() const { return w_.size() / kPerParticle; }
  Real* data() { return w_.data(); }
  // W_i of force part s.
  Tensor3 of(std::size_t i, ForcePart s) const {
    Tensor3 t;
    const Real* w = w_.data() + i * kPerParticle + 9 * static_cast<std::size_t>(s);
    for (std::size_t k = 0; k < 9; ++k) t[k] = w[k];
    return t;
  }

 private:
  std::vector<Real> w_;
};

}  // namespace sdpd

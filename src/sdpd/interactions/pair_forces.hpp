#pragma once
// Pieces of the pair driver (pair_driver.hpp) for force formulas: the j side of a batch of pair forces, the weight of a
// pair in the virial, and the per-particle virial tensors of the stress option (pair_virial.hpp). A
// local-local pair is visited once and adds +f to i and -f to j; a local-ghost pair is visited from the
// local side only, and its mirror pair (the other particle with the ghost of the first) from the other
// side, so a ghost receives nothing and each of the two visits carries half of the pair's virial.
#include <cstddef>
#include <cstdint>

#include "sdpd/interactions/pair_result.hpp"
#include "sdpd/interactions/pair_virial.hpp"
#include "sdpd/neighbour/cell_list.hpp"

namespace sdpd {

[[gnu::always_inline]] inline Real virialWeight(std::uint32_t j, std::size_t nLocal) { return j < nLocal ? 1.0 : 0.5; }

// f_j -= (fx, fy, fz)[k] for the local j = b.j[k] of the batch; f holds the force arrays per axis.
inline void subtractFromLocals(const PairBatch& b, const Real* fx, const Real* fy, const Real* fz, std::size_t nLocal,
                               Real* const f[3]) {
  Real* __restrict gx = f[0];
  Real* __restrict gy = f[1];
  Real* __restrict gz = f[2];
  for (std::size_t k = 0; k < b.n; ++k) {
    const std::uint32_t j = b.j[k];
    if (j >= nLocal) continue;
    gx[j] -= fx[k];
    gy[j] -= fy[k];
    gz[j] -= fz[k];
  }
}

// The force parts of a batch of pairs (stress option): f[s][a][k] is component a of part s of pair k.
struct PartBatch {
  alignas(64) Real f[kPairForceParts][3][PairBatch::kCapacity];
};

// Stores the parts of pair k.
[[gnu::always_inline]] inline void storeParts(PartBatch& b, std::size_t k, const PairForceParts& q) {
  b.f[0][0][k] = q.conservative.x;
  b.f[0][1][k] = q.conservative.y;
  b.f[0][2][k] = q.conservative.z;
  b.f[1][0][k] = q.dissipative.x;
  b.f[1][1][k] = q.dissipative.y;
  b.f[1][2][k] = q.dissipative.z;
  b.f[2][0][k] = q.random.x;
  b.f[2][1][k] = q.random.y;
  b.f[2][2][k] = q.random.z;
  b.f[3][0][k] = q.elastic.x;
  b.f[3][1][k] = q.elastic.y;
  b.f[3][2][k] = q.elastic.z;
}

// W_i^{(s)}_ab += 1/2 f^{(s)}_a r_b for every pair (i, j = b.j[k]) of the batch and each pair part s, and the
// same to W_j for a local j (pair_virial.hpp). i and the local j's are written only by the thread that visits
// the pair.
inline void addPairVirials(std::uint32_t i, const PairBatch& b, const PartBatch& parts, std::size_t nLocal,
                           PairVirial& virial) {
  constexpr std::size_t stride = PairVirial::kPerParticle;
  constexpr std::size_t n = 9 * kPairForceParts;  // the pair parts come first in W_i
  Real* __restrict w = virial.data();
  Real wi[n] = {};
  for (std::size_t k = 0; k < b.n; ++k) {
    const Real r[3] = {0.5 * b.dx[k], 0.5 * b.dy[k], 0.5 * b.dz[k]};
    Real t[n];
    for (int s = 0; s < kPairForceParts; ++s)
      for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 3; ++c) t[9 * s + 3 * a + c] = parts.f[s][a][k] * r[c];
    for (std::size_t q = 0; q < n; ++q) wi[q] += t[q];
    const std::uint32_t j = b.j[k];
    if (j >= nLocal) continue;
    Real* __restrict wj = w + j * stride;
    for (std::size_t q = 0; q < n; ++q) wj[q] += t[q];
  }
  Real* __restrict out = w + i * stride;
  for (std::size_t q = 0; q < n; ++q) out[q] += wi[q];
}

}  // namespace sdpd

#pragma once
// Morris, Fox & Zhu's no-slip walls (J Comput Phys 136, 214, 1997): a wall particle w in a pair with a
// fluid particle f carries the velocity of the fluid extrapolated through the wall plane,
// v_w - (d_w/d_f)(v_f - v_w), so the pair's relative velocity is beta (v_f - v_w) with
// beta = min(beta_max, 1 + d_w/d_f) (d_w, d_f: the distances of w and f to the plane). The SDPD viscous
// force (interactions/sdpd_passes.cpp) and the velocity gradient of a viscoelastic fluid
// (viscoelastic/velocity_gradient.cpp) both use it.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "sdpd/domain/wall_plane.hpp"
#include "sdpd/particles/particle_store.hpp"

namespace sdpd {

// beta for a fluid particle at x_f and a wall particle at x_w along the wall's axis; 1 for a particle of
// the wall on the fluid side of its plane (the first bead of a tethered chain: a particle in the fluid
// that moves with the wall, with nothing to extrapolate through).
inline Real morrisFactor(const WallPlane& wp, Real xf, Real xw) {
  if ((xw - wp.position) * wp.normalSign > 0) return 1;
  const Real df = std::abs(xf - wp.position), dw = std::abs(xw - wp.position);
  return df > 0 ? std::min(wp.betaMax, 1 + dw / df) : wp.betaMax;
}

// beta of the pair (i, j) of a store: 1 for two fluid particles, 0 for two wall particles (no pair),
// Morris's factor for a fluid and a wall particle.
struct PairWallFactor {
  const ParticleStore* p;
  const WallPlane* walls;

  [[gnu::always_inline]] Real operator()(std::uint32_t i, bool wallI, std::uint32_t j) const {
    const bool wallJ = p->isWall(j);
    if (wallI && wallJ) return 0;
    if (!wallI && !wallJ) return 1;
    const std::uint32_t w = wallI ? i : j, f = wallI ? j : i;
    const WallPlane& wp = walls[static_cast<std::size_t>(p->wall[w])];
    return morrisFactor(wp, p->r[wp.axis][f], p->r[wp.axis][w]);
  }
};

}  // namespace sdpd

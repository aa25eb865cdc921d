#pragma once
// Pressure and density of the wall particles from the fluid side (Adami, Hu & Adams, J Comput Phys
// 231, 7057 (2012), eq. 27), for every wall particle that has fluid neighbours:
//   P_w = [sum_f P_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf] / sum_f W_wf,   r_wf = r_w - r_f
//   d_w = sum_f d_f W_wf / sum_f W_wf
// g is the body acceleration of the fluid and a_w = 0 (walls move at constant velocity). The wall
// then pushes back with the pressure the fluid has next to it: a fluid at rest stays at rest whatever
// the kernel, wall thickness or background pressure (a wall's own summation density is truncated at
// its outer face and gave negative pressures there), and a hydrostatic column is held by the g term.
// The density is the fluid's interpolated (Shepard) density, not the EOS inverse of P_w, which the
// van der Waals EOS does not have uniquely; it enters 1/d_w of the pressure, viscous and random
// terms, so the fluctuation-dissipation balance of each pair is kept. Wall particles with no fluid
// within r_c keep their summation density and its pressure (they interact with no fluid).
// A per-particle field of the fluid can be extrapolated alike, q_w = sum_f q_f W_wf / sum_f W_wf: the
// conformation tensor of a viscoelastic fluid, so that the wall pushes back with the elastic stress the
// fluid has next to it as it does with the pressure (viscoelastic/conformation_parts.hpp).
#include <vector>

#include "sdpd/core/vec3.hpp"
#include "sdpd/domain/wall_plane.hpp"
#include "sdpd/kernels/kernel.hpp"

namespace sdpd {

class CellList;
class ParticleStore;

// A field of `components` (at most kMaxWallFieldComponents) values per particle, interleaved.
inline constexpr int kMaxWallFieldComponents = 6;
struct WallField {
  std::vector<Real>* values = nullptr;  // none: nullptr
  int components = 0;
};

// Overwrites number density and pressure (and the values of `field`) of the local wall particles near the
// fluid. Needs the number density, pressure (and `field`) of the fluid particles, ghosts included.
void extrapolateWallPressure(const Kernel& kernel, const std::vector<WallPlane>& walls, const Vec3& bodyAcceleration,
                             Real cutoff, const CellList& cells, ParticleStore& p, WallField field = {});

}  // namespace sdpd

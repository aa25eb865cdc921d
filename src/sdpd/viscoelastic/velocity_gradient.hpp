#pragma once
// The SPH velocity gradient kappa_ab = d v_a / d x_b of every local particle (Vazquez-Quesada, Ellero &
// Espanol, Phys Rev E 79, 056707, 2009; SPEC of the project, section 6):
//   plain      kappa_i = (1/d_i) sum_j F_ij v_ij r_ij^T
//   corrected  kappa_i = [sum_j F_ij v_ij r_ij^T] [sum_j F_ij r_ij r_ij^T]^-1
// with v_ij = v_i - v_j, r_ij = r_i - r_j and F_ij = -W'(r_ij)/r_ij >= 0. For a linear field v = A x
// the plain form gives A M_i with the lattice moment M_i = (1/d_i) sum_j F_ij r_ij r_ij^T (1 on average,
// but e.g. 0.992 for Wendland C2 at r_c = 3 Delta in 2D); the corrected form gives A exactly. The plain
// form is the adjoint of the elastic term of the SDPD momentum equation (exact energy pairing). Pairs
// with wall particles use the fluid's velocity extrapolated through the wall, v_ij -> beta v_ij, as the
// viscous force does (boundary/no_slip.hpp): a linear shear flow at a wall has its gradient there too.
// Wall particles get no gradient.
#include <vector>

#include "sdpd/config/enums.hpp"
#include "sdpd/core/tensor.hpp"
#include "sdpd/domain/wall_plane.hpp"
#include "sdpd/kernels/kernel.hpp"

namespace sdpd {

class CellList;
class ParticleStore;

// kappa of the first nLocal particles of p into `out`, from the velocities `velocity` (3 per particle,
// interleaved, locals and ghosts) and the number densities of p. dim: 2 or 3 (the inverse of the moment
// is in-plane in 2D).
void computeVelocityGradient(const Kernel& kernel, GradientForm form, int dim, const std::vector<WallPlane>& walls,
                             const CellList& cells, const ParticleStore& p, const Real* velocity,
                             std::vector<Mat3>& out);

// The inverse of a symmetric matrix over its first dim axes (zero elsewhere); the zero matrix if it is singular.
Mat3 inverseInPlane(const SymTensor3& m, int dim);

}  // namespace sdpd

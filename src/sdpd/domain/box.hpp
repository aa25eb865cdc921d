#pragma once
// The simulation box [lo, hi) in D = 2 or 3 dimensions, periodic along any subset of axes.
// Along a non-periodic axis the box encloses everything, walls included. A box sheared by
// Lees-Edwards boundary conditions (boundary/lees_edwards.hpp) has sliding images along y.
#include <array>

#include "sdpd/core/vec3.hpp"

namespace sdpd {

class ParticleStore;

// Lees-Edwards sliding images at one instant (Lees & Edwards, J Phys C 5, 1921 (1972)): shear along
// x, gradient along y. The periodic image of the box above it (across the upper y face) is displaced
// by +offset along x and moves with x velocity +velocity relative to the box; the image below by
// -offset and -velocity. Along x and z the images are plain periodic ones.
struct SlidingImages {
  bool enabled = false;
  Real offset = 0;    // delta(t) = gamma(t) L_y, wrapped into [0, L_x)
  Real velocity = 0;  // gamma_dot(t) L_y
};

struct Box {
  int dim = 3;
  Vec3 lo, hi;
  std::array<bool, 3> periodic{true, true, true};
  SlidingImages sliding;  // set for the time of the current positions (app/simulation.cpp)

  Real length(int a) const { return hi[a] - lo[a]; }
  Real volume() const {
    Real v = 1;
    for (int a = 0; a < dim; ++a) v *= length(a);
    return v;
  }
  // Maps a coordinate on periodic axis a into [lo, hi).
  Real wrap(int a, Real x) const {
    Real images;
    return wrap(a, x, images);
  }
  // The same, and the number of box lengths taken off: wrap(a, x) = x - images L_a.
  Real wrap(int a, Real x, Real& images) const;
};

// The streaming velocity that the sliding images impose at position r,
//   u(r) = gamma_dot(t) (y - y_mid) e_x,  gamma_dot(t) L_y = box.sliding.velocity,
// and zero without them: v - u(r) is the peculiar velocity of the kinetic temperature and of the
// kinetic stress. It is the velocity of the images, u(r + L_y e_y) = u(r) + gamma_dot L_y e_x.
inline Vec3 streamingVelocity(const Box& box, const Vec3& r) {
  if (!box.sliding.enabled) return {};
  const Real ly = box.length(1);
  return {box.sliding.velocity / ly * (r.y - (box.lo.y + 0.5 * ly)), 0, 0};
}

// Wraps local particles into the box along periodic axes; throws PhysicsError if a particle left the
// box along a non-periodic axis or is not finite. With sliding images a particle that leaves through
// a y face comes back through the other one as its image there: x -= n offset, v_x -= n velocity
// (n = +1 through the upper face, -1 through the lower). Each wrap adds the box lengths it took off
// to the particle's image count along that axis (ParticleStore::image), a crossing of a sheared y face
// included.
void wrapParticles(const Box& box, ParticleStore& p);

// The unwrapped position r_i + n_i L of local particle i (n_i its image counts), continuous in time:
// what a mean-squared displacement or the bond vectors of a chain across the faces need. With sliding
// images its x lacks the x displacements (offset) of the y crossings: use it along y and z there.
Vec3 unwrappedPosition(const Box& box, const ParticleStore& p, std::size_t i);

// Rebuilds ghost particles: periodic images of every particle within `width` of a periodic face,
// corners and edges included (images of images): appendPeriodicImages along each periodic axis, in
// the order of imageAxisOrder.
void buildPeriodicGhosts(const Box& box, Real width, ParticleStore& p);
// One axis of that: appends the images along periodic axis a of every particle so far (locals and
// the ghosts of earlier axes) within `width` of a face of the box, shifted by -+L_a.
void appendPeriodicImages(const Box& box, int a, Real width, ParticleStore& p);

// Puts ghost g, an image across the upper (side = +1) or lower (side = -1) y face of a sheared box,
// in place: x displaced by side * offset (wrapped into the box), v_x (and the named velocity fields) and
// the ghost's shear velocity (which ParticleStore::refreshGhosts adds to the source's v_x) by side * velocity.
void slideImage(const Box& box, std::size_t g, Real side, ParticleStore& p);

// The order in which the axes are imaged and wrapped: x, y, z, or with sliding images y, x, z, so
// that the x images of the y images (displaced along x) cover the x periodicity.
std::array<int, 3> imageAxisOrder(const Box& box);

}  // namespace sdpd

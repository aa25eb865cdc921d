#include "sdpd/domain/box.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "sdpd/core/error.hpp"
#include "sdpd/core/threads.hpp"
#include "sdpd/particles/particle_store.hpp"

namespace sdpd {

Real Box::wrap(int a, Real x, Real& images) const {
  const Real L = length(a);
  images = std::floor((x - lo[a]) / L);
  Real y = x - L * images;
  if (y >= hi[a]) {  // round-off at the upper face
    y -= L;
    images += 1;
  }
  if (y < lo[a]) y = lo[a];
  return y;
}

std::array<int, 3> imageAxisOrder(const Box& box) {
  if (box.sliding.enabled) return {1, 0, 2};
  return {0, 1, 2};
}

namespace {

// Wraps y across the faces of a sheared box: a particle that went n box lengths up re-enters as its
// image n boxes down, x -= n delta, v_x -= n gamma_dot L_y (x is wrapped after, by the x pass).
// Both count the crossing in the image count n_y.
void wrapSliding(const Box& box, std::size_t i, ParticleStore& p) {
  Real n;
  p.r[1][i] = box.wrap(1, p.r[1][i], n);
  p.r[0][i] -= n * box.sliding.offset;
  p.v[0][i] -= n * box.sliding.velocity;
  p.image[3 * i + 1] += static_cast<std::int32_t>(n);
}

// Wraps coordinate a of particle i into the box and adds the box lengths taken off to n_a.
void wrapPlain(const Box& box, int a, std::size_t i, ParticleStore& p) {
  Real n;
  p.r[a][i] = box.wrap(a, p.r[a][i], n);
  p.image[3 * i + static_cast<std::size_t>(a)] += static_cast<std::int32_t>(n);
}

// What a particle that left along the non-periodic axis a says, with what usually causes it.
std::string escapeMessage(const Box& box, const ParticleStore& p, std::size_t i, int a) {
  const char axis = "xyz"[a];
  const bool wall = p.isWall(i);
  const std::string cause =
      wall ? fmt::format(
                 "a wall particle moves with its wall, and a wall velocity along the non-periodic axis {} takes it "
                 "out: walls can move only along periodic axes",
                 axis)
           : "usually the time step is too large (reduce time.dt), the wall too thin or the velocity too high for the "
             "sound speed, so that the particle crossed a wall";
  const std::string who = wall ? fmt::format("wall particle {} (walls[{}])", p.id[i], p.wall[i])
                               : fmt::format("fluid particle {}", p.id[i]);
  return fmt::format("{} left the box along non-periodic axis {} ({} = {}, box [{}, {}]): {}", who, axis, axis,
                     p.r[a][i], box.lo[a], box.hi[a], cause);
}

}  // namespace

void slideImage(const Box& box, std::size_t g, Real side, ParticleStore& p) {
  p.r[0][g] = box.wrap(0, p.r[0][g] + side * box.sliding.offset);
  p.slideVelocity(g, side * box.sliding.velocity);
}

void wrapParticles(const Box& box, ParticleStore& p) {
  const std::size_t n = p.nLocal();
  for (const int a : imageAxisOrder(box)) {
    if (a >= box.dim) continue;
    const bool sliding = a == 1 && box.sliding.enabled;
    const auto& x = p.r[a];
    const auto& v = p.v[a];
    // On threads; the first particle in trouble (smallest index, whatever the thread count) is
    // reported after the loop, since an exception must not leave a parallel region.
    std::size_t bad = n;
#pragma omp parallel for schedule(static) reduction(min : bad) if (n >= kMinParallelParticles)
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(x[i]) || !std::isfinite(v[i]) ||
          (!box.periodic[a] && (x[i] < box.lo[a] || x[i] > box.hi[a]))) {
        bad = std::min(bad, i);
      } else if (box.periodic[a] && (x[i] < box.lo[a] || x[i] >= box.hi[a])) {
        if (sliding)
          wrapSliding(box, i, p);
        else
          wrapPlain(box, a, i, p);
      }
    }
    if (bad == n) continue;
    if (!std::isfinite(x[bad]) || !std::isfinite(v[bad]))
      throw PhysicsError(
          fmt::format("particle {} has a non-finite position or velocity ({})", p.id[bad], kNonFiniteHint));
    throw PhysicsError(escapeMessage(box, p, bad, a));
  }
}

Vec3 unwrappedPosition(const Box& box, const ParticleStore& p, std::size_t i) {
  Vec3 x = p.position(i);
  for (int a = 0; a < box.dim; ++a) x[a] += p.image[3 * i + static_cast<std::size_t>(a)] * box.length(a);
  return x;
}

void buildPeriodicGhosts(const Box& box, Real width, ParticleStore& p) {
  p.clearGhosts();
  for (const int a : imageAxisOrder(box))
    if (a < box.dim && box.periodic[a]) appendPeriodicImages(box, a, width, p);
}

void appendPeriodicImages(const Box& box, int a, Real width, ParticleStore& p) {
  // Images along axis a of every particle so far (locals and the ghosts of earlier axes, which
  // makes the edge and corner images).
  const Real L = box.length(a);
  std::vector<std::uint32_t> src;
  std::vector<Real> shift;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Real x = p.r[a][i];
    if (x < box.lo[a] + width) {
      src.push_back(static_cast<std::uint32_t>(i));
      shift.push_back(L);
    }
    if (x >= box.hi[a] - width) {
      src.push_back(static_cast<std::uint32_t>(i));
      shift.push_back(-L);
    }
  }
  const std::size_t first = p.size();
  p.addGhosts(src, shift, a);
  if (a == 1 && box.sliding.enabled)
    for (std::size_t k = 0; k < shift.size(); ++k) slideImage(box, first + k, shift[k] > 0 ? 1 : -1, p);
}

}  // namespace sdpd

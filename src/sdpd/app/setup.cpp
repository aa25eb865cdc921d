#include "sdpd/app/setup.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sdpd/config/registry.hpp"
#include "sdpd/core/pair_noise.hpp"
#include "sdpd/particles/lattice.hpp"
#include "sdpd/polymers/chain_builder.hpp"
#include "sdpd/viscoelastic/conformation_parts.hpp"

namespace sdpd {
namespace {

using Index3 = std::array<long, 3>;

// A block of lattice points with index ranges [lo_a, hi_a), whose global ids follow `firstId` in
// the order of the loops below (i fastest): the fluid region, or one wall.
struct LatticeBlock {
  Index3 lo{0, 0, 0}, hi{1, 1, 1};
  std::uint64_t firstId = 0;
  long extent(int a) const { return hi[a] - lo[a]; }
  std::uint64_t size() const { return static_cast<std::uint64_t>(extent(0) * extent(1) * extent(2)); }
  std::uint64_t id(long i, long j, long k) const {
    return firstId + static_cast<std::uint64_t>((i - lo[0]) + extent(0) * ((j - lo[1]) + extent(1) * (k - lo[2])));
  }
};

// Calls fn(point, id) for every point of `block` that subdomain d.rank() owns, in id order. Only the
// index ranges that can reach the subdomain (its bounds in lattice steps, two steps of margin for the
// hexagonal row shift and round-off) are visited; owner() decides each point.
template <class Fn>
void forOwnPoints(const Lattice& lat, const Decomposition& d, const LatticeBlock& block, Fn fn) {
  Index3 lo = block.lo, hi = block.hi;
  for (int a = 0; a < lat.dim; ++a) {
    if (d.dims()[a] == 1) continue;
    lo[a] = std::max(lo[a], static_cast<long>(std::floor(d.lo(a) / lat.step[a])) - 2);
    hi[a] = std::min(hi[a], static_cast<long>(std::ceil(d.hi(a) / lat.step[a])) + 2);
  }
  for (long k = lo[2]; k < hi[2]; ++k)
    for (long j = lo[1]; j < hi[1]; ++j)
      for (long i = lo[0]; i < hi[0]; ++i) {
        const Vec3 x = lat.point(i, j, k);
        if (d.ranks() == 1 || d.owner(x) == d.rank()) fn(x, block.id(i, j, k));
      }
}

// The initial velocity of fluid particle `id` of mass m before the Maxwell-Boltzmann correction:
// Gaussian components of variance kT/m from the counter-based generator keyed on the id.
Vec3 thermalVelocity(const CaseConfig& c, const PairNoise& gen, std::uint64_t id, Real m) {
  const auto z = gen.normals(id, id, 0);
  const Real s = std::sqrt(c.kT / m);
  Vec3 v;
  for (int a = 0; a < c.dim; ++a) v[a] = s * z[a];
  return v;
}

// A run of global ids [first, first + count) of particles of one mass that start with thermal velocities:
// the fluid, the beads of one [[polymers]] entry.
struct ThermalBlock {
  std::uint64_t first = 0, count = 0;
  Real mass = 0;
};

// The centre-of-mass velocity removed from the thermal velocities and the factor that rescales the
// temperature to kT exactly. Every rank computes them over all the thermal particles of the blocks, in
// id order, as LAMMPS's "velocity ... loop all" does: no particle is stored, and the sums, in the order of
// the serial construction, are the same bits on every rank.
struct ThermalCorrection {
  Vec3 drift;
  Real scale = 1;
};

template <class Fn>
void forThermal(const std::vector<ThermalBlock>& blocks, Fn fn) {
  for (const ThermalBlock& b : blocks)
    for (std::uint64_t id = b.first; id < b.first + b.count; ++id) fn(id, b.mass);
}

ThermalCorrection thermalCorrection(const CaseConfig& c, const PairNoise& gen, const std::vector<ThermalBlock>& blocks) {
  Vec3 mom;
  Real mtot = 0;
  long n = 0;
  forThermal(blocks, [&](std::uint64_t id, Real m) {
    mom += thermalVelocity(c, gen, id, m) * m;
    mtot += m;
    ++n;
  });
  ThermalCorrection t;
  if (n == 0) return t;
  for (int a = 0; a < c.dim; ++a) t.drift[a] = mom[a] / mtot;
  Real twoKe = 0;
  forThermal(blocks, [&](std::uint64_t id, Real m) {
    Vec3 v = thermalVelocity(c, gen, id, m);
    for (int a = 0; a < c.dim; ++a) v[a] -= t.drift[a];
    twoKe += m * dot(v, v);
  });
  t.scale = n > 1 && twoKe > 0 ? std::sqrt(c.kT * c.dim * static_cast<Real>(n - 1) / twoKe) : 1;
  return t;
}

// The initial velocities of the local fluid particles and beads (the particles of `blocks`).
void setInitialVelocities(const CaseConfig& c, const std::vector<ThermalBlock>& blocks, ParticleStore& p) {
  const std::size_t n = p.nLocal();
  if (c.velocityInit == VelocityInit::Uniform || c.velocityInit == VelocityInit::TaylorGreen) {
    const Real k = 2 * std::numbers::pi / c.box[0];
    for (std::size_t i = 0; i < n; ++i) {
      if (p.isWall(i)) continue;
      Vec3 v = c.velocityValue;
      if (c.velocityInit == VelocityInit::TaylorGreen) {
        // u = -U cos(kx) sin(ky), v = U sin(kx) cos(ky)   (Taylor & Green 1937)
        const Real x = p.r[0][i], y = p.r[1][i];
        v = {-c.amplitude * std::cos(k * x) * std::sin(k * y), c.amplitude * std::sin(k * x) * std::cos(k * y), 0};
      }
      for (int a = 0; a < 3; ++a) p.v[a][i] = v[a];
    }
  } else if (c.velocityInit == VelocityInit::MaxwellBoltzmann) {
    // Thermal velocities, less the centre-of-mass velocity, rescaled to the temperature kT exactly.
    const PairNoise gen(c.seed ^ 0x5eed5eed5eedULL, ~0ULL);
    const ThermalCorrection t = thermalCorrection(c, gen, blocks);
    for (std::size_t i = 0; i < n; ++i) {
      if (p.isWall(i)) continue;
      const Vec3 v = thermalVelocity(c, gen, p.id[i], p.mass[i]);
      for (int a = 0; a < c.dim; ++a) p.v[a][i] = (v[a] - t.drift[a]) * t.scale;
    }
  }
}

}  // namespace

Box initialBox(const CaseConfig& c) {
  Box b;
  b.dim = c.dim;
  b.periodic = c.periodic;
  for (int a = 0; a < 3; ++a) {
    b.lo[a] = 0;
    b.hi[a] = a < c.dim ? c.box[a] : 1;
    if (a >= c.dim || c.periodic[a]) continue;
    // Walls sit outside the fluid region; a margin of one cutoff lets particles touch them.
    b.lo[a] -= c.cutoff;
    b.hi[a] += c.cutoff;
    for (const auto& w : c.walls)
      if (w.axis == a) (w.high ? b.hi[a] : b.lo[a]) += (w.high ? 1 : -1) * (w.thickness > 0 ? w.thickness : c.cutoff);
  }
  if (c.leesEdwards.enabled) b.sliding = slidingImages(c.leesEdwards.shear, b, 0);
  return b;
}

InitialState buildInitialState(const CaseConfig& c, const Decomposition& d) {
  InitialState s;
  s.box = initialBox(c);
  const Lattice lat(c.dim, c.lattice, c.spacing, c.box);
  const Real m = c.isDpd() ? c.dpd.mass : c.density * lat.cellVolume();
  ParticleStore& p = s.particles;
  p.types = registry::particleTypes(c);
  const TypeId fluidType = p.types.id("fluid"), wallType = p.types.id("wall");
  const LatticeBlock fluid{{0, 0, 0}, lat.count, 0};
  // Beads placed on the lattice take the places of fluid particles: the fluid's ids close up behind them.
  const PlacedChains chains = c.polymers.empty() ? PlacedChains{} : placeChains(c);
  const std::vector<std::uint64_t>& taken = chains.sites;
  std::vector<ThermalBlock> thermal;
  if (c.fill) {
    forOwnPoints(lat, d, fluid, [&](const Vec3& x, std::uint64_t id) {
      const auto before = std::lower_bound(taken.begin(), taken.end(), id);
      if (before == taken.end() || *before != id)
        p.addLocal(x, {}, m, id - static_cast<std::uint64_t>(before - taken.begin()), fluidType);
    });
    thermal.push_back({0, fluid.size() - taken.size(), m});
  }
  std::uint64_t nextId = thermal.empty() ? 0 : thermal.back().count;
  for (const auto& w : c.walls) {
    const long layers = lat.wallLayers(w.axis, w.thickness > 0 ? w.thickness : c.cutoff);
    LatticeBlock wall{{0, 0, 0}, lat.count, nextId};
    wall.lo[w.axis] = w.high ? lat.count[w.axis] : -layers;
    wall.hi[w.axis] = w.high ? lat.count[w.axis] + layers : 0;
    const auto index = static_cast<std::int32_t>(s.walls.size());
    forOwnPoints(lat, d, wall,
                 [&](const Vec3& x, std::uint64_t id) { p.addLocal(x, w.velocity, m, id, wallType, index); });
    nextId += wall.size();
    s.walls.push_back({w.axis, w.high ? c.box[w.axis] : 0.0, w.high ? -1.0 : 1.0, w.velocity, w.betaMax});
  }
  for (const ChainBlock& b : addChains(c, chains, d, s.box, m, nextId, p))
    thermal.push_back({b.firstId, b.beads, b.mass});
  setInitialVelocities(c, thermal, p);
  if (c.leesEdwards.enabled && c.leesEdwards.initialProfile) {
    // The streaming profile u_x = gamma_dot(0) (y - y_mid) on top (as LAMMPS's velocity ramp).
    for (std::size_t i = 0; i < p.nLocal(); ++i) p.v[0][i] += streamingVelocity(s.box, p.position(i)).x;
  }
  addConformationFields(p, c);
  return s;
}

InitialState buildInitialState(const CaseConfig& c) {
  return buildInitialState(c, Decomposition(initialBox(c), 1, 0, c.cutoff));
}

}  // namespace sdpd

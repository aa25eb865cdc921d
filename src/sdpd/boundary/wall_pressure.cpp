#include "sdpd/boundary/wall_pressure.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "sdpd/neighbour/cell_list.hpp"
#include "sdpd/particles/particle_store.hpp"

namespace sdpd {
namespace {

// The fluid-side sums of a wall particle: sum W, sum P W, sum d W, sum rho r_wf W and sum q W of a field.
struct WallSums {
  Real w = 0, pw = 0, dw = 0;
  Vec3 rhoRw;
  std::array<Real, kMaxWallFieldComponents> qw{};
  void add(Real wk, Real pf, Real df, Real rhof, const Vec3& rwf, const Real* q, int comps) {
    w += wk;
    pw += pf * wk;
    dw += df * wk;
    rhoRw += rwf * (rhof * wk);
    for (int k = 0; k < comps; ++k) qw[static_cast<std::size_t>(k)] += q[k] * wk;
  }
  void add(const WallSums& o) {
    w += o.w;
    pw += o.pw;
    dw += o.dw;
    rhoRw += o.rhoRw;
    for (std::size_t k = 0; k < qw.size(); ++k) qw[k] += o.qw[k];
  }
};

// Every fluid-wall pair adds to the sums of its wall particle when that one is local (a ghost wall
// gets its sums on its owner, from the mirror pair). Only particles within `reach` of a wall plane can be
// in such a pair (a wall particle lies beyond its plane, or up to reach - r_c before it: the first bead of a
// tethered chain; a fluid particle lies before the plane, or past it if it entered the wall): the others
// are skipped before their pairs are gathered.
template <class K>
struct WallSumsVisitor {
  struct Accumulator {
    std::uint32_t i;
    bool wall;
    WallSums sums;
  };
  K kernel;
  const ParticleStore& p;
  const std::vector<WallPlane>& walls;
  Real cutoff;
  Real reach;      // cutoff + how far the wall particles reach onto the fluid side of their planes
  WallSums* sums;  // per local particle
  WallField field;

  // How far particle i lies on the fluid side of plane w (negative beyond it).
  Real inside(const WallPlane& w, std::uint32_t i) const { return (p.r[w.axis][i] - w.position) * w.normalSign; }
  bool skip(std::uint32_t i) const {
    if (p.isWall(i)) return -inside(walls[static_cast<std::size_t>(p.wall[i])], i) >= cutoff;
    return std::all_of(walls.begin(), walls.end(), [&](const WallPlane& w) { return inside(w, i) >= reach; });
  }
  Accumulator begin(std::uint32_t i) const { return {i, p.isWall(i), {}}; }
  void pairs(Accumulator& acc, const PairBatch& b) const {
    const std::uint32_t i = acc.i;
    for (std::size_t k = 0; k < b.n; ++k) {
      const std::uint32_t j = b.j[k];
      const bool wallJ = p.isWall(j);
      if (acc.wall == wallJ) continue;  // fluid-fluid or wall-wall
      const Real w = kernel.w(std::sqrt(b.r2[k]));
      const Vec3 rij{b.dx[k], b.dy[k], b.dz[k]};
      if (acc.wall)
        acc.sums.add(w, p.pressure[j], p.numberDensity[j], p.density(j), rij, valuesOf(j), field.components);
      else if (j < p.nLocal())
        sums[j].add(w, p.pressure[i], p.numberDensity[i], p.density(i), Vec3{} - rij, valuesOf(i), field.components);
    }
  }
  Real end(std::uint32_t i, const Accumulator& acc) const {
    if (acc.wall) sums[i].add(acc.sums);
    return 0;
  }
  const Real* valuesOf(std::uint32_t f) const {
    return field.values ? field.values->data() + static_cast<std::size_t>(field.components) * f : nullptr;
  }
};

}  // namespace

void extrapolateWallPressure(const Kernel& kernel, const std::vector<WallPlane>& walls, const Vec3& bodyAcceleration,
                             Real cutoff, const CellList& cells, ParticleStore& p, WallField field) {
  std::vector<WallSums> sums(p.nLocal());
  // A wall particle on the fluid side of its plane (the first bead of a tethered chain) has fluid neighbours
  // up to a cutoff beyond it: the fluid particles that far from the planes visit their pairs too.
  Real reach = cutoff;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.isWall(i)) {
      const WallPlane& w = walls[static_cast<std::size_t>(p.wall[i])];
      reach = std::max(reach, cutoff + (p.r[w.axis][i] - w.position) * w.normalSign);
    }
  std::visit(
      [&](const auto& k) {
        cells.visitPairs(WallSumsVisitor<std::decay_t<decltype(k)>>{k, p, walls, cutoff, reach, sums.data(), field});
      },
      kernel);
  for (std::size_t i = 0; i < p.nLocal(); ++i) {
    const WallSums& s = sums[i];
    if (!p.isWall(i) || s.w <= 0) continue;
    p.pressure[i] = (s.pw + dot(bodyAcceleration, s.rhoRw)) / s.w;
    p.numberDensity[i] = s.dw / s.w;
    for (int k = 0; k < field.components; ++k)
      (*field.values)[static_cast<std::size_t>(field.components) * i + static_cast<std::size_t>(k)] =
          s.qw[static_cast<std::size_t>(k)] / s.w;
  }
}

}  // namespace sdpd

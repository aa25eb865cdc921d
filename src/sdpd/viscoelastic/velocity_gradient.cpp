#include "sdpd/viscoelastic/velocity_gradient.hpp"

#include <array>
#include <cmath>
#include <type_traits>

#include "sdpd/boundary/no_slip.hpp"
#include "sdpd/core/threads.hpp"
#include "sdpd/interactions/pair_driver.hpp"
#include "sdpd/neighbour/cell_list.hpp"
#include "sdpd/particles/particle_store.hpp"

namespace sdpd {
namespace {

// F_ij v_ij r_ij^T (9 components) and, for the corrected form, F_ij r_ij r_ij^T (6 more) as a pair
// formula; both are the same seen from j (v_ji r_ji^T = v_ij r_ij^T, and beta is symmetric). With
// walls, v_ij of a fluid-wall pair is beta v_ij.
template <class K, bool Corrected, bool Walls>
struct VelocityGradientFormula {
  static constexpr bool kForce = false, kNoise = false;
  static constexpr std::size_t kComponents = Corrected ? 15 : 9;
  static constexpr Share kShare = Share::symmetric;
  struct Particle {
    std::uint32_t i;
    bool wall;
    Vec3 v;
  };
  struct Result {
    std::array<Real, kComponents> components;
  };

  K kernel;
  const Real* v;  // 3 per particle
  PairWallFactor beta;

  NoiseMode noiseMode() const { return NoiseMode::off; }
  Particle load(std::uint32_t i) const {
    return {i, Walls && beta.p->isWall(i), {v[3 * i], v[3 * i + 1], v[3 * i + 2]}};
  }
  template <NoiseMode, bool>
  [[gnu::always_inline]] Result eval(const Particle& a, std::uint32_t j, const Vec3& rij, Real r2) const {
    Real F = kernel.f(std::sqrt(r2));
    if constexpr (Walls) F *= beta(a.i, a.wall, j);
    const Vec3 fv = Vec3{a.v.x - v[3 * j], a.v.y - v[3 * j + 1], a.v.z - v[3 * j + 2]} * F;
    Result out;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) out.components[static_cast<std::size_t>(3 * r + c)] = fv[r] * rij[c];
    if constexpr (Corrected) {
      const Vec3 fr = rij * kernel.f(std::sqrt(r2));  // the moment of the positions, without beta
      out.components[9] = fr.x * rij.x, out.components[10] = fr.y * rij.y, out.components[11] = fr.z * rij.z;
      out.components[12] = fr.x * rij.y, out.components[13] = fr.x * rij.z, out.components[14] = fr.y * rij.z;
    }
    return out;
  }
};

}  // namespace

Mat3 inverseInPlane(const SymTensor3& m, int dim) {
  Mat3 inv;
  if (dim == 2) {
    const Real det = m(0, 0) * m(1, 1) - m(0, 1) * m(0, 1);
    if (!(std::abs(det) > 0)) return inv;
    inv(0, 0) = m(1, 1) / det, inv(1, 1) = m(0, 0) / det;
    inv(0, 1) = inv(1, 0) = -m(0, 1) / det;
    return inv;
  }
  const Mat3 a = toMat3(m);
  // The adjugate over the determinant.
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      const int r1 = (c + 1) % 3, r2 = (c + 2) % 3, c1 = (r + 1) % 3, c2 = (r + 2) % 3;
      inv(r, c) = a(r1, c1) * a(r2, c2) - a(r1, c2) * a(r2, c1);
    }
  const Real det = a(0, 0) * inv(0, 0) + a(0, 1) * inv(1, 0) + a(0, 2) * inv(2, 0);
  if (!(std::abs(det) > 0)) return Mat3{};
  for (Real& x : inv.m) x /= det;
  return inv;
}

void computeVelocityGradient(const Kernel& kernel, GradientForm form, int dim, const std::vector<WallPlane>& walls,
                             const CellList& cells, const ParticleStore& p, const Real* velocity,
                             std::vector<Mat3>& out) {
  const std::size_t nl = p.nLocal();
  out.assign(nl, Mat3{});
  std::visit(
      [&](const auto& k) {
        withFlags(
            [&](auto corrected, auto withWalls) {
              constexpr bool C = decltype(corrected)::value;
              using F = VelocityGradientFormula<std::decay_t<decltype(k)>, C, decltype(withWalls)::value>;
              constexpr std::size_t K = F::kComponents;
              std::vector<Real> sums(K * nl, 0.0);
              PairTargets targets;
              targets.nLocal = nl;
              targets.components = sums.data();
              runPairPass(cells, F{k, velocity, {&p, walls.data()}}, targets);
#pragma omp parallel for schedule(static) if (nl >= kMinParallelParticles)
              for (std::size_t i = 0; i < nl; ++i) {
                if (p.isWall(i)) continue;
                Mat3 g;
                std::copy(sums.begin() + static_cast<std::ptrdiff_t>(K * i),
                          sums.begin() + static_cast<std::ptrdiff_t>(K * i + 9), g.m.begin());
                if constexpr (C) {
                  SymTensor3 m;
                  std::copy(sums.begin() + static_cast<std::ptrdiff_t>(K * i + 9),
                            sums.begin() + static_cast<std::ptrdiff_t>(K * i + 15), m.s.begin());
                  out[i] = g * inverseInPlane(m, dim);
                } else {
                  out[i] = g * (1 / p.numberDensity[i]);
                }
              }
            },
            form == GradientForm::Corrected, !walls.empty());
      },
      kernel);
}

}  // namespace sdpd

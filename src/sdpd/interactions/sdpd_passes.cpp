#include "sdpd/interactions/sdpd_passes.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>

#include "sdpd/boundary/no_slip.hpp"
#include "sdpd/core/error.hpp"
#include "sdpd/interactions/pair_driver.hpp"
#include "sdpd/neighbour/cell_list.hpp"
#include "sdpd/particles/particle_store.hpp"

namespace sdpd {
namespace {

// The number density d_i = W(0) + sum_j W(r_ij) as a pair formula: one component, shared alike by j.
template <class K>
struct NumberDensityFormula {
  static constexpr bool kForce = false, kNoise = false;
  static constexpr std::size_t kComponents = 1;
  static constexpr Share kShare = Share::symmetric;
  struct Particle {};
  struct Result {
    std::array<Real, 1> components;
  };

  K kernel;

  NoiseMode noiseMode() const { return NoiseMode::off; }
  Particle load(std::uint32_t) const { return {}; }
  template <NoiseMode, bool>
  [[gnu::always_inline]] Result eval(const Particle&, std::uint32_t, const Vec3&, Real r2) const {
    return {{kernel.w(std::sqrt(r2))}};
  }
};

// P/d^2 of particle k from a field of P/d^2 per particle: one value (scalar P) or six (PressureTensor).
template <class P>
[[gnu::always_inline]] inline P pressureAt(const Real* pOverD2, std::size_t k) {
  if constexpr (std::is_same_v<P, Real>)
    return pOverD2[k];
  else
    return P::at(pOverD2 + P::kComponents * k);
}

// The SDPD pair force (sdpd_pair.hpp) as a pair formula. Without walls (Walls = false) every beta is 1
// and the pair loop has no branch; with walls, fluid-wall pairs get Morris's factor and wall-wall pairs
// no force. P: Real (scalar pressure) or PressureTensor; with a tensor Pi = P 1 - tau_p, the stress split
// puts (P_i/d_i^2 + P_j/d_j^2) F r_ij into the conservative part and the rest into the elastic part.
template <class K, bool Walls, class P>
struct SdpdForceFormula {
  static constexpr bool kForce = true, kNoise = true;
  static constexpr std::size_t kComponents = 0;
  struct Particle {
    std::uint32_t i;
    bool wall;
    Vec3 v;
    Real invD;
    P pOverD2;
    std::uint64_t id;
  };

  SdpdPair<K> pair;
  const ParticleStore* p;  // types, wall indices and positions (walls only)
  const Real* invD;        // 1/d per particle (locals and ghosts)
  const Real* pOverD2;     // P/d^2 per particle, as pressureAt<P> reads it
  const Real* scalarPOverD2;  // P/d^2 of the scalar pressure (the isotropic part of a tensor)
  const WallPlane* walls;
  const Real *vx, *vy, *vz;
  const std::uint64_t* id;

  SdpdForceFormula(const SdpdPair<K>& sdpd, const ParticleStore& store, const Real* inverseDensity,
                   const Real* pressureOverD2, const Real* scalarPressureOverD2, const WallPlane* wallPlanes)
      : pair(sdpd),
        p(&store),
        invD(inverseDensity),
        pOverD2(pressureOverD2),
        scalarPOverD2(scalarPressureOverD2),
        walls(wallPlanes),
        vx(store.v[0].data()),
        vy(store.v[1].data()),
        vz(store.v[2].data()),
        id(store.id.data()) {}

  NoiseMode noiseMode() const { return pair.noiseMode(); }
  Particle load(std::uint32_t i) const {
    return {i, isWall(i), {vx[i], vy[i], vz[i]}, invD[i], pressureAt<P>(pOverD2, i), id[i]};
  }
  template <NoiseMode M, bool Split>
  [[gnu::always_inline]] PairResultOf<Split> eval(const Particle& a, std::uint32_t j, const Vec3& rij, Real r2) const {
    const Real bt = beta(a, j);
    const Vec3 vij = Vec3{a.v.x - vx[j], a.v.y - vy[j], a.v.z - vz[j]} * bt;
    PairResultOf<Split> res = pair.template eval<M, Split>(rij, r2, vij, a.invD, invD[j], a.pOverD2,
                                                           pressureAt<P>(pOverD2, j), a.id, id[j], bt);
    if constexpr (Split && std::is_same_v<P, PressureTensor>) {
      const Vec3 isotropic = pressureForce(rij, scalarPOverD2[a.i], scalarPOverD2[j], pair.kernel.f(std::sqrt(r2)));
      res.parts.elastic = res.parts.conservative - isotropic;
      res.parts.conservative = isotropic;
    }
    if constexpr (Walls) {  // a wall-wall pair (beta = 0) adds nothing
      const bool keep = bt > 0;
      res.force = keep ? res.force : Vec3{};
      res.virial = keep ? res.virial : 0.0;
      if constexpr (Split) {
        const Real k = keep ? 1.0 : 0.0;
        res.parts = {res.parts.conservative * k, res.parts.dissipative * k, res.parts.random * k, res.parts.elastic * k};
      }
    }
    return res;
  }

 private:
  bool isWall(std::uint32_t k) const { return Walls && p->isWall(k); }
  // beta of pair (i, j) (boundary/no_slip.hpp), 0 for a wall-wall pair.
  [[gnu::always_inline]] Real beta(const Particle& a, std::uint32_t j) const {
    if constexpr (!Walls)
      return 1;
    else
      return PairWallFactor{p, walls}(a.i, a.wall, j);
  }
};

// The scratch field `name` of the store with `components` values per particle (created on first use),
// sized for locals and ghosts.
Real* scratchField(ParticleStore& p, const std::string& name, int components = 1) {
  std::vector<Real>* f = p.field(name);
  return (f ? *f : p.addField(name, components, FieldPolicy::Scratch)).data();
}

// The field "pressure_tensor" of the store, checked.
const Real* pressureTensorField(ParticleStore& p) {
  const std::vector<Real>* f = p.field(kPressureTensorField);
  if (!f || p.fieldInfo(kPressureTensorField)->components != PressureTensor::kComponents)
    throw Error(std::string("computeSdpdForces with SdpdPressure::tensor needs the per-particle field \"") +
                kPressureTensorField + "\" with 6 components (xx, yy, zz, xy, xz, yz)");
  return f->data();
}

// 1/d and P/d^2 of every particle, locals and ghosts, into scratch fields of the store, so that their
// memory is reused every step; returns the P/d^2 field.
Real* scalarPressureOverD2(ParticleStore& p, Real* invD) {
  const std::size_t n = p.size();
  Real* out = scratchField(p, "sdpd_pressure_over_d2");
#pragma omp parallel for schedule(static) if (n >= kMinParallelParticles)
  for (std::size_t i = 0; i < n; ++i) {
    invD[i] = 1 / p.numberDensity[i];
    out[i] = p.pressure[i] * invD[i] * invD[i];
  }
  return out;
}

// Pi/d^2 of every particle likewise (invD as scalarPressureOverD2 left it).
Real* tensorPressureOverD2(ParticleStore& p, const Real* invD) {
  const std::size_t n = p.size();
  const Real* pi = pressureTensorField(p);
  Real* out = scratchField(p, "sdpd_pressure_tensor_over_d2", PressureTensor::kComponents);
  constexpr std::size_t c = PressureTensor::kComponents;
#pragma omp parallel for schedule(static) if (n >= kMinParallelParticles)
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t q = 0; q < c; ++q) out[c * i + q] = pi[c * i + q] * invD[i] * invD[i];
  return out;
}

}  // namespace

void computeNumberDensity(const Kernel& kernel, const CellList& cells, ParticleStore& p) {
  std::visit(
      [&](const auto& k) {
        const std::size_t nl = p.nLocal();
        std::fill(p.numberDensity.begin(), p.numberDensity.begin() + static_cast<std::ptrdiff_t>(nl), k.w(0));
        PairTargets targets;
        targets.nLocal = nl;
        targets.components = p.numberDensity.data();
        runPairPass(cells, NumberDensityFormula<std::decay_t<decltype(k)>>{k}, targets);
      },
      kernel);
}

Real computeSdpdForces(const Kernel& kernel, const SdpdPairParams& params, const PairNoise& noise,
                       const std::vector<WallPlane>& walls, const CellList& cells, ParticleStore& p, PairVirial* virial,
                       SdpdPressure pressure) {
  const std::size_t nl = p.nLocal();
  for (int a = 0; a < 3; ++a) std::fill(p.f[a].begin(), p.f[a].begin() + static_cast<std::ptrdiff_t>(nl), 0.0);
  if (virial) virial->reset(nl);
  Real* invD = scratchField(p, "sdpd_inverse_density");
  const Real* scalar = scalarPressureOverD2(p, invD);
  const Real* pOverD2 = pressure == SdpdPressure::scalar ? scalar : tensorPressureOverD2(p, invD);
  const PairTargets targets = PairTargets::forces(p, virial);
  return std::visit(
      [&](const auto& k) {
        using K = std::decay_t<decltype(k)>;
        return withFlags(
            [&](auto withWalls, auto tensor) {
              using P = std::conditional_t<decltype(tensor)::value, PressureTensor, Real>;
              const SdpdForceFormula<K, decltype(withWalls)::value, P> formula(SdpdPair<K>(k, params, noise), p, invD,
                                                                               pOverD2, scalar, walls.data());
              return runPairPass(cells, formula, targets).virial;
            },
            !walls.empty(), pressure == SdpdPressure::tensor);
      },
      kernel);
}

}  // namespace sdpd

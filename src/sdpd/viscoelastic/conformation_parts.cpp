#include "sdpd/viscoelastic/conformation_parts.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "sdpd/config/registry.hpp"
#include "sdpd/core/error.hpp"
#include "sdpd/core/pair_noise.hpp"
#include "sdpd/core/threads.hpp"
#include "sdpd/engine/system.hpp"
#include "sdpd/interactions/pressure_tensor.hpp"
#include "sdpd/interactions/sdpd_passes.hpp"
#include "sdpd/viscoelastic/conformation.hpp"
#include "sdpd/viscoelastic/velocity_gradient.hpp"

namespace sdpd {
namespace {

constexpr const char* kConformationBaseField = "conformation_base";  // c_n + dC~_n + dt R_n/2 (scratch)
constexpr std::uint64_t kNoiseStream = 0x5a17c0ffee0ddULL;           // the conformation noise's own key

SymTensor3 tensorAt(const std::vector<Real>& f, std::size_t i) {
  SymTensor3 t;
  std::copy(f.begin() + static_cast<std::ptrdiff_t>(6 * i), f.begin() + static_cast<std::ptrdiff_t>(6 * i + 6),
            t.s.begin());
  return t;
}
void store(std::vector<Real>& f, std::size_t i, const SymTensor3& t) {
  std::copy(t.s.begin(), t.s.end(), f.begin() + static_cast<std::ptrdiff_t>(6 * i));
}
Mat3 matrixAt(const std::vector<Real>& f, std::size_t i) {
  Mat3 m;
  std::copy(f.begin() + static_cast<std::ptrdiff_t>(9 * i), f.begin() + static_cast<std::ptrdiff_t>(9 * i + 9),
            m.m.begin());
  return m;
}

std::vector<Real>& fieldOf(ParticleStore& p, const char* name, int components, FieldPolicy policy) {
  std::vector<Real>* f = p.field(name);
  return f ? *f : p.addField(name, components, policy);
}

// dC~ of particle `id` at `step`: (N_p tau)^(-1/2) (dW L^T + L dW^T), dW_ab = sqrt(dt) xi_ab over the first
// dim axes, xi standard normal from the counter-based generator (keyed on seed, step and id: the same
// with any number of threads or ranks).
SymTensor3 noiseIncrement(const PairNoise& gen, std::uint64_t id, const Mat3& L, int dim, Real sqrtDt, Real scale) {
  Mat3 dW;
  for (int a = 0; a < dim; ++a) {
    const auto xi = gen.normals(id, id, static_cast<std::uint32_t>(a));
    for (int b = 0; b < dim; ++b) dW(a, b) = sqrtDt * xi[static_cast<std::size_t>(b)];
  }
  return wishartIncrement(L, dW, scale);
}

// The message of a conformation tensor that is not positive-definite.
[[noreturn]] void lostPositiveDefiniteness(const ParticleStore& p, std::size_t i, const SymTensor3& c, long step,
                                           const System& s, const ViscoelasticParameters& v) {
  const std::string more =
      v.noise ? fmt::format(", or raise the dumbbells per particle N_p = {:.4g} (viscoelastic.polymer_viscosity or "
                            "the lattice spacing; the Wishart noise of few dumbbells leaves the positive-definite "
                            "tensors)",
                            v.dumbbells)
              : " (at a high Weissenberg number the explicit scheme needs a smaller dt/tau)";
  throw PhysicsError(fmt::format(
      "the conformation tensor of particle {} at ({:.6g}, {:.6g}, {:.6g}) is no longer positive-definite at step {}: "
      "c = [xx {:.6g}, yy {:.6g}, zz {:.6g}, xy {:.6g}, xz {:.6g}, yz {:.6g}], det c = {:.4g}; reduce time.dt "
      "(dt/tau = {:.4g}){}",
      p.id[i], p.r[0][i], p.r[1][i], p.r[2][i], step, c.s[0], c.s[1], c.s[2], c.s[3], c.s[4], c.s[5], determinant(c),
      s.dt / v.tau, more));
}

// The first local particle (in store order) whose c is not positive-definite, or nLocal.
std::size_t firstIndefinite(const ParticleStore& p, const std::vector<Real>& c, int dim) {
  const std::size_t n = p.nLocal();
  std::size_t first = n;
#pragma omp parallel for schedule(static) reduction(min : first) if (n >= kMinParallelParticles)
  for (std::size_t i = 0; i < n; ++i) {
    Mat3 L;
    if (!p.isWall(i) && !cholesky(tensorAt(c, i), dim, L)) first = std::min(first, i);
  }
  return first;
}

// Pre-force: c~ = c_n + dt R_n + dC~_n, the base c_n + dC~_n + dt R_n/2 of the corrector, and v~.
class ConformationPredictor final : public StepHook {
 public:
  explicit ConformationPredictor(const CaseConfig& c)
      : params_(ViscoelasticParameters::of(c)), seed_(c.seed ^ kNoiseStream), dim_(c.dim) {}
  std::string_view name() const override { return "conformation"; }
  void apply(System& s) override {
    ParticleStore& p = s.particles;
    std::vector<Real>& c = *p.field(kConformationField);
    const std::vector<Real>& rate = *p.field(kConformationRateField);
    std::vector<Real>& base = fieldOf(p, kConformationBaseField, 6, FieldPolicy::Scratch);
    std::vector<Real>& vp = *p.field(kPredictedVelocityField);
    const PairNoise gen(seed_, static_cast<std::uint64_t>(s.step + 1));
    const Real dt = s.dt, sqrtDt = std::sqrt(dt);
    const Real scale = params_.noise ? 1 / std::sqrt(params_.dumbbells * params_.tau) : 0;
    const std::size_t n = p.nLocal();
    std::size_t bad = n;
#pragma omp parallel for schedule(static) reduction(min : bad) if (n >= kMinParallelParticles)
    for (std::size_t i = 0; i < n; ++i) {
      const Real kick = p.isWall(i) ? 0 : 0.5 * dt / p.mass[i];  // wall particles keep their wall's velocity
      for (int a = 0; a < 3; ++a) vp[3 * i + static_cast<std::size_t>(a)] = p.v[a][i] + kick * p.f[a][i];
      if (p.isWall(i)) continue;
      const SymTensor3 cn = tensorAt(c, i), rn = tensorAt(rate, i);
      SymTensor3 b = cn + rn * (0.5 * dt);
      if (params_.noise) {
        Mat3 L;
        if (!cholesky(cn, dim_, L)) {
          bad = std::min(bad, i);
          continue;
        }
        b += noiseIncrement(gen, p.id[i], L, dim_, sqrtDt, scale);
      }
      store(base, i, b);
      store(c, i, b + rn * (0.5 * dt));
    }
    if (bad < n) lostPositiveDefiniteness(p, bad, tensorAt(c, bad), s.step, s, params_);
  }

 private:
  ViscoelasticParameters params_;
  std::uint64_t seed_;
  int dim_;
};

// Post-force: c_{n+1} = base + dt R~/2, then R_{n+1} = R(c_{n+1}, kappa_{n+1}).
class ConformationCorrector final : public StepHook {
 public:
  explicit ConformationCorrector(const CaseConfig& c) : params_(ViscoelasticParameters::of(c)), dim_(c.dim) {}
  std::string_view name() const override { return "conformation"; }
  void apply(System& s) override {
    ParticleStore& p = s.particles;
    std::vector<Real>& c = *p.field(kConformationField);
    std::vector<Real>& rate = *p.field(kConformationRateField);
    const std::vector<Real>& base = *p.field(kConformationBaseField);
    const std::vector<Real>& kappa = *p.field(kVelocityGradientField);
    const Real dt = s.dt;
    const std::size_t n = p.nLocal();
#pragma omp parallel for schedule(static) if (n >= kMinParallelParticles)
    for (std::size_t i = 0; i < n; ++i) {
      if (p.isWall(i)) continue;
      const SymTensor3 next = tensorAt(base, i) + tensorAt(rate, i) * (0.5 * dt);
      store(c, i, next);
      store(rate, i, upperConvectedRate(next, matrixAt(kappa, i), params_.tau));
    }
    const std::size_t bad = firstIndefinite(p, c, dim_);
    if (bad < n) lostPositiveDefiniteness(p, bad, tensorAt(c, bad), s.step, s, params_);
  }

 private:
  ViscoelasticParameters params_;
  int dim_;
};

}  // namespace

void addConformationFields(ParticleStore& p, const CaseConfig& c) {
  if (!c.viscoelastic.enabled) return;
  std::vector<Real>& conf = p.addField(kConformationField, 6, FieldPolicy::Persistent);
  p.addField(kConformationRateField, 6, FieldPolicy::Persistent);
  std::vector<Real>& vp = p.addField(kPredictedVelocityField, 3, FieldPolicy::Scratch);
  p.markVelocity(kPredictedVelocityField);  // Lees-Edwards images move with their image
  const SymTensor3 initial{c.viscoelastic.initialConformation};
  for (std::size_t i = 0; i < p.size(); ++i) {
    store(conf, i, p.isWall(i) ? SymTensor3::identity() : initial);
    for (int a = 0; a < 3; ++a) vp[3 * i + static_cast<std::size_t>(a)] = p.v[a][i];
  }
}

bool ElasticStress::usedBy(const CaseConfig& c) { return c.viscoelastic.enabled && !c.isDpd(); }

ElasticStress::ElasticStress(const InteractionSetup& s)
    : kernel_(registry::makeKernel(s.config.kernel, s.config.dim, s.config.cutoff)),
      form_(s.config.viscoelastic.gradient),
      params_(ViscoelasticParameters::of(s.config)),
      dim_(s.config.dim),
      cutoff_(s.config.cutoff) {}

std::vector<std::string> ElasticStress::writes() const {
  return {kVelocityGradientField, kConformationRateField, kPressureTensorField};
}

PairSums ElasticStress::compute(const ForceContext& ctx) {
  ParticleStore& p = ctx.particles;
  computeVelocityGradient(kernel_, form_, dim_, ctx.walls, ctx.cells, p, p.field(kPredictedVelocityField)->data(),
                          kappa_);
  std::vector<Real>& kappa = fieldOf(p, kVelocityGradientField, 9, FieldPolicy::Scratch);
  std::vector<Real>& pi = fieldOf(p, kPressureTensorField, PressureTensor::kComponents, FieldPolicy::Scratch);
  const std::vector<Real>& c = *p.field(kConformationField);
  std::vector<Real>& rate = *p.field(kConformationRateField);
  const std::size_t n = p.nLocal();
#pragma omp parallel for schedule(static) if (n >= kMinParallelParticles)
  for (std::size_t i = 0; i < n; ++i) {
    std::copy(kappa_[i].m.begin(), kappa_[i].m.end(), kappa.begin() + static_cast<std::ptrdiff_t>(9 * i));
    // Wall particles carry the conformation of the fluid next to them (boundary/wall_pressure.hpp).
    const SymTensor3 ci = tensorAt(c, i);
    if (!p.isWall(i)) store(rate, i, upperConvectedRate(ci, kappa_[i], params_.tau));
    store(pi, i, SymTensor3::identity() * p.pressure[i] - elasticStress(ci, params_.particleModulus, p.numberDensity[i]));
  }
  return {};
}

void addConformationHooks(VelocityVerlet& integrator, const CaseConfig& c) {
  if (!c.viscoelastic.enabled) return;
  integrator.addHook(VelocityVerlet::HookPoint::PreForce, std::make_unique<ConformationPredictor>(c));
  integrator.addHook(VelocityVerlet::HookPoint::PostForce, std::make_unique<ConformationCorrector>(c));
}

}  // namespace sdpd

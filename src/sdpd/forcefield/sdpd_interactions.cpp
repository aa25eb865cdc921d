#include "sdpd/forcefield/sdpd_interactions.hpp"

#include "sdpd/config/case_config.hpp"
#include "sdpd/config/registry.hpp"
#include "sdpd/core/pair_noise.hpp"
#include "sdpd/core/threads.hpp"
#include "sdpd/particles/particle_store.hpp"

namespace sdpd {

bool SdpdDensity::usedBy(const CaseConfig& c) { return !c.isDpd(); }

SdpdDensity::SdpdDensity(const InteractionSetup& s)
    : kernel_(registry::makeKernel(s.config.kernel, s.config.dim, s.config.cutoff)),
      eos_(registry::makeEos(s.config.eos, s.config.density)),
      cutoff_(s.config.cutoff) {}

PairSums SdpdDensity::compute(const ForceContext& c) {
  ParticleStore& p = c.particles;
  computeNumberDensity(kernel_, c.cells, p);
  const std::size_t n = p.nLocal();
#pragma omp parallel for schedule(static) if (n >= kMinParallelParticles)
  for (std::size_t i = 0; i < n; ++i) p.pressure[i] = pressure(eos_, p.density(i));
  return {};
}

bool SdpdForce::usedBy(const CaseConfig& c) { return !c.isDpd(); }

SdpdForce::SdpdForce(const InteractionSetup& s)
    : kernel_(registry::makeKernel(s.config.kernel, s.config.dim, s.config.cutoff)),
      pressure_(s.config.viscoelastic.enabled ? SdpdPressure::tensor : SdpdPressure::scalar),
      seed_(s.config.seed),
      cutoff_(s.config.cutoff) {
  const CaseConfig& c = s.config;
  const ViscousCoefficients ab = ViscousCoefficients::of(c.dim, c.shearViscosity, c.bulkViscosity);
  params_ = {c.dim, ab.a, ab.b, c.kT, s.dt, c.noiseVariates == NoiseVariates::Gaussian};
}

std::vector<std::string> SdpdForce::reads() const {
  std::vector<std::string> r = {"v0", "v1", "v2", "number_density", "pressure"};
  if (pressure_ == SdpdPressure::tensor) r.emplace_back(kPressureTensorField);
  return r;
}

PairSums SdpdForce::compute(const ForceContext& c) {
  const PairNoise noise(seed_, static_cast<std::uint64_t>(c.step));
  return {computeSdpdForces(kernel_, params_, noise, c.walls, c.cells, c.particles, c.pairVirials, pressure_), 0};
}

}  // namespace sdpd

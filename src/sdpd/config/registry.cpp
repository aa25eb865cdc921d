#include "sdpd/config/registry.hpp"

#include <stdexcept>

namespace sdpd::registry {

ParticleTypes particleTypes(const CaseConfig& c) {
  ParticleTypes t({"fluid", "wall"});
  for (const PolymerConfig& pc : c.polymers) t.add(pc.type);
  return t;
}
std::vector<std::string> particleTypeNames(const CaseConfig& c) { return particleTypes(c).names(); }

Kernel makeKernel(KernelType type, int dim, Real cutoff) {
  switch (type) {
    case KernelType::Lucy:
      return Kernel{LucyKernel(dim, cutoff)};
    case KernelType::Quintic:
      return Kernel{QuinticKernel(dim, cutoff)};
    case KernelType::WendlandC2:
      return Kernel{WendlandC2Kernel(dim, cutoff)};
    case KernelType::WendlandC4:
      return Kernel{WendlandC4Kernel(dim, cutoff)};
  }
  throw std::logic_error("registry::makeKernel: a kernel type without a kernel");
}

Eos makeEos(const EosConfig& e, Real rho0) {
  switch (e.type) {
    case EosType::Ideal:
      return Eos{IdealEos{e.soundSpeed}};
    case EosType::Linear:
      return Eos{LinearEos{e.soundSpeed, rho0, e.backgroundPressure}};
    case EosType::Tait:
      return Eos{TaitEos{e.soundSpeed, rho0, e.gamma, e.backgroundPressure}};
    case EosType::VanDerWaals:
      return Eos{VanDerWaalsEos{e.vdwA, e.vdwB, e.vdwTemperature}};
  }
  throw std::logic_error("registry::makeEos: an equation-of-state type without an equation of state");
}

DpdParams makeDpdParams(const CaseConfig& c) {
  if (!c.isDpd() || !c.dt) throw std::logic_error("registry::makeDpdParams: not a DPD case with a time step");
  DpdParams p;
  p.cutoff = c.cutoff;
  p.kT = c.kT;
  p.dt = *c.dt;
  p.gaussian = c.noiseVariates == NoiseVariates::Gaussian;
  const ParticleTypes types = particleTypes(c);
  p.pairs = TypePairTable<DpdCoefficients>(types.size(), {c.dpd.a, c.dpd.gamma});
  for (const DpdPairConfig& pc : c.dpd.pairs)
    p.set(static_cast<TypeId>(pc.types[0]), static_cast<TypeId>(pc.types[1]), {pc.a, pc.gamma});
  const TypeId wall = types.id("wall");
  p.set(wall, wall, {});  // wall particles are frozen: no wall-wall force
  return p;
}

}  // namespace sdpd::registry

#include "sdpd/forcefield/langevin.hpp"

#include <fmt/format.h>

#include <cmath>

#include "sdpd/config/interaction_kind.hpp"
#include "sdpd/config/registry.hpp"
#include "sdpd/core/threads.hpp"
#include "sdpd/particles/particle_store.hpp"

namespace sdpd {
namespace {

using P = LangevinParams;
using namespace schema;

// The bead types of [[polymers]], or the fluid if there are none.
std::vector<int> defaultTypes(const CaseConfig& c) {
  const ParticleTypes t = registry::particleTypes(c);
  std::vector<int> types;
  for (const PolymerConfig& pc : c.polymers) {
    const int id = t.id(pc.type);
    if (std::find(types.begin(), types.end(), id) == types.end()) types.push_back(id);
  }
  if (types.empty()) types.push_back(t.id("fluid"));
  return types;
}

void validate(const P& p, const CaseConfig& c, const TableCtx& t) {
  for (int type : p.types)
    if (type == registry::particleTypes(c).id("wall")) t.failKey("types", "types that move: wall particles are frozen");
  if (!c.dt) t.failKey("gamma", "a case with a fixed time step (time.dt): the noise amplitude depends on it");
}

std::unique_ptr<Interaction> make(const InteractionSetup& s, const P& p) { return std::make_unique<Langevin>(s, p); }

}  // namespace

const InteractionKind& Langevin::kind() {
  static const InteractionKindOf<P> k(
      "langevin",
      {"Langevin thermostat",
       "F_i = -gamma m_i v_i + sqrt(2 gamma m_i kT/dt) xi_i on every particle of the listed types (xi_i standard "
       "normal): beads in an implicit solvent. It does not conserve momentum: chains under it follow Rouse "
       "dynamics (free draining), the reference that SDPD's hydrodynamics (Zimm) is compared with.",
       ""},
      {key<P>("types", &P::types, TypeList{})
           .def(defaultTypes, "the bead types of [[polymers]] (`[\"fluid\"]` without polymers)")
           .doc("the particle types it acts on"),
       key<P>("gamma", &P::gamma, Number{})
           .required([](const CaseConfig&) { return "a number > 0 (a rate: the velocity relaxes as exp(-gamma t))"; })
           .check(positive())
           .unit("1/T")
           .doc("friction rate gamma; D = kT/(m gamma)"),
       key<P>("kT", &P::kT, Number{})
           .def([](const CaseConfig& c) { return c.kT; }, "the case's kT (`fluid.kT`, DPD: `dpd.kT`)")
           .check(nonNegative())
           .unit("M L^2/T^2")
           .doc("temperature of the bath")},
      make, validate);
  return k;
}

Langevin::Langevin(const InteractionSetup& s, const LangevinParams& p)
    : acts_(registry::particleTypes(s.config).size(), false),
      gamma_(p.gamma),
      noise_(std::sqrt(2 * p.gamma * p.kT / s.dt)),
      seed_(s.config.seed ^ 0x1a2b3c4d5e6fULL),
      dim_(s.config.dim) {
  for (int t : p.types) acts_[static_cast<std::size_t>(t)] = true;
}

PairSums Langevin::compute(const ForceContext& c) {
  ParticleStore& p = c.particles;
  const PairNoise gen(seed_, static_cast<std::uint64_t>(c.step));
  const std::size_t n = p.nLocal();
#pragma omp parallel for schedule(static) if (n >= kMinParallelParticles)
  for (std::size_t i = 0; i < n; ++i) {
    if (!acts_[p.type[i]]) continue;
    const auto xi = gen.normals(p.id[i], p.id[i], 0);
    const Real m = p.mass[i], amplitude = noise_ * std::sqrt(m);
    for (int a = 0; a < dim_; ++a) p.f[a][i] += -gamma_ * m * p.v[a][i] + amplitude * xi[static_cast<std::size_t>(a)];
  }
  return {};
}

}  // namespace sdpd

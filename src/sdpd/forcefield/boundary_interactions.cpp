#include "sdpd/forcefield/boundary_interactions.hpp"

#include "sdpd/boundary/body_force.hpp"
#include "sdpd/boundary/wall_pressure.hpp"
#include "sdpd/config/case_config.hpp"
#include "sdpd/config/registry.hpp"
#include "sdpd/viscoelastic/conformation_parts.hpp"

namespace sdpd {

bool WallPressure::usedBy(const CaseConfig& c) { return !c.isDpd() && !c.walls.empty(); }

WallPressure::WallPressure(const InteractionSetup& s)
    : kernel_(registry::makeKernel(s.config.kernel, s.config.dim, s.config.cutoff)),
      bodyAcceleration_(s.config.bodyForce),
      cutoff_(s.config.cutoff),
      conformation_(s.config.viscoelastic.enabled) {}

std::vector<std::string> WallPressure::reads() const {
  std::vector<std::string> r = {"mass", "number_density", "pressure"};
  if (conformation_) r.emplace_back(kConformationField);
  return r;
}

std::vector<std::string> WallPressure::writes() const {
  std::vector<std::string> w = {"number_density", "pressure"};
  if (conformation_) w.emplace_back(kConformationField);
  return w;
}

PairSums WallPressure::compute(const ForceContext& c) {
  const WallField field{conformation_ ? c.particles.field(kConformationField) : nullptr, conformation_ ? 6 : 0};
  extrapolateWallPressure(kernel_, c.walls, bodyAcceleration_, cutoff_, c.cells, c.particles, field);
  return {};
}

// Applied also when g = 0 (f + 0 = f), as before the force field had parts.
bool BodyForce::usedBy(const CaseConfig& /*c*/) { return true; }

BodyForce::BodyForce(const InteractionSetup& s) : g_(s.config.bodyForce) {}

PairSums BodyForce::compute(const ForceContext& c) {
  applyBodyForce(c.particles, g_);
  return {};
}

}  // namespace sdpd

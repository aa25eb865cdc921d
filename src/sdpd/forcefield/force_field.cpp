#include "sdpd/forcefield/force_field.hpp"

#include <algorithm>

#include "sdpd/engine/system.hpp"

namespace sdpd {
namespace {

void addUnique(std::vector<std::string>& to, const std::vector<std::string>& names) {
  for (const std::string& n : names)
    if (std::find(to.begin(), to.end(), n) == to.end()) to.push_back(n);
}

// f = 0 and, on a stress step, W = 0 for the local particles: the interactions of the force stage add.
void zeroForces(System& s, bool stress) {
  ParticleStore& p = s.particles;
  const auto n = static_cast<std::ptrdiff_t>(p.nLocal());
  for (auto& f : p.f) std::fill(f.begin(), f.begin() + n, 0.0);
  if (stress) s.pairVirials.reset(p.nLocal());
}

}  // namespace

const char* phaseName(Stage s) {
  switch (s) {
    case Stage::Density:
      return "density";
    case Stage::WallPressure:
      return "wall_pressure";
    case Stage::Elastic:
      return "elastic_stress";
    case Stage::Force:
      return "forces";
  }
  return "?";
}

ForceField::ForceField(std::vector<std::unique_ptr<Interaction>> interactions)
    : interactions_(std::move(interactions)) {
  for (Stage stage : kStages) {
    StagePlan plan{stage, {}, {}};
    for (const auto& i : interactions_) {
      if (i->stage() != stage) continue;
      plan.members.push_back(i.get());
      addUnique(plan.reads, i->reads());
    }
    if (!plan.members.empty()) stages_.push_back(std::move(plan));
  }
}

Real ForceField::cutoff() const {
  Real c = 0;
  for (const auto& i : interactions_) c = std::max(c, i->cutoff());
  return c;
}

Real ForceField::reach() const {
  Real r = cutoff();
  for (const auto& i : interactions_) r = std::max(r, i->reach());
  return r;
}

void ForceField::initialize(System& s) {
  for (const auto& i : interactions_) i->initialize(s.particles, s.comm);
}

void ForceField::compute(System& s, bool stress) {
  ParticleStore& p = s.particles;
  s.hasPairVirials = stress;
  s.buildNeighbours();
  s.ghostCount += static_cast<double>(p.nGhost());
  s.evaluations += 1;
  const ForceContext context{p, s.cells, s.walls, s.step, stress ? &s.pairVirials : nullptr};
  PairSums sums;
  for (const StagePlan& plan : stages_) {
    auto t = s.timer.time(phaseName(plan.stage));
    if (!plan.reads.empty()) s.ghosts.refresh(s.comm, FieldSet::of(plan.reads), p);
    if (plan.stage == Stage::Force) zeroForces(s, stress);
    for (Interaction* i : plan.members) sums += i->compute(context);
  }
  s.virial = sums.virial;
  s.potentialEnergy = sums.energy;
  s.bytesSent += static_cast<double>(s.ghosts.takeBytesSent());
}

}  // namespace sdpd

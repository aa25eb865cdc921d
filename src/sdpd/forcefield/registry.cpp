#include "sdpd/forcefield/registry.hpp"

#include "sdpd/config/interaction_kind.hpp"
#include "sdpd/forcefield/bonds.hpp"
#include "sdpd/forcefield/boundary_interactions.hpp"
#include "sdpd/forcefield/dpd_interaction.hpp"
#include "sdpd/forcefield/langevin.hpp"
#include "sdpd/forcefield/lennard_jones.hpp"
#include "sdpd/forcefield/sdpd_interactions.hpp"
#include "sdpd/viscoelastic/conformation_parts.hpp"

namespace sdpd {
namespace {

// A kind of interaction of the model: builds it for a case that uses it (I::usedBy), else nothing.
using Maker = std::unique_ptr<Interaction> (*)(const InteractionSetup&);

template <class I>
std::unique_ptr<Interaction> make(const InteractionSetup& s) {
  return I::usedBy(s.config) ? std::make_unique<I>(s) : nullptr;
}

// In list order within a stage: the body force is added after the pair forces of the model, then the
// bonds, the [[interactions]] entries after them.
constexpr Maker kKinds[] = {
    make<SdpdDensity>, make<WallPressure>, make<ElasticStress>, make<SdpdForce>, make<DpdForce>, make<BodyForce>, make<Bonds>,
};

}  // namespace

// The kinds of [[interactions]] entries (config/interaction_kind.hpp), each with its keys.
const std::vector<const InteractionKind*>& interactionKinds() {
  static const std::vector<const InteractionKind*> kinds = {
      &LennardJones::kind(),
      &Langevin::kind(),
  };
  return kinds;
}

ForceField makeForceField(const CaseConfig& c, Real dt) {
  const InteractionSetup setup{c, dt};
  std::vector<std::unique_ptr<Interaction>> list;
  for (Maker m : kKinds)
    if (auto i = m(setup)) list.push_back(std::move(i));
  for (const InteractionConfig& e : c.interactions) list.push_back(interactionKind(e.type).make(setup, *e.params));
  return ForceField(std::move(list));
}

}  // namespace sdpd

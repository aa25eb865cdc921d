#include "sdpd/observers/registry.hpp"

#include <memory>

#include "sdpd/config/case_config.hpp"
#include "sdpd/observers/checkpoint_writer.hpp"
#include "sdpd/observers/conformation_log.hpp"
#include "sdpd/observers/green_kubo_observer.hpp"
#include "sdpd/observers/particle_outputs.hpp"
#include "sdpd/observers/polymer_observer.hpp"
#include "sdpd/observers/profile_observer.hpp"
#include "sdpd/observers/progress_line.hpp"
#include "sdpd/observers/thermo_log.hpp"

namespace sdpd {

void addObservers(ObserverList& list, const CaseConfig& c, Real dt) {
  list.add(std::make_unique<ThermoLog>(c));
  if (c.viscoelastic.enabled) list.add(std::make_unique<ConformationLog>(c));
  if (c.snapshotEvery > 0) list.add(std::make_unique<VtkSnapshots>(c));
  ProfileSampler* profile = nullptr;
  if (c.profile.enabled) profile = &static_cast<ProfileSampler&>(list.add(std::make_unique<ProfileSampler>(c)));
  if (c.greenKubo.enabled) {
    auto& sampler = static_cast<GreenKuboSampler&>(list.add(std::make_unique<GreenKuboSampler>(c, dt)));
    list.add(std::make_unique<GreenKuboWriter>(c, sampler));
  }
  if (profile) list.add(std::make_unique<ProfileWriter>(c, *profile));
  if (c.polymerOutput.enabled) list.add(std::make_unique<PolymerObserver>(c, dt));
  if (c.trajectoryEvery > 0) list.add(std::make_unique<Trajectory>(c));
  list.add(std::make_unique<CheckpointWriter>(c, list));
  list.add(std::make_unique<ProgressLine>());
}

}  // namespace sdpd

#pragma once
// The cases of the equivalence harness: one per interaction of the engine (forcefield/registry.cpp),
// with noise on where the interaction has any. A new interaction is listed here and gets the harness:
// threads 1 vs 2, reordering in cell order and restart (tests/unit/interaction_harness_test.cpp), and
// ranks 1, 2 and 4 (tests/mpi/interaction_harness_test.cpp).
#include <string>
#include <vector>

namespace sdpd {

struct InteractionCase {
  std::string name;  // the interactions it exercises, for the test name
  std::string file;  // in tests/cases/
  std::vector<std::string> overrides;
  // What makes it at least 4096 particles, the size from which the pair loop runs on threads.
  std::vector<std::string> threaded;
};

inline const std::vector<InteractionCase>& interactionCases() {
  static const std::vector<InteractionCase> cases = {
      {"sdpd_density_and_force", "noisy_3d.toml", {}, {"system.box=[1.6,1.6,1.6]"}},
      {"sdpd_wall_pressure_and_body_force", "noisy_channel_2d.toml", {}, {"system.box=[6.4,3.2]"}},
      {"dpd_force",
       "sheared_dpd_3d.toml",
       {},
       {"system.box=[11.093780389610156,11.093780389610156,11.093780389610156]"}},
      {"lennard_jones",
       "wca_fluid_3d.toml",
       {"system.box=[6.563429036687327,6.563429036687327,6.563429036687327]", "interactions.0.cutoff=2.5",
        "interactions.0.shift=force"},
       {"system.box=[17.502477431166206,17.502477431166206,17.502477431166206]"}},
      {"bonds_and_langevin", "polymers/kremer_grest_3d.toml", {}, {"system.box=[20.0,20.0,20.0]", "polymers.0.chains=256"}},
      {"chains_in_sdpd_solvent", "polymers/sdpd_solvent_3d.toml", {"system.box=[8.0,8.0,8.0]"}, {"system.box=[16.0,16.0,16.0]"}},
      {"tethered_chains", "polymers/tethered_2d.toml", {}, {"system.box=[96.0,48.0]", "polymers.0.chains=16"}},
      {"fluctuating_viscoelastic_sheared",
       "viscoelastic/equilibrium_2d.toml",
       {"system.box=[12.0,12.0]", "lees_edwards.shear_rate=0.05"},
       {"system.box=[64.0,64.0]", "lees_edwards.shear_rate=0.05"}},
      // Sheared from rest (no streaming profile at t = 0): the flow develops from the sliding faces, so the
      // forces are those of a real flow (in homogeneous shear they vanish to round-off, which no two
      // decompositions sum alike).
      {"oldroyd_b_sheared",
       "viscoelastic/startup_shear_3d.toml",
       {"system.box=[8.0,8.0,8.0]", "lees_edwards.initial_profile=false"},
       {"system.box=[16.0,16.0,16.0]", "lees_edwards.initial_profile=false"}},
  };
  return cases;
}

}  // namespace sdpd

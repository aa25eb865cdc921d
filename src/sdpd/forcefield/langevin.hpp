#pragma once
// A Langevin thermostat on the particles of chosen types, listed in the case as an [[interactions]] entry
// with type = "langevin" (as LAMMPS's fix langevin): the local friction and noise of a particle in an
// implicit solvent,
//   F_i = -gamma m_i v_i + sqrt(2 gamma m_i kT / dt) xi_i,
// xi_i standard normal per component, drawn from the counter-based generator keyed on (seed, step, id),
// so the trajectory does not depend on the threads, the ranks or the order of the particles. gamma is a
// rate (1/T): the velocity relaxes as exp(-gamma t), the particle diffuses with D = kT/(m gamma). It does
// not conserve momentum (its friction is not pairwise): chains under it show Rouse, not Zimm, dynamics.
#include <vector>

#include "sdpd/core/pair_noise.hpp"
#include "sdpd/forcefield/interaction.hpp"

namespace sdpd {

class InteractionKind;

// The keys of an entry.
struct LangevinParams {
  std::vector<int> types;  // TypeIds
  Real gamma{}, kT{};
  bool operator==(const LangevinParams&) const = default;
};

class Langevin final : public Interaction {
 public:
  static const InteractionKind& kind();
  Langevin(const InteractionSetup& s, const LangevinParams& p);
  std::string_view name() const override { return "langevin"; }
  Stage stage() const override { return Stage::Force; }
  std::vector<std::string> reads() const override { return {}; }
  std::vector<std::string> writes() const override { return {"f0", "f1", "f2"}; }
  Real cutoff() const override { return 0; }
  PairSums compute(const ForceContext& c) override;

 private:
  std::vector<bool> acts_;  // by TypeId
  Real gamma_, noise_;      // gamma and sqrt(2 gamma kT / dt)
  std::uint64_t seed_;
  int dim_;
};

}  // namespace sdpd

#pragma once
// Smoothed Dissipative Particle Dynamics (Español & Revenga, Phys Rev E 67, 026705 (2003)) as two
// interactions: the summation density with the equation of state, then the pair forces
// (interactions/sdpd_passes.hpp).
#include "sdpd/forcefield/interaction.hpp"
#include "sdpd/interactions/eos.hpp"
#include "sdpd/interactions/sdpd_pair.hpp"
#include "sdpd/interactions/sdpd_passes.hpp"
#include "sdpd/kernels/kernel.hpp"

namespace sdpd {

// d_i = sum_j W(r_ij) (j = i included), then P_i = P(m_i d_i) of the equation of state, for the locals.
class SdpdDensity final : public Interaction {
 public:
  static constexpr const char* kName = "sdpd_density";
  static bool usedBy(const CaseConfig& c);
  explicit SdpdDensity(const InteractionSetup& s);
  std::string_view name() const override { return kName; }
  Stage stage() const override { return Stage::Density; }
  std::vector<std::string> reads() const override { return {}; }  // positions only
  std::vector<std::string> writes() const override { return {"number_density", "pressure"}; }
  Real cutoff() const override { return cutoff_; }
  PairSums compute(const ForceContext& c) override;

 private:
  Kernel kernel_;
  Eos eos_;
  Real cutoff_;
};

// The SDPD pair forces: conservative (pressure), viscous and random, with Morris's no-slip factor for
// fluid-wall pairs. 1/d and P/d^2 of the ghosts follow from their number density and pressure (or, in a
// viscoelastic fluid, the pressure tensor).
class SdpdForce final : public Interaction {
 public:
  static constexpr const char* kName = "sdpd_force";
  static bool usedBy(const CaseConfig& c);
  explicit SdpdForce(const InteractionSetup& s);
  std::string_view name() const override { return kName; }
  Stage stage() const override { return Stage::Force; }
  std::vector<std::string> reads() const override;
  std::vector<std::string> writes() const override { return {"f0", "f1", "f2"}; }
  Real cutoff() const override { return cutoff_; }
  PairSums compute(const ForceContext& c) override;

 private:
  Kernel kernel_;
  SdpdPairParams params_;
  SdpdPressure pressure_;  // tensor: a viscoelastic fluid's P 1 - tau_p (the elastic stress stage)
  std::uint64_t seed_;
  Real cutoff_;
};

}  // namespace sdpd

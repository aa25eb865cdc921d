#pragma once
// The boundary terms of the force field: the wall pressure from the fluid side
// (boundary/wall_pressure.hpp) and the uniform body force (boundary/body_force.hpp).
#include "sdpd/forcefield/interaction.hpp"
#include "sdpd/kernels/kernel.hpp"

namespace sdpd {

// Number density and pressure of the wall particles near the fluid, extrapolated from the fluid
// (Adami, Hu & Adams, J Comput Phys 231, 7057 (2012)); SDPD with walls. In a viscoelastic fluid also
// the conformation tensor, whose elastic stress the wall particles then carry.
class WallPressure final : public Interaction {
 public:
  static constexpr const char* kName = "wall_pressure";
  static bool usedBy(const CaseConfig& c);
  explicit WallPressure(const InteractionSetup& s);
  std::string_view name() const override { return kName; }
  Stage stage() const override { return Stage::WallPressure; }
  std::vector<std::string> reads() const override;
  std::vector<std::string> writes() const override;
  Real cutoff() const override { return cutoff_; }
  PairSums compute(const ForceContext& c) override;

 private:
  Kernel kernel_;
  Vec3 bodyAcceleration_;
  Real cutoff_;
  bool conformation_;  // a viscoelastic fluid: c is extrapolated too
};

// f_i += m_i g on every fluid particle, after the pair forces.
class BodyForce final : public Interaction {
 public:
  static constexpr const char* kName = "body_force";
  static bool usedBy(const CaseConfig& c);
  explicit BodyForce(const InteractionSetup& s);
  std::string_view name() const override { return kName; }
  Stage stage() const override { return Stage::Force; }
  std::vector<std::string> reads() const override { return {}; }
  std::vector<std::string> writes() const override { return {"f0", "f1", "f2"}; }
  Real cutoff() const override { return 0; }
  PairSums compute(const ForceContext& c) override;

 private:
  Vec3 g_;
};

}  // namespace sdpd

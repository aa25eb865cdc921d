#pragma once
// The parts of a viscoelastic fluid ([viscoelastic], viscoelastic/conformation.hpp): the per-particle
// fields, the interaction that turns c into the elastic stress and the integrator hooks that advance c.
//
// Time integration (Heun for the drift, Euler-Maruyama for the noise: Ito, so <c> = 1 at rest), in the
// velocity-Verlet step of integrate/integrator.hpp, with R_n = R(c_n, kappa_n) kept per particle:
//   pre-force   c~ = c_n + dt R_n + dC~_n         (dC~_n from the Cholesky factor of c_n; the predictor)
//               v~ = v(t+dt/2) + dt f(t)/(2m)     (v(t+dt) to O(dt^2))
//   force       kappa_{n+1} from x(t+dt), v~; Pi = P 1 - tau_p(c~); R~ = R(c~, kappa_{n+1})
//   post-force  c_{n+1} = c_n + dt (R_n + R~)/2 + dC~_n;  R_{n+1} = R(c_{n+1}, kappa_{n+1})
// The predicted c~ is within O(dt^2) of c_{n+1}, so the forces of the step keep the scheme second
// order for the drift. kappa from v(t+dt/2) instead of v~ lags by half a step: at equilibrium (2D,
// N_p = 100, G = 10, auto dt) it heated the fluid by 2.4 % (0.67 % at dt/2); with v~, see
// docs/viscoelastic.md. R_n is a persistent field (in the checkpoint): a restart continues bitwise.
#include <memory>
#include <string_view>
#include <vector>

#include "sdpd/core/tensor.hpp"
#include "sdpd/forcefield/interaction.hpp"
#include "sdpd/integrate/integrator.hpp"
#include "sdpd/kernels/kernel.hpp"
#include "sdpd/viscoelastic/viscoelastic_parameters.hpp"

namespace sdpd {

inline constexpr const char* kConformationField = "conformation";           // c: xx, yy, zz, xy, xz, yz
inline constexpr const char* kConformationRateField = "conformation_rate";  // R_n, same layout
inline constexpr const char* kVelocityGradientField = "velocity_gradient";  // kappa, row-major (scratch)
inline constexpr const char* kPredictedVelocityField = "velocity_predicted";  // v~ (scratch)

// The fields of a viscoelastic case, c = [viscoelastic] initial_conformation (walls: 1), R = 0 and v~ = v,
// for the particles of p; nothing without [viscoelastic].
void addConformationFields(ParticleStore& p, const CaseConfig& c);

// The elastic stress stage: kappa_i, R(c_i, kappa_i) and the pressure tensor Pi_i = P_i 1 - tau_p(c_i)
// of the local particles, which the SDPD force stage reads from the ghosts. Wall particles carry the c
// that the wall-pressure stage extrapolated from the fluid (boundary/wall_pressure.hpp), so the wall
// pushes back with the fluid's elastic stress as with its pressure.
class ElasticStress final : public Interaction {
 public:
  static constexpr const char* kName = "elastic_stress";
  static bool usedBy(const CaseConfig& c);
  explicit ElasticStress(const InteractionSetup& s);
  std::string_view name() const override { return kName; }
  Stage stage() const override { return Stage::Elastic; }
  std::vector<std::string> reads() const override { return {kPredictedVelocityField, "number_density"}; }
  std::vector<std::string> writes() const override;
  Real cutoff() const override { return cutoff_; }
  PairSums compute(const ForceContext& c) override;

 private:
  Kernel kernel_;
  GradientForm form_;
  ViscoelasticParameters params_;
  int dim_;
  Real cutoff_;
  std::vector<Mat3> kappa_;
};

// The hooks that advance c (above); nothing without [viscoelastic].
void addConformationHooks(VelocityVerlet& integrator, const CaseConfig& c);

}  // namespace sdpd

// Viscoelastic fluids ([viscoelastic], docs/viscoelastic.md):
//  * homogeneous start-up of shear of an Oldroyd-B fluid under Lees-Edwards at kT = 0 (Ellero & Tanner
//    2005): tau_xy = eta_p gamma_dot (1 - e^(-t/tau)), tau_xx = 2 eta_p tau gamma_dot^2 [1 - (1 + t/tau)
//    e^(-t/tau)], tau_yy = 0 within 1 % (the test that catches kappa^T tau + tau kappa in place of
//    kappa tau + tau kappa^T, which start-up Poiseuille flow cannot see), in 2D and 3D, with the
//    moment-corrected velocity gradient; the plain gradient where the kernel's lattice moment allows it;
//  * the fluctuating model at rest (Vazquez-Quesada, Ellero & Espanol 2009): <c_aa> = 1, Var c_xx = 2/N_p,
//    Var c_xy = 1/N_p within 3 standard errors, T_kin = kT within 1 %.
// The stress is G (<c> - 1) over the fluid particles (the box is periodic, so the mean number density is n0
// and (1/V) sum_i tau_p,i/d_i = G (<c> - 1)).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "cases/case_text.hpp"
#include "sdpd/app/simulation.hpp"
#include "sdpd/config/case_reader.hpp"
#include "sdpd/viscoelastic/conformation_parts.hpp"
#include "harmonic_fit.hpp"
#include "thermal_equilibrium.hpp"
#include "validation_report.hpp"

namespace sdpd {
namespace {

// The mean conformation tensor of the fluid particles and the means of c_xx^2 and c_xy^2.
struct ConformationMoments {
  SymTensor3 mean;
  Real xx2 = 0, xy2 = 0;
};
ConformationMoments moments(const ParticleStore& p) {
  const std::vector<Real>& c = *p.field(kConformationField);
  ConformationMoments m;
  Real n = 0;
  for (std::size_t i = 0; i < p.nLocal(); ++i) {
    if (p.isWall(i)) continue;
    for (std::size_t q = 0; q < 6; ++q) m.mean.s[q] += c[6 * i + q];
    m.xx2 += c[6 * i] * c[6 * i];
    m.xy2 += c[6 * i + 3] * c[6 * i + 3];
    n += 1;
  }
  m.mean *= 1 / n;
  m.xx2 /= n;
  m.xy2 /= n;
  return m;
}

// Start-up of shear: the largest relative error of tau_xy and tau_xx over the sampled times (after the
// first relaxation time/10, where both are far from 0), and max |tau_yy| / (eta_p gamma_dot).
struct StartupErrors {
  Real xy = 0, xx = 0, yy = 0;
};

StartupErrors startupShear(const std::string& caseName, const std::vector<std::string>& sets, const std::string& label) {
  const CaseConfig c = parseCase(caseText(caseName), caseName, sets);
  Simulation sim(c);
  const Real etaP = c.viscoelastic.polymerViscosity, tau = c.viscoelastic.relaxationTime;
  const Real rate = c.leesEdwards.shear.rate, G = etaP / tau;
  report::Curves curves(fmt::format("Start-up of shear, Oldroyd-B ({})", label),
                        fmt::format("Markers: the elastic stress G(<c> - 1) of the fluid particles; lines: "
                                    "Oldroyd-B. Wi = {}, eta_p = {}, tau = {}, Lees-Edwards, kT = 0.",
                                    tau * rate, etaP, tau));
  const int panel = curves.panel("t / τ", "τ_xy/(η_p γ̇), τ_xx/(2 η_p τ γ̇²)");
  StartupErrors e;
  while (sim.stepIndex() < c.steps) {
    for (int k = 0; k < 50; ++k) sim.step();
    const Real t = sim.time(), x = t / tau, decay = std::exp(-x);
    const SymTensor3 stress = (moments(sim.particles()).mean - SymTensor3::identity()) * G;
    const Real xy = etaP * rate * (1 - decay), xx = 2 * etaP * tau * rate * rate * (1 - (1 + x) * decay);
    curves.add(panel, "τ_xy", {.x = x, .measured = stress.s[3] / (etaP * rate), .reference = xy / (etaP * rate)});
    curves.add(panel, "τ_xx", {.x = x, .measured = stress.s[0] / (2 * etaP * tau * rate * rate),
                               .reference = xx / (2 * etaP * tau * rate * rate)});
    e.yy = std::max(e.yy, std::abs(stress.s[1]) / (etaP * rate));
    if (x < 0.1) continue;
    e.xy = std::max(e.xy, std::abs(stress.s[3] / xy - 1));
    e.xx = std::max(e.xx, std::abs(stress.s[0] / xx - 1));
  }
  curves.write();
  fmt::print("{}: max relative error tau_xy {:.3g}, tau_xx {:.3g}; max |tau_yy|/(eta_p gamma_dot) {:.3g}\n", label, e.xy,
             e.xx, e.yy);
  return e;
}

void expectStartup(const StartupErrors& e, Real tolerance) {
  report::expectBelow("max |τ_xy/τ_xy,Oldroyd-B − 1| over t ≥ τ/10", e.xy, tolerance);
  report::expectBelow("max |τ_xx/τ_xx,Oldroyd-B − 1| over t ≥ τ/10", e.xx, tolerance);
  report::expectBelow("max |τ_yy|/(η_p γ̇)", e.yy, 1e-9);
}

// Measured: max errors 2.7e-6 (tau_xy) and 2.0e-5 (tau_xx): the time step's (Heun, dt/tau = 0.0045).
TEST(ViscoelasticStartupShear, OldroydB2DCorrectedGradient) {
  expectStartup(startupShear("viscoelastic/startup_shear_2d.toml", {}, "2D, Wendland C2, r_c = 3 Δ, corrected κ"), 0.01);
}

// The plain gradient carries the lattice moment (1/(D d)) sum F r^2 of the (sheared) lattice: quintic at
// r_c = 3 Delta within 0.04 % (tau_xy) and 0.4 % (tau_xx). (Wendland C2 is 0.9 % and 1.9 % off, Lucy at
// 2.5 Delta in 3D 2.5 % and 5 %: those need the corrected gradient.)
TEST(ViscoelasticStartupShear, OldroydB2DPlainGradientQuintic) {
  expectStartup(startupShear("viscoelastic/startup_shear_2d.toml",
                             {"viscoelastic.gradient=\"plain\"", "kernel.type=\"quintic\""},
                             "2D, quintic, r_c = 3 Δ, plain κ"),
                0.01);
}

// Measured: 2.0e-6 and 1.8e-5.
TEST(ViscoelasticStartupShear, OldroydB3DCorrectedGradient) {
  expectStartup(startupShear("viscoelastic/startup_shear_3d.toml", {}, "3D, Lucy, r_c = 2.5 Δ, corrected κ"), 0.01);
}

// Small-amplitude oscillatory shear (saos_2d.toml): G' and G'' from a fit of the total shear stress
// sigma_xy(t) (kinetic + pair virial: the solvent's viscous stress and the elastic part) over one period
// after a quarter period, against Oldroyd-B with the solvent, G'' = G omega tau/(1 + (omega tau)^2) + eta_s omega.
struct Moduli {
  Real storage = 0, loss = 0;
};
Moduli oscillatoryShear(Real omegaTau, report::Curves& curves, int panel) {
  const CaseConfig base = parseCase(caseText("viscoelastic/saos_2d.toml"), "saos_2d.toml");
  const Real omega = base.leesEdwards.shear.angularFrequency, gamma0 = base.leesEdwards.shear.amplitude;
  const Real tau = omegaTau / omega, x = omegaTau;
  const CaseConfig c =
      parseCase(caseText("viscoelastic/saos_2d.toml"), "saos_2d.toml",
                {fmt::format("viscoelastic.relaxation_time={}", tau),
                 fmt::format("viscoelastic.initial_conformation=[1.0, 1.0, {}]", gamma0 * x / (1 + x * x))});
  Simulation sim(c);
  const Real period = 2 * std::numbers::pi / omega;
  HarmonicFit fit(omega);
  while (sim.time() < 1.25 * period) {
    for (long k = 0; k < c.thermoEvery; ++k) sim.step();
    const Real sigma = sim.stress()->total()[1];
    if (sim.time() >= 0.25 * period) fit.add(sim.time(), sigma);
    curves.add(panel, fmt::format("ωτ = {}", omegaTau), {.x = sim.time() / period, .measured = sigma / gamma0});
  }
  return {fit.sine() / gamma0, fit.cosine() / gamma0};
}

void checkOscillatoryShear(const std::vector<Real>& omegaTaus) {
  const CaseConfig c = parseCase(caseText("viscoelastic/saos_2d.toml"), "saos_2d.toml");
  const Real etaP = c.viscoelastic.polymerViscosity, etaS = c.shearViscosity, omega = c.leesEdwards.shear.angularFrequency;
  report::Curves curves("Small-amplitude oscillatory shear, Oldroyd-B (2D, quintic 3 Δ, 10 particles across)",
                        fmt::format("σ_xy(t)/γ₀ of the whole fluid (solvent and elastic stress); G′ and G″ are "
                                    "fitted over one period after a quarter period. η_s = {}, η_p = {}, ω = {}, "
                                    "ρωL²/|η*| ≤ 0.05, kT = 0.",
                                    etaS, etaP, omega));
  const int panel = curves.panel("t / T", "σ_xy / γ₀");
  for (Real x : omegaTaus) {
    const Moduli m = oscillatoryShear(x, curves, panel);
    const Real G = etaP * omega / x, storage = G * x * x / (1 + x * x), loss = G * x / (1 + x * x) + etaS * omega;
    fmt::print("omega tau = {}: G' = {:.6g} (Oldroyd-B {:.6g}), G'' = {:.6g} ({:.6g})\n", x, m.storage, storage, m.loss,
               loss);
    report::expectRelative(fmt::format("G′ at ωτ = {}", x), m.storage, storage, 0.03);
    report::expectRelative(fmt::format("G″ (with η_s ω) at ωτ = {}", x), m.loss, loss, 0.03);
  }
  curves.write();
}

TEST(ViscoelasticOscillatoryShear, StorageAndLossModuli2D) { checkOscillatoryShear({1}); }
TEST(ViscoelasticOscillatoryShearFull, StorageAndLossModuliOverTwoDecades2D) { checkOscillatoryShear({0.1, 1, 10}); }

// The fluctuating model at rest: every 10 steps the particle means of c and of c_xx^2, c_xy^2 and the
// kinetic temperature, with standard errors from 20 blocks (each 20 relaxation times long).
// Also the shear-stress fluctuation of the whole fluid, G(0) = (V/kT) <tau_xy^2> with tau_xy = G <c_xy> over the
// particles: equal to G at every resolution, since N_p grows with the particle volume (Vazquez-Quesada et al.).
void fluctuatingEquilibrium(long steps, const std::vector<std::string>& sets = {}) {
  std::vector<std::string> all = {fmt::format("time.steps={}", steps)};
  all.insert(all.end(), sets.begin(), sets.end());
  const CaseConfig c = parseCase(caseText("viscoelastic/equilibrium_2d.toml"), "equilibrium_2d.toml", all);
  Simulation sim(c);
  const ViscoelasticParameters v = ViscoelasticParameters::of(c);
  const Real np = v.dumbbells, V = sim.fluidVolume();
  for (int k = 0; k < 1000; ++k) sim.step();  // the velocities relax from their Maxwell-Boltzmann start
  std::vector<Real> xx, yy, xy, varXx, varXy, kT, g0;
  while (sim.stepIndex() < c.steps) {
    for (int k = 0; k < 10; ++k) sim.step();
    const ConformationMoments m = moments(sim.particles());
    xx.push_back(m.mean.s[0]);
    yy.push_back(m.mean.s[1]);
    xy.push_back(m.mean.s[3]);
    varXx.push_back(m.xx2);
    varXy.push_back(m.xy2);
    kT.push_back(sim.thermo().kineticTemperature / c.kT);
    const Real tauXy = v.modulus * m.mean.s[3];
    g0.push_back(V / c.kT * tauXy * tauXy);
  }
  using thermal::blockMean;
  const auto cxx = blockMean(xx, 20), cyy = blockMean(yy, 20), cxy = blockMean(xy, 20);
  const auto sxx = blockMean(varXx, 20), sxy = blockMean(varXy, 20), t = blockMean(kT, 20), g = blockMean(g0, 20);
  fmt::print("Delta = {}, N_p = {}: <c_xx> = {:.5f} +- {:.5f}, <c_yy> = {:.5f} +- {:.5f}, <c_xy> = {:.5f} +- {:.5f}\n"
             "  N_p Var c_xx / 2 = {:.4f} +- {:.4f}, N_p Var c_xy = {:.4f} +- {:.4f}, T_kin/kT = {:.5f} +- {:.5f}, "
             "G(0)/G = {:.4f} +- {:.4f}\n",
             c.spacing, np, cxx.mean, cxx.error, cyy.mean, cyy.error, cxy.mean, cxy.error,
             np * (sxx.mean - cxx.mean * cxx.mean) / 2, np * sxx.error / 2, np * sxy.mean, np * sxy.error, t.mean, t.error,
             g.mean / v.modulus, g.error / v.modulus);
  auto within3 = [](const char* q, const thermal::MeanError& m, Real reference) {
    report::expect({.quantity = fmt::format("{} (tolerance: 3 standard errors)", q),
                    .measured = m.mean,
                    .reference = reference,
                    .error = std::abs(m.mean - reference),
                    .tolerance = 3 * m.error,
                    .standardError = m.error});
  };
  within3("⟨c_xx⟩", cxx, 1);
  within3("⟨c_yy⟩", cyy, 1);
  within3("⟨c_xy⟩", cxy, 0);
  // <c_xx^2> - <c_xx>^2 with <c_xx> = 1: the variance 2/N_p; <c_xy^2> = 1/N_p.
  within3("⟨c_xx²⟩ = 1 + 2/N_p", sxx, 1 + 2 / np);
  within3("⟨c_xy²⟩ = 1/N_p", sxy, 1 / np);
  within3("G(0) = (V/k_BT)⟨τ_xy²⟩ of the fluid (reference G)", g, v.modulus);
  report::expectNear("T_kin / k_BT", t.mean, 1, 0.01, t.error);
}

// Measured (20000 steps, 400 particles, N_p = 100): see docs/viscoelastic.md.
TEST(ViscoelasticEquilibrium, FluctuatingConformation2D) { fluctuatingEquilibrium(20000); }

// The same fluid (eta_p, tau, kT) at twice the spacing: 100 particles of N_p = 400 dumbbells each, r_c = 3 Delta.
TEST(ViscoelasticEquilibrium, FluctuatingConformationAtTwiceTheSpacing2D) {
  fluctuatingEquilibrium(20000, {"lattice.spacing=2.0", "kernel.cutoff=6.0"});
}

}  // namespace
}  // namespace sdpd

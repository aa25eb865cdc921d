// Lees-Edwards boundary conditions against analytic references (docs/physics_notes.md, "Lees-Edwards
// start-up and oscillatory shear"):
//  * start-up of planar Couette flow in a Lees-Edwards box: SDPD at kT = 0 from rest (no initial
//    ramp) develops the linear profile u = gamma_dot (y - L/2); the profiles against the series
//    solution of the periodic sawtooth deviation (2 % in the transient, 1 % at steady state, as the
//    channel tests);
//  * oscillatory shear gamma(t) = gamma0 sin(omega t), SDPD at kT = 0 started from the streaming
//    profile: the profiles against the exact solution (periodic part and transient), and the
//    amplitude and phase of u at two heights against the periodic solution;
//  * with noise, SDPD and DPD under steady shear: the peculiar kinetic temperature within 1 % of kT and
//    the mean velocity profile linear with slope gamma_dot.
//
// Deterministic runs: reduced units L = L_y = 1, rho0 = 1, eta = nu = 1, Tait EOS with c0 = 10 and
// P_b = 1, quintic kernel r_c = 3 Delta, 30 rows across, a box 2 cutoffs long along x (and z), dt =
// auto (the viscous limit). The profile is measured as in the channel tests (profile_comparison.hpp).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "analytic_flows.hpp"
#include "cases/case_text.hpp"
#include "harmonic_fit.hpp"
#include "profile_comparison.hpp"
#include "sdpd/app/simulation.hpp"
#include "sdpd/config/case_reader.hpp"
#include "thermal_equilibrium.hpp"
#include "validation_report.hpp"

namespace sdpd {
namespace {

constexpr double kHeight = 1, kNu = 1;
constexpr double kTransientTolerance = 0.02, kSteadyTolerance = 0.01;  // as in channel_flow_test.cpp

struct ShearBox {
  int dim = 2;
  int across = 30;  // lattice rows along y
  std::string kernel = "quintic";
  double cutoffSpacings = 3;
  std::string leesEdwards;  // the body of the [lees_edwards] section
};

std::string caseToml(const ShearBox& c) {
  const double dx = kHeight / c.across, rc = c.cutoffSpacings * dx, thin = 2 * std::ceil(c.cutoffSpacings) * dx;
  const std::string box = c.dim == 3 ? fmt::format("[{0:.17g}, {1:.17g}, {0:.17g}]", thin, kHeight)
                                     : fmt::format("[{:.17g}, {:.17g}]", thin, kHeight);
  return fmt::format(R"(
[system]
dimension = {}
box = {}
[lattice]
spacing = {:.17g}
[fluid]
density = 1.0
shear_viscosity = {:.17g}
kT = 0.0
eos = {{ type = "tait", sound_speed = 10.0, background_pressure = 1.0 }}
[kernel]
type = "{}"
cutoff = {:.17g}
[lees_edwards]
{}
)",
                     c.dim, box, dx, kNu, c.kernel, rc, c.leesEdwards);
}

std::string setup(const ShearBox& c, const std::string& what) {
  return fmt::format("{}D Lees-Edwards {} with {} (r_c = {} Δ), {} rows", c.dim, what, c.kernel, c.cutoffSpacings,
                     c.across);
}

// Runs sim until the step nearest to t, calling onStep after each step.
template <class OnStep>
void advanceTo(Simulation& sim, double t, const OnStep& onStep) {
  while (sim.time() < t - 0.5 * sim.dt()) {
    sim.step();
    onStep();
  }
}

void writeProfiles(const std::string& title, const std::string& caption, const std::string& yLabel, double scale,
                   const std::vector<ProfileCurve>& profiles) {
  report::Curves curves(title, caption);
  const int panel = curves.panel("y / L", yLabel);
  for (const ProfileCurve& p : profiles)
    for (std::size_t k = 0; k < p.simulated.size(); ++k)
      curves.add(panel, p.label,
                 {.x = (static_cast<double>(k) + 0.5) / static_cast<double>(p.simulated.size()),
                  .measured = p.simulated[k] / scale,
                  .reference = p.reference[k] / scale});
  curves.write();
}

// ---------------------------------------------------------------------------------------------------------
// Start-up of steady shear from rest.

constexpr double kShearRate = 1;  // the faces slide at +-gamma_dot L/2 = 0.5 relative to the middle: Ma = 0.05
const std::vector<double> kTransientTimes{0.0225, 0.045, 0.1125};  // L^2/nu, as the channel tests
constexpr double kEndTime = 1, kSteadyFrom = 0.9;

void expectStartupMatchesSeries(ShearBox c) {
  c.leesEdwards = fmt::format("shear_rate = {}\ninitial_profile = false", kShearRate);
  const auto t0 = std::chrono::steady_clock::now();
  Simulation sim(parseCase(caseToml(c), "lees_edwards_startup.toml"));
  const Reference ref = [](double y, double t) { return analytic::leesEdwardsStartup(y, t, kShearRate, kNu, kHeight); };
  std::vector<ProfileCurve> profiles;
  std::vector<double> errors;
  for (double t : kTransientTimes) {
    advanceTo(sim, t, [] {});
    ProfileComparison now(c.across, kHeight);
    now.sample(sim.allParticles(), ref, sim.time());
    errors.push_back(now.l2RelativeError());
    profiles.push_back(now.curve(fmt::format("t ν/L² = {}", t)));
  }
  ProfileComparison steady(c.across, kHeight);
  advanceTo(sim, kEndTime, [&] {
    if (sim.time() >= kSteadyFrom && sim.stepIndex() % 10 == 0) steady.sample(sim.allParticles(), ref, sim.time());
  });
  profiles.push_back(steady.curve(fmt::format("steady: mean over t ν/L² ∈ [{}, {}]", kSteadyFrom, kEndTime)));
  fmt::print("{}: dt = {:.6g}, {:.2f} s\n", setup(c, "start-up"), sim.dt(),
             std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  writeProfiles(setup(c, "start-up of steady shear from rest"),
                "Markers: sdpd at kT = 0, v_x averaged over the particles of each lattice row (instantaneous in the "
                "transient, time-averaged at steady state); lines: the series solution of the periodic sawtooth "
                "deviation (docs/physics_notes.md) averaged over the same particles. The sliding faces are y = 0 "
                "and y = L. Reduced units: L = 1, ρ₀ = 1, ν = 1, γ̇ = 1.",
                "v_x / (γ̇ L)", kShearRate * kHeight, profiles);
  for (std::size_t k = 0; k < kTransientTimes.size(); ++k) {
    fmt::print("  t = {:<7} L2 relative error {:.3f} %\n", kTransientTimes[k], 100 * errors[k]);
    report::expectBelow(fmt::format("L2 relative error of v_x, t ν/L² = {}", kTransientTimes[k]), errors[k],
                        kTransientTolerance);
  }
  fmt::print("  steady    L2 relative error {:.3f} %\n", 100 * steady.l2RelativeError());
  report::expectBelow("L2 relative error of v_x, steady", steady.l2RelativeError(), kSteadyTolerance);
}

TEST(LeesEdwardsStartup2D, QuinticMatchesSeries) { expectStartupMatchesSeries({}); }
// 3D: the b-term needs r_c = 4 Delta for the steady 1 % (channel_flow_test.cpp, header).
TEST(LeesEdwardsStartup3DFull, QuinticMatchesSeries) {
  expectStartupMatchesSeries({.dim = 3, .cutoffSpacings = 4, .leesEdwards = {}});
}

// ---------------------------------------------------------------------------------------------------------
// Oscillatory shear.

// gamma(t) = gamma0 sin(omega t) with omega L^2/nu = 50: Stokes layers of depth sqrt(2 nu/omega) = 0.2 L
// at the sliding faces; the faces reach gamma0 omega L/2 = 1 (Ma = 0.1).
constexpr double kOmega = 50, kStrainAmplitude = 0.04;
constexpr double kPeriod = 2 * std::numbers::pi / kOmega;
constexpr double kFitFrom = 3 * kPeriod;  // the transient has decayed to exp(-4 pi^2 nu kFitFrom/L^2) = 4e-7
constexpr int kFitPeriods = 2;
constexpr double kAmplitudeTolerance = 0.01, kPhaseTolerance = 0.01;  // relative; radians

TEST(LeesEdwardsOscillatory2D, QuinticMatchesPeriodicSolution) {
  // The closed form of the periodic solution is its Fourier series summed (both derived in the notes).
  for (const double y : {0.02, 0.3, 0.77})
    for (const double t : {0.0, 0.4})
      EXPECT_NEAR(analytic::leesEdwardsOscillationSeries(y, t, kStrainAmplitude, kOmega, kNu, kHeight, 200000),
                  analytic::leesEdwardsOscillationPeriodic(y, t, kStrainAmplitude, kOmega, kNu, kHeight), 1e-9);

  ShearBox c;
  c.leesEdwards = fmt::format("strain_amplitude = {}\nangular_frequency = {}", kStrainAmplitude, kOmega);
  const auto t0 = std::chrono::steady_clock::now();
  Simulation sim(parseCase(caseToml(c), "lees_edwards_oscillatory.toml"));
  const Reference ref = [](double y, double t) {
    return analytic::leesEdwardsOscillation(y, t, kStrainAmplitude, kOmega, kNu, kHeight);
  };
  const Reference periodic = [](double y, double t) {
    return analytic::leesEdwardsOscillationPeriodic(y, t, kStrainAmplitude, kOmega, kNu, kHeight);
  };
  // Instantaneous profiles at four phases of the first periods (the transient included), then the
  // amplitude and phase of the bin means at two heights over kFitPeriods periods.
  const std::vector<double> times{0.25 * kPeriod, 0.5 * kPeriod, 1.75 * kPeriod, 3 * kPeriod};
  std::vector<ProfileCurve> profiles;
  std::vector<double> errors;
  for (double t : times) {
    advanceTo(sim, t, [] {});
    ProfileComparison now(c.across, kHeight);
    now.sample(sim.allParticles(), ref, sim.time());
    errors.push_back(now.l2RelativeError());
    profiles.push_back(now.curve(fmt::format("t / T = {}", t / kPeriod)));
  }
  const std::vector<int> bins{0, c.across / 4};  // next to the sliding face y = 0, and y = L/4
  std::vector<HarmonicFit> simulated(bins.size(), HarmonicFit(kOmega)), reference(bins.size(), HarmonicFit(kOmega));
  advanceTo(sim, kFitFrom, [] {});
  advanceTo(sim, kFitFrom + kFitPeriods * kPeriod, [&] {
    ProfileComparison now(c.across, kHeight);
    now.sample(sim.allParticles(), periodic, sim.time());
    const ProfileCurve p = now.curve("");
    for (std::size_t k = 0; k < bins.size(); ++k) {
      simulated[k].add(sim.time(), p.simulated[static_cast<std::size_t>(bins[k])]);
      reference[k].add(sim.time(), p.reference[static_cast<std::size_t>(bins[k])]);
    }
  });
  fmt::print("{}: dt = {:.6g}, {:.2f} s\n", setup(c, "oscillatory shear"), sim.dt(),
             std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  const double scale = kStrainAmplitude * kOmega * kHeight;
  writeProfiles(
      setup(c, "oscillatory shear γ(t) = γ₀ sin ωt"),
      fmt::format("Markers: sdpd at kT = 0 started from the streaming profile, v_x averaged over the particles "
                  "of each lattice row; lines: the exact solution (periodic part and transient, "
                  "docs/physics_notes.md) averaged over the same particles. ω L²/ν = {}, γ₀ = {}, "
                  "period T = {:.4g} L²/ν.",
                  kOmega, kStrainAmplitude, kPeriod),
      "v_x / (γ₀ ω L)", scale, profiles);
  for (std::size_t k = 0; k < times.size(); ++k) {
    fmt::print("  t/T = {:<5} L2 relative error {:.3f} %\n", times[k] / kPeriod, 100 * errors[k]);
    report::expectBelow(fmt::format("L2 relative error of v_x, t/T = {}", times[k] / kPeriod), errors[k],
                        kTransientTolerance);
  }
  for (std::size_t k = 0; k < bins.size(); ++k) {
    const double y = (bins[k] + 0.5) / c.across;
    fmt::print("  y/L = {:.4f}: amplitude {:.5f} (periodic solution {:.5f}), phase {:+.5f} ({:+.5f}) rad\n", y,
               simulated[k].amplitude() / scale, reference[k].amplitude() / scale, simulated[k].phase(),
               reference[k].phase());
    report::expectRelative(fmt::format("amplitude of v_x at y/L = {:.4f}", y), simulated[k].amplitude(),
                           reference[k].amplitude(), kAmplitudeTolerance);
    report::expectNear(fmt::format("phase of v_x at y/L = {:.4f} (rad)", y), simulated[k].phase(), reference[k].phase(),
                       kPhaseTolerance);
  }
}

// ---------------------------------------------------------------------------------------------------------
// Steady shear with noise: the peculiar temperature and the mean profile.

struct ShearedThermal {
  thermal::MeanError temperature;           // T_kin / kT (peculiar, from thermo)
  thermal::MeanError slope;                 // slope of the mean v_x(y) / gamma_dot
  std::vector<thermal::MeanError> profile;  // the mean v_x in each bin, over the blocks
  double seconds = 0;
};

// Equilibrates `config` (a sheared case started with the streaming profile) and samples every step for
// `blocks` blocks of `blockSteps` steps: thermo's T_kin, and the bin means of v_x in `bins` layers along y,
// whose least-squares slope is taken per block.
ShearedThermal runShearedThermal(const CaseConfig& config, long equilibration, int blocks, long blockSteps, int bins) {
  const auto t0 = thermal::Clock::now();
  Simulation sim(config);
  for (long s = 0; s < equilibration; ++s) sim.step();
  const double ly = config.box[1], rate = config.leesEdwards.shear.rate;
  std::vector<double> temperature, slope;
  std::vector<std::vector<double>> binMeans(static_cast<std::size_t>(bins));
  for (int b = 0; b < blocks; ++b) {
    double tSum = 0;
    std::vector<double> sumV(static_cast<std::size_t>(bins)), count(sumV.size());
    for (long s = 0; s < blockSteps; ++s) {
      sim.step();
      tSum += sim.thermo().kineticTemperature / config.kT;
      const ParticleStore p = sim.allParticles();
      for (std::size_t i = 0; i < p.nLocal(); ++i) {
        const auto k = static_cast<std::size_t>(std::min(bins - 1, static_cast<int>(p.r[1][i] / ly * bins)));
        sumV[k] += p.v[0][i];
        count[k] += 1;
      }
    }
    temperature.push_back(tSum / static_cast<double>(blockSteps));
    // Least-squares slope of the bin means against the bin centres.
    double sy = 0, su = 0, syy = 0, syu = 0;
    for (int k = 0; k < bins; ++k) {
      const double y = (k + 0.5) * ly / bins,
                   u = sumV[static_cast<std::size_t>(k)] / count[static_cast<std::size_t>(k)];
      binMeans[static_cast<std::size_t>(k)].push_back(u);
      sy += y;
      su += u;
      syy += y * y;
      syu += y * u;
    }
    slope.push_back((bins * syu - sy * su) / (bins * syy - sy * sy) / rate);
  }
  std::vector<thermal::MeanError> profile;
  for (const auto& m : binMeans) profile.push_back(thermal::meanError(m));
  return {thermal::meanError(temperature), thermal::meanError(slope), profile, thermal::secondsSince(t0)};
}

void expectShearedThermal(const std::string& label, const CaseConfig& config, long equilibration, int blocks,
                          long blockSteps, int bins) {
  const ShearedThermal r = runShearedThermal(config, equilibration, blocks, blockSteps, bins);
  const double rate = config.leesEdwards.shear.rate, ly = config.box[1];
  report::Curves curves(label + ": mean velocity profile under steady Lees–Edwards shear",
                        fmt::format("Markers: v_x averaged over the particles of each of {} layers and over {} blocks "
                                    "(error bars: standard error over the blocks); line: the imposed streaming "
                                    "profile γ̇ (y − L_y/2). Peculiar T_kin/kT − 1 = {:+.4f} ± {:.4f}.",
                                    bins, blocks, r.temperature.mean - 1, r.temperature.error));
  const int panel = curves.panel("y / L_y", "v_x / (γ̇ L_y)");
  for (int k = 0; k < bins; ++k) {
    const double y = (k + 0.5) / bins;
    const thermal::MeanError& u = r.profile[static_cast<std::size_t>(k)];
    curves.add(
        panel, "sdpd",
        {.x = y, .measured = u.mean / (rate * ly), .measuredError = u.error / (rate * ly), .reference = y - 0.5});
  }
  curves.write();
  fmt::print("{}: T_kin/kT - 1 = {:+.5f} +- {:.5f}, slope/gamma_dot - 1 = {:+.4f} +- {:.4f} ({:.1f} s)\n", label,
             r.temperature.mean - 1, r.temperature.error, r.slope.mean - 1, r.slope.error, r.seconds);
  report::expectNear("peculiar T_kin / kT", r.temperature.mean, 1.0, 0.01, r.temperature.error);
  // The slope of the mean profile is gamma_dot exactly in the steady state; 3 % is ~5 standard errors.
  report::expectNear("slope of the mean v_x(y) / γ̇", r.slope.mean, 1.0, 0.03, r.slope.error);
}

// SDPD: the thermal box of the equilibrium tests (8^3, Wendland C2 r_c = 2.5 Delta, kT = 0.1, dt = auto)
// sheared at gamma_dot = 0.05 (the faces slide at +-0.2 = 0.6 sqrt(kT/m); Re = gamma_dot L^2/nu = 3.2).
TEST(LeesEdwardsThermal, SdpdPeculiarTemperatureUnderSteadyShear) {
  thermal::ThermalBox box;
  box.cells = 8;
  const CaseConfig c = parseCase(resolvedCaseToml(box.config()), "sdpd_shear.toml", {"lees_edwards.shear_rate=0.05"});
  expectShearedThermal("SDPD 8^3, gamma_dot = 0.05", c, 500, 20, 500, 8);
}

const std::string kShearedDpd = caseText("lees_edwards_thermal/sheared_dpd.toml");

TEST(LeesEdwardsThermal, DpdPeculiarTemperatureUnderSteadyShear) {
  expectShearedThermal("DPD 8^3 cells, gamma_dot = 0.2", parseCase(kShearedDpd, "dpd_shear.toml"), 500, 20, 1500, 8);
}

// The DPD peculiar temperature against the shear rate (the same box, 20 blocks of 60 time units per
// rate): within 1 % of kT up to gamma_dot = 0.2, then rising roughly as gamma_dot^2 (recorded, not
// checked, above 0.2).
TEST(LeesEdwardsThermalFull, DpdTemperatureVersusShearRate) {
  report::Curves curves("DPD peculiar temperature under steady Lees–Edwards shear (8³ cells, dt = 0.04, λ = 0.65)",
                        "Markers: T_kin/kT − 1 of the velocities relative to γ̇ (y − L_y/2), mean ± standard error "
                        "over 20 blocks of 60 time units; line: kT (checked within 1 % for γ̇ ≤ 0.2).");
  const int panel = curves.panel("γ̇ (DPD units)", "T_kin / kT − 1");
  for (const double rate : {0.1, 0.2, 0.35, 0.5, 1.0}) {
    const CaseConfig c = parseCase(kShearedDpd, "dpd_shear.toml", {fmt::format("lees_edwards.shear_rate={}", rate)});
    const ShearedThermal r = runShearedThermal(c, 500, 20, 1500, 8);
    fmt::print("gamma_dot = {}: T_kin/kT - 1 = {:+.5f} +- {:.5f}, slope/gamma_dot - 1 = {:+.4f} +- {:.4f} ({:.1f} s)\n",
               rate, r.temperature.mean - 1, r.temperature.error, r.slope.mean - 1, r.slope.error, r.seconds);
    curves.add(panel, "sdpd",
               {.x = rate, .measured = r.temperature.mean - 1, .measuredError = r.temperature.error, .reference = 0});
    if (rate <= 0.2)
      report::expectNear(fmt::format("peculiar T_kin / kT at γ̇ = {}", rate), r.temperature.mean, 1.0, 0.01,
                         r.temperature.error);
  }
  curves.write();
}

}  // namespace
}  // namespace sdpd

// Start-up plane Poiseuille flow of an Oldroyd-B fluid between no-slip walls against the series of Waters
// & King (1970) (docs/viscoelastic.md): walls at y = 0 and L = 1, rho = 1, eta0 = eta_s + eta_p = 1,
// beta = eta_s/eta0, E = tau eta0/(rho L^2), body force g = 8 from rest, so that the Newtonian steady
// centreline velocity is U0 = rho g L^2/(8 eta0) = 1 and t~ = t, u~ = u. Tait EOS with c0 = 30 (the
// overshoot reaches 3.25 U0: Ma <= 0.11), kT = 0, quintic kernel at 3 Delta, the corrected velocity
// gradient; the wall particles carry the conformation of the fluid next to them.
// The background pressure follows the largest elastic tension: near the walls the flow stretches the
// dumbbells to c_xx ~ 2 (tau gamma_dot_w)^2 (gamma_dot_w ~ 4 u_peak/L), so Pi_xx = P - tau_xx turns
// tensile and the particles clump (the tensile instability of SPH) unless P_b is about a tenth of
// tau_xx,max = 2 G (tau gamma_dot_w)^2: E = 1.375 (tau_xx,max ~ 420) broke up at t~ = 0.85 with P_b = 1
// and at 1.3 with P_b = 20, and ran past t~ = 3 with 50 or 100. A P_b much larger than rho U^2 locks the
// kT = 0 lattice rows instead: E = 0.5 (tau_xx,max ~ 70) peaked at t~ = 0.394 with P_b = 20 and at
// 0.381 with 100 (series 0.398), E = 1.375 3 % low with 300. So P_b = 50, 10, 1 for E = 1.375, 0.5, 0.1.
// Checked: the centreline velocity (the two middle rows) against time, its overshoot amplitude and
// time within 2 % (measured and reference taken alike from the samples, the peak refined by a parabola
// through the three highest), the profiles at t~ = 0.25, 0.5, 1 within 3 % (L2 error over the rows
// normalised by U0).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "analytic_flows.hpp"
#include "profile_comparison.hpp"
#include "sdpd/app/simulation.hpp"
#include "sdpd/config/case_reader.hpp"
#include "validation_report.hpp"

namespace sdpd {
namespace {

struct WatersKingCase {
  double E, beta;
  double backgroundPressure;
  int across = 40;
};

std::string caseToml(const WatersKingCase& w) {
  const double dx = 1.0 / w.across, thin = 8 * dx;
  return fmt::format(R"(
[system]
dimension = 2
box = [{thin:.17g}, 1.0]
periodic = [true, false]
[lattice]
spacing = {dx:.17g}
[fluid]
density = 1.0
shear_viscosity = {etaS:.17g}
kT = 0.0
eos = {{ type = "tait", sound_speed = 30.0, background_pressure = {pb:.17g} }}
[kernel]
type = "quintic"
cutoff = {rc:.17g}
[body_force]
acceleration = [8.0, 0.0]
[[walls]]
axis = "y"
side = "low"
[[walls]]
axis = "y"
side = "high"
[viscoelastic]
relaxation_time = {tau:.17g}
polymer_viscosity = {etaP:.17g}
)",
                     fmt::arg("thin", thin), fmt::arg("dx", dx), fmt::arg("etaS", w.beta), fmt::arg("rc", 3 * dx),
                     fmt::arg("tau", w.E), fmt::arg("etaP", 1 - w.beta), fmt::arg("pb", w.backgroundPressure));
}

// The time and value of the largest sample, refined by a parabola through it and its neighbours.
std::array<double, 2> peak(const std::vector<double>& t, const std::vector<double>& u) {
  std::size_t k = 1;
  for (std::size_t i = 1; i + 1 < u.size(); ++i)
    if (u[i] > u[k]) k = i;
  const double a = u[k - 1], b = u[k], c = u[k + 1], h = t[k + 1] - t[k];
  const double shift = 0.5 * (a - c) / (a - 2 * b + c);
  return {t[k] + shift * h, b - 0.25 * (a - c) * shift};
}

struct WatersKingResult {
  std::array<double, 2> peakSim, peakRef;
  std::vector<double> profileErrors;  // at kProfileTimes
};
const std::vector<double> kProfileTimes{0.25, 0.5, 1.0};

WatersKingResult runWatersKing(const WatersKingCase& w, double endTime, report::Curves& curves, int centrePanel,
                               int profilePanel) {
  Simulation sim(parseCase(caseToml(w), "waters_king.toml"));
  const Reference ref = [&w](double y, double t) { return analytic::watersKing(y, t, w.E, w.beta); };
  const std::string series = fmt::format("E = {}, β = {:.4g}", w.E, w.beta);
  std::vector<double> times, sim0, ref0;
  WatersKingResult r;
  std::size_t nextProfile = 0;
  const int middle = w.across / 2;
  while (sim.time() < endTime) {
    for (int k = 0; k < 10; ++k) sim.step();
    ProfileComparison now(w.across, 1.0);
    now.sample(sim.allParticles(), ref, sim.time());
    const ProfileCurve p = now.curve(series);
    const auto mid = [&](const std::vector<double>& v) { return 0.5 * (v[middle - 1] + v[middle]); };
    times.push_back(sim.time());
    sim0.push_back(mid(p.simulated));
    ref0.push_back(mid(p.reference));
    if (times.size() % 10 == 0)
      curves.add(centrePanel, series, {.x = sim.time(), .measured = sim0.back(), .reference = ref0.back()});
    if (nextProfile < kProfileTimes.size() && sim.time() >= kProfileTimes[nextProfile] - 0.5 * sim.dt() * 10) {
      double sum = 0;
      for (int k = 0; k < w.across; ++k) {
        const double d = p.simulated[static_cast<std::size_t>(k)] - p.reference[static_cast<std::size_t>(k)];
        sum += d * d;
        curves.add(profilePanel, fmt::format("{}, t = {}", series, kProfileTimes[nextProfile]),
                   {.x = (k + 0.5) / w.across, .measured = p.simulated[static_cast<std::size_t>(k)],
                    .reference = p.reference[static_cast<std::size_t>(k)]});
      }
      r.profileErrors.push_back(std::sqrt(sum / w.across));  // U0 = 1
      ++nextProfile;
    }
  }
  r.peakSim = peak(times, sim0);
  r.peakRef = peak(times, ref0);
  fmt::print("{}, {} across: peak u = {:.4f} at t = {:.4f} (series {:.4f} at {:.4f}); profile L2/U0 at t = 0.25, "
             "0.5, 1: {:.4f} {:.4f} {:.4f}; dt = {:.3g}\n",
             series, w.across, r.peakSim[1], r.peakSim[0], r.peakRef[1], r.peakRef[0], r.profileErrors.at(0),
             r.profileErrors.at(1), r.profileErrors.at(2), sim.dt());
  return r;
}

void checkWatersKing(const std::vector<WatersKingCase>& cases, double endTime) {
  report::Curves curves("Start-up Poiseuille flow of an Oldroyd-B fluid (2D, quintic 3 Δ)",
                        "Markers: sdpd, v_x of the middle rows (top) and of every row (bottom), kT = 0; lines: the "
                        "series of Waters & King (1970) at the same particles. Units: L, ρL²/η₀, U0 = ρgL²/(8η₀).");
  const int centre = curves.panel("t η₀/(ρL²)", "u_centre / U0");
  const int profile = curves.panel("y / L", "u / U0");
  for (const WatersKingCase& w : cases) {
    const WatersKingResult r = runWatersKing(w, endTime, curves, centre, profile);
    const std::string at = fmt::format("E = {}, β = {:.4g}, {} across", w.E, w.beta, w.across);
    report::expectRelative("overshoot of the centreline velocity, " + at, r.peakSim[1], r.peakRef[1], 0.02);
    report::expectRelative("time of the overshoot, " + at, r.peakSim[0], r.peakRef[0], 0.02);
    for (std::size_t k = 0; k < kProfileTimes.size(); ++k)
      report::expectBelow(fmt::format("L2 error of the profile / U0 at t = {}, {}", kProfileTimes[k], at),
                          r.profileErrors[k], 0.03);
  }
  curves.write();
}

// The series against tabulated centreline values at (E, beta) = (1.375, 1/11), (0.5, 0.1), (0.1, 0.1) at
// t = 0.1 ... 5 (4 digits), against the centreline velocities of OpenFOAM-dev's WatersKing utility for its
// tutorial case (half-width h = 1, nu_p = 1, nu_s = 0.1, lambda = 5: E = 1.375, beta = 1/11; U(t) at
// t = 1, 2, 5, 10, 20 over its U0 = 2.2727, at t~ = t eta0/(rho (2h)^2) = 0.275 t), and its t = 0 and steady limits.
TEST(WatersKingSeries, MatchesTabulatedCentrelineValues) {
  const double table[3][7] = {{0.7999, 1.9568, 3.1421, 2.2811, 0.2558, 1.2966, 0.9950},
                              {0.7997, 1.8550, 2.0986, 0.7166, 1.1163, 0.9880, 1.0013},
                              {0.7950, 1.2413, 1.0056, 1.0038, 1.0000, 1.0000, 1.0000}};
  const double times[7] = {0.1, 0.25, 0.5, 1, 2, 3, 5};
  const double sets[3][2] = {{1.375, 1.0 / 11}, {0.5, 0.1}, {0.1, 0.1}};
  for (int s = 0; s < 3; ++s)
    for (int k = 0; k < 7; ++k)
      EXPECT_NEAR(analytic::watersKing(0.5, times[k], sets[s][0], sets[s][1]), table[s][k], 6e-5) << s << " " << k;
  const double openFoam[5][2] = {{1, 4.8399}, {2, 7.3172}, {5, 2.0061}, {10, 2.6864}, {20, 2.3652}};
  for (const auto& [t, u] : openFoam)
    EXPECT_NEAR(analytic::watersKing(0.5, 0.275 * t, 1.375, 1.0 / 11), u / 2.2727, 1e-4) << "t = " << t;
  EXPECT_NEAR(analytic::watersKing(0.3, 0, 1.375, 1.0 / 11), 0, 1e-9);  // the truncated tail
  EXPECT_NEAR(analytic::watersKing(0.3, 200, 0.5, 0.1), 4 * 0.3 * 0.7, 1e-9);
}

// Quick: the oscillatory case E = 1.375, beta = 1/11 to t = 1.2 (past the overshoot at 0.605).
TEST(WatersKing2D, OscillatoryStartupMatchesSeries) { checkWatersKing({{1.375, 1.0 / 11, 50}}, 1.2); }

// Full: the three sets of the issue at 40 across to t = 3, and E = 1.375 at 20 and 80 across (resolution study).
TEST(WatersKing2DFull, ThreeElasticityNumbersAndResolution) {
  checkWatersKing({{1.375, 1.0 / 11, 50}, {0.5, 0.1, 10}, {0.1, 0.1, 1}, {1.375, 1.0 / 11, 50, 20}, {1.375, 1.0 / 11, 50, 80}},
                  3);
}

}  // namespace
}  // namespace sdpd

// Ideal chains (tests/cases/polymers/ideal_chains_3d.toml): FENE bonds only, no non-bonded force, no
// solvent, a Langevin thermostat. Their bonds are independent random vectors, so whatever the bond
// distribution (Doi & Edwards 1986, ch. 2 and 4):
//   <R_e^2>/<R_g^2> = 6N/(N + 1),   <R_g^2> = <b^2> (N^2 - 1)/(6N),
//   <|X_p|^2> = <b^2>/(8 N sin^2(p pi/2N)) for every Rouse mode p = 1 .. N-1 (analysis/chain_statistics.hpp),
// each checked within 3 % with the measured <b^2>. The averages are over the chains and, in blocks, over
// time (the standard errors from the spread of the block means). Quick: N = 8; Full: N = 8, 16, 32.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "cases/case_text.hpp"
#include "sdpd/analysis/chain_statistics.hpp"
#include "sdpd/app/simulation.hpp"
#include "sdpd/config/case_reader.hpp"
#include "sdpd/domain/box.hpp"
#include "thermal_equilibrium.hpp"
#include "validation_report.hpp"

namespace sdpd {
namespace {

using thermal::blockMean;
using thermal::Clock;
using thermal::MeanError;
using thermal::secondsSince;

struct IdealChains {
  MeanError ratio, rg2, bond2;
  std::vector<MeanError> modes;  // <|X_p|^2>, p = 1 .. N-1
};

// `chains` chains of n beads; after `equilibration` steps, samples every `every` steps over `blocks`
// blocks of `blockSteps`.
IdealChains runIdealChains(long n, long chains, long equilibration, int blocks, long blockSteps, long every) {
  const auto t0 = Clock::now();
  Simulation sim(parseCase(caseText("polymers/ideal_chains_3d.toml"), "ideal_chains_3d.toml",
                           {fmt::format("polymers.0.beads={}", n), fmt::format("polymers.0.chains={}", chains),
                            "output.polymers.start_step=0"}));
  for (long s = 0; s < equilibration; ++s) sim.step();
  const ParticleStore& p = sim.particles();
  std::vector<Real> ratio, rg2, bond2;
  std::vector<std::vector<Real>> modes(static_cast<std::size_t>(n - 1));
  std::vector<Vec3> r(p.nLocal());
  for (long s = 0; s < blocks * blockSteps; ++s) {
    sim.step();
    if ((s + 1) % every != 0) continue;
    for (std::size_t i = 0; i < p.nLocal(); ++i) r[p.id[i]] = unwrappedPosition(sim.box(), p, i);
    ChainShape mean;
    std::vector<Real> x2(static_cast<std::size_t>(n - 1), 0.0);
    for (long c = 0; c < chains; ++c) {
      const std::span<const Vec3> beads(r.data() + static_cast<std::size_t>(c * n), static_cast<std::size_t>(n));
      const ChainShape shape = chainShape(beads);
      mean.rg2 += shape.rg2 / static_cast<Real>(chains);
      mean.re2 += shape.re2 / static_cast<Real>(chains);
      mean.bond2 += shape.bond2 / static_cast<Real>(chains);
      const std::vector<Vec3> x = rouseModes(beads);
      for (std::size_t k = 0; k < x.size(); ++k) x2[k] += dot(x[k], x[k]) / static_cast<Real>(chains);
    }
    ratio.push_back(mean.re2 / mean.rg2);
    rg2.push_back(mean.rg2);
    bond2.push_back(mean.bond2);
    for (std::size_t k = 0; k < x2.size(); ++k) modes[k].push_back(x2[k]);
  }
  IdealChains out{blockMean(ratio, blocks), blockMean(rg2, blocks), blockMean(bond2, blocks), {}};
  for (const auto& m : modes) out.modes.push_back(blockMean(m, blocks));
  fmt::print("N = {}: Re2/Rg2 = {:.4f} +- {:.4f} (ideal {:.4f}), Rg2 = {:.5f} +- {:.5f}, b2 = {:.5f}  ({:.1f} s)\n", n,
             out.ratio.mean, out.ratio.error, 6.0 * static_cast<Real>(n) / static_cast<Real>(n + 1), out.rg2.mean,
             out.rg2.error, out.bond2.mean, secondsSince(t0));
  return out;
}

void checkIdealChains(const std::vector<long>& sizes, long chains, long equilibration, int blocks, long blockSteps) {
  report::Curves curves(
      "Ideal chains: statics of the discrete chain",
      fmt::format("Bead-spring chains with FENE bonds (K = 30 k_BT/σ², R0 = 1.5σ), no other force between "
                  "beads, no solvent, a Langevin thermostat (γ = 0.5/τ); {} chains per length, mean ± standard "
                  "error over {} blocks of {} steps (dt = 0.01τ). Left: ⟨|X_p|²⟩ of the Rouse modes against "
                  "the exact discrete-chain result ⟨b²⟩/(8N sin²(pπ/2N)) with the measured ⟨b²⟩ (lines). Right: "
                  "⟨R_e²⟩/⟨R_g²⟩ against 6N/(N + 1).",
                  chains, blocks, blockSteps));
  const int modePanel = curves.panel("mode p", "⟨|X_p|²⟩ / σ²", report::Scale::Log, report::Scale::Log);
  const int ratioPanel = curves.panel("beads N", "⟨R_e²⟩/⟨R_g²⟩");
  for (long n : sizes) {
    const IdealChains r = runIdealChains(n, chains, equilibration, blocks, blockSteps, 10);
    const Real ideal = 6.0 * static_cast<Real>(n) / static_cast<Real>(n + 1);
    curves.add(
        ratioPanel, "R_e²/R_g²",
        {.x = static_cast<double>(n), .measured = r.ratio.mean, .measuredError = r.ratio.error, .reference = ideal});
    report::expectRelative(fmt::format("<Re^2>/<Rg^2> at N = {} vs 6N/(N+1) (relative)", n), r.ratio.mean, ideal, 0.03,
                           r.ratio.error);
    const Real rg2 = r.bond2.mean * static_cast<Real>(n * n - 1) / (6.0 * static_cast<Real>(n));
    report::expectRelative(fmt::format("<Rg^2> at N = {} vs <b^2>(N^2-1)/(6N) (relative)", n), r.rg2.mean, rg2, 0.03,
                           r.rg2.error);
    Real worst = 0;
    for (long p = 1; p < n; ++p) {
      const MeanError& m = r.modes[static_cast<std::size_t>(p - 1)];
      const Real exact = idealRouseModeSquare(n, p, r.bond2.mean);
      curves.add(modePanel, fmt::format("N = {}", n),
                 {.x = static_cast<double>(p), .measured = m.mean, .measuredError = m.error, .reference = exact});
      worst = std::max(worst, std::abs(m.mean / exact - 1));
    }
    fmt::print("N = {}: max over p of |<X_p^2>/exact - 1| = {:.4f}\n", n, worst);
    report::expectBelow(fmt::format("max over p of |<X_p^2>/exact - 1| at N = {}", n), worst, 0.03);
  }
  curves.write();
}

TEST(IdealChainStatics, DiscreteRouseModes) { checkIdealChains({8}, 200, 1000, 20, 500); }

TEST(IdealChainStatics, DiscreteRouseModesFull) { checkIdealChains({8, 16, 32}, 200, 4000, 20, 2000); }

}  // namespace
}  // namespace sdpd

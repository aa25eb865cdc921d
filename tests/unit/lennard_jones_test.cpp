// The Lennard-Jones interaction (forcefield/lennard_jones.hpp, interactions/lennard_jones_pair.hpp): the
// pair force is -dU/dr for every shift and vanishes beyond the cutoff; the pass of a Simulation equals
// a brute-force sum over the listed type pairs (forces, virial, energy) and obeys Newton's third law;
// the [[interactions]] entry is read with its defaults, refused with the key's message when wrong and
// written back by resolvedCaseToml unchanged.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "cases/case_text.hpp"
#include "energy_drift.hpp"
#include "sdpd/app/simulation.hpp"
#include "sdpd/config/case_reader.hpp"
#include "sdpd/config/interaction_kind.hpp"
#include "sdpd/config/registry.hpp"
#include "sdpd/core/error.hpp"
#include "sdpd/forcefield/lennard_jones.hpp"

namespace sdpd {
namespace {

const Real kWcaCutoff = std::pow(2.0, 1.0 / 6);

Real energyAt(Real r, const LennardJonesCoefficients& c) { return lennardJones({r, 0, 0}, r * r, c).energy; }

// F(r) = -dU/dr by a central difference, for the three shifts and a few distances; at and beyond r_c
// nothing; U and F at r_c- as the shift makes them.
TEST(LennardJonesPair, ForceIsMinusTheDerivativeOfTheEnergy) {
  for (LjShift shift : {LjShift::None, LjShift::Energy, LjShift::Force}) {
    const LennardJonesCoefficients c(1.3, 0.9, 2.2, shift);
    for (Real r : {0.8, 0.95, 1.01, 1.3, 1.7, 2.1}) {
      const Real h = 1e-5 * r;
      const Real dUdr = (energyAt(r + h, c) - energyAt(r - h, c)) / (2 * h);
      // along x: the force on i is F(r) e_x
      const PairResult res = lennardJones({r, 0, 0}, r * r, c);
      EXPECT_NEAR(res.force.x, -dUdr, 1e-7 * std::max(1.0, std::abs(dUdr))) << nameOf(shift) << " r = " << r;
      EXPECT_NEAR(res.virial, r * res.force.x, 1e-14 * std::max(1.0, std::abs(res.virial)));
    }
    for (Real r : {2.2, 2.5}) {
      const PairResult beyond = lennardJones({0, r, 0}, r * r, c);
      EXPECT_EQ(beyond.energy, 0.0);
      EXPECT_EQ(norm(beyond.force), 0.0);
    }
    const Real below = 2.2 * (1 - 1e-12);
    const PairResult edge = lennardJones({below, 0, 0}, below * below, c);
    const Real s6 = std::pow(0.9 / 2.2, 6);
    const Real uCut = 4 * 1.3 * (s6 * s6 - s6), fCut = 24 * 1.3 * (2 * s6 * s6 - s6) / 2.2;
    EXPECT_NEAR(edge.energy, shift == LjShift::None ? uCut : 0.0, 1e-10);
    EXPECT_NEAR(edge.force.x, shift == LjShift::Force ? 0.0 : fCut, 1e-10);
  }
}

// WCA: U(sigma) = epsilon, U = F = 0 at the minimum 2^(1/6) sigma where it is cut.
TEST(LennardJonesPair, WcaIsTheShiftedRepulsiveBranch) {
  const LennardJonesCoefficients c(2.0, 1.5, 1.5 * kWcaCutoff, LjShift::Energy);
  EXPECT_NEAR(energyAt(1.5, c), 2.0, 1e-14);
  const Real below = 1.5 * kWcaCutoff * (1 - 1e-9);
  EXPECT_NEAR(energyAt(below, c), 0.0, 1e-12);
  EXPECT_NEAR(lennardJones({below, 0, 0}, below * below, c).force.x, 0.0, 1e-7);
  EXPECT_GT(lennardJones({1.4, 0, 0}, 1.4 * 1.4, c).force.x, 0.0);  // repulsive
}

// The WCA fluid case with fewer particles: 6^3 at the same density.
std::string smallFluid(const std::string& extra = "") { return caseText("wca_fluid_3d.toml") + extra; }
const std::vector<std::string> kSmallBox = {"system.box=[6.563429036687327,6.563429036687327,6.563429036687327]",
                                            "dpd.gamma=0.0"};

struct BruteForce {
  std::array<std::vector<Real>, 3> f;
  Real virial = 0, energy = 0;
};

// Every pair of local particles once, at its minimum image along the periodic axes, through the pair
// potential, for the listed type pairs only.
BruteForce bruteForce(const ParticleStore& p, const Box& box, const LennardJonesParams& lj) {
  const LennardJonesCoefficients c(lj.epsilon, lj.sigma, lj.cutoff, lj.shift);
  BruteForce out;
  for (auto& fa : out.f) fa.assign(p.nLocal(), 0.0);
  for (std::size_t i = 0; i < p.nLocal(); ++i)
    for (std::size_t j = i + 1; j < p.nLocal(); ++j) {
      std::array<int, 2> types{p.type[i], p.type[j]};
      std::sort(types.begin(), types.end());
      if (std::find(lj.pairs.begin(), lj.pairs.end(), types) == lj.pairs.end()) continue;
      Vec3 rij = p.position(i) - p.position(j);
      for (int a = 0; a < box.dim; ++a)
        if (box.periodic[a]) rij[a] -= box.length(a) * std::round(rij[a] / box.length(a));
      const PairResult res = lennardJones(rij, dot(rij, rij), c);
      for (int a = 0; a < 3; ++a) {
        out.f[a][i] += res.force[a];
        out.f[a][j] -= res.force[a];
      }
      out.virial += res.virial;
      out.energy += res.energy;
    }
  return out;
}

const LennardJonesParams& ljOf(const CaseConfig& c) {
  return dynamic_cast<const ParamsOf<LennardJonesParams>&>(*c.interactions.at(0).params).value;
}

// Compares the forces of the Simulation's last force evaluation with the brute-force sums. With
// dpd.a = dpd.gamma = 0 the DPD pair force is zero, so the forces are the Lennard-Jones forces.
void expectBruteForce(const Simulation& sim) {
  const ParticleStore& p = sim.particles();
  const BruteForce ref = bruteForce(p, sim.box(), ljOf(sim.config()));
  Real maxF = 0, maxDiff = 0;
  Vec3 total;
  for (std::size_t i = 0; i < p.nLocal(); ++i)
    for (int a = 0; a < 3; ++a) {
      maxF = std::max(maxF, std::abs(ref.f[a][i]));
      maxDiff = std::max(maxDiff, std::abs(p.f[a][i] - ref.f[a][i]));
      total[a] += p.f[a][i];
    }
  ASSERT_GT(maxF, 1.0);
  EXPECT_LT(maxDiff / maxF, 1e-12);
  EXPECT_LT(norm(total), 1e-11 * maxF);  // Newton's third law
  const ThermoSample t = sim.thermo();
  EXPECT_NEAR(t.potentialEnergy, ref.energy, 1e-12 * std::abs(ref.energy));
  const Real volume = sim.system().fluidVolume(), n = static_cast<Real>(p.nLocal());
  const Real kinetic = t.kineticTemperature * 3 * (n - 1);  // sum m |c - c_cm|^2
  EXPECT_NEAR(t.pressure, (kinetic + ref.virial) / (3 * volume), 1e-12 * std::abs(t.pressure));
}

class LennardJonesPass : public ::testing::TestWithParam<std::string> {};

// The attractive fluid at 2.5 sigma with each shift, and WCA: after a few steps off the lattice.
TEST_P(LennardJonesPass, MatchesBruteForceSumOverPairs) {
  std::vector<std::string> sets = kSmallBox;
  sets.push_back("interactions.0.cutoff=" + GetParam().substr(0, GetParam().find(' ')));
  sets.push_back("interactions.0.shift=" + GetParam().substr(GetParam().find(' ') + 1));
  Simulation sim(parseCase(smallFluid(), "lj.toml", sets));
  for (int k = 0; k < 10; ++k) sim.step();
  expectBruteForce(sim);
}

INSTANTIATE_TEST_SUITE_P(Cutoffs, LennardJonesPass,
                         ::testing::Values("2.5 none", "2.5 energy", "2.5 force", "1.122462048309373 energy"),
                         [](const ::testing::TestParamInfo<std::string>& tp) {
                           std::string name = tp.param;
                           std::replace(name.begin(), name.end(), '.', '_');
                           std::replace(name.begin(), name.end(), ' ', '_');
                           return name;
                         });

// Only the listed type pairs interact: in a channel, fluid-wall alone (the fluid particles feel the
// walls and not each other; wall-wall pairs have no force either way).
TEST(LennardJonesTypes, OnlyTheListedPairsInteract) {
  const std::string channel = caseText("lennard_jones/fluid_wall_channel.toml");
  Simulation sim(parseCase(channel, "lj_walls.toml"));
  for (int k = 0; k < 5; ++k) sim.step();
  const CaseConfig& c = sim.config();
  EXPECT_EQ(ljOf(c).pairs, (std::vector<std::array<int, 2>>{{0, 1}}));
  const ParticleStore& p = sim.particles();
  const BruteForce ref = bruteForce(p, sim.box(), ljOf(c));
  Real maxF = 0, maxDiff = 0;
  for (std::size_t i = 0; i < p.nLocal(); ++i) {
    if (p.isWall(i)) continue;  // frozen: their force is not integrated
    for (int a = 0; a < 3; ++a) {
      maxF = std::max(maxF, std::abs(ref.f[a][i]));
      maxDiff = std::max(maxDiff, std::abs(p.f[a][i] - ref.f[a][i]));
    }
  }
  ASSERT_GT(maxF, 0.1);
  EXPECT_LT(maxDiff / maxF, 1e-12);
}

// Without a thermostat (dpd.gamma = 0: no dissipative and no random force) velocity Verlet conserves
// E_kin + U up to an error of order dt^2: halving dt quarters the largest deviation over the same time.
// WCA: U and F are continuous at the cutoff.
TEST(LennardJonesEnergy, ConservedToSecondOrderInTheTimeStep) {
  auto deviation = [](Real dt) {
    std::vector<std::string> sets = kSmallBox;
    sets.push_back(fmt::format("time.dt={}", dt));
    Simulation sim(parseCase(smallFluid(), "lj_nve.toml", sets));
    return maxEnergyDeviationPerParticle(sim, 0.5);
  };
  const Real d1 = deviation(0.004), d2 = deviation(0.002), d3 = deviation(0.001);
  fmt::print("max |E - E0| / N over t = 0.5: dt 0.004: {:.3e}, 0.002: {:.3e}, 0.001: {:.3e}\n", d1, d2, d3);
  EXPECT_LT(d1, 2e-3 * 0.9);  // 0.2 % of k_BT per particle at dt = 0.004
  EXPECT_NEAR(d1 / d2, 4, 0.6);
  EXPECT_NEAR(d2 / d3, 4, 0.6);
}

std::string errorOf(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    parseCase(text, "lj.toml", sets);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(LennardJonesCase, DefaultsErrorsAndRoundTrip) {
  const std::string full = caseText("wca_fluid_3d.toml");
  const std::string minimal =
      full.substr(0, full.find("[[interactions]]")) + "[[interactions]]\ntype = \"lj\"\ncutoff = 2.5\n";
  const CaseConfig c = parseCase(minimal, "lj.toml");
  ASSERT_EQ(c.interactions.size(), 1u);
  const LennardJonesParams& lj = ljOf(c);
  const int fluid = registry::particleTypes(c).id("fluid");
  EXPECT_EQ(lj.pairs, (std::vector<std::array<int, 2>>{{fluid, fluid}}));
  EXPECT_EQ(lj.epsilon, 1.0);
  EXPECT_EQ(lj.sigma, 1.0);
  EXPECT_EQ(lj.cutoff, 2.5);
  EXPECT_EQ(lj.shift, LjShift::Energy);
  // resolvedCaseToml writes every key; read again, it is the same case.
  CaseConfig back = parseCase(resolvedCaseToml(c), "resolved.toml");
  back.sourceFile = c.sourceFile;
  EXPECT_TRUE(back == c) << resolvedCaseToml(c);
  EXPECT_FALSE(parseCase(minimal, "lj.toml", {"interactions.0.sigma=1.1"}) == c);

  const std::string noCutoff = minimal.substr(0, minimal.find("cutoff = 2.5"));
  EXPECT_NE(errorOf(noCutoff).find("interactions[0].cutoff is missing: expected a number > 0"), std::string::npos)
      << errorOf(noCutoff);
  // Each override, refused with this part of the message.
  const std::pair<std::string, std::string> refused[] = {
      {"interactions.0.type=ljx", "interactions[0].type = 'ljx': unknown name; allowed: lj"},
      {"interactions.0.sigma=-1.0", "interactions[0].sigma = -1.0: must be > 0"},
      {"interactions.0.cutoff=6.0", "interactions[0].cutoff = 6.0: at most half the periodic box length system.box[0]"},
      {"interactions.0.pairs=[[\"fluid\",\"solvent\"]]", "interactions[0].pairs[0]"},
      {"interactions.0.shift=\"both\"", "interactions[0].shift = 'both': unknown name; allowed: none, energy, force"},
      {"interactions.0.epsilon_=1.0", "interactions[0].epsilon_"},
  };
  for (const auto& [set, message] : refused) {
    const std::string error = errorOf(minimal, {set});
    EXPECT_NE(error.find(message), std::string::npos) << set << ": " << error;
  }
}

}  // namespace
}  // namespace sdpd

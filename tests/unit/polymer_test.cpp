// Polymers: the bond potentials (interactions/bond_potential.hpp) are -dU/dr; the chain statistics
// (analysis/chain_statistics.hpp) of known conformations, and the exact ideal-chain Rouse amplitudes
// against the modes of single-bond chains; the placement of the chains (polymers/chain_builder.hpp):
// bond lengths, distances, determinism; the bond pass of a Simulation against a direct sum over the
// bonds (forces, virial, energy, Newton's third law) and the stretched-bond error; the [[polymers]] keys.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "cases/case_text.hpp"
#include "energy_drift.hpp"
#include "sdpd/analysis/chain_statistics.hpp"
#include "sdpd/app/simulation.hpp"
#include "sdpd/config/case_reader.hpp"
#include "sdpd/core/error.hpp"
#include "sdpd/domain/box.hpp"
#include "sdpd/interactions/bond_potential.hpp"
#include "sdpd/io/vtk_writer.hpp"
#include "sdpd/particles/structure_fields.hpp"
#include "sdpd/polymers/bond_topology.hpp"
#include "sdpd/polymers/chain_builder.hpp"

namespace sdpd {
namespace {

const BondPotential kFene{BondStyle::Fene, 30, 1.5, 0};
const BondPotential kHarmonic{BondStyle::Harmonic, 12, 3.0, 0.8};

// F(r) = -dU/dr by central differences, the force along r_ij.
TEST(BondPotential, ForceIsMinusTheDerivativeOfTheEnergy) {
  for (const BondPotential& b : {kFene, kHarmonic})
    for (Real r : {0.3, 0.7, 0.97, 1.2, 1.45}) {
      const Real h = 1e-6 * r;
      const Real dUdr = (b.energy((r + h) * (r + h)) - b.energy((r - h) * (r - h))) / (2 * h);
      EXPECT_NEAR(b.forceOverR(r * r) * r, -dUdr, 1e-7 * std::max(1.0, std::abs(dUdr))) << nameOf(b.style) << r;
    }
  // U(0) = 0 for FENE, U(r0) = 0 for harmonic; FENE is attractive everywhere and undefined from R0 on.
  EXPECT_EQ(kFene.energy(0), 0.0);
  EXPECT_EQ(kHarmonic.energy(0.8 * 0.8), 0.0);
  EXPECT_LT(kFene.forceOverR(0.01), 0.0);
  EXPECT_TRUE(kFene.valid(1.4999 * 1.4999));
  EXPECT_FALSE(kFene.valid(1.5 * 1.5));
}

// A straight chain of N beads a apart: R_g^2 = a^2 (N^2 - 1)/12, R_e^2 = (N - 1)^2 a^2, b^2 = a^2; its
// Rouse modes do not change with a translation.
TEST(ChainStatistics, StraightChain) {
  const long n = 7;
  const Real a = 0.9;
  std::vector<Vec3> r, shifted;
  for (long k = 0; k < n; ++k) {
    r.push_back({a * static_cast<Real>(k), 0, 0});
    shifted.push_back(r.back() + Vec3{3, -2, 5});
  }
  const ChainShape s = chainShape(r);
  EXPECT_NEAR(s.rg2, a * a * (n * n - 1) / 12.0, 1e-13);
  EXPECT_NEAR(s.re2, (n - 1) * (n - 1) * a * a, 1e-12);
  EXPECT_NEAR(s.bond2, a * a, 1e-14);
  EXPECT_NEAR(s.centre.x, a * (n - 1) / 2.0, 1e-14);
  const std::vector<Vec3> x = rouseModes(r), y = rouseModes(shifted);
  ASSERT_EQ(x.size(), static_cast<std::size_t>(n - 1));
  for (std::size_t p = 0; p < x.size(); ++p) EXPECT_NEAR(norm(x[p] - y[p]), 0.0, 1e-13);
}

// <|X_p|^2> of a chain of independent bonds is sum_k <b_k^2> |X_p(chain with bond k alone)|^2/b^2: the
// sum over the N - 1 single-bond chains equals the closed form b^2/(8 N sin^2(p pi/2N)) for every p.
TEST(ChainStatistics, IdealRouseAmplitudesAreTheSumOverSingleBonds) {
  for (long n : {2L, 5L, 16L}) {
    std::vector<Real> sum(static_cast<std::size_t>(n - 1), 0.0);
    for (long k = 0; k + 1 < n; ++k) {
      std::vector<Vec3> r;
      for (long m = 0; m < n; ++m) r.push_back({m > k ? 1.0 : 0.0, 0, 0});
      const std::vector<Vec3> x = rouseModes(r);
      for (std::size_t p = 0; p < x.size(); ++p) sum[p] += dot(x[p], x[p]);
    }
    for (long p = 1; p < n; ++p)
      EXPECT_NEAR(sum[static_cast<std::size_t>(p - 1)], idealRouseModeSquare(n, p, 1.0), 1e-14) << n << " " << p;
  }
  // The continuous chain's p^-2 law is the small-p limit: N b^2/(2 pi^2 p^2).
  EXPECT_NEAR(idealRouseModeSquare(1000, 1, 1.0) / (1000 / (2 * std::numbers::pi * std::numbers::pi)), 1, 1e-6);
}

const std::string kKremerGrest = "polymers/kremer_grest_3d.toml";

Vec3 forceOn(const ParticleStore& p, std::size_t i) { return {p.f[0][i], p.f[1][i], p.f[2][i]}; }

// Consecutive beads `step` apart (unwrapped), every other pair at least min_distance apart through the
// periodic faces, the same chains from the same seed, others from another.
TEST(ChainBuilder, RandomWalksKeepTheirStepAndDistance) {
  const CaseConfig c = parseCase(caseText(kKremerGrest), "kg.toml");
  const std::vector<Vec3> r = placeChains(c);
  const PolymerConfig& pc = c.polymers.at(0);
  ASSERT_EQ(r.size(), static_cast<std::size_t>(pc.chains * pc.beads));
  Real closest = 1e9;
  for (std::size_t i = 0; i < r.size(); ++i) {
    for (int a = 0; a < 3; ++a) EXPECT_TRUE(std::isfinite(r[i][a]));
    if (i % static_cast<std::size_t>(pc.beads) != 0) {
      EXPECT_NEAR(norm(r[i] - r[i - 1]), pc.step, 1e-12);
    }
    for (std::size_t j = i + 1; j < r.size(); ++j) {
      if (j == i + 1 && j % static_cast<std::size_t>(pc.beads) != 0) continue;  // bonded
      Vec3 d = r[i] - r[j];
      for (int a = 0; a < 3; ++a) d[a] -= c.box[a] * std::round(d[a] / c.box[a]);
      closest = std::min(closest, norm(d));
    }
  }
  EXPECT_GE(closest, pc.minDistance);
  EXPECT_EQ(placeChains(c), r);
  const CaseConfig other = parseCase(caseText(kKremerGrest), "kg.toml", {"system.seed=8"});
  EXPECT_NE(placeChains(other), r);
}

// Along a wall axis the walk stays in the fluid region.
TEST(ChainBuilder, StaysInTheRegionAlongAWallAxis) {
  const CaseConfig c =
      parseCase(caseText(kKremerGrest), "kg.toml",
                {"system.periodic=[true,true,false]", "dpd.density=1.0", "walls=[{axis='z'},{axis='z',side='high'}]"});
  for (const Vec3& x : placeChains(c)) {
    EXPECT_GE(x.z, 0.0);
    EXPECT_LE(x.z, c.box[2]);
  }
}

TEST(ChainBuilder, TooManyBeadsForTheirDistanceIsAConfigError) {
  const CaseConfig c =
      parseCase(caseText(kKremerGrest), "kg.toml", {"polymers.0.chains=400", "polymers.0.min_distance=0.96"});
  try {
    placeChains(c);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("min_distance"), std::string::npos) << e.what();
  }
}

// The beads in the store: types, masses, molecules, bonds to their neighbours, image counts that
// unwrap them to the walk.
TEST(ChainBuilder, BeadsCarryTheirChainAndBonds) {
  Simulation sim(parseCase(caseText(kKremerGrest), "kg.toml"));
  const ParticleStore& p = sim.particles();
  const CaseConfig& c = sim.config();
  const std::vector<Vec3> walk = placeChains(c);
  ASSERT_EQ(p.nLocal(), walk.size());
  const auto& molecule = *p.field<std::int64_t>(kMoleculeField);
  const auto& partner = *p.field<std::int64_t>(kBondPartnerField);
  const auto beads = static_cast<std::uint64_t>(c.polymers[0].beads);
  for (std::size_t i = 0; i < p.nLocal(); ++i) {
    const std::uint64_t id = p.id[i];
    EXPECT_EQ(p.types.name(p.type[i]), "bead");
    EXPECT_EQ(molecule[i], static_cast<std::int64_t>(id / beads));
    EXPECT_EQ(partner[2 * i], id % beads == 0 ? -1 : static_cast<std::int64_t>(id - 1));
    EXPECT_EQ(partner[2 * i + 1], id % beads == beads - 1 ? -1 : static_cast<std::int64_t>(id + 1));
    EXPECT_NEAR(norm(unwrappedPosition(sim.box(), p, i) - walk[id]), 0.0, 1e-12);
  }
}

// ParaView snapshots draw the bonds as lines: every bond whose two beads are in the same periodic image
// (the others would cross the box), and the beads carry their molecule.
TEST(ChainOutput, SnapshotsDrawTheBondsAsLines) {
  Simulation sim(parseCase(caseText(kKremerGrest), "kg.toml"));
  for (int k = 0; k < 20; ++k) sim.step();
  const ParticleStore& p = sim.particles();
  const auto beads = static_cast<std::uint64_t>(sim.config().polymers[0].beads);
  std::vector<std::size_t> index(p.nLocal());
  for (std::size_t i = 0; i < p.nLocal(); ++i) index[p.id[i]] = i;
  std::size_t drawn = 0, crossing = 0;
  for (std::uint64_t id = 0; id + 1 < p.nLocal(); ++id) {
    if (id % beads == beads - 1) continue;
    const std::size_t i = index[id], j = index[id + 1];
    const bool same = std::equal(p.image.begin() + 3 * i, p.image.begin() + 3 * i + 3, p.image.begin() + 3 * j);
    (same ? drawn : crossing) += 1;
  }
  ASSERT_GT(drawn, 0u);
  const std::string vtp = vtpText(p);
  EXPECT_NE(vtp.find(fmt::format("NumberOfLines=\"{}\"", drawn)), std::string::npos) << crossing;
  EXPECT_NE(vtp.find("Name=\"molecule\""), std::string::npos);
}

// The force of the bond pass equals a direct sum over the bonds at their minimum image (the WCA pair
// switched off: the only force between beads is the bonds'), after a few steps.
TEST(BondPass, MatchesADirectSumOverTheBonds) {
  for (const std::string bond : {"fene", "harmonic"}) {
    std::vector<std::string> sets = {"interactions=[]", "polymers.0.bond=" + bond};
    if (bond == "harmonic") sets.push_back("polymers.0.rest_length=0.9");
    Simulation sim(parseCase(caseText(kKremerGrest), "kg.toml", sets));
    for (int k = 0; k < 5; ++k) sim.step();
    const ParticleStore& p = sim.particles();
    const PolymerConfig& pc = sim.config().polymers[0];
    const BondPotential b{pc.bond, pc.stiffness, pc.maxLength, pc.restLength};
    std::vector<std::size_t> index(p.nLocal());
    for (std::size_t i = 0; i < p.nLocal(); ++i) index[p.id[i]] = i;
    std::vector<Vec3> f(p.nLocal());
    Real energy = 0, virial = 0;
    for (std::size_t id = 0; id + 1 < p.nLocal(); ++id) {
      if ((id + 1) % static_cast<std::size_t>(pc.beads) == 0) continue;
      const std::size_t i = index[id], j = index[id + 1];
      Vec3 rij = p.position(i) - p.position(j);
      for (int a = 0; a < 3; ++a) rij[a] -= sim.box().length(a) * std::round(rij[a] / sim.box().length(a));
      const Vec3 fij = rij * b.forceOverR(dot(rij, rij));
      f[i] += fij;
      f[j] -= fij;
      energy += b.energy(dot(rij, rij));
      virial += dot(rij, fij);
    }
    Real maxF = 0, maxDiff = 0;
    Vec3 total;
    for (std::size_t i = 0; i < p.nLocal(); ++i) {
      maxF = std::max(maxF, norm(f[i]));
      maxDiff = std::max(maxDiff, norm(forceOn(p, i) - f[i]));
      total += forceOn(p, i);
    }
    ASSERT_GT(maxF, 1.0) << bond;
    EXPECT_LT(maxDiff / maxF, 1e-12) << bond;
    EXPECT_LT(norm(total), 1e-11 * maxF) << bond;
    EXPECT_NEAR(sim.thermo().potentialEnergy, energy, 1e-12 * std::abs(energy)) << bond;
    EXPECT_NEAR(sim.system().virial, virial, 1e-11 * std::abs(virial)) << bond;
  }
}

// An isolated Kremer-Grest chain without thermostat (FENE + WCA, no Langevin, no DPD force) conserves
// E_kin + U up to an error of order dt^2: halving dt quarters the largest deviation over the same time.
TEST(BondPass, IsolatedChainConservesEnergyToSecondOrder) {
  auto deviation = [](Real dt) {
    Simulation sim(parseCase(caseText(kKremerGrest), "kg.toml",
                             {"polymers.0.chains=1", "polymers.0.beads=16", fmt::format("time.dt={}", dt),
                              "interactions=[{type='lj',pairs=[['bead','bead']],cutoff=1.122462048309373}]"}));
    return maxEnergyDeviationPerParticle(sim, 0.5);
  };
  const Real d1 = deviation(0.004), d2 = deviation(0.002), d3 = deviation(0.001);
  fmt::print("max |E - E0| / N over t = 0.5: dt 0.004: {:.3e}, 0.002: {:.3e}, 0.001: {:.3e}\n", d1, d2, d3);
  EXPECT_LT(d1, 0.01);  // 1 % of k_BT per bead at dt = 0.004
  EXPECT_NEAR(d1 / d2, 4, 0.6);
  EXPECT_NEAR(d2 / d3, 4, 0.6);
}

// A bond that reaches max_length stops the run with a message that names the bond, the step and what
// to change.
TEST(BondPass, StretchedBondIsAPhysicsError) {
  Simulation sim(parseCase(caseText(kKremerGrest), "kg.toml",
                           {"polymers.0.bond=harmonic", "polymers.0.rest_length=0.2", "polymers.0.max_length=1.0",
                            "polymers.0.step=0.99", "polymers.0.stiffness=0.01", "interactions=[]"}));
  try {
    for (int k = 0; k < 2000; ++k) sim.step();
    FAIL() << "no error";
  } catch (const PhysicsError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("the bond between beads"), std::string::npos) << m;
    EXPECT_NE(m.find("polymers[0].max_length = 1"), std::string::npos) << m;
    EXPECT_NE(m.find("at step"), std::string::npos) << m;
  }
}

std::string errorOf(const std::vector<std::string>& sets) {
  try {
    parseCase(caseText(kKremerGrest), "kg.toml", sets);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(PolymerCase, KeysErrorsAndRoundTrip) {
  const CaseConfig c = parseCase(caseText(kKremerGrest), "kg.toml");
  ASSERT_EQ(c.polymers.size(), 1u);
  EXPECT_EQ(c.polymers[0].type, "bead");
  EXPECT_EQ(c.polymers[0].bond, BondStyle::Fene);
  CaseConfig back = parseCase(resolvedCaseToml(c), "resolved.toml");
  back.sourceFile = c.sourceFile;
  EXPECT_TRUE(back == c) << resolvedCaseToml(c);
  EXPECT_NE(errorOf({"polymers.0.type=fluid"}).find("polymers[0].type"), std::string::npos);
  EXPECT_NE(errorOf({"polymers.0.type=Bead"}).find("lower-case"), std::string::npos);
  EXPECT_NE(errorOf({"polymers.0.rest_length=1.0"}).find("only with bond = \"harmonic\""), std::string::npos);
  EXPECT_NE(errorOf({"polymers.0.step=1.5"}).find("< max_length"), std::string::npos);
  EXPECT_NE(errorOf({"polymers.0.beads=1"}).find("polymers[0].beads"), std::string::npos);
  EXPECT_NE(errorOf({"polymers.0.max_length=5.5"}).find("half the shortest periodic box length"), std::string::npos);
  EXPECT_NE(errorOf({"interactions.0.pairs=[['bead','blob']]"}).find("bead"), std::string::npos);
  // Without chains, no polymer output and no bead type.
  EXPECT_NE(errorOf({"polymers=[]", "interactions=[]"}).find("[[polymers]]"), std::string::npos);
}

}  // namespace
}  // namespace sdpd

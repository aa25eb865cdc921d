// Polymers: the bond potentials (interactions/bond_potential.hpp) are -dU/dr; the chain statistics
// (analysis/chain_statistics.hpp) of known conformations, and the exact ideal-chain Rouse amplitudes
// against the modes of single-bond chains; the placement of the chains (polymers/chain_builder.hpp):
// bond lengths, distances, determinism; the bond pass of a Simulation against a direct sum over the
// bonds (forces, virial, energy, Newton's third law) and the stretched-bond error; the [[polymers]] keys.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>

#include "cases/case_text.hpp"
#include "energy_drift.hpp"
#include "error_messages.hpp"
#include "sdpd/analysis/chain_statistics.hpp"
#include "sdpd/app/setup.hpp"
#include "sdpd/app/simulation.hpp"
#include "sdpd/config/case_reader.hpp"
#include "sdpd/config/interaction_kind.hpp"
#include "sdpd/core/error.hpp"
#include "sdpd/domain/box.hpp"
#include "sdpd/forcefield/lennard_jones.hpp"
#include "sdpd/interactions/bond_potential.hpp"
#include "sdpd/io/h5md_writer.hpp"
#include "sdpd/io/hdf5_file.hpp"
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

// A straight chain of N beads a apart along x: R_g^2 = a^2 (N^2 - 1)/12, R_e^2 = (N - 1)^2 a^2, b^2 = a^2,
// spans (N - 1) a, 0, 0 (a zigzag in y adds its amplitude to span_y); its Rouse modes do not change with a
// translation.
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
  EXPECT_NEAR(s.span.x, a * (n - 1), 1e-14);
  EXPECT_EQ(s.span.y, 0);
  std::vector<Vec3> zigzag = r;
  for (std::size_t k = 1; k < zigzag.size(); k += 2) zigzag[k].y = -0.3;
  EXPECT_NEAR(chainShape(zigzag).span.y, 0.3, 1e-15);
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
  const std::vector<Vec3> r = placeChains(c).positions;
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
  EXPECT_EQ(placeChains(c).positions, r);
  const CaseConfig other = parseCase(caseText(kKremerGrest), "kg.toml", {"system.seed=8"});
  EXPECT_NE(placeChains(other).positions, r);
}

// Along a wall axis the walk stays in the fluid region.
TEST(ChainBuilder, StaysInTheRegionAlongAWallAxis) {
  const CaseConfig c =
      parseCase(caseText(kKremerGrest), "kg.toml",
                {"system.periodic=[true,true,false]", "dpd.density=1.0", "walls=[{axis='z'},{axis='z',side='high'}]"});
  for (const Vec3& x : placeChains(c).positions) {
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
  const std::vector<Vec3> walk = placeChains(c).positions;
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
// Chains on the fluid lattice (placement = "lattice"): the beads take the places of fluid particles (the
// particles stay those of the lattice, each point once), the fluid's ids close up (0 .. n_fluid - 1, the
// beads after them), every bond is one lattice spacing, and the walks are self-avoiding; on the cubic
// lattice in 3D and the hexagonal one in 2D.
TEST(ChainBuilder, LatticeWalksTakeThePlacesOfFluidParticles) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"3d cubic", {"system.box=[8.0, 8.0, 8.0]", "polymers.0.chains=6", "polymers.0.beads=20"}},
      {"2d hexagonal",
       {"system.dimension=2", "system.box=[12.0, 12.12435565298214]", "lattice.type=\"hexagonal\"",
        "polymers.0.chains=5", "polymers.0.beads=12"}}};
  for (const auto& [label, sets] : cases) {
    const CaseConfig c = parseCase(caseText("polymers/sdpd_solvent_3d.toml"), "solvent.toml", sets);
    const InitialState s = buildInitialState(c);
    const ParticleStore& p = s.particles;
    const ParticleCount count = countParticles(c);
    const auto beads = static_cast<std::size_t>(c.polymers[0].chains * c.polymers[0].beads);
    ASSERT_EQ(static_cast<double>(p.nLocal()), count.total()) << label;
    EXPECT_EQ(count.beads, static_cast<double>(beads)) << label;
    std::vector<std::size_t> byId(p.nLocal());
    std::vector<bool> seen(p.nLocal(), false);
    for (std::size_t i = 0; i < p.nLocal(); ++i) {
      ASSERT_LT(p.id[i], p.nLocal()) << label;
      seen[p.id[i]] = true;
      byId[p.id[i]] = i;
      EXPECT_EQ(p.type[i] == p.types.id("bead"), p.id[i] >= p.nLocal() - beads) << label << " id " << p.id[i];
    }
    EXPECT_EQ(std::count(seen.begin(), seen.end(), true), static_cast<long>(p.nLocal())) << label;
    // Every particle on its own lattice point: the closest pair is one spacing apart.
    Real closest = 1e9;
    for (std::size_t i = 0; i < p.nLocal(); ++i)
      for (std::size_t j = i + 1; j < p.nLocal(); ++j) {
        Vec3 d = p.position(i) - p.position(j);
        for (int a = 0; a < c.dim; ++a) d[a] -= c.box[a] * std::round(d[a] / c.box[a]);
        closest = std::min(closest, norm(d));
      }
    EXPECT_NEAR(closest, c.spacing, 1e-9) << label;
    for (std::size_t id = p.nLocal() - beads; id + 1 < p.nLocal(); ++id) {
      if ((id + 1 - (p.nLocal() - beads)) % static_cast<std::size_t>(c.polymers[0].beads) == 0) continue;
      const Vec3 b = unwrappedPosition(s.box, p, byId[id + 1]) - unwrappedPosition(s.box, p, byId[id]);
      EXPECT_NEAR(norm(b), c.spacing, 1e-9) << label << " bond " << id;
    }
    EXPECT_EQ(placeChains(c).sites.size(), beads) << label;
  }
}

// A lattice walk has no step or min_distance of its own, and needs the fluid.
TEST(ChainBuilder, LatticePlacementKeys) {
  const std::string text = caseText("polymers/sdpd_solvent_3d.toml");
  EXPECT_THROW(parseCase(text, "s.toml", {"polymers.0.step=1.0"}), ConfigError);
  EXPECT_THROW(parseCase(text, "s.toml", {"polymers.0.min_distance=0.5"}), ConfigError);
  EXPECT_THROW(parseCase(text, "s.toml", {"lattice.fill=false"}), ConfigError);
  EXPECT_THROW(parseCase(text, "s.toml", {"polymers.0.max_length=0.9", "polymers.0.rest_length=0.5"}), ConfigError);
  const CaseConfig c = parseCase(text, "s.toml");
  EXPECT_EQ(parseCase(resolvedCaseToml(c), "resolved.toml").polymers, c.polymers);
}

// Tethered chains (tether_wall): the first bead of every chain is a particle of the named wall, half a
// lattice spacing from its plane, with the wall's velocity; it stays in place while the other beads, of
// the thermal set, move, and its bond holds the chain. Both placements; a wall that the case lacks is a
// ConfigError naming the key.
TEST(TetheredChains, FirstBeadIsAFixedParticleOfItsWall) {
  const std::string text = caseText("polymers/tethered_2d.toml");
  // On the lattice of an SDPD solvent; random walks of Kremer-Grest chains in an implicit solvent.
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {text, {}},
      {caseText(kKremerGrest),
       {"system.periodic=[true, false, true]", "system.box=[10.40041911525952, 10.40041911525952, 10.40041911525952]",
        "walls=[{axis='y', side='low'}]", "polymers.0.tether_wall=0", "time.steps=200"}}};
  for (const auto& [caseFile, sets] : cases) {
    Simulation sim(parseCase(caseFile, "tethered.toml", sets));
    const std::string placement = sim.config().polymers[0].placement == ChainPlacement::Lattice ? "lattice" : "walk";
    const CaseConfig& c = sim.config();
    const auto beads = static_cast<std::uint64_t>(c.polymers[0].beads);
    const std::uint64_t first = static_cast<std::uint64_t>(countParticles(c).fluid + countParticles(c).wall);
    const ParticleStore& p = sim.particles();
    std::map<std::uint64_t, Vec3> start;
    long anchors = 0;
    for (std::size_t i = 0; i < p.nLocal(); ++i) {
      if (p.id[i] < first) continue;
      const bool anchor = (p.id[i] - first) % beads == 0;
      start[p.id[i]] = p.position(i);
      EXPECT_EQ(p.wall[i], anchor ? 0 : -1) << placement << " bead " << p.id[i];
      if (!anchor) continue;
      ++anchors;
      EXPECT_NEAR(p.r[1][i], 0.5 * c.spacing, 1e-12) << placement;
      EXPECT_EQ(norm(p.velocity(i)), 0.0) << placement;
    }
    EXPECT_EQ(anchors, c.polymers[0].chains) << placement;
    for (long k = 0; k < c.steps; ++k) sim.step();
    Real moved = 0;
    for (std::size_t i = 0; i < p.nLocal(); ++i) {
      if (p.id[i] < first) continue;
      const Real d = norm(p.position(i) - start[p.id[i]]);
      if ((p.id[i] - first) % beads == 0)
        EXPECT_EQ(d, 0.0) << placement << " anchor " << p.id[i];
      else
        moved = std::max(moved, d);
    }
    EXPECT_GT(moved, 0.1) << placement;
  }
  for (const std::string set : {"polymers.0.tether_wall=2", "polymers.0.tether_wall=1"}) {
    const std::string message = configErrorOf(text, {set, "walls=[{axis='y', side='low'}]"});
    EXPECT_NE(message.find("polymers[0].tether_wall"), std::string::npos) << message;
    EXPECT_NE(message.find("0 to 0"), std::string::npos) << message;
  }
  const CaseConfig c = parseCase(text, "tethered.toml");
  EXPECT_EQ(parseCase(resolvedCaseToml(c), "resolved.toml").polymers, c.polymers);
}

// Chains from a file of positions (placement = "file"): the beads start where the file says (unwrapped:
// the second chain crosses the periodic face at x = 10), and a file that does not fit names its line.
TEST(ChainBuilder, PositionsFromAFile) {
  namespace fs = std::filesystem;
  const fs::path path = fs::temp_directory_path() / "sdpd_bead_positions.txt";
  auto write = [&](const std::string& text) { std::ofstream(path) << text; };
  write("# two chains of 3\n1 1 1\n1.9, 1, 1\n2.8 1 1\n\n9.5 5 5\n10.4 5 5\n11.3 5 5\n");
  const std::vector<std::string> sets = {"polymers.0.chains=2", "polymers.0.beads=3", "polymers.0.placement=\"file\"",
                                         "polymers.0.file=\"" + path.string() + "\""};
  // The Kremer-Grest case without its random-walk keys (step, min_distance).
  std::string text = caseText(kKremerGrest);
  for (const std::string line : {"step = 0.97\n", "min_distance = 0.9\n"}) text.erase(text.find(line), line.size());
  auto without = [&](std::string key) {
    std::vector<std::string> s;
    for (const auto& x : sets)
      if (x.find(key) == std::string::npos) s.push_back(x);
    return s;
  };
  const CaseConfig c = parseCase(text, "kg.toml", sets);
  const InitialState s = buildInitialState(c);
  const ParticleStore& p = s.particles;
  ASSERT_EQ(p.nLocal(), 6u);
  const std::vector<Vec3> expected = {{1, 1, 1}, {1.9, 1, 1}, {2.8, 1, 1}, {9.5, 5, 5}, {10.4, 5, 5}, {11.3, 5, 5}};
  for (std::size_t i = 0; i < p.nLocal(); ++i) {
    const Vec3 r = unwrappedPosition(s.box, p, i);
    EXPECT_LT(norm(r - expected[p.id[i]]), 1e-12) << p.id[i];
  }
  EXPECT_EQ(parseCase(resolvedCaseToml(c), "resolved.toml").polymers, c.polymers);
  auto errorOf = [&](const std::vector<std::string>& set) {
    try {
      parseCase(text, "kg.toml", set);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_NE(errorOf(without("polymers.0.file")).find("file"), std::string::npos);
  EXPECT_NE(errorOf(without("placement")).find("only with placement"), std::string::npos);
  write("1 1 1\n1.9 1\n2.8 1 1\n9.5 5 5\n10.4 5 5\n11.3 5 5\n");
  EXPECT_NE(errorOf(sets).find(path.string() + ":2: '1.9 1': 2 numbers"), std::string::npos) << errorOf(sets);
  write("1 1 1\n1.9 1 1\n2.8 1 1\n9.5 5 5\n10.4 5 5\n");
  EXPECT_NE(errorOf(sets).find("5 beads; the chains need 6"), std::string::npos) << errorOf(sets);
  write("1 1 1\n1.9 1 1\n2.8 1 1\n9.5 5 5\n10.4 5 5\n12.0 5 5\n");
  EXPECT_NE(errorOf(sets).find("the bond between beads 4 and 5 is 1.6"), std::string::npos) << errorOf(sets);
  fs::remove(path);
  EXPECT_NE(errorOf(sets).find("an existing file"), std::string::npos) << errorOf(sets);
}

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
// The forces, energy and virial of a direct sum over the bonds and, with `lj`, over the WCA pairs of beads
// in the molecule scope: every pair of locals once, at its minimum image.
struct DirectSum {
  std::vector<Vec3> f;
  Real energy = 0, virial = 0;
  long pairs = 0;                      // WCA pairs inside the cutoff in the scope
  Tensor3 bondVirial{}, pairVirial{};  // sum f_ij (x) r_ij over the bonds, over the WCA pairs
};
DirectSum directSum(const Simulation& sim, const LennardJonesParams* lj = nullptr) {
  const ParticleStore& p = sim.particles();
  const PolymerConfig& pc = sim.config().polymers[0];
  const BondPotential b{pc.bond, pc.stiffness, pc.maxLength, pc.restLength};
  std::vector<std::size_t> index(p.nLocal());
  for (std::size_t i = 0; i < p.nLocal(); ++i) index[p.id[i]] = i;
  DirectSum out{std::vector<Vec3>(p.nLocal())};
  auto minimumImage = [&](std::size_t i, std::size_t j) {
    Vec3 rij = p.position(i) - p.position(j);
    for (int a = 0; a < 3; ++a) rij[a] -= sim.box().length(a) * std::round(rij[a] / sim.box().length(a));
    return rij;
  };
  auto add = [&](std::size_t i, std::size_t j, const Vec3& rij, const Vec3& fij, Real u, Tensor3& tensor) {
    out.f[i] += fij;
    out.f[j] -= fij;
    out.energy += u;
    out.virial += dot(rij, fij);
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 3; ++c) tensor[3 * a + c] += fij[a] * rij[c];
  };
  for (std::size_t id = 0; id + 1 < p.nLocal(); ++id) {
    if ((id + 1) % static_cast<std::size_t>(pc.beads) == 0) continue;
    const std::size_t i = index[id], j = index[id + 1];
    const Vec3 rij = minimumImage(i, j);
    add(i, j, rij, rij * b.forceOverR(dot(rij, rij)), b.energy(dot(rij, rij)), out.bondVirial);
  }
  if (!lj) return out;
  const LennardJonesCoefficients c(lj->epsilon, lj->sigma, lj->cutoff, lj->shift);
  const std::vector<std::int64_t>& molecule = *p.field<std::int64_t>(kMoleculeField);
  for (std::size_t i = 0; i < p.nLocal(); ++i)
    for (std::size_t j = i + 1; j < p.nLocal(); ++j) {
      const bool same = molecule[i] == molecule[j];
      if ((lj->molecules == MoleculeScope::Intra && !same) || (lj->molecules == MoleculeScope::Inter && same)) continue;
      const Vec3 rij = minimumImage(i, j);
      const PairResult r = lennardJones(rij, dot(rij, rij), c);
      if (dot(rij, rij) < c.rc2) ++out.pairs;
      add(i, j, rij, r.force, r.energy, out.pairVirial);
    }
  return out;
}

void expectDirectSum(const Simulation& sim, const DirectSum& ref, const std::string& what) {
  const ParticleStore& p = sim.particles();
  Real maxF = 0, maxDiff = 0;
  Vec3 total;
  for (std::size_t i = 0; i < p.nLocal(); ++i) {
    maxF = std::max(maxF, norm(ref.f[i]));
    maxDiff = std::max(maxDiff, norm(forceOn(p, i) - ref.f[i]));
    total += forceOn(p, i);
  }
  ASSERT_GT(maxF, 1.0) << what;
  EXPECT_LT(maxDiff / maxF, 1e-12) << what;
  EXPECT_LT(norm(total), 1e-11 * maxF) << what;
  EXPECT_NEAR(sim.thermo().potentialEnergy, ref.energy, 1e-12 * std::abs(ref.energy)) << what;
  EXPECT_NEAR(sim.system().virial, ref.virial, 1e-11 * std::abs(ref.virial)) << what;
}

// The bonds in an H5MD trajectory: connectivity/bonds [B][2] lists the ids of the two beads of every bond
// once, lower id first, chain after chain, and refers to its particles group.
TEST(ChainOutput, TrajectoryHoldsTheBondsAsConnectivity) {
  namespace fs = std::filesystem;
  const CaseConfig c = parseCase(caseText(kKremerGrest), "kg.toml", {"polymers.0.chains=3", "polymers.0.beads=5"});
  const InitialState s = buildInitialState(c);
  const fs::path dir = fs::temp_directory_path() / "sdpd_h5md_bonds";
  fs::remove_all(dir);
  H5mdWriter::create(dir.string(), "trajectory", {"position"}, s.box, s.particles, "");
  const h5::File f = h5::File::open((dir / "trajectory.h5").string(), false);
  const h5::Handle d = h5::openDataset(f.get(), "connectivity/bonds");
  EXPECT_EQ(h5::shape(d.get()), (std::vector<hsize_t>{12, 2}));
  const std::vector<std::int64_t> bonds = h5::readDataset<std::int64_t>(d.get());
  std::vector<std::int64_t> expected;
  for (std::int64_t chain = 0; chain < 3; ++chain)
    for (std::int64_t n = 0; n < 4; ++n) expected.insert(expected.end(), {5 * chain + n, 5 * chain + n + 1});
  EXPECT_EQ(bonds, expected);
  EXPECT_TRUE(h5::hasAttribute(d.get(), "particles_group"));
}

TEST(BondPass, MatchesADirectSumOverTheBonds) {
  for (const std::string bond : {"fene", "harmonic"}) {
    std::vector<std::string> sets = {"interactions=[]", "polymers.0.bond=" + bond};
    if (bond == "harmonic") sets.push_back("polymers.0.rest_length=0.9");
    Simulation sim(parseCase(caseText(kKremerGrest), "kg.toml", sets));
    for (int k = 0; k < 5; ++k) sim.step();
    expectDirectSum(sim, directSum(sim), bond);
  }
}

// The WCA pair between beads of any molecules, only within a molecule, only between molecules (the
// Langevin thermostat left out: the forces are bonds + WCA).
TEST(MoleculeScope, PairsOfTheScopeOnly) {
  long pairs[3] = {};
  for (const std::string scope : {"any", "intra", "inter"}) {
    const std::string wca =
        "interactions=[{type=\"lj\", pairs=[[\"bead\", \"bead\"]], cutoff=1.122462048309373, "
        "molecules=\"" +
        scope + "\"}]";
    Simulation sim(parseCase(caseText(kKremerGrest), "kg.toml", {wca, "polymers.0.chains=24"}));
    for (int k = 0; k < 5; ++k) sim.step();
    const auto& lj = dynamic_cast<const ParamsOf<LennardJonesParams>&>(*sim.config().interactions.at(0).params).value;
    const DirectSum ref = directSum(sim, &lj);
    pairs[static_cast<int>(lj.molecules)] = ref.pairs;
    expectDirectSum(sim, ref, scope);
  }
  EXPECT_GT(pairs[1], 0);  // both scopes have pairs in range
  EXPECT_GT(pairs[2], 0);
}

// On a step with the stress (a thermo step), the bonds' virial is its own part of the stress tensor and the
// WCA pairs' the conservative part: sigma^(s) = -sum f_ij (x) r_ij / V over the bonds and over the pairs.
TEST(BondPass, BondVirialIsItsOwnPartOfTheStress) {
  Simulation sim(parseCase(caseText(kKremerGrest), "kg.toml"));
  for (long k = 0; k < sim.config().thermoEvery; ++k) sim.step();
  const std::optional<StressTensor> stress = sim.stress();
  ASSERT_TRUE(stress);
  const auto& lj = dynamic_cast<const ParamsOf<LennardJonesParams>&>(*sim.config().interactions.at(0).params).value;
  const DirectSum ref = directSum(sim, &lj);
  const Real volume = sim.fluidVolume();
  auto expectPart = [&](ForcePart part, const Tensor3& sum) {
    Real scale = 0;
    for (Real x : sum) scale = std::max(scale, std::abs(x) / volume);
    ASSERT_GT(scale, 0);
    for (std::size_t k = 0; k < 9; ++k)
      EXPECT_NEAR(stress->pair[static_cast<std::size_t>(part)][k], -sum[k] / volume, 1e-12 * scale) << k;
  };
  expectPart(ForcePart::bond, ref.bondVirial);
  expectPart(ForcePart::conservative, ref.pairVirial);
  for (ForcePart none : {ForcePart::dissipative, ForcePart::random})  // no DPD force, Langevin has no virial
    for (Real x : stress->pair[static_cast<std::size_t>(none)]) EXPECT_EQ(x, 0);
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
  const std::string m = physicsErrorWithin(sim, 2000);
  EXPECT_NE(m.find("the bond between beads"), std::string::npos) << m;
  EXPECT_NE(m.find("polymers[0].max_length = 1"), std::string::npos) << m;
  EXPECT_NE(m.find("at step"), std::string::npos) << m;
}

std::string errorOf(const std::vector<std::string>& sets) {
  try {
    parseCase(caseText(kKremerGrest), "kg.toml", sets);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

std::string fileText(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The shapes, the Rouse-mode averages and the correlators of output.polymers continue across a restart
// as in an uninterrupted run: the three files are the same bytes.
TEST(PolymerOutput, ContinuesAcrossARestart) {
  namespace fs = std::filesystem;
  const std::vector<std::string> sets = {"output.polymers.every=5", "output.polymers.modes=4"};
  auto caseTo = [&](long steps) {
    std::vector<std::string> s = sets;
    s.push_back(fmt::format("time.steps={}", steps));
    return parseCase(caseText(kKremerGrest), "kg.toml", s);
  };
  const fs::path straight = fs::temp_directory_path() / "sdpd_polymer_output_straight",
                 resumed = fs::temp_directory_path() / "sdpd_polymer_output_resumed";
  for (const fs::path& d : {straight, resumed}) fs::remove_all(d);
  RunOptions opts;
  opts.quiet = true;
  opts.outDir = straight.string();
  Simulation(caseTo(300)).run(opts);
  opts.outDir = resumed.string();
  Simulation first(caseTo(135));
  first.run(opts);
  Simulation second(caseTo(300));
  EXPECT_TRUE(second.restore((resumed / "checkpoint.h5").string()).empty());
  second.run(opts);
  for (const char* f : {"polymers.csv", "polymer_modes.csv", "polymer_dynamics.csv"}) {
    EXPECT_FALSE(fileText(straight / f).empty()) << f;
    EXPECT_EQ(fileText(resumed / f), fileText(straight / f)) << f;
  }
  EXPECT_NE(fileText(straight / "polymer_dynamics.csv").find("polymer,time,msd_cm,c_1,c_2,c_3,c_4,samples\n"),
            std::string::npos);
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

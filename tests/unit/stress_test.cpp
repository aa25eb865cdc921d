// The stress tensor (analysis/stress.hpp) and the stress option of the force passes
// (interactions/pair_virial.hpp): the forces are bitwise those of the pass without it; the per-particle
// virials sum to the pair virial of a plain sum over the pairs of the cell list; the split parts add up
// to the total; the trace gives the thermo virial pressure; the binned stress sums to the global one;
// the kinetic part is taken relative to the streaming velocity. SDPD and DPD, 3D periodic and 2D with
// walls, noise on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "cases/case_text.hpp"
#include "sdpd/analysis/stress.hpp"
#include "sdpd/app/setup.hpp"
#include "sdpd/app/simulation.hpp"
#include "sdpd/config/case_reader.hpp"
#include "sdpd/config/registry.hpp"
#include "sdpd/interactions/dpd_passes.hpp"
#include "sdpd/interactions/sdpd_passes.hpp"

namespace sdpd {
namespace {

const std::string kSdpd3d = caseText("stress/sdpd_3d.toml");

const std::string kSdpdChannel2d = caseText("stress/sdpd_channel_2d.toml");

const std::string kDpd3d = caseText("stress/dpd_3d.toml");

const std::string kDpdChannel2d = caseText("stress/dpd_channel_2d.toml");

struct NamedCase {
  const char* name;
  std::string toml;
};
void PrintTo(const NamedCase& c, std::ostream* os) { *os << c.name; }

// One force evaluation of the simulation's current state, on a copy of its store.
struct Pass {
  ParticleStore p;
  CellList cells;
  Real virial = 0;
};

Pass forcePass(const Simulation& sim, PairVirial* w) {
  Pass out{sim.particles(), {}, 0};
  const CaseConfig& c = sim.config();
  buildPeriodicGhosts(sim.box(), c.cutoff, out.p);
  out.cells.build(sim.box(), c.cutoff, out.p.r, out.p.size(), out.p.nLocal());
  const PairNoise noise(c.seed, static_cast<std::uint64_t>(sim.stepIndex()));
  if (c.isDpd()) {
    out.virial = computeDpdForces(registry::makeDpdParams(c), noise, !c.walls.empty(), out.cells, out.p, w).virial;
    return out;
  }
  const Kernel kernel = registry::makeKernel(c.kernel, c.dim, c.cutoff);
  computeNumberDensity(kernel, out.cells, out.p);
  const Eos eos = registry::makeEos(c.eos, c.density);
  for (std::size_t i = 0; i < out.p.nLocal(); ++i) out.p.pressure[i] = pressure(eos, out.p.density(i));
  out.p.refreshGhosts(FieldSet::of({"v0", "v1", "v2", "number_density", "pressure"}));
  const ViscousCoefficients ab = ViscousCoefficients::of(c.dim, c.shearViscosity, c.bulkViscosity);
  const SdpdPairParams params{c.dim, ab.a, ab.b, c.kT, sim.dt(), c.noiseVariates == NoiseVariates::Gaussian};
  out.virial = computeSdpdForces(kernel, params, noise, buildInitialState(c).walls, out.cells, out.p, w);
  return out;
}

Real maxAbs(const Tensor3& t) {
  Real m = 0;
  for (Real x : t) m = std::max(m, std::abs(x));
  return m;
}

class StressOption : public ::testing::TestWithParam<NamedCase> {};

// With the stress option the forces and the scalar virial are bitwise the same, and the trace of the
// summed per-particle virials is the scalar virial.
TEST_P(StressOption, KeepsTheForcesAndTheScalarVirial) {
  Simulation sim(parseCase(GetParam().toml, "stress.toml"));
  for (int k = 0; k < 3; ++k) sim.step();
  PairVirial w;
  const Pass plain = forcePass(sim, nullptr), stressed = forcePass(sim, &w);
  for (int a = 0; a < 3; ++a)
    for (std::size_t i = 0; i < plain.p.nLocal(); ++i) ASSERT_EQ(plain.p.f[a][i], stressed.p.f[a][i]) << i;
  EXPECT_EQ(plain.virial, stressed.virial);
  ASSERT_EQ(w.particles(), plain.p.nLocal());
  Real tr = 0;
  for (std::size_t i = 0; i < w.particles(); ++i)
    for (int s = 0; s < kForceParts; ++s) tr += trace(w.of(i, static_cast<ForcePart>(s)));
  EXPECT_NEAR(tr, plain.virial, 1e-12 * std::abs(plain.virial));
}

// The trace of sigma is minus D times the thermo pressure (same kinetic part, same virial).
TEST_P(StressOption, TraceIsTheVirialPressure) {
  Simulation sim(parseCase(GetParam().toml, "stress.toml"));
  for (int k = 0; k < 3; ++k) {
    sim.step();
    const auto s = sim.stress();
    ASSERT_TRUE(s.has_value());
    const ThermoSample t = sim.thermo();
    EXPECT_NEAR(s->pressure(sim.config().dim), t.pressure, 1e-12 * std::abs(t.pressure));
    EXPECT_NEAR(-trace(t.stress) / sim.config().dim, t.pressure, 1e-12 * std::abs(t.pressure));
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, StressOption,
                         ::testing::Values(NamedCase{"sdpd_3d", kSdpd3d}, NamedCase{"sdpd_channel_2d", kSdpdChannel2d},
                                           NamedCase{"dpd_3d", kDpd3d}, NamedCase{"dpd_channel_2d", kDpdChannel2d}),
                         [](const ::testing::TestParamInfo<NamedCase>& tp) { return std::string(tp.param.name); });

// Sum over the pairs of the cell list, pair by pair, of the split formula: sum_pairs weight f^(s) (x) r,
// weight 1 for a local-local pair and 1/2 for a local-ghost pair (its mirror pair carries the rest).
std::array<Tensor3, kPairForceParts> pairSum(const Simulation& sim, const Pass& pass) {
  const CaseConfig& c = sim.config();
  const ParticleStore& p = pass.p;
  const PairNoise noise(c.seed, static_cast<std::uint64_t>(sim.stepIndex()));
  std::array<Tensor3, kPairForceParts> sum{};
  auto add = [&](std::uint32_t j, const Vec3& rij, const PairForceParts& q) {
    const Real weight = j < p.nLocal() ? 1.0 : 0.5;
    const Vec3 parts[kPairForceParts] = {q.conservative, q.dissipative, q.random};
    for (int s = 0; s < kPairForceParts; ++s)
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) sum[s][3 * a + b] += weight * parts[s][a] * rij[b];
  };
  if (c.isDpd()) {
    const DpdPair pair(registry::makeDpdParams(c), noise);
    pass.cells.forEachPair([&](std::uint32_t i, std::uint32_t j, Real dx, Real dy, Real dz, Real r2) {
      const Vec3 rij{dx, dy, dz};
      const auto res = pair.eval<NoiseMode::uniform, true>(rij, r2, p.velocity(i) - p.velocity(j),
                                                           pair.of(p.type[i], p.type[j]), p.id[i], p.id[j]);
      add(j, rij, res.parts);
    });
    return sum;
  }
  const ViscousCoefficients ab = ViscousCoefficients::of(c.dim, c.shearViscosity, c.bulkViscosity);
  const SdpdPairParams params{c.dim, ab.a, ab.b, c.kT, sim.dt(), false};
  std::visit(
      [&](const auto& k) {
        const SdpdPair<std::decay_t<decltype(k)>> pair(k, params, noise);
        pass.cells.forEachPair([&](std::uint32_t i, std::uint32_t j, Real dx, Real dy, Real dz, Real r2) {
          const Vec3 rij{dx, dy, dz};
          const Real di = p.numberDensity[i], dj = p.numberDensity[j];
          const auto res = pair.template eval<NoiseMode::uniform, true>(
              rij, r2, p.velocity(i) - p.velocity(j), 1 / di, 1 / dj, p.pressure[i] / (di * di),
              p.pressure[j] / (dj * dj), p.id[i], p.id[j], 1.0);
          add(j, rij, res.parts);
        });
      },
      registry::makeKernel(c.kernel, c.dim, c.cutoff));
  return sum;
}

// The per-particle virials W_i (half of each pair to each local particle of it) sum to the pair sum, part
// by part (periodic boxes: no wall factor to reproduce). These Newtonian fluids have no elastic part
// (tests/unit/viscoelastic_test.cpp checks it): zero in both.
TEST(PairVirial, PerParticleSumIsThePairSum) {
  for (const std::string& toml : {kSdpd3d, kDpd3d}) {
    Simulation sim(parseCase(toml, "stress.toml"));
    for (int k = 0; k < 3; ++k) sim.step();
    PairVirial w;
    const Pass pass = forcePass(sim, &w);
    const auto ref = pairSum(sim, pass);
    for (int s = 0; s < kPairForceParts; ++s) {
      Tensor3 sum{};
      for (std::size_t i = 0; i < w.particles(); ++i) sum += w.of(i, static_cast<ForcePart>(s));
      const Real scale = maxAbs(ref[s]);
      if (static_cast<ForcePart>(s) == ForcePart::elastic) {
        EXPECT_EQ(scale, 0);
        EXPECT_EQ(maxAbs(sum), 0);
        continue;
      }
      ASSERT_GT(scale, 0) << "part " << s;
      for (std::size_t k = 0; k < 9; ++k)
        EXPECT_NEAR(sum[k], ref[s][k], 1e-11 * scale) << "part " << s << " component " << k;
    }
    // DPD forces are central: every part is symmetric. The SDPD pressure force is central too.
    for (int s = 0; s < (sim.config().isDpd() ? kPairForceParts : 1); ++s)
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < a; ++b) EXPECT_NEAR(ref[s][3 * a + b], ref[s][3 * b + a], 1e-11 * maxAbs(ref[s]));
  }
}

// The split parts of a pair add up to its force, and the split evaluation gives bitwise the same force.
TEST(PairVirial, PartsAddUpToTheForce) {
  Simulation sim(parseCase(kSdpd3d, "stress.toml"));
  const PairNoise noise(3, 7);
  const ViscousCoefficients ab = ViscousCoefficients::of(3, 0.5, 0.3);
  const SdpdPair<WendlandC2Kernel> sdpd(WendlandC2Kernel(3, 0.25), {3, ab.a, ab.b, 1e-3, 1e-3, false}, noise);
  DpdParams dp;
  const TypeId fluid = 0;
  dp.pairs = TypePairTable<DpdCoefficients>(1);
  dp.set(fluid, fluid, {25, 4.5});
  const DpdPair dpd(DpdParams(dp), noise);
  for (int k = 0; k < 50; ++k) {
    const Vec3 rij{0.01 * (k % 7) - 0.03, 0.004 * (k % 11) - 0.02, 0.013 * (k % 5) - 0.025};
    const Vec3 vij{0.3 * std::sin(k), 0.2 * std::cos(3.0 * k), -0.1 * std::sin(2.0 * k)};
    const Real r2 = dot(rij, rij);
    const auto split = sdpd.eval<NoiseMode::uniform, true>(rij, r2, vij, 0.9, 1.1, 2.0, 2.5, 10, 20 + k, 1.0);
    const auto plain = sdpd.eval<NoiseMode::uniform>(rij, r2, vij, 0.9, 1.1, 2.0, 2.5, 10, 20 + k, 1.0);
    const auto dsplit = dpd.eval<NoiseMode::uniform, true>(rij * 10, r2 * 100, vij, dpd.of(fluid, fluid), 10, 20 + k);
    const auto dplain = dpd.eval<NoiseMode::uniform>(rij * 10, r2 * 100, vij, dpd.of(fluid, fluid), 10, 20 + k);
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(split.force[a], plain.force[a]);
      EXPECT_EQ(dsplit.force[a], dplain.force[a]);
      const PairForceParts& q = split.parts;
      EXPECT_NEAR(q.conservative[a] + q.dissipative[a] + q.random[a], plain.force[a], 1e-13 * norm(plain.force));
      const PairForceParts& d = dsplit.parts;
      EXPECT_NEAR(d.conservative[a] + d.dissipative[a] + d.random[a], dplain.force[a], 1e-13 * norm(dplain.force));
    }
    EXPECT_GT(norm(split.parts.random), 0);
    EXPECT_GT(norm(dsplit.parts.random), 0);
  }
}

// The profile's bins (covering the periodic box) add up to the global stress.
TEST(BinnedStress, BinsSumToTheGlobalStress) {
  for (const std::string& toml : {kSdpd3d, kDpd3d}) {
    Simulation sim(parseCase(toml, "stress.toml"));
    sim.step();
    sim.sampleProfile();
    const StressTensor global = *sim.stress();
    const Profile& prof = *sim.profile();
    const Real binVolume = sim.fluidVolume() / prof.bins();
    StressTensor sum;
    for (int k = 0; k < prof.bins(); ++k) {
      const StressTensor b = prof.meanStress(k);
      for (std::size_t c = 0; c < 9; ++c) {
        sum.kinetic[c] += b.kinetic[c] * binVolume / sim.fluidVolume();
        for (int s = 0; s < kForceParts; ++s) sum.pair[s][c] += b.pair[s][c] * binVolume / sim.fluidVolume();
      }
    }
    EXPECT_NE(prof.meanStress(0).total()[0], prof.meanStress(1).total()[0]);  // the bins differ
    for (std::size_t c = 0; c < 9; ++c) {
      EXPECT_NEAR(sum.kinetic[c], global.kinetic[c], 1e-12 * maxAbs(global.kinetic));
      for (int s = 0; s < kForceParts; ++s)
        EXPECT_NEAR(sum.pair[s][c], global.pair[s][c], 1e-12 * maxAbs(global.pair[s]));
    }
  }
}

// The kinetic stress is Galilean invariant (taken relative to the centre-of-mass velocity), and with a
// given streaming velocity u(r) it is sum m (v - u)(v - u) / V.
TEST(KineticStress, RelativeToTheStreamingVelocity) {
  Simulation sim(parseCase(kSdpd3d, "stress.toml"));
  sim.step();
  const StressTensor before = *sim.stress();
  ParticleStore& p = sim.particles();
  for (std::size_t i = 0; i < p.nLocal(); ++i) p.v[0][i] += 0.7;
  const StressTensor after = *sim.stress();
  for (std::size_t c = 0; c < 9; ++c) EXPECT_NEAR(after.kinetic[c], before.kinetic[c], 1e-10 * maxAbs(before.kinetic));
  // A shear profile u = g y e_x: sum m (v - u)(v - u) over the particles.
  StreamingVelocity u;
  u.gradient[1] = 0.4;
  PairVirial none;
  none.reset(p.nLocal());
  const StressTensor sheared = stressSums(p, none, u).stress(2.0);
  Real xy = 0;
  for (std::size_t i = 0; i < p.nLocal(); ++i) xy += p.mass[i] * (p.v[0][i] - 0.4 * p.r[1][i]) * p.v[1][i];
  EXPECT_NEAR(sheared.kinetic[1], -xy / 2.0, 1e-12 * std::abs(xy));
  EXPECT_NEAR(sheared.kinetic[1], sheared.kinetic[3], 1e-15 * std::abs(xy));
}

}  // namespace
}  // namespace sdpd

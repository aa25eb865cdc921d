// The DPD pair functor (Groot & Warren, J Chem Phys 107, 4423, 1997): exact antisymmetry with noise on, symmetric
// noise, the conservative force as -dU/dr, fluctuation-dissipation of the random and dissipative parts
// (sigma^2 w_R^2 = 2 kT gamma w_D, Espanol & Warren 1995), no noise at kT = 0, and the type-pair table.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>

#include "sdpd/config/case_reader.hpp"
#include "sdpd/config/registry.hpp"
#include "sdpd/core/pair_noise.hpp"
#include "sdpd/interactions/dpd_pair.hpp"

namespace sdpd {
namespace {

const ParticleTypes kTypes = registry::particleTypes(CaseConfig{});
const TypeId kFluid = kTypes.id("fluid"), kWall = kTypes.id("wall");

DpdParams params(Real kT, bool gaussian, Real dt = 0.04, Real rc = 1.3) {
  DpdParams p;
  p.cutoff = rc;
  p.kT = kT;
  p.dt = dt;
  p.gaussian = gaussian;
  p.pairs = TypePairTable<DpdCoefficients>(kTypes.size());
  p.set(kFluid, kFluid, {25, 4.5});
  p.set(kFluid, kWall, {40, 7});
  return p;
}

Vec3 randomUnitVector(std::mt19937_64& gen) {
  std::normal_distribution<Real> n;
  Vec3 e{n(gen), n(gen), n(gen)};
  return e * (1 / norm(e));
}

// Swapping i and j negates the pair force bit for bit, random part included: the magnitude depends on
// r, e.v_ij (even under the swap) and theta_ij (symmetric), and multiplies r_ij. So the momentum change of
// a step is zero to the round-off of the sums.
TEST(DpdPair, SwappingParticlesNegatesForceExactly) {
  std::mt19937_64 gen(3);
  std::uniform_real_distribution<Real> u(0.0, 1.0);
  for (const bool gaussian : {false, true}) {
    const DpdParams p = params(1.0, gaussian);
    const DpdPair pair(p, PairNoise(42, 17));
    for (int k = 0; k < 2000; ++k) {
      const Real r = p.cutoff * (0.01 + 0.98 * u(gen));
      const Vec3 rij = randomUnitVector(gen) * r, vij = randomUnitVector(gen) * (3 * u(gen));
      const std::uint64_t idi = gen() % 100000, idj = gen() % 100000;
      const DpdPair::Coefficients& c = k % 2 == 0 ? pair.of(kFluid, kFluid) : pair.of(kWall, kFluid);
      const PairResult ij = pair(rij, dot(rij, rij), vij, c, idi, idj);
      const PairResult ji = pair(rij * -1.0, dot(rij, rij), vij * -1.0, c, idj, idi);
      ASSERT_EQ(ij.force.x, -ji.force.x) << "sample " << k;
      ASSERT_EQ(ij.force.y, -ji.force.y) << "sample " << k;
      ASSERT_EQ(ij.force.z, -ji.force.z) << "sample " << k;
      ASSERT_EQ(ij.virial, ji.virial);
      ASSERT_NEAR(ij.virial, dot(rij, ij.force), 1e-12 * std::abs(ij.virial) + 1e-15);
    }
  }
}

// theta_ij is the same for (i, j) and (j, i), differs between pairs and steps, and has zero mean and unit
// variance (uniform: on [-sqrt 3, sqrt 3]; Gaussian: kurtosis 3).
TEST(DpdPair, NoiseIsSymmetricWithUnitVariance) {
  for (const bool gaussian : {false, true}) {
    const DpdPair pair(params(1.0, gaussian), PairNoise(7, 11)), later(params(1.0, gaussian), PairNoise(7, 12));
    constexpr int N = 200000;
    Real mean = 0, var = 0, fourth = 0;
    int sameAsNextStep = 0, sameAsNextPair = 0;
    for (int k = 0; k < N; ++k) {
      const auto i = static_cast<std::uint64_t>(2 * k + 1), j = static_cast<std::uint64_t>(2 * k);
      const Real t = pair.theta(i, j);
      ASSERT_EQ(t, pair.theta(j, i));
      sameAsNextStep += t == later.theta(i, j) ? 1 : 0;
      sameAsNextPair += t == pair.theta(i, j + 2) ? 1 : 0;
      mean += t / N;
      var += t * t / N;
      fourth += t * t * t * t / N;
    }
    // 16-bit uniform variates repeat with probability 2^-16 (3 expected in 2e5); normals practically never.
    EXPECT_LT(sameAsNextStep, 20);
    EXPECT_LT(sameAsNextPair, 20);
    // Standard errors: sqrt(1/N) for the mean, sqrt((kurtosis - 1)/N) for the variance.
    EXPECT_NEAR(mean, 0, 5 * std::sqrt(1.0 / N));
    EXPECT_NEAR(var, 1, 5 * std::sqrt(2.0 / N));
    // Fourth moment 3 (Gaussian) or 9/5 (uniform), within ~5 standard errors sqrt((<t^8> - <t^4>^2)/N).
    EXPECT_NEAR(fourth, gaussian ? 3.0 : 1.8, gaussian ? 0.12 : 0.03);
  }
}

// F^C = a w(r) e = -dU/dr e with U = a r_c w^2/2: central difference of U against the force at kT = 0,
// v_ij = 0; and F -> 0 at r -> r_c (the force is continuous at the cutoff).
TEST(DpdPair, ConservativeForceIsMinusGradientOfSoftPotential) {
  const DpdParams p = params(0.0, false);
  const DpdPair pair(p, PairNoise(1, 1));
  const DpdPair::Coefficients& c = pair.of(kFluid, kFluid);
  const auto potential = [&](Real r) {
    const Real w = 1 - r / p.cutoff;
    return c.a * p.cutoff * w * w / 2;
  };
  const Vec3 e{2.0 / 3, -1.0 / 3, 2.0 / 3};
  for (Real r = 0.05; r < p.cutoff; r += 0.05) {
    const Vec3 rij = e * r;
    const PairResult res = pair(rij, r * r, Vec3{}, c, 1, 2);
    const Real h = 1e-6, dUdr = (potential(r + h) - potential(r - h)) / (2 * h);
    EXPECT_NEAR(dot(res.force, e), -dUdr, 1e-7 * c.a) << "r = " << r;
    EXPECT_NEAR(norm(res.force - e * dot(res.force, e)), 0, 1e-12 * c.a);  // central
    EXPECT_NEAR(res.virial, r * c.a * (1 - r / p.cutoff), 1e-12 * c.a);
  }
  const Real rEdge = p.cutoff * (1 - 1e-12);
  EXPECT_LT(norm(pair(e * rEdge, rEdge * rEdge, Vec3{}, c, 1, 2).force), 1e-10 * c.a);
}

// kT = 0 draws no random numbers: the seed does not matter, and the force is conservative + dissipative.
TEST(DpdPair, ZeroTemperatureDrawsNoNoise) {
  const DpdPair a(params(0.0, false), PairNoise(1, 5)), b(params(0.0, true), PairNoise(999, 6));
  const Vec3 rij{0.3, -0.2, 0.4}, vij{0.5, 0.1, -0.7};
  const PairResult ra = a(rij, dot(rij, rij), vij, a.of(kFluid, kFluid), 3, 8);
  const PairResult rb = b(rij, dot(rij, rij), vij, b.of(kFluid, kFluid), 3, 8);
  EXPECT_EQ(ra.force.x, rb.force.x);
  EXPECT_EQ(ra.force.y, rb.force.y);
  EXPECT_EQ(ra.force.z, rb.force.z);
  EXPECT_EQ(a.noiseMode(), NoiseMode::off);
}

// Fluctuation-dissipation, pair by pair: the dissipative part of the formula, D(v) = F(v) - F(0) at kT = 0,
// is -gamma_D (e.v) e with gamma_D = gamma w^2; the random part R = F(kT) - F(kT = 0) lies along e and its
// impulse X = R dt has <X> = 0 and <X^2> = 2 kT gamma_D dt (Espanol & Warren 1995: sigma^2 w_R^2 =
// 2 kT gamma w_D). Both are measured from the formula (nothing is taken from its coefficients but the inputs
// a, gamma, kT), for the fluid-fluid and the fluid-wall coefficients, at three distances, with uniform and
// Gaussian variates. Monte Carlo over N independent pairs: the variance estimate has a standard error of
// sqrt((kurtosis - 1)/N) <X^2> (kurtosis 1.8 uniform, 3 Gaussian); tolerance 5 standard errors.
TEST(DpdPair, RandomAndDissipativePartsSatisfyFluctuationDissipation) {
  const Real kT = 0.7, dt = 0.02;
  const Vec3 e{1.0 / 3, -2.0 / 3, 2.0 / 3};
  const Vec3 v{0.4, 0.3, -0.5};
  for (const bool gaussian : {false, true}) {
    const DpdPair hot(params(kT, gaussian, dt), PairNoise(2024, 3)),
        cold(params(0.0, gaussian, dt), PairNoise(2024, 3));
    for (const auto types : {std::array{kFluid, kFluid}, std::array{kFluid, kWall}}) {
      const DpdPair::Coefficients& c = hot.of(types[0], types[1]);
      const DpdPair::Coefficients& c0 = cold.of(types[0], types[1]);
      for (const Real r : {0.2, 0.65, 1.1}) {
        const Vec3 rij = e * r;
        const Vec3 dissipative = cold(rij, r * r, v, c0, 1, 2).force - cold(rij, r * r, Vec3{}, c0, 1, 2).force;
        const Real gammaD = -dot(dissipative, e) / dot(e, v);
        const Real w = 1 - r / 1.3;
        EXPECT_NEAR(gammaD, c.gamma * w * w, 1e-12 * c.gamma);
        EXPECT_NEAR(norm(dissipative - e * dot(dissipative, e)), 0, 1e-12);
        constexpr int N = 100000;
        Real mean = 0, var = 0, across = 0;
        for (int k = 0; k < N; ++k) {
          const auto i = static_cast<std::uint64_t>(2 * k + 1), j = static_cast<std::uint64_t>(2 * k);
          const Vec3 X = (hot(rij, r * r, v, c, i, j).force - cold(rij, r * r, v, c0, i, j).force) * dt;
          mean += dot(X, e) / N;
          var += dot(X, e) * dot(X, e) / N;
          across = std::max(across, norm(X - e * dot(X, e)));
        }
        const Real expected = 2 * kT * gammaD * dt;
        const std::string where = std::string(gaussian ? "gaussian" : "uniform") + " r = " + std::to_string(r);
        EXPECT_LT(across, 1e-12 * std::sqrt(expected)) << where;
        EXPECT_NEAR(mean, 0, 5 * std::sqrt(expected / N)) << where;
        EXPECT_NEAR(var, expected, 5 * std::sqrt((gaussian ? 2.0 : 0.8) / N) * expected) << where;
      }
    }
  }
}

// The case file's [dpd] and [[dpd.pairs]] become the type-pair table: fluid-fluid from dpd.a and dpd.gamma,
// fluid-wall from its [[dpd.pairs]] entry (or else the fluid-fluid values), wall-wall zero; symmetric.
TEST(DpdPair, TypePairTableFromCaseFile) {
  const std::string text = R"(
[model]
type = "dpd"
[system]
box = [6.933612743506348, 3.4668063717531740, 6.933612743506348]
periodic = [true, false, true]
[dpd]
a = 20.0
gamma = 3.0
kT = 0.5
[[dpd.pairs]]
types = ["wall", "fluid"]
a = 50.0
[[walls]]
axis = "y"
[[walls]]
axis = "y"
side = "high"
)";
  const DpdParams p = registry::makeDpdParams(parseCase(text, "dpd_pairs.toml"));
  EXPECT_EQ(p.of(kFluid, kFluid).a, 20.0);
  EXPECT_EQ(p.of(kFluid, kFluid).gamma, 3.0);
  EXPECT_EQ(p.of(kFluid, kWall).a, 50.0);
  EXPECT_EQ(p.of(kWall, kFluid).a, 50.0);
  EXPECT_EQ(p.of(kWall, kFluid).gamma, 3.0);  // not given: the fluid-fluid value
  EXPECT_EQ(p.of(kWall, kWall).a, 0.0);
  EXPECT_EQ(p.of(kWall, kWall).gamma, 0.0);
  EXPECT_EQ(p.kT, 0.5);
  EXPECT_EQ(p.dt, 0.04);
  EXPECT_EQ(p.cutoff, 1.0);
  EXPECT_FALSE(p.gaussian);
}

}  // namespace
}  // namespace sdpd

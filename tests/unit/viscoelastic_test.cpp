// The conformation tensor (viscoelastic/conformation.hpp), the SPH velocity gradient
// (viscoelastic/velocity_gradient.hpp) and the [viscoelastic] section of the case file.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "cases/case_text.hpp"
#include "error_messages.hpp"
#include "sdpd/app/simulation.hpp"
#include "sdpd/config/case_reader.hpp"
#include "sdpd/config/registry.hpp"
#include "sdpd/core/error.hpp"
#include "sdpd/interactions/sdpd_passes.hpp"
#include "sdpd/io/h5md_writer.hpp"
#include "sdpd/io/hdf5_file.hpp"
#include "sdpd/io/vtk_writer.hpp"
#include "sdpd/kernels/kernel.hpp"
#include "sdpd/viscoelastic/conformation.hpp"
#include "sdpd/viscoelastic/conformation_parts.hpp"
#include "sdpd/viscoelastic/velocity_gradient.hpp"

namespace sdpd {
namespace {

Mat3 randomMatrix(std::mt19937& rng, int dim) {
  std::uniform_real_distribution<Real> u(-1, 1);
  Mat3 m;
  for (int a = 0; a < dim; ++a)
    for (int b = 0; b < dim; ++b) m(a, b) = u(rng);
  return m;
}

// A random positive-definite tensor over the first dim axes (c_zz = 1 in 2D).
SymTensor3 randomConformation(std::mt19937& rng, int dim) {
  const Mat3 a = randomMatrix(rng, dim);
  SymTensor3 c = symmetricPart(a * transpose(a)) + SymTensor3::identity() * 0.3;
  if (dim == 2) c.s[2] = 1;
  return c;
}

TEST(Conformation, UpperConvectedRateIsKappaCPlusCKappaTransposed) {
  std::mt19937 rng(1);
  for (int dim : {2, 3}) {
    const Mat3 kappa = randomMatrix(rng, dim);
    const SymTensor3 c = randomConformation(rng, dim);
    const Real tau = 0.7;
    const Mat3 ref = kappa * toMat3(c) + toMat3(c) * transpose(kappa) + (Mat3::identity() - toMat3(c)) * (1 / tau);
    const SymTensor3 r = upperConvectedRate(c, kappa, tau);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) EXPECT_NEAR(r(a, b), ref(a, b), 1e-14) << a << b;
  }
}

// Simple shear kappa_xy = gamma_dot: R_xx = 2 gamma_dot c_xy and R_yy = 0 (the transposed form
// kappa^T c + c kappa would give R_xx = 0 and R_yy = 2 gamma_dot c_xy).
TEST(Conformation, SimpleShearStretchesAlongTheFlow) {
  Mat3 kappa;
  kappa(0, 1) = 0.5;
  const SymTensor3 c{{1, 1, 1, 0.2, 0, 0}};
  const SymTensor3 r = upperConvectedRate(c, kappa, 1e300);
  EXPECT_DOUBLE_EQ(r.s[SymTensor3::xx], 2 * 0.5 * 0.2);
  EXPECT_DOUBLE_EQ(r.s[SymTensor3::yy], 0);
  EXPECT_DOUBLE_EQ(r.s[SymTensor3::xy], 0.5 * 1);
}

TEST(Conformation, CholeskyFactorOfAPositiveDefiniteTensorOnly) {
  std::mt19937 rng(2);
  for (int dim : {2, 3}) {
    const SymTensor3 c = randomConformation(rng, dim);
    Mat3 L;
    ASSERT_TRUE(cholesky(c, dim, L));
    const Mat3 llt = L * transpose(L);
    for (int a = 0; a < dim; ++a)
      for (int b = 0; b < dim; ++b) EXPECT_NEAR(llt(a, b), c(a, b), 1e-14);
    for (int a = 0; a < 3; ++a)
      for (int b = a + 1; b < 3; ++b) EXPECT_EQ(L(a, b), 0.0);
  }
  Mat3 L;
  EXPECT_FALSE(cholesky(SymTensor3{{1, 1, 1, 1.5, 0, 0}}, 2, L));  // det = 1 - 2.25 < 0
  EXPECT_FALSE(cholesky(SymTensor3{{1, -0.1, 1, 0, 0, 0}}, 3, L));
}

// dC~ = s (dW L^T + L dW^T) is linear in the iid entries of dW (variance dt): its covariance is
// dt s^2 sum_ab (d dC/d dW_ab) (x) (d dC/d dW_ab), which must equal SPEC's Wishart covariance
// dt/(N_p tau) [d_aa' c_bb' + d_ab' c_ba' + d_ba' c_ab' + d_bb' c_aa'] with s^2 = 1/(N_p tau).
TEST(Conformation, WishartIncrementHasTheCovarianceOfTheDumbbells) {
  std::mt19937 rng(3);
  for (int dim : {2, 3}) {
    const SymTensor3 c = randomConformation(rng, dim);
    Mat3 L;
    ASSERT_TRUE(cholesky(c, dim, L));
    const Real npTau = 7.5, s = 1 / std::sqrt(npTau);
    Real cov[3][3][3][3] = {};
    for (int p = 0; p < dim; ++p)
      for (int q = 0; q < dim; ++q) {
        Mat3 unit;
        unit(p, q) = 1;
        const SymTensor3 d = wishartIncrement(L, unit, s);
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b)
            for (int e = 0; e < 3; ++e)
              for (int f = 0; f < 3; ++f) cov[a][b][e][f] += d(a, b) * d(e, f);
      }
    auto delta = [dim](int a, int b) { return a == b && a < dim ? 1.0 : 0.0; };
    auto cc = [&](int a, int b) { return a < dim && b < dim ? c(a, b) : 0.0; };
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        for (int e = 0; e < 3; ++e)
          for (int f = 0; f < 3; ++f) {
            const Real ref =
                (delta(a, e) * cc(b, f) + delta(a, f) * cc(b, e) + delta(b, e) * cc(a, f) + delta(b, f) * cc(a, e)) /
                npTau;
            EXPECT_NEAR(cov[a][b][e][f], ref, 1e-14) << dim << "D " << a << b << e << f;
          }
  }
}

TEST(Conformation, ElasticStressIsTheModulusTimesTheStretch) {
  const SymTensor3 t = elasticStress(SymTensor3{{1.5, 0.8, 1, 0.25, 0, 0}}, 2.0, 1.5);
  EXPECT_DOUBLE_EQ(t.s[0], 3.0 * 0.5);
  EXPECT_DOUBLE_EQ(t.s[1], 3.0 * -0.2);
  EXPECT_DOUBLE_EQ(t.s[2], 0);
  EXPECT_DOUBLE_EQ(t.s[3], 3.0 * 0.25);
}

// A linear velocity field v = A x over a randomly displaced lattice: the corrected gradient is A
// exactly, the plain one A M_i with the moment M_i = (1/d_i) sum_j F_ij r_ij r_ij^T, at every particle
// whose neighbours are all inside the box (the periodic images carry the velocity of their source).
void checkLinearField(const std::string& caseName) {
  Simulation sim(parseCase(caseText(caseName), caseName));
  ParticleStore p = sim.particles();
  const CaseConfig& c = sim.config();
  const int dim = c.dim;
  std::mt19937 rng(4);
  std::uniform_real_distribution<Real> jitter(-0.2, 0.2);
  const Mat3 A = randomMatrix(rng, dim);
  for (std::size_t i = 0; i < p.nLocal(); ++i) {
    for (int a = 0; a < dim; ++a) p.r[a][i] += jitter(rng);
    const Vec3 v = A * p.position(i);
    for (int a = 0; a < 3; ++a) p.v[a][i] = v[a];
  }
  buildPeriodicGhosts(sim.box(), c.cutoff, p);
  CellList cells;
  cells.build(sim.box(), c.cutoff, p.r, p.size(), p.nLocal());
  const Kernel kernel = QuinticKernel(dim, c.cutoff);
  computeNumberDensity(kernel, cells, p);
  std::vector<Real> v3(3 * p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int a = 0; a < 3; ++a) v3[3 * i + static_cast<std::size_t>(a)] = p.v[a][i];
  std::vector<Mat3> corrected, plain;
  computeVelocityGradient(kernel, GradientForm::Corrected, dim, {}, cells, p, v3.data(), corrected);
  computeVelocityGradient(kernel, GradientForm::Plain, dim, {}, cells, p, v3.data(), plain);
  const QuinticKernel& q = std::get<QuinticKernel>(kernel);
  int checked = 0;
  for (std::size_t i = 0; i < p.nLocal(); ++i) {
    bool inside = true;
    for (int a = 0; a < dim; ++a)
      inside = inside && p.r[a][i] > c.cutoff + 0.2 && p.r[a][i] < c.box[a] - c.cutoff - 0.2;
    if (!inside) continue;
    Mat3 m;  // the moment, by brute force over the locals
    for (std::size_t j = 0; j < p.nLocal(); ++j) {
      const Vec3 rij = p.position(i) - p.position(j);
      const Real r = norm(rij);
      if (j == i || r >= c.cutoff) continue;
      m += outer(rij, rij) * (q.f(r) / p.numberDensity[i]);
    }
    const Mat3 am = A * m;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        EXPECT_NEAR(corrected[i](a, b), a < dim && b < dim ? A(a, b) : 0.0, 1e-12) << "particle " << i;
        EXPECT_NEAR(plain[i](a, b), am(a, b), 1e-12) << "particle " << i;
      }
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

TEST(VelocityGradient, CorrectedIsExactAndPlainCarriesTheMomentForALinearField2D) {
  checkLinearField("viscoelastic/startup_shear_2d.toml");
}
TEST(VelocityGradient, CorrectedIsExactAndPlainCarriesTheMomentForALinearField3D) {
  checkLinearField("viscoelastic/startup_shear_3d.toml");
}

// The message of the ConfigError that the test case `name` with the overrides `sets` raises ("" if none).
std::string configError(const std::string& name, const std::vector<std::string>& sets) {
  return configErrorOf(caseText(name), sets, name);
}

TEST(ViscoelasticCase, ErrorsNameTheKeyAndWhatIsAllowed) {
  const std::string eq = "viscoelastic/equilibrium_2d.toml";
  EXPECT_EQ(configError(eq, {}), "");
  const std::string few = configError(eq, {"viscoelastic.polymer_viscosity=0.15"});
  EXPECT_NE(few.find("viscoelastic.polymer_viscosity"), std::string::npos) << few;
  EXPECT_NE(few.find("N_p = eta_p/(tau n0 kT) = 1.5"), std::string::npos) << few;
  const std::string cold = configError(eq, {"fluid.kT=0.0"});
  EXPECT_NE(cold.find("viscoelastic.model"), std::string::npos) << cold;
  EXPECT_NE(cold.find("fluid.kT > 0"), std::string::npos) << cold;
  const std::string indefinite = configError(eq, {"viscoelastic.initial_conformation=[1.0, 1.0, 1.5]"});
  EXPECT_NE(indefinite.find("viscoelastic.initial_conformation"), std::string::npos) << indefinite;
  EXPECT_NE(indefinite.find("positive-definite"), std::string::npos) << indefinite;
  const std::string tau = configError(eq, {"viscoelastic.relaxation_time=-1.0"});
  EXPECT_NE(tau.find("viscoelastic.relaxation_time"), std::string::npos) << tau;
  const std::string dpd = configErrorOf(
      "[model]\ntype = \"dpd\"\n[system]\ndimension = 2\nbox = [8.0, 8.0]\n[viscoelastic]\n"
      "relaxation_time = 1.0\npolymer_viscosity = 1.0\n",
      {}, "dpd.toml");
  EXPECT_NE(dpd.find("dpd.toml:8: viscoelastic."), std::string::npos) << dpd;
  EXPECT_NE(dpd.find("only for model.type = \"sdpd\""), std::string::npos) << dpd;
}

// A run whose conformation tensor leaves the positive-definite tensors stops with a PhysicsError that
// names the particle, the step and what to change (N_p = 10 dumbbells at dt/tau = 0.024 in 2D).
TEST(ViscoelasticCase, LossOfPositiveDefinitenessStopsTheRun) {
  Simulation sim(parseCase(caseText("viscoelastic/equilibrium_2d.toml"), "equilibrium_2d.toml",
                           {"viscoelastic.polymer_viscosity=1.0"}));
  const std::string m = physicsErrorWithin(sim, 2000);
  EXPECT_NE(m.find("is no longer positive-definite at step"), std::string::npos) << m;
  EXPECT_NE(m.find("reduce time.dt"), std::string::npos) << m;
  EXPECT_NE(m.find("N_p = 10"), std::string::npos) << m;
}

// The elastic part of the stress tensor is -(1/V) sum_pairs f_el (x) r_ij with f_el = -[(tau_i/d_i^2 +
// tau_j/d_j^2) . r_ij] F_ij, tau = P 1 - Pi from the pressure tensor the force pass used; the conservative
// part holds the isotropic pressure only (a direct sum over the pairs at the minimum image).
TEST(ViscoelasticStress, ElasticForceIsItsOwnPartOfTheStress) {
  Simulation sim(parseCase(caseText("viscoelastic/equilibrium_2d.toml"), "eq.toml", {"system.box=[10.0,10.0]"}));
  for (long k = 0; k < sim.config().thermoEvery; ++k) sim.step();
  const std::optional<StressTensor> stress = sim.stress();
  ASSERT_TRUE(stress);
  const ParticleStore& p = sim.particles();
  const CaseConfig& c = sim.config();
  const Kernel kernel = registry::makeKernel(c.kernel, c.dim, c.cutoff);
  const std::vector<Real>& pi = *p.field(kPressureTensorField);
  auto tensorOverD2 = [&](std::size_t i) {
    SymTensor3 t;
    for (std::size_t q = 0; q < 6; ++q) t.s[q] = pi[6 * i + q] / (p.numberDensity[i] * p.numberDensity[i]);
    return t;
  };
  Tensor3 elastic{}, conservative{};
  for (std::size_t i = 0; i < p.nLocal(); ++i)
    for (std::size_t j = i + 1; j < p.nLocal(); ++j) {
      Vec3 rij = p.position(i) - p.position(j);
      for (int a = 0; a < c.dim; ++a) rij[a] -= c.box[a] * std::round(rij[a] / c.box[a]);
      const Real r = norm(rij);
      if (r >= c.cutoff) continue;
      const Real F = std::visit([r](const auto& k) { return k.f(r); }, kernel);
      const Real iso = p.pressure[i] / (p.numberDensity[i] * p.numberDensity[i]) +
                       p.pressure[j] / (p.numberDensity[j] * p.numberDensity[j]);
      const Vec3 total = ((tensorOverD2(i) + tensorOverD2(j)) * rij) * F, isotropic = rij * (iso * F);
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
          elastic[static_cast<std::size_t>(3 * a + b)] += (total[a] - isotropic[a]) * rij[b];
          conservative[static_cast<std::size_t>(3 * a + b)] += isotropic[a] * rij[b];
        }
    }
  const Real volume = sim.fluidVolume();
  auto expectPart = [&](ForcePart part, const Tensor3& sum) {
    Real scale = 0;
    for (Real x : sum) scale = std::max(scale, std::abs(x) / volume);
    ASSERT_GT(scale, 0);
    for (std::size_t k = 0; k < 9; ++k)
      EXPECT_NEAR(stress->pair[static_cast<std::size_t>(part)][k], -sum[k] / volume, 1e-12 * scale) << k;
  };
  expectPart(ForcePart::elastic, elastic);
  expectPart(ForcePart::conservative, conservative);
}

// c in the outputs: the VTP snapshot has the 6-component array "conformation" in ParaView's order of a
// symmetric tensor (xx, yy, zz, xy, yz, xz), the H5MD trajectory particles/all/conformation/value [frames][N][6]
// in the order xx, yy, zz, xy, xz, yz.
TEST(ViscoelasticOutput, ConformationInSnapshotsAndTrajectory) {
  namespace fs = std::filesystem;
  Simulation sim(parseCase(caseText("viscoelastic/startup_shear_3d.toml"), "s.toml",
                           {"system.box=[6.0,6.0,6.0]", "viscoelastic.initial_conformation=[1.5, 1.2, 1.1, 0.1, 0.2, 0.3]",
                            "output.trajectory_fields=[\"position\", \"conformation\"]"}));
  const ParticleStore& p = sim.particles();
  const std::string vtp = vtpText(p);
  const std::string head = "Name=\"conformation\" NumberOfComponents=\"6\" format=\"ascii\">\n          ";
  const std::size_t at = vtp.find(head);
  ASSERT_NE(at, std::string::npos);
  EXPECT_EQ(vtp.substr(at + head.size(), 24), "1.5 1.2 1.1 0.1 0.3 0.2 ");
  const fs::path dir = fs::temp_directory_path() / "sdpd_h5md_conformation";
  fs::remove_all(dir);
  {
    H5mdWriter w = H5mdWriter::create(dir.string(), "trajectory", sim.config().trajectoryFields, sim.box(), p, "");
    w.write(p, 0, 0.0);
  }
  const h5::File f = h5::File::open((dir / "trajectory.h5").string(), false);
  const h5::Handle d = h5::openDataset(f.get(), "particles/all/conformation/value");
  EXPECT_EQ(h5::shape(d.get()), (std::vector<hsize_t>{1, p.nLocal(), 6}));
  const std::vector<Real> c = h5::readDataset<Real>(d.get());
  EXPECT_EQ(std::vector<Real>(c.begin(), c.begin() + 6), (std::vector<Real>{1.5, 1.2, 1.1, 0.1, 0.2, 0.3}));
  const std::string refused =
      configErrorOf(caseText("noisy_3d.toml"), {"output.trajectory_fields=[\"position\", \"conformation\"]"});
  EXPECT_NE(refused.find("only a case with [viscoelastic]"), std::string::npos) << refused;
}

}  // namespace
}  // namespace sdpd

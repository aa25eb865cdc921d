// The key tables of [model], [system], [lattice] and of the fluid: [fluid] with [fluid.eos] and
// [kernel] for SDPD, [dpd] with [[dpd.pairs]] for DPD.
#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "sdpd/config/case_schema.hpp"
#include "sdpd/config/registry.hpp"
#include "sdpd/particles/lattice.hpp"
#include "sdpd/particles/particle_store.hpp"

namespace sdpd::schema {
namespace {

using CC = CaseConfig;
// A cutoff of more than 16 lattice spacings means more than 17 000 neighbours per particle in 3D.
constexpr Real kMaxCutoffSpacings = 16;

std::vector<LatticeType> latticesFor(const CC& c) {
  return c.dim == 3 ? std::vector<LatticeType>{LatticeType::Cubic}
                    : std::vector<LatticeType>{LatticeType::Square, LatticeType::Hexagonal};
}

const std::string kNoiseDoc =
    "distribution of the unit-variance random numbers of the pair noise: `\"uniform\"` (on [-sqrt 3, sqrt 3], 16-bit "
    "resolution; the sum over pairs and steps makes the velocities nearly Gaussian, measured kurtosis 2.986 +- 0.004) "
    "or `\"gaussian\"` (Box-Muller, 3x slower runs with noise, kurtosis 3.004 +- 0.003)";
const std::string kKtDoc = "thermal energy k_B T of the noise";

Real zetaMax(const CC& c) { return (c.dim + 2.0) * c.shearViscosity / c.dim; }

// van der Waals: P = rho T/(1 - b rho) - a rho^2 needs b rho < 1 and dP/drho = T/(1 - b rho)^2 - 2 a rho > 0.
Real vdwSoundSpeed2(const EosConfig& e, Real rho) {
  return e.vdwTemperature / ((1 - e.vdwB * rho) * (1 - e.vdwB * rho)) - 2 * e.vdwA * rho;
}
bool isVdw(const CC& c) { return c.eos.type == EosType::VanDerWaals; }
bool hasSoundSpeed(const CC& c) { return c.eos.type != EosType::VanDerWaals; }
bool isTait(const CC& c) { return c.eos.type == EosType::Tait; }
bool hasBackground(const CC& c) { return c.eos.type == EosType::Tait || c.eos.type == EosType::Linear; }

SectionPtr eosSection() {
  using E = EosConfig;
  auto t = table<E>(
      "eos", [](auto& c) -> auto& { return c.eos; },
      {key<E>("type", &E::type, Choice<EosType>{})
           .def(EosType::Tait)
           .doc("equation of state")
           .allowed("`\"ideal\"`: P = c^2 rho; `\"linear\"`: P = c^2 (rho - rho0) + P_b; `\"tait\"`: P = (rho0 "
                    "c0^2/gamma)[(rho/rho0)^gamma - 1] + P_b; `\"van_der_waals\"`: P = rho T/(1 - b rho) - a rho^2"),
       key<E>("sound_speed", &E::soundSpeed, Number{})
           .when(hasSoundSpeed)
           .def(10)
           .check(positive())
           .unit("L/T")
           .doc("c (ideal, linear) or c0 (tait); not for van_der_waals"),
       key<E>("gamma", &E::gamma, Number{})
           .when(isTait)
           .def(7)
           .check([](const Real& g, const E&, const CC&) { return g >= 1; },
                  [](const E&, const CC&) { return std::string("must be >= 1"); }, ">= 1")
           .doc("Tait exponent (tait only)"),
       key<E>("background_pressure", &E::backgroundPressure, Number{})
           .when(hasBackground)
           .def(0)
           .check(nonNegative())
           .unit("M/(L^(D-2) T^2)")
           .doc("P_b, against the tensile instability (linear, tait only); keep it below 10 rho0 U^2 when kT = 0 "
                "(see \"Background pressure\" below)"),
       key<E>("a", &E::vdwA, Number{})
           .when(isVdw)
           .def(0)
           .check(nonNegative())
           .check([](const Real&, const E& e,
                     const CC& c) { return e.vdwB * c.density >= 1 || vdwSoundSpeed2(e, c.density) > 0; },
                  [](const E& e, const CC& c) {
                    return fmt::format(
                        "the fluid is mechanically unstable at fluid.density = {} and temperature {} "
                        "(dP/drho = {:.4g} <= 0); lower a or raise temperature",
                        c.density, e.vdwTemperature, vdwSoundSpeed2(e, c.density));
                  },
                  "and dP/drho = T/(1 - b rho0)^2 - 2 a rho0 > 0 at fluid.density")
           .unit("pressure L^(2D)/M^2")
           .doc("attraction a (van_der_waals only)"),
       key<E>("b", &E::vdwB, Number{})
           .when(isVdw)
           .def(0)
           .check(nonNegative())
           .check([](const Real& b, const E&, const CC& c) { return b * c.density < 1; },
                  [](const E&, const CC& c) {
                    return fmt::format("b * fluid.density must be < 1 (fluid.density = {})", c.density);
                  },
                  "and b * fluid.density < 1")
           .unit("L^D/M")
           .doc("excluded volume b (van_der_waals only)"),
       key<E>("temperature", &E::vdwTemperature, Number{})
           .when(isVdw)
           .def(1)
           .check(positive())
           .unit("L^2/T^2")
           .doc("the T of the van der Waals pressure (an energy per unit mass, independent of fluid.kT)")});
  t->doc = SectionDoc{
      "(equation of state)", "",
      "**Background pressure.** With `fluid.kT = 0` nothing but the flow moves a particle off its lattice\n"
      "site, and a background pressure P(rho0) much larger than the dynamic pressure rho0 U^2 holds the\n"
      "particles in rows that slide past each other instead of flowing: a 2D Poiseuille flow with the ideal\n"
      "EOS (P(rho0) = rho0 c^2, that is P(rho0)/(rho0 U^2) = 1/Ma^2 = 100 at Ma = 0.1) reached 0.37 of its\n"
      "centreline velocity, while the expected density variation of `check` (0.6 %) looked fine. `check`\n"
      "and `run` therefore warn when kT = 0, U > 0 and P(rho0) > 10 rho0 U^2 (U the flow speed of the\n"
      "summary, `time.dt` below): use `\"tait\"` or `\"linear\"` with `background_pressure` about rho0 U^2\n"
      "(the examples use P_b = 1 = rho0 U^2, ratio 1), or thermal noise (kT > 0). No example warns\n"
      "(CTest `cli.example_without_warning.*`).\n\n"
      "A key that does not belong to the chosen `type` (e.g. `sound_speed` with `van_der_waals`) is an\n"
      "unknown key."};
  return t;
}

// Whether the type pair t is (name, name).
bool isTypePair(const std::array<int, 2>& t, const char* name, const CC& c) {
  return t[0] == t[1] && t[0] == static_cast<int>(registry::particleTypes(c).id(name));
}

// [[dpd.pairs]]: every pair of particle types but fluid-fluid (dpd.a, dpd.gamma) and wall-wall (frozen:
// no force), with the values in use, listed or not.
void completeDpdPairs(std::vector<DpdPairConfig>& pairs, const CC& c) {
  std::vector<DpdPairConfig> all;
  const int types = static_cast<int>(registry::particleTypes(c).size());
  for (int s = 0; s < types; ++s)
    for (int t = s; t < types; ++t) {
      if (isTypePair({s, t}, "fluid", c) || isTypePair({s, t}, "wall", c)) continue;
      DpdPairConfig pc{{s, t}, c.dpd.a, c.dpd.gamma};
      for (const DpdPairConfig& o : pairs)
        if (o.types == pc.types) pc = o;
      all.push_back(pc);
    }
  pairs = std::move(all);
}

SectionPtr dpdPairsSection() {
  using P = DpdPairConfig;
  auto t = std::make_shared<Array<P>>(
      "pairs", [](auto& c) -> auto& { return c.dpd.pairs; },
      std::vector<Key<P>>{
          key<P>("types", &P::types, TypePair{})
              .required([](const CC& c) { return TypePair::expected(c); })
              .check(
                  [](const std::array<int, 2>& ty, const P&, const CC& c) { return !isTypePair(ty, "fluid", c); },
                  [](const P&, const CC&) { return std::string("the fluid-fluid pair is set by dpd.a and dpd.gamma"); })
              .check([](const std::array<int, 2>& ty, const P&, const CC& c) { return !isTypePair(ty, "wall", c); },
                     [](const P&, const CC&) {
                       return std::string("wall particles are frozen: a wall-wall pair has no force");
                     })
              .allowed("two of `\"fluid\"`, `\"wall\"`; not `[\"fluid\", \"fluid\"]` (that is `dpd.a`, `dpd.gamma`), "
                       "not `[\"wall\", \"wall\"]` (frozen walls exert no force on each other); each pair at most once")
              .doc("the two particle types, in either order"),
          key<P>("a", &P::a, Number{})
              .def([](const CC& c) { return c.dpd.a; }, "`dpd.a`")
              .check(nonNegative())
              .unit("as `dpd.a`")
              .doc("a_ij of this pair"),
          key<P>("gamma", &P::gamma, Number{})
              .def([](const CC& c) { return c.dpd.gamma; }, "`dpd.gamma`")
              .check(nonNegative())
              .unit("as `dpd.gamma`")
              .doc("gamma_ij of this pair")});
  t->validate([](const P& p, const std::vector<P>& before, const TableCtx& ctx) {
     for (const P& o : before)
       if (o.types == p.types) ctx.failKey("types", "a second entry for the same pair of types");
   }).derive(completeDpdPairs);
  t->doc =
      SectionDoc{"(an array of tables, one per pair of particle types)", "",
                 "`system.box` must be a whole number of these lattice steps along each axis (at rho = 3 in 3D the "
                 "step\nis 3^(-1/3) = 0.693361274...; a wrong length is refused with the nearest valid ones).\n"
                 "With DPD, `time.dt` defaults to `0.04` and `time.lambda` to `0.65` (Groot and Warren's choice, "
                 "which keeps\nthe kinetic temperature within 1 % of kT up to dt = 0.05; docs/physics_notes.md). DPD "
                 "walls are the same\nfrozen lattice slabs as SDPD walls; a fluid particle feels a wall particle "
                 "through the fluid-wall a and\ngamma only (no reflection): soft walls can be penetrated, so give the "
                 "fluid-wall pair a larger `a`.\n`thermo.csv`'s density columns show the global mass density m N/V "
                 "for DPD (it has no local density),\nand its pressure is the virial pressure (sum m |v − v_cm|² + "
                 "sum_pairs r_ij·F_ij)/(D V)."};
  return t;
}

// One particle per lattice cell: the cell volume is 1/rho.
void deriveDpdLattice(CC& c, CC&) {
  const Real unitCell = Lattice(c.dim, c.lattice, 1.0, Vec3{}).cellVolume();
  c.spacing = std::pow(1 / (c.dpd.numberDensity * unitCell), 1.0 / c.dim);
  c.density = c.dpd.mass * c.dpd.numberDensity;
}

}  // namespace

SectionPtr modelSection() {
  return table<CC>("model", self,
                   {key<CC>("type", &CC::model, Choice<Model>{})
                        .def(Model::Sdpd)
                        .doc("the fluid model: smoothed dissipative particle dynamics (Español & Revenga 2003) or "
                             "Groot–Warren dissipative particle dynamics (Groot & Warren 1997)")});
}

SectionPtr systemSection() {
  return table<CC>(
      "system", self,
      {key<CC>("dimension", &CC::dim, Integer<int>{2, 3}).def(3).allowed("`2` or `3`").doc("spatial dimension D"),
       key<CC>("box", &CC::box,
               Vector{Check<Real>{[](const Real& x) { return x > 0; }, "every box length must be > 0", "> 0"}})
           .required([](const CC& c) { return fmt::format("an array of {} box lengths > 0", c.dim); })
           .allowed("D numbers > 0, each a whole number of lattice steps (see below)")
           .unit("L")
           .doc("lengths of the fluid region [0, box_a) along each axis; walls lie outside it"),
       key<CC>("periodic", &CC::periodic, Flags{})
           .def(
               [](const CC& c) {
                 return std::array<bool, 3>{true, true, c.dim == 3};
               },
               "all `true` (2D: `[true, true]`)")
           .doc("which axes are periodic"),
       key<CC>("seed", &CC::seed, Integer<std::uint64_t>{0, std::numeric_limits<long>::max()})
           .def(1)
           .allowed("integer >= 0")
           .doc("seed of the counter-based random numbers (thermal noise, Maxwell-Boltzmann start)")});
}

SectionPtr latticeSection() {
  auto t = table<CC>(
      "lattice", self,
      {key<CC>("type", &CC::lattice, Choice<LatticeType>{latticesFor})
           .def([](const CC& c) { return c.dim == 3 ? LatticeType::Cubic : LatticeType::Square; },
                "`\"square\"` (2D), `\"cubic\"` (3D)")
           .allowed("2D: `\"square\"`, `\"hexagonal\"` (rows along x, row spacing sqrt(3)/2 spacing, odd rows shifted "
                    "by spacing/2); 3D: `\"cubic\"`")
           .doc("lattice"),
       key<CC>("spacing", &CC::spacing, Number{})
           .only(Model::Sdpd, "",
                 "with DPD the lattice spacing follows from dpd.density (one particle per lattice cell): leave it "
                 "out")
           .def(0.1)
           .check(positive())
           .unit("L")
           .doc("nearest-neighbour distance Delta; the particle volume is Delta^D (hexagonal: sqrt(3)/2 Delta^2). "
                "With `model.type = \"dpd\"` one particle per lattice cell gives Delta = rho^(-1/D) (hexagonal: "
                "(2/(sqrt(3) rho))^(1/2)) from `dpd.density`"),
       key<CC>("fill", &CC::fill, Boolean{})
           .def(true)
           .doc("`false`: no fluid particles (the beads of [[polymers]] only, e.g. chains with a Langevin "
                "thermostat and no solvent); the spacing still sets the fluid particle mass")});
  t->doc = SectionDoc{"", "The fluid starts on a regular lattice with points at cell centres, (k + 1/2) step_a.", ""};
  return t;
}

SectionPtr fluidSection() {
  auto t = table<CC>(
      "fluid", self,
      {key<CC>("density", &CC::density, Number{})
           .def(1)
           .check(positive())
           .unit("M/L^D")
           .doc("reference mass density rho0; particle mass m = rho0 times the particle volume"),
       key<CC>("shear_viscosity", &CC::shearViscosity, Number{})
           .def(1)
           .check(nonNegative())
           .unit("M/(L^(D-2) T)")
           .doc("dynamic shear viscosity eta"),
       key<CC>("bulk_viscosity", &CC::bulkViscosity, Number{})
           .def(0)
           .check(nonNegative())
           .check([](const Real& z, const CC&, const CC& c) { return z <= zetaMax(c); },
                  [](const CC&, const CC& c) {
                    return fmt::format(
                        "must be <= (D+2) eta/D = {} so that the viscous coefficient a = (D+2)eta/D - zeta stays >= 0",
                        zetaMax(c));
                  })
           .allowed("0 <= zeta <= (D+2) eta / D (keeps the viscous coefficient a = (D+2)eta/D - zeta >= 0)")
           .unit("as eta")
           .doc("bulk viscosity zeta"),
       key<CC>("kT", &CC::kT, Number{})
           .def(0)
           .check(nonNegative())
           .unit("M L^2/T^2")
           .doc(kKtDoc + "; `0` gives deterministic SPH"),
       key<CC>("noise_variates", &CC::noiseVariates, Choice<NoiseVariates>{})
           .def(NoiseVariates::Uniform)
           .doc(kNoiseDoc)});
  t->only(Model::Sdpd).child(eosSection());
  return t;
}

SectionPtr dpdSection() {
  auto t = table<CC>(
      "dpd", self,
      {key<CC>(
           "a", [](auto& c) -> auto& { return c.dpd.a; }, Number{})
           .def(25)
           .check(nonNegative("(a < 0 is an attraction, under which the DPD fluid collapses)"))
           .unit("M L/T^2 (force)")
           .doc("conservative amplitude a_ij of fluid-fluid pairs (and of every pair that `pairs` does not list)"),
       key<CC>(
           "gamma", [](auto& c) -> auto& { return c.dpd.gamma; }, Number{})
           .def(4.5)
           .check(nonNegative())
           .allowed(">= 0 (`0`: no thermostat, no noise)")
           .unit("M/T")
           .doc("friction gamma_ij of fluid-fluid pairs (and of every pair that `pairs` does not list)"),
       key<CC>("kT", &CC::kT, Number{}).def(1).check(nonNegative()).unit("M L^2/T^2").doc(kKtDoc + "; `0`: no noise"),
       key<CC>("cutoff", &CC::cutoff, Number{})
           .def(1)
           .check(positive())
           .check([](const Real& rc, const CC&,
                     const CC& c) { return !(c.dpd.numberDensity > 0) || rc <= kMaxCutoffSpacings * c.spacing; },
                  [](const CC&, const CC& c) {
                    return fmt::format("must be at most {} lattice spacings ({} at dpd.density = {})",
                                       kMaxCutoffSpacings, c.spacing, c.dpd.numberDensity);
                  })
           .allowed("> 0, at most 16 lattice spacings")
           .unit("L")
           .doc("interaction range r_c"),
       key<CC>(
           "density", [](auto& c) -> auto& { return c.dpd.numberDensity; }, Number{})
           .def(3)
           .check(positive("(particles per unit volume)"))
           .unit("1/L^D")
           .doc("number density rho: particles per unit volume (area in 2D), one per lattice cell"),
       key<CC>(
           "mass", [](auto& c) -> auto& { return c.dpd.mass; }, Number{})
           .def(1)
           .check(positive())
           .unit("M")
           .doc("particle mass m"),
       key<CC>("noise_variates", &CC::noiseVariates, Choice<NoiseVariates>{})
           .def(NoiseVariates::Uniform)
           .doc("distribution of theta_ij: `\"uniform\"` (one 16-bit uniform variate on [-sqrt 3, sqrt 3] per pair "
                "and step) or `\"gaussian\"` (Box–Muller)")});
  t->only(Model::Dpd).derive(deriveDpdLattice).child(dpdPairsSection());
  t->doc =
      SectionDoc{"(model.type = \"dpd\")",
                 "Groot & Warren, J Chem Phys 107, 4423 (1997). Each pair closer than `cutoff` r_c interacts\n"
                 "along e_ij = r_ij/r with F_ij = [a_ij w − gamma_ij w² (e_ij·v_ij) + sigma_ij w theta_ij dt^(-1/2)] "
                 "e_ij,\nw = 1 − r/r_c, sigma_ij² = 2 gamma_ij kT; theta_ij is symmetric in i and j, of zero mean and "
                 "unit\nvariance, from the counter-based pair noise (keyed on the seed, the step and the two particle "
                 "ids). The\ndefaults are Groot and Warren's water-like fluid (r_c = m = kT = 1). `pairs`, an array of "
                 "tables, sets\na_ij and gamma_ij of other pairs of particle types (below; fluid-wall = fluid-fluid "
                 "unless listed).",
                 ""};
  return t;
}

SectionPtr kernelSection() {
  auto t = table<CC>(
      "kernel", self,
      {key<CC>("type", &CC::kernel, Choice<KernelType>{})
           .def(KernelType::WendlandC2)
           .allowed("`\"lucy\"`, `\"wendland_c2\"`, `\"wendland_c4\"`, `\"quintic\"` (Morris's quintic spline, h_s = "
                    "cutoff/3)")
           .doc("smoothing kernel"),
       key<CC>("cutoff", &CC::cutoff, Number{})
           .def([](const CC& c) { return 3 * c.spacing; }, "3 x `lattice.spacing`")
           .check(positive())
           .check([](const Real& rc, const CC&,
                     const CC& c) { return rc > c.spacing && rc <= kMaxCutoffSpacings * c.spacing; },
                  [](const CC&, const CC& c) {
                    return fmt::format(
                        "must be larger than lattice.spacing = {} and at most {} spacings "
                        "(2-4 spacings are usual)",
                        c.spacing, kMaxCutoffSpacings);
                  })
           .allowed("spacing < cutoff <= 16 spacings; 2-4 spacings are usual")
           .unit("L")
           .doc("kernel support r_c: W(r) = 0 for r >= r_c")});
  t->only(Model::Sdpd);
  return t;
}

}  // namespace sdpd::schema

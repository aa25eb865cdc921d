// The key tables of the run: [neighbour], [initial], [time], [body_force], [[walls]], [lees_edwards],
// [output] with [output.profile] and [output.green_kubo], and the provenance record [sdpd].
#include <fmt/format.h>

#include <algorithm>

#include "sdpd/config/case_schema.hpp"
#include "sdpd/core/version.hpp"
#include "sdpd/io/h5md_writer.hpp"

namespace sdpd::schema {
namespace {

using CC = CaseConfig;
// DPD has no automatic time step: dt = 0.04 (Groot & Warren 1997) unless given.
constexpr Real kDpdDt = 0.04;

// A count of steps or an interval in steps, from lo to 2^50.
template <class S>
auto steps(std::string name, long S::*field, long lo, long def) {
  auto k = key<S>(std::move(name), field, Integer<long>{lo, kMaxSteps});
  k.def(def);
  return k;
}

std::string cutoffKey(const CC& c) { return caseSchema().pathOf(c, "cutoff", ""); }
std::string kTKey(const CC& c) { return caseSchema().pathOf(c, "kT", ""); }

void checkWallSide(const WallConfig& w, const std::vector<WallConfig>& before, const TableCtx& ctx) {
  for (const WallConfig& o : before)
    if (o.axis == w.axis && o.high == w.high)
      ctx.failAtTable("side", fmt::format("'{}'", w.high ? "high" : "low"),
                      fmt::format("a second wall on the same side of axis {}", "xyz"[w.axis]));
}

// A thickness of 0 means one cutoff.
void resolveWallThickness(std::vector<WallConfig>& walls, const CC& c) {
  for (WallConfig& w : walls)
    if (w.thickness == 0) w.thickness = c.cutoff;
}

bool oscillating(const LeesEdwardsConfig& le) { return le.shear.angularFrequency > 0; }

// gamma(t) = shear_rate t + strain_amplitude sin(angular_frequency t). The checks that need the box, the
// walls and dt are in checkLeesEdwards (case_checks.cpp).
void checkShear(const LeesEdwardsConfig&, const CC&, const TableCtx& ctx) {
  const std::string oscillation = "oscillatory shear gamma(t) = strain_amplitude sin(angular_frequency t) needs both";
  const bool amplitude = ctx.given("strain_amplitude"), frequency = ctx.given("angular_frequency");
  if (amplitude && !frequency)
    ctx.failKey("strain_amplitude", oscillation + ": lees_edwards.angular_frequency is missing");
  if (frequency && !amplitude)
    ctx.failKey("angular_frequency", oscillation + ": lees_edwards.strain_amplitude is missing");
  if (!ctx.given("shear_rate") && !amplitude)
    ctx.failAtTable("", show(ctx.table.table()),
                    "give shear_rate (steady shear), or strain_amplitude and angular_frequency (oscillatory shear), or "
                    "both");
}

void checkGreenKuboNoise(const GreenKuboConfig&, const CC& c, const TableCtx& ctx) {
  if (c.kT <= 0)
    ctx.failAtTable("", "a [output.green_kubo] section", fmt::format("needs thermal fluctuations: {} > 0", kTKey(c)));
}

SectionPtr profileSection() {
  using P = ProfileConfig;
  auto t = table<P>(
      "profile", [](auto& c) -> auto& { return c.profile; },
      {key<P>("axis", &P::axis, Axis{}).def(1).doc("axis along which the fluid region [0, box_axis) is binned"),
       key<P>("bins", &P::bins, Integer<int>{1, 1000000})
           .def(20)
           .allowed("1 to 10^6, and at most the number of fluid particles")
           .doc("number of bins; each keeps its sums and binned stress (some 360 bytes) in memory and in every "
                "checkpoint, so more bins than fluid particles are refused (a bin must be able to hold particles)"),
       steps<P>("every", &P::every, 1, 10).unit("steps").doc("sample every N steps"),
       steps<P>("start_step", &P::startStep, 0, 0).unit("steps").doc("first step that is averaged"),
       steps<P>("write_every", &P::writeEvery, 0, 0)
           .unit("steps")
           .doc("also write the running average every N steps; `0`: only at the end")});
  t->presence(&P::enabled);
  t->doc = SectionDoc{
      "(present: a binned, time-averaged profile is written to `profile.csv`)", "",
      "Columns of `profile.csv`: bin centre, particle count, mass density, mean SPH density, vx, vy, vz, "
      "kinetic\ntemperature, then the stress tensor of the bin (docs/physics_notes.md, \"Stress tensor\"): "
      "`sigma_xx`,\n`sigma_xy`, ..., `sigma_zz` (sigma_ab: the a component of the traction on a surface of "
      "normal b), the six\nparts of sigma_xy (`sigma_xy_kinetic`, `sigma_xy_conservative` (SDPD: "
      "pressure; Lennard-Jones), `sigma_xy_dissipative`,\n`sigma_xy_random`, `sigma_xy_elastic` (the conformation "
      "stress of [viscoelastic]), `sigma_xy_bond`: the bonds of chains, the polymer stress), `pressure` = −tr(sigma)/D, `N1` = sigma_xx − "
      "sigma_yy, `N2` = sigma_yy − sigma_zz (0 in 2D). The\nbin's stress is its particles' kinetic part m "
      "(v − u)(v − u) (u: the centre-of-mass velocity of the\nfluid) and pair virials W_i, over the bin "
      "volume; the steps that sample the profile compute the pair\nvirials (the force pass then takes about "
      "twice as long).\nThe running sums are part of the checkpoint: a restart continues the average if the "
      "checkpoint has a\nprofile along the same `axis` in the same number of `bins`, and otherwise starts it "
      "again with a\nwarning."};
  return t;
}

void checkPolymersPresent(const PolymerOutputConfig&, const CC& c, const TableCtx& ctx) {
  if (c.polymers.empty()) ctx.failAtTable("", "an [output.polymers] section", "needs chains: a [[polymers]] entry");
}

SectionPtr polymerOutputSection() {
  using O = PolymerOutputConfig;
  auto t = table<O>(
      "polymers", [](auto& c) -> auto& { return c.polymerOutput; },
      {steps<O>("every", &O::every, 1, 100).unit("steps").doc("sample every N steps"),
       steps<O>("start_step", &O::startStep, 0, 0).unit("steps").doc("first step sampled"),
       steps<O>("write_every", &O::writeEvery, 0, 0)
           .unit("steps")
           .doc("also write polymer_modes.csv and polymer_dynamics.csv every N steps; `0`: only at the end"),
       key<O>("modes", &O::modes, Integer<long>{0, 1L << 20})
           .def(3)
           .doc("the Rouse modes p = 1 .. `modes` whose autocorrelation C_p(t) polymer_dynamics.csv shows (at "
                "most N - 1 of a chain of N beads)")});
  t->presence(&O::enabled).validate(checkPolymersPresent);
  t->doc = SectionDoc{
      "(present: the shape of the chains of [[polymers]])", "",
      "`polymers.csv`, one row per sample and [[polymers]] entry: `step`, `time`, `polymer` (the entry), the "
      "means over its chains of `rg2` (R_g^2 = (1/N) sum_n |R_n - R_cm|^2), `re2` (|R_N - R_1|^2), "
      "`bond2` (the squared bond length) and `span_x`, `span_y`, `span_z` (max_n - min_n of the bead coordinate: "
      "the extension of a tethered chain along the flow), from the unwrapped bead positions.\n`polymer_modes.csv`: per entry "
      "and Rouse mode p = 1 .. N-1 (X_p = (1/N) sum_n R_n cos(p pi (n - 1/2)/N)), the average `xp2` of "
      "|X_p|^2 over the chains and samples, and `xp2_ideal` = <b^2>/(8 N sin^2(p pi/(2N))) from the measured "
      "mean squared bond: what an ideal chain (no excluded volume) has exactly.\n`polymer_dynamics.csv`, "
      "per entry and lag `time` (multiple-tau: 16 lags per level, each level twice as coarse): `msd_cm`, the "
      "mean squared displacement of the chains' centres of mass <|R_cm(t0 + t) - R_cm(t0)|^2>, and "
      "`c_1` .. `c_K`, the normalised autocorrelations <X_p(t0) . X_p(t0 + t)>/<|X_p|^2> of the first "
      "`modes` Rouse modes (Doi & Edwards ch. 4), averaged over chains and time origins; `samples`: the "
      "time origins of the MSD at that lag. D_cm is the long-time slope of msd_cm/(2 d) (d the "
      "dimension), tau_p the decay time of c_p (`python3 -m sdpd_plot.polymers OUT` fits both). The running sums and the "
      "correlators are part of the checkpoint: a restart continues them."};
  return t;
}

SectionPtr greenKuboSection() {
  using G = GreenKuboConfig;
  auto t = table<G>(
      "green_kubo", [](auto& c) -> auto& { return c.greenKubo; },
      {steps<G>("start_step", &G::startStep, 0, 0).unit("steps").doc("first step sampled (leave time to equilibrate)"),
       steps<G>("write_every", &G::writeEvery, 0, 0)
           .unit("steps")
           .doc("also write the two files every N steps; `0`: only at the end"),
       key<G>("points", &G::points, Integer<int>{4, 1024})
           .def(16)
           .check([](const int& p, const G&, const CC&) { return p % 2 == 0; },
                  [](const G&, const CC&) { return std::string("must be an even integer in [4, 1024]"); })
           .allowed("even integer, 4 to 1024")
           .doc("correlator points per level (lags 0..points−1 at full resolution)"),
       key<G>("levels", &G::levels, Integer<int>{1, 40})
           .def(20)
           .doc("correlator levels: the longest lag is (points − 1) 2^(levels − 1) steps"),
       key<G>("plateau", &G::plateau, Window{})
           .def(std::nullopt)
           .unit("T")
           .doc("time window [from, to] over which the running integrals are averaged; absent: from the first lag at "
                "which the shear correlation is <= 0 to twice that lag")});
  t->presence(&G::enabled).validate(checkGreenKuboNoise);
  t->doc = SectionDoc{
      "(present: Green–Kubo viscosities from the stress autocorrelation)",
      "The stress tensor is sampled every step from `start_step` on (its random part is white noise, whose\n"
      "lag-0 spike carries the dissipative viscosity and must not be skipped: docs/physics_notes.md,\n"
      "\"Green–Kubo viscosities\") into an online multiple-tau correlator (memory independent of the run "
      "length).\nNeeds thermal noise (`fluid.kT > 0`, DPD: `dpd.kT > 0`).",
      "`green_kubo.csv`, one row per lag: `time`, the correlations times V/kT (`C_shear`: the ordered\n"
      "off-diagonal components averaged; `C_longitudinal`: the diagonal ones; `C_pressure`) and their "
      "running\nintegrals (trapezoid rule, lag 0 weighted dt/2): `eta`, `eta_longitudinal` (= zeta + "
      "2(D−1)/D eta),\n`zeta_pressure` (the pressure formula), `zeta` = eta_longitudinal − 2(D−1)/D eta (the "
      "bulk viscosity of\nthe momentum equation; for SDPD zeta_pressure differs from it, physics notes).\n"
      "`green_kubo_plateau.csv`: `quantity,value,from,to` for eta, eta_longitudinal, zeta_pressure, zeta "
      "and\nthe number of samples. The correlators are part of the checkpoint: a restart continues them (a "
      "checkpoint\nwith other points or levels starts them again, with a warning)."};
  return t;
}

// [sdpd]: what resolvedCaseToml records (version, git hash, case file), so that a resolved.toml can be
// run again. Its values are accepted and not read.
class Provenance final : public Section {
 public:
  Provenance() : Section("sdpd") {
    doc.intro =
        "Written by sdpd into `resolved.toml`: `version`, `git` and `case_file`, for the record. The keys are\n"
        "accepted, and not read, so that a resolved case can be run again.";
  }
  void read(const toml::node* n, const std::string& path, const std::string& source, CaseConfig&) const override {
    if (!n) return;
    if (!n->is_table()) At{*n, path, source}.fail(fmt::format("expected a table, got {}", typeName(*n)));
    TableReader r(*n->as_table(), path, source);
    for (const std::string& k : names()) r.take(k);
    r.finish();
  }
  void write(const CaseConfig& c, toml::table& parent) const override {
    parent.insert(name(), toml::table{{"version", sdpdVersion()}, {"git", sdpdGitHash()}, {"case_file", c.sourceFile}});
  }
  void document(std::string& out, const std::string& path) const override { heading(out, fmt::format("[{}]", path)); }
  std::string pathOf(const CaseConfig&, std::string_view, const std::string&) const override { return {}; }
  std::vector<std::string> names() const override { return {"version", "git", "case_file"}; }
};

}  // namespace

SectionPtr neighbourSection() {
  return table<CC>("neighbour", self,
                   {steps<CC>("reorder_every", &CC::reorderEvery, 0, 100)
                        .unit("steps")
                        .doc("lay the particles out in memory in cell order every N steps, so that neighbours are "
                             "close in memory (like LAMMPS's `atom_modify sort`); `0`: never. Changes only the order "
                             "of floating-point sums: trajectories agree with an unsorted run to round-off")});
}

SectionPtr initialSection() {
  return table<CC>(
      "initial", self,
      {key<CC>("velocity", &CC::velocityInit, Choice<VelocityInit>{})
           .def(VelocityInit::Zero)
           .allowed("`\"zero\"`; `\"uniform\"` (the vector `value`); `\"taylor_green\"`: u = -U cos(kx) sin(ky), v = "
                    "U sin(kx) cos(ky), k = 2 pi / box_x, needs a 2D box periodic along x and y; "
                    "`\"maxwell_boltzmann\"`: Gaussian velocities of variance kT/m, zero total momentum, rescaled to "
                    "kT exactly, needs kT > 0")
           .doc("initial fluid velocity"),
       key<CC>("value", &CC::velocityValue, Vector{}).def(Vec3{}).unit("L/T").doc("the velocity of `\"uniform\"`"),
       key<CC>("amplitude", &CC::amplitude, Number{}).def(1).unit("L/T").doc("U of `\"taylor_green\"`")});
}

SectionPtr timeSection() {
  auto t = table<CC>(
      "time", self,
      {key<CC>("dt", &CC::dt, TimeStep{kDpdDt})
           .def(std::nullopt, kDpdDt)
           .unit("T")
           .doc("time step; `\"auto\"` takes `safety` times the smallest limit below"),
       key<CC>("safety", &CC::dtSafety, Number{})
           .only(Model::Sdpd, "the factor on dt = \"auto\"")
           .def(1)
           .check([](const Real& x, const CC&, const CC&) { return x > 0 && x <= 1; },
                  [](const CC&, const CC&) { return std::string("must be in (0, 1]"); }, "0 < safety <= 1")
           .doc("factor on the automatic dt (ignored when dt is a number)"),
       steps<CC>("steps", &CC::steps, 0, 1000)
           .allowed("integer, 0 <= steps <= 2^50")
           .doc("the step at which the run ends: the number of steps of a run from the start, and also the end of a "
                "run continued with `--restart` (which goes on from the checkpoint's step up to `steps`; a checkpoint "
                "beyond it is an error)"),
       key<CC>("lambda", &CC::lambda, Number{})
           .def(0.5, 0.65)
           .check([](const Real& x, const CC&, const CC&) { return x >= 0 && x <= 1; },
                  [](const CC&, const CC&) { return std::string("must be in [0, 1]"); }, "0 <= lambda <= 1")
           .doc("Groot-Warren velocity-Verlet parameter; 0.5 is plain velocity Verlet. DPD: Groot & Warren's 0.65 "
                "keeps T_kin within 1 % of kT at dt = 0.04 (plain velocity Verlet heats by 2.5 %); SDPD: 0.5 (0.65 "
                "over-damps its noise)")});
  t->doc = SectionDoc{
      "", "",
      "The limits (Morris et al. 1997, with h = cutoff/3): acoustic 0.25 h/(c + |v|max + sqrt(kT/m)),\n"
      "viscous 0.125 h^2/nu, body force 0.25 sqrt(h/|g|). |v|max is the largest of the initial velocity,\n"
      "the wall speeds, the Poiseuille estimate g L^2/(8 nu) and the Lees-Edwards face speed\n"
      "max|d gamma/dt| L_y/2. A `dt` above a limit is allowed, and\n"
      "`check` and `run` print a warning that names the limit.\n\n"
      "Inputs too large for doubles are refused before the run (exit code 2), with the keys and values\n"
      "that caused it: a flow speed U (|v|max above, computed with `std::hypot`, so components up to 1e308\n"
      "are fine) whose square U^2 or kinetic energy M U^2/2 of the fluid overflows, e.g.\n"
      "`body_force.acceleration = [1e200, 0.0]` or `lees_edwards.shear_rate = 1e300`; and a `dt = \"auto\"`\n"
      "that is not a finite number > 0 because a limit is 0 or NaN, e.g. nu = eta/rho = inf from\n"
      "`shear_viscosity = 1e300` and `density = 1e-10`, or sqrt(kT/m) = inf. A run whose `thermo.csv` row\n"
      "would hold a value that is not finite (nan, inf) stops with exit code 1 and a message naming the\n"
      "step and the column, like a particle with a non-finite position; the row and the final checkpoint\n"
      "are not written, so `thermo.csv` and the last `checkpoint.h5` hold the last finite state."};
  return t;
}

SectionPtr bodyForceSection() {
  return table<CC>("body_force", self,
                   {key<CC>("acceleration", &CC::bodyForce, Vector{})
                        .def(Vec3{})
                        .unit("L/T^2")
                        .doc("uniform body force per unit mass g on every fluid particle")});
}

SectionPtr wallsSection() {
  using W = WallConfig;
  auto t = std::make_shared<Array<W>>(
      "walls", [](auto& c) -> auto& { return c.walls; },
      std::vector<Key<W>>{
          key<W>("axis", &W::axis, Axis{})
              .def(1)
              .check([](const int& a, const W&, const CC& c) { return !c.periodic[a]; },
                     [](const W& w, const CC&) {
                       return fmt::format("a wall needs a non-periodic axis, but system.periodic[{}] is true", w.axis);
                     },
                     "an axis that is not periodic", true)
              .doc("normal of the wall"),
          key<W>("side", &W::high, Side{})
              .def(false)
              .allowed("`\"low\"`, `\"high\"`; at most one wall per side of an axis")
              .doc("`\"low\"`: below the fluid (x_axis < 0); `\"high\"`: above it (x_axis > box_axis)"),
          key<W>("velocity", &W::velocity, Vector{})
              .def(Vec3{})
              .check([](const Vec3& v, const W& w, const CC&) { return v[w.axis] == 0; },
                     [](const W& w, const CC&) {
                       return fmt::format("the component along the wall normal ({}) must be 0", "xyz"[w.axis]);
                     },
                     "D numbers; the component along `axis` must be 0")
              .unit("L/T")
              .doc("velocity of the wall (the no-slip velocity)"),
          key<W>("thickness", &W::thickness, Number{})
              .def(0)
              .check(nonNegative("(0 means the kernel cutoff)"))
              .check([](const Real& th, const W&, const CC& c) { return th == 0 || th >= c.cutoff * (1 - 1e-9); },
                     [](const W&, const CC& c) {
                       return fmt::format("must be at least {} = {} (or 0, which means the cutoff)", cutoffKey(c),
                                          c.cutoff);
                     })
              .allowed("`0` or >= the cutoff (a fluid particle next to the wall must see a full kernel)")
              .unit("L")
              .doc("thickness of the particle slab; `0` means one cutoff (`kernel.cutoff`, DPD: `dpd.cutoff`)"),
          key<W>("beta_max", &W::betaMax, Number{})
              .only(Model::Sdpd, "Morris's no-slip factor",
                    "DPD walls take their a and gamma from [[dpd.pairs]] types = [\"fluid\", \"wall\"]")
              .def(10)
              .check([](const Real& b, const W&, const CC&) { return b >= 1; },
                     [](const W&, const CC&) { return std::string("must be >= 1"); }, ">= 1")
              .doc("cap of Morris's no-slip factor beta = 1 + d_wall/d_fluid (docs/physics_notes.md); DPD walls: "
                   "`[[dpd.pairs]]`")});
  t->validate(checkWallSide).derive(resolveWallThickness);
  t->doc = SectionDoc{"(an array of tables, one per wall; `walls = []` means none)",
                      "A wall is a slab of frozen particles continuing the fluid lattice outside the box; its no-slip "
                      "plane\nis the box face (x_axis = 0 for `\"low\"`, x_axis = box_axis for `\"high\"`).",
                      ""};
  return t;
}

SectionPtr leesEdwardsSection() {
  using L = LeesEdwardsConfig;
  auto t = table<L>(
      "lees_edwards", [](auto& c) -> auto& { return c.leesEdwards; },
      {key<L>(
           "shear_rate", [](auto& l) -> auto& { return l.shear.rate; }, Number{})
           .def(0)
           .unit("1/T")
           .doc("steady shear rate gamma_dot"),
       key<L>(
           "strain_amplitude", [](auto& l) -> auto& { return l.shear.amplitude; }, Number{})
           .def(0)
           .writeIf(oscillating)
           .allowed("any number; needs `angular_frequency`")
           .doc("amplitude gamma0 of the oscillatory strain gamma0 sin(omega t)"),
       key<L>(
           "angular_frequency", [](auto& l) -> auto& { return l.shear.angularFrequency; }, Number{})
           .def([](const CC&) { return 0.0; }, "-")
           .writeIf(oscillating)
           .check(positive())
           .allowed("> 0; needs `strain_amplitude`")
           .unit("1/T")
           .doc("omega of the oscillation"),
       key<L>("initial_profile", &L::initialProfile, Boolean{})
           .def(true)
           .doc("start with the streaming profile u_x = d gamma/dt(0) (y - L_y/2) added to the initial velocities (as "
                "LAMMPS's `velocity ramp`); `false` starts the fluid as `[initial]` says (e.g. at rest)")});
  t->presence(&L::enabled).validate(checkShear);
  t->doc = SectionDoc{
      "(present: the box is sheared by Lees–Edwards boundary conditions)",
      "Planar shear along x with the gradient along y: the periodic images of the box across the y faces\n"
      "slide past it (Lees & Edwards 1972). The strain of the box is gamma(t) = `shear_rate` t +\n"
      "`strain_amplitude` sin(`angular_frequency` t); the image above the box is displaced along x by\n"
      "gamma(t) L_y and moves at d gamma/dt L_y. A particle that leaves through a y face re-enters through\n"
      "the other one shifted by -+gamma(t) L_y along x with v_x -+ d gamma/dt L_y. Both models (SDPD, DPD),\n"
      "2D and 3D (z is the vorticity axis), noise on or off. Details, timing and checks:\n"
      "docs/physics_notes.md.",
      "At least one of `shear_rate` and `strain_amplitude` must be given (both superpose). A case is refused\n"
      "when: x or y is not periodic; there is any wall (one normal to y, the gradient axis, would replace\n"
      "the sliding images; a frozen wall normal to z cannot follow the sheared box); the offset per step\n"
      "max|d gamma/dt| L_y dt, with max|d gamma/dt| = |shear_rate| + |strain_amplitude angular_frequency|,\n"
      "exceeds the cutoff (`kernel.cutoff`, DPD: `dpd.cutoff`). With `time.dt = \"auto\"` the acoustic limit\n"
      "counts the face speed max|d gamma/dt| L_y/2 in |v|max, which keeps the offset below r_c/6.\n\n"
      "With Lees–Edwards, `thermo.csv`'s `kT` and the kinetic part of its `pressure` use the peculiar\n"
      "velocity v - d gamma/dt(t) (y - L_y/2) e_x; `kinetic_energy` and the momenta are those of v. The\n"
      "x momentum changes whenever a particle is remapped through a y face. The `kT` column of\n"
      "`profile.csv` is relative to each bin's time-averaged mean velocity, so under shear it also holds the\n"
      "spread of the streaming velocity across the bin, up to m (gamma_dot w)^2/12 for bins of width w along\n"
      "y (and the oscillation itself under oscillatory shear): use thermo's `kT` for the temperature. The "
      "checkpoint holds the time,\nwhich determines the offset, so a restart continues exactly; the shear "
      "parameters come from the case\nfile like every other parameter."};
  return t;
}

SectionPtr outputSection() {
  auto t = table<CC>(
      "output", self,
      {steps<CC>("thermo_every", &CC::thermoEvery, 1, 100)
           .unit("steps")
           .doc("write a row of `thermo.csv` every N steps (and at the last step; a run continued with `--restart` "
                "from a step off this grid drops that last row, as an uninterrupted run has none there)"),
       steps<CC>("snapshot_every", &CC::snapshotEvery, 0, 0)
           .unit("steps")
           .doc("write a VTK snapshot (`snapshots/particles_*.vtp`, listed in `particles.pvd` for ParaView) every N "
                "steps; `0`: none. Point arrays: velocity, density, pressure, type, id, and `molecule` with [[polymers]], "
                "`conformation` with [viscoelastic] (a symmetric tensor in ParaView's order xx, yy, zz, xy, yz, xz)"),
       key<CC>("progress", &CC::progress, Tristate{})
           .def([](const CC&) { return -1; }, "on when stderr is a terminal")
           .doc("progress line (steps/s, ETA) on stderr"),
       steps<CC>("checkpoint_every", &CC::checkpointEvery, 0, 0)
           .unit("steps")
           .doc("also write `checkpoint.h5` (the complete state, for `sdpd run --restart`) every N steps; a "
                "checkpoint is always written at the end of the run and when SIGINT/SIGTERM stops it; `0`: only then"),
       steps<CC>("trajectory_every", &CC::trajectoryEvery, 0, 0)
           .unit("steps")
           .doc("append a frame to the H5MD trajectory `trajectory.h5` (with `trajectory.xmf` for ParaView) every N "
                "steps, starting with the initial state; `0`: no trajectory"),
       key<CC>("trajectory_fields", &CC::trajectoryFields, Names{trajectoryFieldNames})
           .def(std::vector<std::string>{"position", "velocity", "density", "id", "type"})
           .check([](const std::vector<std::string>& f, const CC&,
                     const CC&) { return std::find(f.begin(), f.end(), "position") != f.end(); },
                  [](const CC&, const CC&) {
                    return std::string("must include \"position\" (the points of the XDMF description)");
                  },
                  "distinct names from that list, `\"position\"` among them")
           .check([](const std::vector<std::string>& f, const CC&,
                     const CC& c) { return c.viscoelastic.enabled || std::find(f.begin(), f.end(), "conformation") == f.end(); },
                  [](const CC&, const CC&) {
                    return std::string("has \"conformation\", which only a case with [viscoelastic] has");
                  },
                  "`\"conformation\"` only with [viscoelastic]")
           .doc("the per-particle fields of the trajectory: `\"position\"`, `\"velocity\"`, `\"force\"`, "
                "`\"density\"` (mass density m d_i), `\"pressure\"`, `\"conformation\"` ([viscoelastic]: c as xx, yy, zz, "
                "xy, xz, yz) (one frame per output step), `\"mass\"`, "
                "`\"id\"`, `\"type\"` (written once; `type` is the H5MD `species`: 0 fluid, 1 wall, then the bead types of [[polymers]] in order)")});
  t->child(profileSection()).child(greenKuboSection()).child(polymerOutputSection());
  t->doc = SectionDoc{"", "",
                      "A run continued with `--restart` continues these outputs from the checkpoint's step (README,\n"
                      "\"Output, checkpoints and restart\"); the keys may differ from the first run's, except that an\n"
                      "existing `trajectory.h5` must hold the same `trajectory_fields`."};
  return t;
}

SectionPtr provenanceSection() { return std::make_shared<Provenance>(); }

}  // namespace sdpd::schema

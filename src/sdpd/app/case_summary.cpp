#include "sdpd/app/case_summary.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "sdpd/config/case_reader.hpp"
#include "sdpd/config/registry.hpp"
#include "sdpd/core/error.hpp"
#include "sdpd/particles/lattice.hpp"

namespace sdpd {
namespace {

double latticeNeighbours(const CaseConfig& c) {
  const Lattice lat(c.dim, c.lattice, c.spacing, c.box);
  const long m = static_cast<long>(std::ceil(c.cutoff / std::min(lat.step.x, lat.step.y))) + 1;
  const Vec3 o = lat.point(0, 0, 0);
  long n = 0;
  const long mz = c.dim == 3 ? m : 0;
  for (long k = -mz; k <= mz; ++k)
    for (long j = -m; j <= m; ++j)
      for (long i = -m; i <= m; ++i) {
        const Real r = norm(lat.point(i, j, k) - o);
        // Lattice points at r_c itself (e.g. 3 spacings) carry W = 0: not counted, whatever the rounding.
        if (r > 0 && r < c.cutoff * (1 - 1e-9)) ++n;
      }
  return static_cast<double>(n);
}

// |v| without overflow: sqrt(x^2 + y^2 + z^2) overflows for components above 1.3e154.
Real magnitude(const Vec3& v) { return std::hypot(v.x, v.y, v.z); }

// The flow speed U (the largest velocity scale of the case) and the key that sets it, for messages.
struct FlowSpeed {
  Real value = 0;
  std::string source = "no flow";
  void raise(Real u, std::string what) {
    if (u > value) {
      value = u;
      source = std::move(what);
    }
  }
};

FlowSpeed flowSpeed(const CaseConfig& c, const CaseSummary& s, Real g) {
  FlowSpeed u;
  if (c.velocityInit == VelocityInit::Uniform)
    u.raise(magnitude(c.velocityValue), fmt::format("initial.value = {}", show(c.velocityValue, c.dim)));
  if (c.velocityInit == VelocityInit::TaylorGreen)
    u.raise(std::abs(c.amplitude), fmt::format("initial.amplitude = {}", show(c.amplitude)));
  for (std::size_t k = 0; k < c.walls.size(); ++k)
    u.raise(magnitude(c.walls[k].velocity),
            fmt::format("walls[{}].velocity = {}", k, show(c.walls[k].velocity, c.dim)));
  if (c.leesEdwards.enabled)  // the streaming velocity reaches gamma_dot L_y/2 at the y faces
    u.raise(c.leesEdwards.shear.maxRate() * c.box[1] / 2,
            fmt::format(
                "max|d gamma/dt| L_y/2 of lees_edwards.shear_rate = {}, strain_amplitude = {}, angular_frequency = {}",
                show(c.leesEdwards.shear.rate), show(c.leesEdwards.shear.amplitude),
                show(c.leesEdwards.shear.angularFrequency)));
  if (!c.walls.empty() && g > 0 && s.kinematicViscosity > 0)  // Poiseuille centreline
    u.raise(g * s.flowLength * s.flowLength / (8 * s.kinematicViscosity),
            fmt::format("g L^2/(8 nu) of body_force.acceleration = {}", show(c.bodyForce, c.dim)));
  return u;
}

std::string soundSpeedSource(const CaseConfig& c) {
  const EosConfig& e = c.eos;
  if (e.type == EosType::VanDerWaals)
    return fmt::format("fluid.eos.a = {}, b = {}, temperature = {}", show(e.vdwA), show(e.vdwB),
                       show(e.vdwTemperature));
  return fmt::format("fluid.eos.sound_speed = {}", show(e.soundSpeed));
}

std::string massSource(const CaseConfig& c) {
  return c.isDpd() ? fmt::format("dpd.mass = {}", show(c.dpd.mass))
                   : fmt::format("fluid.density = {}", show(c.density));
}

// The inputs of each time-step limit, in the order of timeStepLimits(), for the message of a dt that
// is not a number > 0.
std::vector<std::string> limitInputs(const CaseConfig& c, const CaseSummary& s, const FlowSpeed& u) {
  return {
      fmt::format("c = {:.4g} from {}, |v|max = U = {:.4g} from {}, sqrt(kT/m) = {:.4g} from fluid.kT = {} and m = "
                  "{:.4g} ({})",
                  s.soundSpeed, soundSpeedSource(c), u.value, u.source, s.thermalSpeed, show(c.kT), s.mass,
                  massSource(c)),
      fmt::format("nu = eta/rho = {:.4g} from fluid.shear_viscosity = {} and {}", s.kinematicViscosity,
                  show(c.shearViscosity), massSource(c)),
      fmt::format("|g| = {:.4g} from body_force.acceleration = {}", magnitude(c.bodyForce), show(c.bodyForce, c.dim))};
}

// Inputs too large for doubles: thermo.csv sums m |v|^2 over the fluid, and dt = "auto" must be a
// number > 0 (an overflowing sound speed, flow speed or viscosity makes a limit 0 or NaN).
void refuseOverflow(const CaseConfig& c, const CaseSummary& s, const FlowSpeed& u) {
  const Real fluidMass = s.fluidParticles * s.mass;
  if (!std::isfinite(fluidMass))
    throw ConfigError(fmt::format("{}: {} makes the fluid's mass M = {:.4g} overflow a double", c.sourceFile,
                                  massSource(c), fluidMass));
  // Both |v|^2 of a particle and the kinetic energy M U^2/2 of the fluid must be doubles.
  const Real maxSpeed = std::sqrt(std::min(1.0, 2 / fluidMass)) * std::sqrt(std::numeric_limits<Real>::max());
  if (!(u.value < maxSpeed))
    throw ConfigError(
        fmt::format("{}: {} gives the flow speed U = {:.4g}, whose square U^2 or kinetic energy M U^2/2 "
                    "(fluid mass M = {:.4g}, {}) overflows a double: allowed U < {:.3g}",
                    c.sourceFile, u.source, u.value, fluidMass, massSource(c), maxSpeed));
  if (std::isfinite(s.dt) && s.dt > 0) return;
  const std::vector<std::string> inputs = limitInputs(c, s, u);
  std::string why;
  for (std::size_t k = 0; k < s.limits.size() && why.empty(); ++k)
    if (!(s.limits[k].value > 0))
      why = fmt::format(": the {} limit {} = {} with {}", s.limits[k].name, s.limits[k].formula, s.limits[k].value,
                        inputs[k]);
  throw ConfigError(
      fmt::format("{}: time.dt = \"auto\" gives dt = {}, not a finite number > 0{}", c.sourceFile, s.dt, why));
}

// With kT = 0 nothing but the flow moves a particle off its lattice site, and a background pressure
// P(rho0) much larger than the dynamic pressure rho0 U^2 holds the particles in rows that slide past
// each other instead of flowing (docs/case_file.md, "Background pressure").
constexpr Real kLatticePressureRatio = 10;

std::optional<std::string> latticeWarning(const CaseConfig& c, const Eos& eos, Real u) {
  if (c.isDpd() || c.kT != 0 || !(u > 0)) return std::nullopt;
  const Real background = pressure(eos, c.density), dynamic = c.density * u * u;
  if (!(background > kLatticePressureRatio * dynamic)) return std::nullopt;
  return fmt::format(
      "the background pressure P(rho0) = {:.4g} (fluid.eos.type = \"{}\") is {:.3g} times the dynamic "
      "pressure rho0 U^2 = {:.4g} and fluid.kT = 0: the particles may stay in lattice rows that slide "
      "past each other and the flow falls short of its expected speed; use a background pressure below "
      "{:.0f} rho0 U^2 (fluid.eos.type = \"tait\" or \"linear\" with background_pressure about rho0 U^2) "
      "or thermal noise (fluid.kT > 0)",
      background, nameOf(c.eos.type), background / dynamic, dynamic, kLatticePressureRatio);
}

}  // namespace

CaseSummary summarize(const CaseConfig& c) {
  CaseSummary s;
  const ParticleCount pc = countParticles(c);
  s.fluidParticles = pc.fluid;
  s.wallParticles = pc.wall;
  s.beads = pc.beads;
  s.neighbours = latticeNeighbours(c);
  const Lattice lat(c.dim, c.lattice, c.spacing, c.box);
  const Eos eos = registry::makeEos(c.eos, c.density);
  if (c.isDpd()) {
    // Groot & Warren, J Chem Phys 107, 4423, 1997 (m = 1 there; the kinetic viscosity term is m kT/(gamma r_c^3)).
    constexpr Real alpha = 0.101;
    const Real rho = c.dpd.numberDensity, a = c.dpd.a, gamma = c.dpd.gamma, rc = c.cutoff, kT = c.kT;
    s.dpd = true;
    s.mass = c.dpd.mass;
    s.dpdPressure = rho * kT + alpha * a * rho * rho;
    s.soundSpeed = std::sqrt((kT + 2 * alpha * a * rho) / s.mass);  // c^2 = dp/d(m rho)
    s.dpdViscosity = gamma > 0 ? 45 * s.mass * kT / (4 * std::numbers::pi * gamma * rc * rc * rc) +
                                     2 * std::numbers::pi * gamma * rho * rho * std::pow(rc, 5) / 1575
                               : std::numeric_limits<Real>::infinity();
    s.dpdDiffusion = gamma > 0 ? 45 * kT / (2 * std::numbers::pi * gamma * rho * rc * rc * rc)
                               : std::numeric_limits<Real>::infinity();
    s.kinematicViscosity = s.dpdViscosity / (s.mass * rho);
    s.dpdSchmidt = s.kinematicViscosity / s.dpdDiffusion;
  } else {
    s.mass = c.density * lat.cellVolume();
    s.soundSpeed = std::sqrt(soundSpeed2(eos, c.density));
    s.kinematicViscosity = c.shearViscosity / c.density;
  }
  s.thermalSpeed = std::sqrt(c.kT / s.mass);
  const Real g = magnitude(c.bodyForce);

  s.flowLength = c.box[0];
  for (const auto& w : c.walls) s.flowLength = c.box[w.axis];
  if (c.leesEdwards.enabled) s.flowLength = c.box[1];
  const FlowSpeed flow = flowSpeed(c, s, g);
  const Real u = flow.value;
  s.flowSpeed = u;

  // The time-step limits of Morris, Fox & Zhu (1997) are SPH stability limits; DPD has a given dt (0.04 by default).
  if (!c.isDpd()) s.limits = timeStepLimits(c.cutoff, s.soundSpeed, u, s.thermalSpeed, s.kinematicViscosity, g);
  Real dtMax = std::numeric_limits<Real>::infinity();
  for (const auto& l : s.limits) dtMax = std::min(dtMax, l.value);
  if (c.dt) {
    s.dt = *c.dt;
    for (const auto& l : s.limits)
      if (s.dt > l.value)
        s.warnings.push_back(
            fmt::format("time.dt = {:.4g} exceeds the {} limit {} = {:.4g}", s.dt, l.name, l.formula, l.value));
  } else {
    s.dt = c.dtSafety * dtMax;
  }

  if (c.leesEdwards.enabled) {
    s.maxShearRate = c.leesEdwards.shear.maxRate();
    s.shearOffsetPerStep = s.maxShearRate * c.box[1] * s.dt / c.cutoff;
  }
  s.reynolds =
      s.kinematicViscosity > 0 ? u * s.flowLength / s.kinematicViscosity : std::numeric_limits<Real>::infinity();
  s.mach = u / s.soundSpeed;
  s.thermalToFlow = u > 0 ? s.thermalSpeed / u : (s.thermalSpeed > 0 ? std::numeric_limits<Real>::infinity() : 0);
  const Real c2 = s.soundSpeed * s.soundSpeed;
  // Morris et al. (1997): delta ~ max(U^2, nu U/L, g L)/c^2.
  s.densityVariation = std::max({u * u, s.kinematicViscosity * u / s.flowLength, g * s.flowLength}) / c2;
  if (auto w = latticeWarning(c, eos, u)) s.warnings.push_back(*w);
  refuseOverflow(c, s, flow);
  return s;
}

std::string CaseSummary::text() const {
  std::string t;
  t += fmt::format("particles            {:.0f} fluid + {:.0f} wall{}\n", fluidParticles, wallParticles,
                   beads > 0 ? fmt::format(" + {:.0f} bead", beads) : "");
  t += fmt::format("neighbours/particle  {:.0f} (lattice, inside the cutoff)\n", neighbours);
  t += fmt::format("particle mass        {:.6g}\n", mass);
  if (dpd) {
    t += fmt::format("DPD pressure         {:.6g} (Groot-Warren EOS rho kT + 0.101 a rho^2)\n", dpdPressure);
    t += fmt::format("DPD viscosity        {:.6g} (Groot-Warren kinetic estimate; conservative forces ignored)\n",
                     dpdViscosity);
    t += fmt::format("DPD self-diffusion   {:.6g}, Schmidt number {:.3g} (same estimate)\n", dpdDiffusion, dpdSchmidt);
  }
  t += fmt::format("sound speed c        {:.6g}{}\n", soundSpeed, dpd ? " (from the Groot-Warren EOS)" : "");
  t += fmt::format("flow scales          U = {:.6g}, L = {:.6g}, nu = {:.6g}\n", flowSpeed, flowLength,
                   kinematicViscosity);
  t += fmt::format("thermal speed        sqrt(kT/m) = {:.6g}\n", thermalSpeed);
  for (const auto& l : limits) t += fmt::format("dt limit {:<11} {} = {:.6g}\n", l.name, l.formula, l.value);
  t += fmt::format("dt                   {:.6g}\n", dt);
  if (maxShearRate > 0)
    t += fmt::format("Lees-Edwards         max|dgamma/dt| = {:.6g}, offset per step {:.4g} r_c\n", maxShearRate,
                     shearOffsetPerStep);
  t += fmt::format("Reynolds  U L/nu     {:.6g}\n", reynolds);
  t += fmt::format("Mach      U/c        {:.6g}\n", mach);
  t += fmt::format("thermal/flow speed   {:.6g}\n", thermalToFlow);
  t += fmt::format("density variation    {:.3g} (expected, max(U^2, nu U/L, g L)/c^2)\n", densityVariation);
  for (const auto& w : warnings) t += "warning: " + w + "\n";
  return t;
}

}  // namespace sdpd

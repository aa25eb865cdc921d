// The key table of [viscoelastic]: the conformation tensor of every fluid particle (viscoelastic/).
#include <fmt/format.h>

#include <cmath>

#include "sdpd/config/case_schema.hpp"
#include "sdpd/core/tensor.hpp"
#include "sdpd/viscoelastic/conformation.hpp"
#include "sdpd/viscoelastic/viscoelastic_parameters.hpp"

namespace sdpd::schema {
namespace {

using CC = CaseConfig;
using V = ViscoelasticConfig;

bool fluctuating(const CC& c) { return c.viscoelastic.model == ViscoelasticModel::Fluctuating; }

// The fluctuating model needs a temperature and at least D dumbbells per particle (below, the Wishart
// process of c leaves the positive-definite tensors); c(0) must be positive-definite.
void checkViscoelastic(const V& v, const CC& c, const TableCtx& ctx) {
  Mat3 L;
  if (!cholesky(SymTensor3{v.initialConformation}, c.dim, L))
    ctx.failKey("initial_conformation", "a positive-definite tensor (a conformation: c = <q q^T>/<q^2>_eq)");
  if (v.model != ViscoelasticModel::Fluctuating) return;
  if (!(c.kT > 0))
    ctx.failKey("model", fmt::format("\"oldroyd_b\" while fluid.kT = {} (the fluctuating model draws the noise of c at "
                                     "fluid.kT: set fluid.kT > 0)",
                                     c.kT));
  const ViscoelasticParameters p = ViscoelasticParameters::of(c);
  if (p.dumbbells < c.dim)
    ctx.failKey("polymer_viscosity",
                fmt::format("a value that gives at least D = {} dumbbells per particle: N_p = eta_p/(tau n0 kT) = {:.4g} "
                            "(n0 = {:.4g} particles per unit volume); the Wishart noise of c needs N_p >= D to keep c "
                            "positive-definite. Raise polymer_viscosity or the lattice spacing, or use model = "
                            "\"oldroyd_b\"",
                            c.dim, p.dumbbells, p.numberDensity));
}

}  // namespace

SectionPtr viscoelasticSection() {
  auto t = table<V>(
      "viscoelastic", [](auto& c) -> auto& { return c.viscoelastic; },
      {key<V>("model", &V::model, Choice<ViscoelasticModel>{})
           .def(ViscoelasticModel::OldroydB)
           .doc("`\"oldroyd_b\"`: Oldroyd-B by SPH (Ellero & Tanner 2005), no noise on c; `\"fluctuating\"`: N_p "
                "Hookean dumbbells per particle with the thermal noise of c at fluid.kT (Vazquez-Quesada, Ellero & "
                "Espanol 2009)"),
       key<V>("relaxation_time", &V::relaxationTime, Number{})
           .required([](const CC&) { return std::string("a number > 0"); })
           .check(positive())
           .unit("T")
           .doc("the relaxation time tau (lambda) of the dumbbells"),
       key<V>("polymer_viscosity", &V::polymerViscosity, Number{})
           .required([](const CC&) { return std::string("a number > 0"); })
           .check(positive())
           .unit("M/(L^(D-2) T)")
           .doc("eta_p = G tau, G = n_p kT the modulus; the same at every resolution (with `\"fluctuating\"`, N_p = "
                "eta_p/(tau n0 kT) dumbbells per particle, n0 the particles per unit volume)"),
       key<V>("gradient", &V::gradient, Choice<GradientForm>{})
           .def([](const CC& c) { return fluctuating(c) ? GradientForm::Plain : GradientForm::Corrected; },
                "`\"corrected\"` (oldroyd_b), `\"plain\"` (fluctuating)")
           .doc("the velocity gradient kappa_i: `\"plain\"` (1/d_i) sum_j F_ij v_ij r_ij^T, the adjoint of the "
                "momentum coupling (exact energy pairing, but off by the kernel's lattice moment (1/(D d_i)) sum_j "
                "F_ij r_ij^2, e.g. 0.992 for Wendland C2 at r_c = 3 Delta in 2D); `\"corrected\"`: the same "
                "times [sum_j F_ij r_ij r_ij^T]^-1 (exact for any linear velocity field)"),
       key<V>("initial_conformation", &V::initialConformation, SymmetricTensor{})
           .def(std::array<Real, 6>{1, 1, 1, 0, 0, 0})
           .doc("c at t = 0, positive-definite (the identity: the dumbbells at rest)")});
  t->presence(&V::enabled).only(Model::Sdpd).validate(checkViscoelastic);
  t->doc = SectionDoc{
      "(present: a viscoelastic fluid)",
      "Every fluid particle carries the conformation tensor c of its Hookean dumbbells, advanced by\n"
      "dc = [kappa c + c kappa^T + (1 - c)/tau] dt (+ the Wishart noise of `\"fluctuating\"`), and the\n"
      "elastic stress tau_p = G (c - 1) (G = eta_p/tau; per particle g d_i, g = G/n0) enters the SDPD\n"
      "pressure term as the tensor P 1 - tau_p. Wall particles carry c = 1 (no elastic stress). Equations,\n"
      "time integration and validation: docs/viscoelastic.md.",
      ""};
  return t;
}

}  // namespace sdpd::schema

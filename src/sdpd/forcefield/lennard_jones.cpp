#include "sdpd/forcefield/lennard_jones.hpp"

#include <fmt/format.h>

#include <cmath>

#include "sdpd/config/interaction_kind.hpp"
#include "sdpd/config/registry.hpp"
#include "sdpd/interactions/pair_driver.hpp"
#include "sdpd/particles/structure_fields.hpp"

namespace sdpd {
namespace {

// The pair potential as a pair formula (interactions/pair_driver.hpp): the coefficients are looked up
// by (type_i, type_j); a pair that is not listed has r_c = 0, hence no force. Conservative: the whole
// force is the conservative part of the stress. With Molecules, a pair whose molecules are not in the
// scope has no force either: it is evaluated as if beyond the cutoff (selected per pair, without a branch).
constexpr Real kOutOfScope = 1e300;  // a squared distance beyond every cutoff

template <bool Molecules>
struct LennardJonesFormula {
  static constexpr bool kForce = true, kNoise = false, kEnergy = true;
  static constexpr std::size_t kComponents = 0;
  struct Particle {
    std::size_t row;     // index(type_i, 0)
    std::int64_t molecule;
  };

  const LennardJonesCoefficients* table;  // flat: index(type_i, type_j)
  std::size_t types;
  const TypeId* type;
  const std::int64_t* molecule;  // with Molecules
  bool intra;                    // the scope: same molecule (intra) or not (inter)

  NoiseMode noiseMode() const { return NoiseMode::off; }
  Particle load(std::uint32_t i) const { return {type[i] * types, Molecules ? molecule[i] : 0}; }
  template <NoiseMode M, bool Split>
  [[gnu::always_inline]] PairResultOf<Split> eval(const Particle& a, std::uint32_t j, const Vec3& rij, Real r2) const {
    Real r2InScope = r2;
    if constexpr (Molecules) {
      const bool same = a.molecule >= 0 && molecule[j] == a.molecule;
      r2InScope = same == intra ? r2 : kOutOfScope;
    }
    const PairResult r = lennardJones(rij, r2InScope, table[a.row + type[j]]);
    if constexpr (Split)
      return {r.force, r.virial, r.energy, {r.force, {}, {}, {}}};
    else
      return r;
  }
};

using P = LennardJonesParams;
using namespace schema;

// A periodic box holds one image of a partner within the cutoff only if it is at least 2 r_c long.
// Molecules exist only with chains.
void validate(const P& p, const CaseConfig& c, const TableCtx& t) {
  if (p.molecules != MoleculeScope::Any && c.polymers.empty())
    t.failKey("molecules", "\"any\" in a case without molecules (no [[polymers]] entry)");
  for (int a = 0; a < c.dim; ++a)
    if (c.periodic[static_cast<std::size_t>(a)] && c.box[a] < 2 * p.cutoff)
      t.failKey("cutoff", fmt::format("at most half the periodic box length system.box[{}] = {}", a, c.box[a]));
}

std::unique_ptr<Interaction> make(const InteractionSetup& s, const P& p) {
  return std::make_unique<LennardJones>(s, p);
}

}  // namespace

const InteractionKind& LennardJones::kind() {
  static const InteractionKindOf<P> k(
      "lj",
      {"Lennard-Jones, WCA",
       "U(r) = 4 epsilon [(sigma/r)^12 - (sigma/r)^6] for r < cutoff, shifted by `shift`, between the listed type "
       "pairs. `cutoff` = 2^(1/6) sigma (`1.122462048309373` for sigma = 1) with `shift = \"energy\"` is the "
       "purely repulsive WCA potential; 2.5 sigma is the usual cutoff of the attractive fluid. Conservative, without noise: with "
       "`model.type = \"dpd\"` and `dpd.a = 0` the DPD pair force is its thermostat (the Lennard-Jones fluid of "
       "docs/validation).",
       ""},
      {key<P>("pairs", &P::pairs, TypePairs{})
           .def(
               [](const CaseConfig& c) {
                 const int fluid = registry::particleTypes(c).id("fluid");
                 return std::vector<std::array<int, 2>>{{fluid, fluid}};
               },
               R"(`[["fluid", "fluid"]]`)")
           .doc("the type pairs it acts between"),
       key<P>("epsilon", &P::epsilon, Number{}).def(1).check(positive()).unit("M L^2/T^2").doc("well depth epsilon"),
       key<P>("sigma", &P::sigma, Number{}).def(1).check(positive()).unit("L").doc("diameter sigma"),
       key<P>("cutoff", &P::cutoff, Number{})
           .required([](const CaseConfig&) { return "a number > 0 (2.5 sigma; 2^(1/6) sigma for WCA)"; })
           .check(positive())
           .unit("L")
           .doc("cutoff r_c: no force beyond it"),
       key<P>("shift", &P::shift, Choice<LjShift>{})
           .def(LjShift::Energy)
           .doc("`\"none\"`: U_LJ truncated; `\"energy\"`: U_LJ - U_LJ(r_c); `\"force\"`: also F_LJ(r_c) "
                "subtracted from the force (U and F vanish at r_c)"),
       key<P>("molecules", &P::molecules, Choice<MoleculeScope>{})
           .def(MoleculeScope::Any)
           .doc("`\"any\"`: every pair of the listed types; `\"intra\"`: only pairs within one molecule (a "
                "chain's own excluded volume: chains that do not see each other, as isolated chains in one box); "
                "`\"inter\"`: only pairs of different molecules (or outside any)")},
      make, validate);
  return k;
}

LennardJones::LennardJones(const InteractionSetup& setup, const LennardJonesParams& p)
    : coefficients_(registry::particleTypes(setup.config).size()), cutoff_(p.cutoff), molecules_(p.molecules) {
  for (const auto& [s, t] : p.pairs)
    coefficients_.set(static_cast<std::size_t>(s), static_cast<std::size_t>(t),
                      LennardJonesCoefficients(p.epsilon, p.sigma, p.cutoff, p.shift));
}

PairSums LennardJones::compute(const ForceContext& c) {
  ParticleStore& p = c.particles;
  const PairTargets targets = PairTargets::forces(p, c.pairVirials);
  if (molecules_ == MoleculeScope::Any)
    return runPairPass(c.cells, LennardJonesFormula<false>{&coefficients_[0], coefficients_.types(), p.type.data(), nullptr, false},
                       targets);
  const std::int64_t* molecule = p.field<std::int64_t>(kMoleculeField)->data();
  return runPairPass(c.cells,
                     LennardJonesFormula<true>{&coefficients_[0], coefficients_.types(), p.type.data(), molecule,
                                               molecules_ == MoleculeScope::Intra},
                     targets);
}

}  // namespace sdpd

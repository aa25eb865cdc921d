#pragma once
// Typed, validated parameters of a case file. The defaults, checks, units and meanings of the keys
// are declared once, in the key tables of config/case_schema*.cpp: they fill these structs (the
// reader), write them back (resolvedCaseToml) and document them (docs/case_file.md). A struct made
// here directly holds zeros.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sdpd/boundary/lees_edwards.hpp"
#include "sdpd/config/enums.hpp"
#include "sdpd/core/vec3.hpp"

namespace sdpd {

// [fluid.eos]
struct EosConfig {
  EosType type{};
  Real soundSpeed{};                      // c (ideal, linear) or c0 (tait)
  Real gamma{};                           // tait exponent
  Real backgroundPressure{};              // P_b (linear, tait)
  Real vdwA{}, vdwB{}, vdwTemperature{};  // van_der_waals: P = rho kT/(1 - b rho) - a rho^2
  bool operator==(const EosConfig&) const = default;
};

// [[walls]]
struct WallConfig {
  int axis{};
  bool high{};  // false: the wall below the fluid (x[axis] < 0), true: above (x[axis] > L)
  Vec3 velocity;
  Real thickness{};  // the reader resolves 0 ("one cutoff") to the cutoff
  Real betaMax{};    // cap of Morris's no-slip factor 1 + d_wall/d_fluid (SDPD)
  bool operator==(const WallConfig&) const = default;
};

// [output.profile]
struct ProfileConfig {
  bool enabled{};
  int axis{};
  int bins{};
  long every{};       // sample every N steps
  long startStep{};   // first step that is averaged
  long writeEvery{};  // write the running average every N steps; 0: only at the end
  bool operator==(const ProfileConfig&) const = default;
};

// [output.green_kubo]: Green-Kubo viscosities from the stress autocorrelation (analysis/green_kubo.hpp).
struct GreenKuboConfig {
  bool enabled{};
  long startStep{};   // first step sampled (the stress is sampled every step from there on)
  long writeEvery{};  // write green_kubo.csv every N steps; 0: only at the end
  int points{};       // correlator points per level
  int levels{};       // correlator levels: the longest lag is (points - 1) 2^(levels - 1) steps
  std::optional<std::array<Real, 2>> plateau;  // [from, to] time window of the plateau; empty: automatic
  bool operator==(const GreenKuboConfig&) const = default;
};

// [output.polymers]: the shape of the chains of [[polymers]] (observers/polymer_observer.hpp).
struct PolymerOutputConfig {
  bool enabled{};
  long every{};       // sample every N steps
  long startStep{};   // first step sampled
  long writeEvery{};  // write the averaged Rouse modes every N steps; 0: only at the end
  long modes{};       // the Rouse modes p = 1 .. modes whose autocorrelation is measured
  bool operator==(const PolymerOutputConfig&) const = default;
};

// [[dpd.pairs]]: a_ij and gamma_ij of a pair of particle types. The reader lists every pair but
// fluid-fluid (dpd.a, dpd.gamma) and wall-wall (no force), types sorted, in type order.
struct DpdPairConfig {
  std::array<int, 2> types{};  // TypeIds: indices in registry::particleTypeNames(c)
  Real a{}, gamma{};
  bool operator==(const DpdPairConfig&) const = default;
};

// [dpd]: Groot-Warren DPD (Groot & Warren 1997). The keys dpd.kT, dpd.cutoff and dpd.noise_variates
// fill the CaseConfig fields kT, cutoff and noiseVariates that both models share; the lattice spacing
// and the mass density follow from the number density (one particle per lattice cell).
struct DpdConfig {
  Real a{};              // conservative amplitude a_ij of fluid-fluid pairs
  Real gamma{};          // friction gamma_ij likewise
  Real numberDensity{};  // rho: particles per unit volume
  Real mass{};           // particle mass m
  std::vector<DpdPairConfig> pairs;
  bool operator==(const DpdConfig&) const = default;
};

// [lees_edwards]: shear along x, gradient along y (boundary/lees_edwards.hpp).
struct LeesEdwardsConfig {
  bool enabled{};
  ShearProtocol shear;
  bool initialProfile{};  // start with the streaming profile u_x = gamma_dot(0) (y - y_mid) added
  bool operator==(const LeesEdwardsConfig&) const = default;
};

// [[polymers]]: linear bead-spring chains of `beads` beads each, placed as random walks
// (polymers/chain_builder.hpp) and held together by bonds between consecutive beads
// (interactions/bond_potential.hpp).
struct PolymerConfig {
  std::string type;    // the particle type of the beads
  long chains{};
  long beads{};        // per chain
  Real mass{};         // of a bead; 0: the mass of a fluid particle
  BondStyle bond{};
  Real stiffness{};    // K
  Real maxLength{};    // FENE: R0; harmonic: the longest a bond may stretch
  Real restLength{};   // harmonic r0
  Real step{};         // the bond length of the initial random walk
  Real minDistance{};  // beads start at least this far from every bead placed before them but their bonded neighbour
  ChainPlacement placement{};  // random walks on top of the fluid, on the fluid lattice in its place, or from a file
  std::string file;            // placement = file: the bead positions (absolute path; polymers/bead_file.hpp)
  int tetherWall{-1};          // the [[walls]] entry that holds the first bead of every chain; -1: free chains
  bool operator==(const PolymerConfig&) const = default;
};

// [viscoelastic]: every fluid particle carries the conformation tensor c of its Hookean dumbbells
// (viscoelastic/conformation.hpp): Oldroyd-B by SPH, or its fluctuating form with N_p dumbbells per particle.
struct ViscoelasticConfig {
  bool enabled{};
  ViscoelasticModel model{};
  Real relaxationTime{};     // tau (lambda)
  Real polymerViscosity{};   // eta_p = G tau
  GradientForm gradient{};   // the velocity gradient kappa_i: moment-corrected or plain
  std::array<Real, 6> initialConformation{};  // xx, yy, zz, xy, xz, yz
  bool operator==(const ViscoelasticConfig&) const = default;
};

// The parameters of one [[interactions]] entry, of the struct its kind declares
// (config/interaction_kind.hpp).
class InteractionParams {
 public:
  virtual ~InteractionParams() = default;
  virtual bool equals(const InteractionParams& o) const = 0;
};

// [[interactions]]: a pair interaction of a listed kind (forcefield/registry.cpp), named by `type`.
struct InteractionConfig {
  std::string type;
  std::shared_ptr<const InteractionParams> params;  // never null once read
  bool operator==(const InteractionConfig& o) const { return type == o.type && params->equals(*o.params); }
};

struct CaseConfig {
  std::string sourceFile;
  // [model]
  Model model{};
  // [system]
  int dim{};
  Vec3 box;  // lengths of the fluid region
  std::array<bool, 3> periodic{};
  std::uint64_t seed{};
  // [lattice]
  LatticeType lattice{};
  Real spacing{};  // DPD: (cell volume factor / dpd.density)^(1/D)
  bool fill{};     // false: the fluid region starts without fluid particles
  // [initial]
  VelocityInit velocityInit{};
  Vec3 velocityValue;  // uniform velocity
  Real amplitude{};    // taylor_green amplitude U
  // [fluid]
  Real density{};  // mass density rho0; DPD: dpd.mass * dpd.density
  Real shearViscosity{};
  Real bulkViscosity{};
  Real kT{};                      // SDPD: fluid.kT; DPD: dpd.kT
  NoiseVariates noiseVariates{};  // unit-variance variates of the pair noise
  EosConfig eos;
  // [kernel]
  KernelType kernel{};
  Real cutoff{};  // SDPD: kernel.cutoff; DPD: dpd.cutoff
  // [neighbour]
  long reorderEvery{};  // store the particles in cell order every N steps; 0: never
  // [time]
  std::optional<Real> dt;  // empty: auto
  Real dtSafety{};
  long steps{};   // the step at which the run ends (a restart continues up to it)
  Real lambda{};  // Groot-Warren velocity-Verlet lambda; 1/2 is plain velocity Verlet
  // [body_force]
  Vec3 bodyForce;  // acceleration
  // [[walls]]
  std::vector<WallConfig> walls;
  // [lees_edwards]
  LeesEdwardsConfig leesEdwards;
  // [[polymers]]
  std::vector<PolymerConfig> polymers;
  // [viscoelastic]
  ViscoelasticConfig viscoelastic;
  // [[interactions]]
  std::vector<InteractionConfig> interactions;
  // [output]
  long thermoEvery{};
  long snapshotEvery{};  // 0: no snapshots
  int progress{};        // -1: when stderr is a terminal, 0: off, 1: on
  ProfileConfig profile;
  GreenKuboConfig greenKubo;
  PolymerOutputConfig polymerOutput;
  long checkpointEvery{};  // 0: a checkpoint only at the end of the run (and on SIGINT/SIGTERM)
  long trajectoryEvery{};  // 0: no H5MD trajectory
  std::vector<std::string> trajectoryFields;
  // [dpd] (model = "dpd" only)
  DpdConfig dpd;

  bool isDpd() const { return model == Model::Dpd; }
  bool operator==(const CaseConfig&) const = default;
};

}  // namespace sdpd

#pragma once
// An interaction: one term of the force field (forcefield/force_field.hpp), in the spirit of Mirheo's
// interactions with declared channels. Each states
//   name()     what it is, for messages ("sdpd_force");
//   stage()    when it runs: the stages run in the order of Stage, each before the next reads its results;
//   reads()    the particle arrays it reads from the ghosts (ParticleStore::forEachArray names: "v0",
//              "number_density", ...), on top of what the ghost build carries (position, id, type, wall);
//              the force field refreshes the ghosts with the union over a stage before the stage runs;
//   writes()   the arrays it writes for the local particles;
//   cutoff()   the range of its pairs over the cell list (0: it has no pair pass): the cell size is the
//              largest;
//   reach()    how far from a particle it reads others (default: cutoff(); a bond reaches its partner):
//              the ghost width is the largest.
// An interaction of the force stage adds to the forces f and, on a stress step, to the per-particle pair
// virials; the force field zeroes both before the stage. compute() returns the interaction's share of the
// pair virial sum_pairs r_ij . f_ij of this rank and of the potential energy sum_pairs U(r_ij) (zero for
// one-body terms and for forces without a potential).
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "sdpd/core/vec3.hpp"
#include "sdpd/domain/wall_plane.hpp"
#include "sdpd/interactions/pair_result.hpp"

namespace sdpd {

class CellList;
class Communicator;
class PairVirial;
class ParticleStore;
struct CaseConfig;

// The stages of a force evaluation, in the order they run. Each is a timing phase of its own.
enum class Stage {
  Density,       // summation density and the equation of state ("density")
  WallPressure,  // wall particles take the pressure of the fluid next to them ("wall_pressure")
  Elastic,       // the velocity gradient and the elastic stress of a viscoelastic fluid ("elastic_stress")
  Force,         // the forces ("forces")
};
inline constexpr Stage kStages[] = {Stage::Density, Stage::WallPressure, Stage::Elastic, Stage::Force};
// The timing phase of a stage.
const char* phaseName(Stage s);

// What an interaction works on at one force evaluation.
struct ForceContext {
  ParticleStore& particles;  // locals and ghosts
  const CellList& cells;     // of the current positions, ghosts included
  const std::vector<WallPlane>& walls;
  long step;                // the step whose forces these are (the counter of the pair noise)
  PairVirial* pairVirials;  // non-null on a stress step: add the per-particle pair virials too
};

class Interaction {
 public:
  virtual ~Interaction() = default;
  virtual std::string_view name() const = 0;
  virtual Stage stage() const = 0;
  virtual std::vector<std::string> reads() const = 0;
  virtual std::vector<std::string> writes() const = 0;
  virtual Real cutoff() const = 0;
  virtual Real reach() const { return cutoff(); }
  // Once, on this rank's particles of the initial state, before the first force evaluation (not after a
  // restart, whose particles come from the checkpoint); collective.
  virtual void initialize(ParticleStore& /*p*/, const Communicator& /*comm*/) {}
  virtual PairSums compute(const ForceContext& c) = 0;
};

// What the registry (forcefield/registry.hpp) gives an interaction to build itself from.
struct InteractionSetup {
  const CaseConfig& config;
  Real dt;  // the time step of the run (the pair noise amplitude depends on it)
};

}  // namespace sdpd

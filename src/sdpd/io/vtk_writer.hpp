#pragma once
// ParaView snapshots: one VTK XML PolyData file (.vtp) per snapshot with the particles as vertices and
// their position, velocity, density, pressure, type, id (and molecule, in a case with chains), the bonds
// of [[polymers]] chains as lines; a .pvd collection lists them with their times.
// With several MPI ranks each rank writes the piece of its own particles (NAME_STEP_rR.vtp) and the root
// a parallel PolyData file (NAME_STEP.pvtp) that lists the pieces: no rank holds the whole system.
#include <string>
#include <vector>

#include "sdpd/parallel/communicator.hpp"

namespace sdpd {

class ParticleStore;

class VtkSeriesWriter {
 public:
  // Files go to DIR/snapshots/NAME_STEP.vtp (one rank) or NAME_STEP_rR.vtp and NAME_STEP.pvtp (several),
  // and DIR/NAME.pvd. Collective over comm, as write().
  VtkSeriesWriter(std::string dir, std::string name, Communicator comm = Communicator::self());
  // This rank's local particles of p.
  void write(const ParticleStore& p, long step, double time);
  // Continues the series of an earlier run restarted at `step`: keeps the entries of DIR/NAME.pvd up
  // to that step (the snapshots after it are written again).
  void resume(long step);

 private:
  std::string dir_, name_;
  Communicator comm_;
  void writeCollection() const;
  std::string pvdPath() const;
  std::vector<std::pair<double, std::string>> entries_;
};

// The .vtp text of the local particles, with the bonds whose two beads are local and in the same
// periodic image as lines (a piece under MPI leaves out the bonds to other ranks' pieces).
std::string vtpText(const ParticleStore& p);
// The .pvtp text of the pieces `NAME_STEP_r0.vtp` ... for `ranks` ranks, whose point arrays are those of p
// (every rank's store has the same fields).
std::string pvtpText(const std::string& piecePrefix, int ranks, const ParticleStore& p);

}  // namespace sdpd

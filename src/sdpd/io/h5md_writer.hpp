#pragma once
// Trajectories in the H5MD 1.1 layout (https://nongnu.org/h5md/), with an XDMF descriptor next to
// them so that ParaView opens the time series directly:
//
//   NAME.h5
//     h5md                  +version = [1, 1]; author (+name), creator (+name = "sdpd", +version)
//     particles/all
//       box                 +dimension = D, +boundary = ["periodic" | "none"] * D; edges [D]
//       position            step [frames], time [frames], value [frames][N][D]
//       velocity, force     (as position)
//       density, pressure   step, time, value [frames][N]
//       mass [N], id [N], species [N]   time-independent (the case-file name of species is "type")
//     parameters/sdpd/resolved_toml     the resolved case
//     parameters/sdpd/frame_fnv1a64     [frames] the FNV-1a 64 checksum of each frame: for each series
//                                       in case-file order its element name, step, time and values
//   NAME.xmf                one Polyvertex grid per frame, reading hyperslabs of NAME.h5
//
// Particles are written sorted by global id (row k is the particle with the k-th smallest id), not in
// memory order, which changes when the store is reordered. The first dimension of each value grows by
// one frame at a time (chunked, unlimited); the file is flushed after every frame and the .xmf
// rewritten atomically, listing only flushed frames.
#include <memory>
#include <string>
#include <vector>

namespace sdpd {

class ParticleStore;
struct Box;

// The per-particle fields a trajectory can hold, as named in the case file (output.trajectory_fields).
const std::vector<std::string>& trajectoryFieldNames();

class H5mdWriter {
 public:
  // Creates DIR/NAME.h5 and DIR/NAME.xmf for `fields` (names from trajectoryFieldNames(), "position"
  // among them) and writes the time-independent fields from p.
  static H5mdWriter create(const std::string& dir, const std::string& name, const std::vector<std::string>& fields,
                           const Box& box, const ParticleStore& p, const std::string& caseToml);
  // Continues DIR/NAME.h5 for a run restarted at `step`: the frames up to `step` are verified against
  // their checksums, those after it dropped. Throws ConfigError if the file holds other fields,
  // particles or dimension, IoError if it cannot be read or a frame does not match its checksum.
  static H5mdWriter resume(const std::string& dir, const std::string& name, const std::vector<std::string>& fields,
                           const Box& box, const ParticleStore& p, long step);
  H5mdWriter(H5mdWriter&&) noexcept;
  H5mdWriter& operator=(H5mdWriter&&) noexcept;
  ~H5mdWriter();

  // Appends a frame of the local particles at this step and time.
  void write(const ParticleStore& p, long step, double time);
  long frames() const;
  const std::string& path() const;

 private:
  struct Impl;
  explicit H5mdWriter(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace sdpd

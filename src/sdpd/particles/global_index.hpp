#pragma once
// From a particle's global id to its index in this rank's store, for the parts that name particles by id
// (the two ends of a bond, the members of a rigid body). A particle may be held several times: once as
// a local (on its owner) and as ghosts (periodic images, copies from other ranks). find() returns the
// local copy where this rank owns the particle; closestImage() the copy nearest to a position, which
// is the partner of a bond across a periodic face or a subdomain face (LAMMPS's closest_image does the
// same). The indices are those of one ghost build: rebuild after every build (and after anything that
// reorders the store). Ghosts are shifted copies, so the distance is the plain one.
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

#include "sdpd/core/vec3.hpp"

namespace sdpd {

class ParticleStore;

class GlobalIndex {
 public:
  static constexpr std::uint32_t kAbsent = std::numeric_limits<std::uint32_t>::max();

  GlobalIndex() = default;
  explicit GlobalIndex(const ParticleStore& p) { rebuild(p); }
  // Indexes every copy of every particle; with `only`, a per-particle field of p (e.g. the molecule
  // ids), just the particles whose value there is >= 0 (the others are absent).
  void rebuild(const ParticleStore& p, const std::vector<std::int64_t>* only = nullptr);

  // The local copy of `id`, or where this rank holds ghosts only, the first of them; kAbsent where it
  // holds none.
  std::uint32_t find(std::uint64_t id) const;
  // The copy of `id` closest to x (the first of them in store order at equal distances), kAbsent if none.
  std::uint32_t closestImage(const ParticleStore& p, std::uint64_t id, const Vec3& x) const;
  // The number of copies of `id` this rank holds.
  std::size_t copies(std::uint64_t id) const;

 private:
  std::unordered_map<std::uint64_t, std::uint32_t> first_;  // id -> its first copy in store order
  std::vector<std::uint32_t> next_;                         // next copy of the same id, kAbsent after the last
};

}  // namespace sdpd

#include "sdpd/particles/global_index.hpp"

#include "sdpd/particles/particle_store.hpp"

namespace sdpd {

void GlobalIndex::rebuild(const ParticleStore& p, const std::vector<std::int64_t>* only) {
  first_.clear();
  if (!only) first_.reserve(p.size());
  next_.assign(p.size(), kAbsent);
  // Backwards, each copy put in front of the later ones: every chain runs in store order, so it starts
  // with the local copy (locals come first).
  for (std::size_t k = p.size(); k-- > 0;) {
    const auto i = static_cast<std::uint32_t>(k);
    if (only && (*only)[k] < 0) continue;
    const auto [it, inserted] = first_.try_emplace(p.id[i], i);
    if (!inserted) {
      next_[i] = it->second;
      it->second = i;
    }
  }
}

std::uint32_t GlobalIndex::find(std::uint64_t id) const {
  const auto it = first_.find(id);
  return it == first_.end() ? kAbsent : it->second;
}

std::uint32_t GlobalIndex::closestImage(const ParticleStore& p, std::uint64_t id, const Vec3& x) const {
  std::uint32_t best = kAbsent;
  Real bestDistance2 = 0;
  for (std::uint32_t i = find(id); i != kAbsent; i = next_[i]) {
    const Vec3 d = p.position(i) - x;
    const Real d2 = dot(d, d);
    if (best == kAbsent || d2 < bestDistance2) {
      best = i;
      bestDistance2 = d2;
    }
  }
  return best;
}

std::size_t GlobalIndex::copies(std::uint64_t id) const {
  std::size_t n = 0;
  for (std::uint32_t i = find(id); i != kAbsent; i = next_[i]) ++n;
  return n;
}

}  // namespace sdpd

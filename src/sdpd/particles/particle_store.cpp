#include "sdpd/particles/particle_store.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace sdpd {

void ParticleStore::resize(std::size_t n) {
  forEachArray([n](const char*, auto& array, int components, FieldPolicy) {
    array.resize(n * static_cast<std::size_t>(components));
  });
  ghostSource.resize(n);
  ghostShearVelocity.resize(n);  // new entries are 0: plain images and locals
}

void ParticleStore::copyParticle(std::size_t from, std::size_t to) {
  forEachArray([from, to](const char*, auto& array, int components, FieldPolicy) {
    const auto c = static_cast<std::size_t>(components);
    for (std::size_t k = 0; k < c; ++k) array[to * c + k] = array[from * c + k];
  });
}

void ParticleStore::addLocal(const Vec3& pos, const Vec3& vel, Real m, std::uint64_t gid, ParticleType t,
                             std::int32_t wallIndex) {
  const std::size_t i = appendLocals(1);
  for (int a = 0; a < 3; ++a) {
    r[a][i] = pos[a];
    v[a][i] = vel[a];
    f[a][i] = 0;
  }
  mass[i] = m;
  numberDensity[i] = 0;
  pressure[i] = 0;
  id[i] = gid;
  type[i] = t;
  wall[i] = wallIndex;
}

std::size_t ParticleStore::appendLocals(std::size_t n) {
  if (nGhost() != 0) throw std::logic_error("ParticleStore::appendLocals with ghosts present");
  const std::size_t i0 = size();
  resize(i0 + n);
  for (std::size_t i = i0; i < i0 + n; ++i) ghostSource[i] = static_cast<std::uint32_t>(i);
  nLocal_ = i0 + n;
  return i0;
}

std::size_t ParticleStore::appendGhosts(std::size_t n) {
  const std::size_t g0 = size();
  resize(g0 + n);
  for (std::size_t g = g0; g < g0 + n; ++g) ghostSource[g] = static_cast<std::uint32_t>(g);
  return g0;
}

void ParticleStore::clearGhosts() { resize(nLocal_); }

void ParticleStore::addGhosts(const std::vector<std::uint32_t>& src, const std::vector<Real>& shift, int axis) {
  const std::size_t g0 = size();
  resize(g0 + src.size());
  for (std::size_t k = 0; k < src.size(); ++k) {
    const std::size_t g = g0 + k, s = src[k];
    copyParticle(s, g);
    r[axis][g] += shift[k];
    // A ghost of a ghost refers to the original local particle (or to the copy from another rank).
    ghostSource[g] = s < nLocal_ ? static_cast<std::uint32_t>(s) : ghostSource[s];
    // The shear velocity is relative to the source's velocity: an image of a periodic image inherits
    // it; an image of a local or of a copy from another rank (its own source, whose velocity already
    // has its shear velocity) starts at 0.
    ghostShearVelocity[g] = ghostSource[s] == s ? 0 : ghostShearVelocity[s];
  }
}

void ParticleStore::refreshGhosts() { refreshGhosts(nLocal_, size()); }

void ParticleStore::refreshGhosts(std::size_t from, std::size_t to) {
  for (std::size_t g = from; g < to; ++g) {
    const std::size_t s = ghostSource[g];
    for (int a = 0; a < 3; ++a) v[a][g] = v[a][s];
    v[0][g] += ghostShearVelocity[g];
    numberDensity[g] = numberDensity[s];
    pressure[g] = pressure[s];
  }
}

void ParticleStore::reorder(const std::vector<std::uint32_t>& order) {
  if (nGhost() != 0) throw std::logic_error("ParticleStore::reorder with ghosts present");
  // Each index at most once and below nLocal: anything else would read past the arrays or duplicate
  // a particle (a stale order, e.g. of a cell list built before the particles changed).
  std::vector<bool> seen(nLocal_, false);
  for (const std::uint32_t k : order) {
    if (k >= nLocal_ || seen[k])
      throw std::logic_error(fmt::format("ParticleStore::reorder: index {} {} of {} local particles", k,
                                         k >= nLocal_ ? "out of range" : "repeated", nLocal_));
    seen[k] = true;
  }
  forEachArray([&order](const char*, auto& array, int components, FieldPolicy) {
    const auto c = static_cast<std::size_t>(components);
    auto old = array;
    array.resize(order.size() * c);
    for (std::size_t k = 0; k < order.size(); ++k)
      for (std::size_t m = 0; m < c; ++m) array[k * c + m] = old[order[k] * c + m];
  });
  nLocal_ = order.size();
  ghostSource.resize(nLocal_);
  for (std::size_t i = 0; i < nLocal_; ++i) ghostSource[i] = static_cast<std::uint32_t>(i);
}

Field& ParticleStore::addField(const std::string& name, int components, FieldPolicy policy) {
  Field& fld = fields_[name];
  fld.components = components;
  fld.policy = policy;
  fld.data.assign(size() * static_cast<std::size_t>(components), 0.0);
  return fld;
}

Field* ParticleStore::field(const std::string& name) {
  auto it = fields_.find(name);
  return it == fields_.end() ? nullptr : &it->second;
}

}  // namespace sdpd

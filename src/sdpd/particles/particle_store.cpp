#include "sdpd/particles/particle_store.hpp"

#include <fmt/format.h>

#include <stdexcept>
#include <type_traits>

namespace sdpd {
namespace {

// array[to] = array[from] for every component; `from` is taken from ghostSource for each ghost.
template <class T>
void copyRows(std::vector<T>& array, std::size_t c, const std::vector<std::uint32_t>& source, std::size_t from,
              std::size_t to) {
  if (c == 1) {
    for (std::size_t g = from; g < to; ++g) array[g] = array[source[g]];
    return;
  }
  for (std::size_t g = from; g < to; ++g)
    for (std::size_t k = 0; k < c; ++k) array[g * c + k] = array[source[g] * c + k];
}

}  // namespace

const char* elementTypeName(ElementType e) {
  switch (e) {
    case ElementType::Float64:
      return "f64";
    case ElementType::Int32:
      return "i32";
    case ElementType::Int64:
      return "i64";
    case ElementType::UInt64:
      return "u64";
    case ElementType::UInt8:
      break;
  }
  return "u8";
}

const std::vector<FieldInfo>& ParticleStore::coreFields() {
  static const std::vector<FieldInfo> fields = [] {
    auto core = [](const char* name, ElementType e, bool ghost, int components = 1) {
      return FieldInfo{name, e, components, FieldPolicy::Persistent, ghost, true};
    };
    std::vector<FieldInfo> out;
    for (const char* name : {"r0", "r1", "r2"}) out.push_back(core(name, ElementType::Float64, true));
    for (const char* name : {"v0", "v1", "v2", "f0", "f1", "f2", "mass", "number_density", "pressure"})
      out.push_back(core(name, ElementType::Float64, false));
    out.push_back(core("id", ElementType::UInt64, true));
    out.push_back(core("type", ElementType::UInt8, true));
    out.push_back(core("wall", ElementType::Int32, true));
    out.push_back(core("image", ElementType::Int32, false, 3));
    return out;
  }();
  return fields;
}

std::vector<FieldInfo> ParticleStore::fieldList() const {
  std::vector<FieldInfo> out;
  forEachArray([&out](const FieldInfo& info, const auto&) { out.push_back(info); });
  return out;
}

const FieldInfo* ParticleStore::fieldInfo(const std::string& name) const {
  for (const FieldInfo& info : coreFields())
    if (info.name == name) return &info;
  const auto it = named_.find(name);
  return it == named_.end() ? nullptr : &it->second.info;
}

void ParticleStore::resize(std::size_t n) {
  visitCore(*this,
            [n](const FieldInfo& info, auto& array) { array.resize(n * static_cast<std::size_t>(info.components)); });
  visitNamed(*this, [n](const FieldInfo& info, auto& column) {
    column.data.resize(n * static_cast<std::size_t>(info.components), column.fill);
  });
  ghostSource.resize(n);
  ghostShearVelocity.resize(n);  // new entries are 0: plain images and locals
}

void ParticleStore::addLocal(const Vec3& pos, const Vec3& vel, Real m, std::uint64_t gid, TypeId t,
                             std::int32_t wallIndex) {
  if (t >= types.size())
    throw std::logic_error(fmt::format("ParticleStore::addLocal: type {} of {} registered", t, types.size()));
  const std::size_t i = appendLocals(1);
  for (int a = 0; a < 3; ++a) {
    r[a][i] = pos[a];
    v[a][i] = vel[a];
    f[a][i] = 0;
    image[3 * i + static_cast<std::size_t>(a)] = 0;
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

ParticleStore ParticleStore::emptyLike() const {
  ParticleStore out;
  out.types = types;
  for (const auto& [name, nf] : named_)
    std::visit(
        [&](const auto& c) {
          using C = std::decay_t<decltype(c)>;
          out.named_[name] = {nf.info, C{{}, c.fill}};
        },
        nf.column);
  return out;
}

void ParticleStore::clearGhosts() { resize(nLocal_); }

void ParticleStore::addGhosts(const std::vector<std::uint32_t>& src, const std::vector<Real>& shift, int axis) {
  const std::size_t g0 = size();
  resize(g0 + src.size());
  for (std::size_t k = 0; k < src.size(); ++k) {
    const std::size_t g = g0 + k, s = src[k];
    // A ghost of a ghost refers to the original local particle (or to the copy from another rank).
    ghostSource[g] = s < nLocal_ ? static_cast<std::uint32_t>(s) : ghostSource[s];
    // The shear velocity is relative to the source's velocity: an image of a periodic image inherits
    // it; an image of a local or of a copy from another rank (its own source, whose velocity already
    // has its shear velocity) starts at 0.
    ghostShearVelocity[g] = ghostSource[s] == s ? 0 : ghostShearVelocity[s];
  }
  // Every field of the particles copied, array by array (src[k] is a local or an earlier ghost).
  forEachArray([&](const FieldInfo& info, auto& array) {
    const auto c = static_cast<std::size_t>(info.components);
    for (std::size_t k = 0; k < src.size(); ++k)
      for (std::size_t m = 0; m < c; ++m) array[(g0 + k) * c + m] = array[src[k] * c + m];
  });
  for (std::size_t k = 0; k < src.size(); ++k) r[axis][g0 + k] += shift[k];
}

void ParticleStore::refreshGhosts(const FieldSet& fields, std::size_t from, std::size_t to) {
  forEachArray([&](const FieldInfo& info, auto& array) {
    if (fields.contains(info.name, info.policy))
      copyRows(array, static_cast<std::size_t>(info.components), ghostSource, from, to);
  });
  addShearVelocity(fields, from, to);
}

void ParticleStore::addShearVelocity(const FieldSet& fields, std::size_t from, std::size_t to) {
  if (fields.contains("v0", FieldPolicy::Persistent))
    for (std::size_t g = from; g < to; ++g) v[0][g] += ghostShearVelocity[g];
  for (auto& [name, nf] : named_) {
    if (!nf.info.velocity || !fields.contains(name, nf.info.policy)) continue;
    std::vector<Real>& a = std::get<Column<Real>>(nf.column).data;
    const auto c = static_cast<std::size_t>(nf.info.components);
    for (std::size_t g = from; g < to; ++g) a[c * g] += ghostShearVelocity[g];
  }
}

void ParticleStore::slideVelocity(std::size_t g, Real dv) {
  v[0][g] += dv;
  ghostShearVelocity[g] += dv;
  for (auto& [name, nf] : named_)
    if (nf.info.velocity)
      std::get<Column<Real>>(nf.column).data[static_cast<std::size_t>(nf.info.components) * g] += dv;
}

void ParticleStore::markVelocity(const std::string& name) {
  const auto it = named_.find(name);
  if (it == named_.end() || !std::holds_alternative<Column<Real>>(it->second.column))
    throw std::logic_error("ParticleStore::markVelocity: no Real field '" + name + "'");
  it->second.info.velocity = true;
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
  forEachArray([&order](const FieldInfo& info, auto& array) {
    const auto c = static_cast<std::size_t>(info.components);
    auto old = array;
    array.resize(order.size() * c);
    for (std::size_t k = 0; k < order.size(); ++k)
      for (std::size_t m = 0; m < c; ++m) array[k * c + m] = old[order[k] * c + m];
  });
  nLocal_ = order.size();
  ghostSource.resize(nLocal_);
  ghostShearVelocity.resize(nLocal_);
  for (std::size_t i = 0; i < nLocal_; ++i) ghostSource[i] = static_cast<std::uint32_t>(i);
}

}  // namespace sdpd

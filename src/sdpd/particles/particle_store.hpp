#pragma once
// Structure-of-arrays particle storage. Local (owned) particles come first, ghosts (periodic images and
// copies from other ranks) after them.
//
// Every per-particle array is a field with a name, an element type, a number of components, a policy
// and a ghost flag (FieldInfo), and all of them are listed in one table:
//   - the core fields are named members, for fast access in the pair loops (p.r[a][i], p.v[a][i]):
//       "r0" "r1" "r2" "v0" "v1" "v2" "f0" "f1" "f2"  Float64 (Real), 1 component each (position,
//                                                     velocity, force per axis a = 0, 1, 2)
//       "mass" "number_density" "pressure"             Float64, 1 component
//       "id"                                           UInt64, the global id, stable for the whole run
//       "type"                                         UInt8, the TypeId (particle_types.hpp)
//       "wall"                                         Int32, the wall of a wall particle, -1 for others
//       "image"                                        Int32, 3 components: the image counts n_a
//     all Persistent (they move with a particle); ghosts carry r, id, type and wall from their build.
//   - named fields, added at run time by the parts that need them (addField): element type Float64, Int32
//     or Int64, any number of components, Persistent or Scratch; structure_fields.hpp adds the molecule
//     and body ids this way.
// Enumeration: forEachArray(fn) calls fn(const FieldInfo&, std::vector<T>& array) for every field, the
// core ones first in the order above, then the named ones by name; fieldList() lists the FieldInfos in
// the same order. array holds info.components values per particle, interleaved (array[i * c + k]), for
// locals and ghosts. Whatever is added to the store is visited there, so reordering, migration,
// gathers, ghost copies, checkpoints and writers carry it.
#include <array>
#include <concepts>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "sdpd/core/vec3.hpp"
#include "sdpd/particles/field_set.hpp"
#include "sdpd/particles/particle_types.hpp"

namespace sdpd {

enum class ElementType : std::uint8_t { Float64, Int32, Int64, UInt64, UInt8 };

template <class T>
constexpr ElementType elementTypeOf();
template <>
constexpr ElementType elementTypeOf<Real>() {
  return ElementType::Float64;
}
template <>
constexpr ElementType elementTypeOf<std::int32_t>() {
  return ElementType::Int32;
}
template <>
constexpr ElementType elementTypeOf<std::int64_t>() {
  return ElementType::Int64;
}
template <>
constexpr ElementType elementTypeOf<std::uint64_t>() {
  return ElementType::UInt64;
}
template <>
constexpr ElementType elementTypeOf<TypeId>() {
  return ElementType::UInt8;
}
// "f64", "i32", "i64", "u64", "u8" (the names of the checkpoint's element types).
const char* elementTypeName(ElementType e);

// The element types a named field may have.
template <class T>
concept NamedFieldElement = std::same_as<T, Real> || std::same_as<T, std::int32_t> || std::same_as<T, std::int64_t>;

struct FieldInfo {
  std::string name;
  ElementType element = ElementType::Float64;
  int components = 1;  // values per particle, interleaved
  FieldPolicy policy = FieldPolicy::Persistent;
  bool ghost = false;  // ghosts carry it from their build (ghostBuildFields, parallel/particle_buffer.hpp)
  bool core = false;   // a named member of ParticleStore; false: added with addField
  bool velocity = false;  // a velocity (x first): Lees-Edwards images add their shear velocity to x
  bool operator==(const FieldInfo&) const = default;
};

namespace detail {
// The storage of a named field: its values and the value of new particles.
template <class T>
struct Column {
  std::vector<T> data;
  T fill{};
};
struct NamedField {
  FieldInfo info;
  std::variant<Column<Real>, Column<std::int32_t>, Column<std::int64_t>> column;
};
}  // namespace detail

class ParticleStore {
 public:
  std::array<std::vector<Real>, 3> r, v, f;  // position, velocity, force per axis
  std::vector<Real> mass;
  std::vector<Real> numberDensity;  // d_i = sum_j W_ij (recomputed every step)
  std::vector<Real> pressure;       // P(rho_i) (recomputed every step)
  std::vector<std::uint64_t> id;    // global id, stable for the whole run
  std::vector<TypeId> type;         // index in `types`
  std::vector<std::int32_t> wall;   // index of the wall a wall particle belongs to, -1 for the others
  // Image counts, image[3 i + a] = n_a: the box lengths wrapParticles took off along axis a, so that
  // r + n L is the unwrapped position (domain/box.hpp unwrappedPosition). Meaningful for locals only:
  // an image or a copy from another rank holds whatever its source held (or 0).
  std::vector<std::int32_t> image;
  std::vector<std::uint32_t> ghostSource;  // for ghosts: index of the local particle it copies
  // For ghosts: the x velocity added to the velocity of its source (ghostSource) — a Lees-Edwards image
  // moves with its box (domain/box.hpp); a copy from another rank across a sheared face gets it added to
  // what its owner sends (parallel/ghost_exchange). 0 for plain periodic images and for locals.
  std::vector<Real> ghostShearVelocity;
  ParticleTypes types;  // the names of the TypeIds in `type`, registered by the set-up

  std::size_t size() const { return id.size(); }
  std::size_t nLocal() const { return nLocal_; }
  std::size_t nGhost() const { return size() - nLocal_; }
  Real density(std::size_t i) const { return mass[i] * numberDensity[i]; }
  // Whether particle i belongs to a wall: the one test the passes make.
  bool isWall(std::size_t i) const { return wall[i] >= 0; }

  // Appends a local particle (only before any ghost exists) of a registered type.
  void addLocal(const Vec3& pos, const Vec3& vel, Real m, std::uint64_t gid, TypeId t, std::int32_t wallIndex = -1);
  // Removes all ghosts.
  void clearGhosts();
  // Appends, for every k, a copy of particle src[k] shifted by `shift` along `axis` (one resize); an
  // image of a ghost keeps that ghost's shear velocity.
  void addGhosts(const std::vector<std::uint32_t>& src, const std::vector<Real>& shift, int axis);
  // Copies `fields` from the source particles (ghostSource) to the ghosts [from, to), which must be
  // images made by addGhosts (copies from another rank are refreshed by parallel/ghost_exchange); with
  // the velocity in the set, v_x gets the ghost's shear velocity added.
  void refreshGhosts(const FieldSet& fields, std::size_t from, std::size_t to);
  // The same for every ghost (a serial store, whose ghosts are all images).
  void refreshGhosts(const FieldSet& fields) { refreshGhosts(fields, nLocal_, size()); }
  // v_x, and the x component of each named velocity field, of `fields` += the shear velocity of each ghost
  // in [from, to).
  void addShearVelocity(const FieldSet& fields, std::size_t from, std::size_t to);
  // Ghost g slides: its v_x, the x components of the named velocity fields and its shear velocity += dv.
  void slideVelocity(std::size_t g, Real dv);
  // Marks the named Real field `name` (x component first) as a velocity (FieldInfo::velocity).
  void markVelocity(const std::string& name);
  // Reorders the local particles: new index k holds old particle order[k] (no ghosts may exist).
  // `order` may list fewer particles than there are: the others are removed (migration to another rank).
  void reorder(const std::vector<std::uint32_t>& order);
  // Appends n local particles (only before any ghost exists) and returns the index of the first; the
  // caller fills their fields (named fields start at their fill value).
  std::size_t appendLocals(std::size_t n);
  // Appends n ghosts that have no local source (copies from another rank, which the caller fills and
  // refreshes) and returns the index of the first; each is its own ghostSource.
  std::size_t appendGhosts(std::size_t n);
  // A store without particles that has the same types and named fields (a gather's target).
  ParticleStore emptyLike() const;

  template <class Fn>
  void forEachArray(Fn&& fn) {
    visitCore(*this, fn);
    visitNamed(*this, [&fn](const FieldInfo& info, auto& column) { fn(info, column.data); });
  }
  template <class Fn>
  void forEachArray(Fn&& fn) const {
    visitCore(*this, fn);
    visitNamed(*this, [&fn](const FieldInfo& info, const auto& column) { fn(info, column.data); });
  }
  std::vector<FieldInfo> fieldList() const;
  // The field `name` (core or named), or nullptr.
  const FieldInfo* fieldInfo(const std::string& name) const;

  // Adds the named field `name` (std::logic_error if a field has that name) with `components` values
  // per particle, all `fill` (new particles too), and returns its array.
  template <NamedFieldElement T = Real>
  std::vector<T>& addField(const std::string& name, int components, FieldPolicy policy, bool ghost = false,
                           T fill = T{});
  // The array of the named field `name`, nullptr if there is none; std::logic_error if it holds another
  // element type than T.
  template <NamedFieldElement T = Real>
  std::vector<T>* field(const std::string& name);
  template <NamedFieldElement T = Real>
  const std::vector<T>* field(const std::string& name) const {
    return const_cast<ParticleStore*>(this)->field<T>(name);
  }

  Vec3 position(std::size_t i) const { return {r[0][i], r[1][i], r[2][i]}; }
  Vec3 velocity(std::size_t i) const { return {v[0][i], v[1][i], v[2][i]}; }

 private:
  template <class T>
  using Column = detail::Column<T>;
  using NamedField = detail::NamedField;
  // The FieldInfos of the core fields, in visitCore's order.
  static const std::vector<FieldInfo>& coreFields();
  template <class Self, class Fn>
  static void visitCore(Self& s, Fn&& fn);
  template <class Self, class Fn>
  static void visitNamed(Self& s, Fn&& fn) {
    for (auto& [name, nf] : s.named_) std::visit([&](auto& column) { fn(nf.info, column); }, nf.column);
  }
  void resize(std::size_t n);
  std::size_t nLocal_ = 0;
  std::map<std::string, NamedField> named_;
};

template <class Self, class Fn>
void ParticleStore::visitCore(Self& s, Fn&& fn) {
  const std::vector<FieldInfo>& c = coreFields();
  std::size_t k = 0;
  for (auto* axes : {&s.r, &s.v, &s.f})
    for (auto& x : *axes) fn(c[k++], x);
  fn(c[k++], s.mass);
  fn(c[k++], s.numberDensity);
  fn(c[k++], s.pressure);
  fn(c[k++], s.id);
  fn(c[k++], s.type);
  fn(c[k++], s.wall);
  fn(c[k], s.image);
}

template <NamedFieldElement T>
std::vector<T>& ParticleStore::addField(const std::string& name, int components, FieldPolicy policy, bool ghost,
                                        T fill) {
  if (components < 1) throw std::logic_error("ParticleStore::addField: '" + name + "' without components");
  if (fieldInfo(name)) throw std::logic_error("ParticleStore::addField: '" + name + "' exists");
  NamedField& nf = named_[name];
  nf.info = {name, elementTypeOf<T>(), components, policy, ghost, false};
  Column<T>& c = nf.column.template emplace<Column<T>>();
  c.fill = fill;
  c.data.assign(size() * static_cast<std::size_t>(components), fill);
  return c.data;
}

template <NamedFieldElement T>
std::vector<T>* ParticleStore::field(const std::string& name) {
  const auto it = named_.find(name);
  if (it == named_.end()) return nullptr;
  auto* c = std::get_if<Column<T>>(&it->second.column);
  if (!c) throw std::logic_error("ParticleStore::field: '" + name + "' holds another element type");
  return &c->data;
}

}  // namespace sdpd

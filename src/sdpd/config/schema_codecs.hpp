#pragma once
// The value types of case-file keys. A codec reads a TOML node into its Value (refusing wrong types
// with a message that says what is expected), writes the Value back (resolvedCaseToml) and describes
// it for docs/case_file.md (text: a value; allowed: what any value of the type may be).
#include <toml++/toml.h>

#include <fmt/format.h>
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sdpd/config/case_config.hpp"
#include "sdpd/config/toml_read.hpp"

namespace sdpd::schema {

// A check of a value alone: `message` says what is allowed, `doc` is its short form for the docs.
template <class T>
struct Check {
  bool (*ok)(const T&);
  std::string message, doc;
};
Check<Real> positive(std::string why = "");
Check<Real> nonNegative(std::string why = "");

struct Number {
  using Value = Real;
  Real read(const At& at, const CaseConfig&) const { return readReal(at); }
  void put(toml::table& t, std::string_view k, Real v, const CaseConfig&) const { t.insert(k, v); }
  std::string text(Real v) const { return fmt::format("`{}`", v); }
  std::string allowed() const { return "any number"; }
};

template <class I>
struct Integer {
  using Value = I;
  long lo, hi;
  I read(const At& at, const CaseConfig&) const { return static_cast<I>(readInteger(at, lo, hi)); }
  void put(toml::table& t, std::string_view k, I v, const CaseConfig&) const { t.insert(k, static_cast<int64_t>(v)); }
  std::string text(I v) const { return fmt::format("`{}`", v); }
  std::string allowed() const {
    return hi >= (1L << 50) ? fmt::format("integer >= {}", lo) : fmt::format("integer, {} to {}", lo, hi);
  }
};
constexpr long kMaxSteps = 1L << 50;  // the bound of step counts and intervals

struct Boolean {
  using Value = bool;
  bool read(const At& at, const CaseConfig&) const { return readBool(at); }
  void put(toml::table& t, std::string_view k, bool v, const CaseConfig&) const { t.insert(k, v); }
  std::string text(bool v) const { return v ? "`true`" : "`false`"; }
  std::string allowed() const { return "`true`, `false`"; }
};

std::string quotedList(const std::vector<std::string>& names);  // `"a"`, `"b"`

// One of the names of enum E; `among` narrows them for the case read so far (null: all).
template <class E>
struct Choice {
  using Value = E;
  std::vector<E> (*among)(const CaseConfig&) = nullptr;
  E read(const At& at, const CaseConfig& c) const {
    std::vector<std::string> names;
    for (E e : among ? among(c) : values()) names.emplace_back(nameOf(e));
    return *enumFromName<E>(readName(at, names));
  }
  void put(toml::table& t, std::string_view k, E v, const CaseConfig&) const { t.insert(k, std::string(nameOf(v))); }
  std::string text(E v) const { return fmt::format("`\"{}\"`", nameOf(v)); }
  std::string allowed() const { return quotedList(enumNames<E>()); }
  static std::vector<E> values() {
    std::vector<E> v;
    for (const auto& entry : EnumNames<E>::values) v.push_back(entry.first);
    return v;
  }
};

// "x", "y" and in 3D "z", as the axis index.
struct Axis {
  using Value = int;
  int read(const At& at, const CaseConfig& c) const;
  void put(toml::table& t, std::string_view k, int v, const CaseConfig&) const;
  std::string text(int v) const;
  std::string allowed() const { return "an axis"; }
};

// "low" (false) or "high" (true).
struct Side {
  using Value = bool;
  bool read(const At& at, const CaseConfig&) const { return readName(at, {"low", "high"}) == "high"; }
  void put(toml::table& t, std::string_view k, bool high, const CaseConfig&) const {
    t.insert(k, high ? "high" : "low");
  }
  std::string text(bool high) const { return high ? "`\"high\"`" : "`\"low\"`"; }
  std::string allowed() const { return "`\"low\"`, `\"high\"`"; }
};

// D numbers, each optionally checked (named key[a] in a message).
struct Vector {
  using Value = Vec3;
  std::optional<Check<Real>> each;
  Vec3 read(const At& at, const CaseConfig& c) const;
  void put(toml::table& t, std::string_view k, const Vec3& v, const CaseConfig& c) const;
  std::string text(const Vec3& v) const;
  std::string allowed() const { return each ? "D numbers " + each->doc : "D numbers"; }
};

// A symmetric tensor: [xx, yy, zz, xy, xz, yz] in 3D, [xx, yy, xy] in 2D (zz = 1, xz = yz = 0: the z axis
// of a conformation tensor in 2D); held as xx, yy, zz, xy, xz, yz.
struct SymmetricTensor {
  using Value = std::array<Real, 6>;
  Value read(const At& at, const CaseConfig& c) const;
  void put(toml::table& t, std::string_view k, const Value& v, const CaseConfig& c) const;
  std::string text(const Value& v) const;
  std::string allowed() const { return "[xx, yy, zz, xy, xz, yz] (3D) or [xx, yy, xy] (2D)"; }
};

struct Flags {
  using Value = std::array<bool, 3>;
  Value read(const At& at, const CaseConfig& c) const;
  void put(toml::table& t, std::string_view k, const Value& v, const CaseConfig& c) const;
  std::string text(const Value& v) const;
  std::string allowed() const { return "D booleans"; }
};

// A name of one's own: lower-case letters, digits and '_', starting with a letter, not one of `taken`.
struct OwnName {
  using Value = std::string;
  std::vector<std::string> taken;
  Value read(const At& at, const CaseConfig&) const;
  void put(toml::table& t, std::string_view k, const Value& v, const CaseConfig&) const { t.insert(k, v); }
  std::string text(const Value& v) const { return fmt::format("`\"{}\"`", v); }
  std::string allowed() const;
};

// The path of an existing file, relative to the case file's folder or absolute; held absolute (so that
// resolved.toml, written elsewhere, names the same file).
struct FilePath {
  using Value = std::string;
  Value read(const At& at, const CaseConfig& c) const;
  void put(toml::table& t, std::string_view k, const Value& v, const CaseConfig&) const { t.insert(k, v); }
  std::string text(const Value& v) const { return fmt::format("`\"{}\"`", v); }
  std::string allowed() const { return "the path of a file (relative to the case file's folder)"; }
};

// Distinct names from a list.
struct Names {
  using Value = std::vector<std::string>;
  const std::vector<std::string>& (*list)();
  Value read(const At& at, const CaseConfig&) const { return readNames(at, list()); }
  void put(toml::table& t, std::string_view k, const Value& v, const CaseConfig&) const;
  std::string text(const Value& v) const;
  std::string allowed() const { return "distinct names from that list"; }
};

// time.dt: a number > 0, or "auto" (empty) with SDPD.
struct TimeStep {
  using Value = std::optional<Real>;
  Real dpdDefault;
  Value read(const At& at, const CaseConfig& c) const;
  void put(toml::table& t, std::string_view k, const Value& v, const CaseConfig&) const;
  std::string text(const Value& v) const { return v ? fmt::format("`{}`", *v) : "`\"auto\"`"; }
  std::string allowed() const { return "a number > 0, or `\"auto\"` (SDPD only)"; }
};

// A time window [from, to], 0 <= from < to; absent by default.
struct Window {
  using Value = std::optional<std::array<Real, 2>>;
  Value read(const At& at, const CaseConfig&) const;
  void put(toml::table& t, std::string_view k, const Value& v, const CaseConfig&) const;
  std::string text(const Value&) const { return "absent"; }
  std::string allowed() const { return "two times, 0 <= from < to"; }
};

// Two particle type names, as TypeIds (registry::particleTypes(c) of the case read so far) in increasing order.
struct TypePair {
  using Value = std::array<int, 2>;
  Value read(const At& at, const CaseConfig&) const;
  void put(toml::table& t, std::string_view k, const Value& v, const CaseConfig&) const;
  std::string text(const Value& v) const;
  std::string allowed() const;
  static std::string expected(const CaseConfig& c);
};

// Distinct particle type names of the case read so far, as TypeIds.
struct TypeList {
  using Value = std::vector<int>;
  Value read(const At& at, const CaseConfig& c) const;
  void put(toml::table& t, std::string_view k, const Value& v, const CaseConfig& c) const;
  std::string text(const Value& v) const;
  std::string allowed() const;
};

// Distinct pairs of particle type names, [["fluid", "fluid"], ...], each as a TypePair.
struct TypePairs {
  using Value = std::vector<std::array<int, 2>>;
  Value read(const At& at, const CaseConfig& c) const;
  void put(toml::table& t, std::string_view k, const Value& v, const CaseConfig& c) const;
  std::string text(const Value& v) const;
  std::string allowed() const { return "a non-empty array of distinct type pairs, each " + TypePair().allowed(); }
};

// A boolean that may be left to the run (-1): 1 true, 0 false; written only when given.
struct Tristate {
  using Value = int;
  int read(const At& at, const CaseConfig&) const { return readBool(at) ? 1 : 0; }
  void put(toml::table& t, std::string_view k, int v, const CaseConfig&) const {
    if (v >= 0) t.insert(k, v == 1);
  }
  std::string text(int v) const { return v < 0 ? "absent" : v == 1 ? "`true`" : "`false`"; }
  std::string allowed() const { return "`true`, `false`"; }
};

}  // namespace sdpd::schema

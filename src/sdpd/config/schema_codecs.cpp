#include "sdpd/config/schema_codecs.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "sdpd/config/registry.hpp"

namespace sdpd::schema {

Check<Real> positive(std::string why) {
  return {[](const Real& x) { return x > 0; }, why.empty() ? "must be > 0" : "must be > 0 " + why, "> 0"};
}
Check<Real> nonNegative(std::string why) {
  return {[](const Real& x) { return x >= 0; }, why.empty() ? "must be >= 0" : "must be >= 0 " + why, ">= 0"};
}

std::string quotedList(const std::vector<std::string>& names) {
  std::vector<std::string> q;
  for (const auto& n : names) q.push_back(fmt::format("`\"{}\"`", n));
  return fmt::format("{}", fmt::join(q, ", "));
}

int Axis::read(const At& at, const CaseConfig& c) const {
  const std::vector<std::string> names =
      c.dim == 3 ? std::vector<std::string>{"x", "y", "z"} : std::vector<std::string>{"x", "y"};
  return readName(at, names)[0] - 'x';
}
void Axis::put(toml::table& t, std::string_view k, int v, const CaseConfig&) const {
  t.insert(k, std::string(1, "xyz"[v]));
}
std::string Axis::text(int v) const { return fmt::format("`\"{}\"`", "xyz"[v]); }

Vec3 Vector::read(const At& at, const CaseConfig& c) const {
  readArray(at, c.dim, "numbers");
  Vec3 out;
  for (int a = 0; a < c.dim; ++a) {
    const At e = at.element(static_cast<std::size_t>(a));
    out[a] = readReal(e);
    if (each && !each->ok(out[a])) e.fail(each->message);
  }
  return out;
}
void Vector::put(toml::table& t, std::string_view k, const Vec3& v, const CaseConfig& c) const {
  toml::array a;
  for (int d = 0; d < c.dim; ++d) a.push_back(v[d]);
  t.insert(k, std::move(a));
}
std::string Vector::text(const Vec3& v) const {
  return v == Vec3{} ? "zeros" : fmt::format("`[{}, {}, {}]`", v.x, v.y, v.z);
}

// The components of a symmetric tensor that a case of dimension dim lists, as indices of xx, yy, zz, xy, xz, yz.
static std::vector<std::size_t> listedComponents(int dim) {
  return dim == 3 ? std::vector<std::size_t>{0, 1, 2, 3, 4, 5} : std::vector<std::size_t>{0, 1, 3};
}
SymmetricTensor::Value SymmetricTensor::read(const At& at, const CaseConfig& c) const {
  const std::vector<std::size_t> listed = listedComponents(c.dim);
  readArray(at, static_cast<int>(listed.size()), "numbers");
  Value out{1, 1, 1, 0, 0, 0};
  for (std::size_t k = 0; k < listed.size(); ++k) out[listed[k]] = readReal(at.element(k));
  return out;
}
void SymmetricTensor::put(toml::table& t, std::string_view k, const Value& v, const CaseConfig& c) const {
  toml::array a;
  for (std::size_t q : listedComponents(c.dim)) a.push_back(v[q]);
  t.insert(k, std::move(a));
}
std::string SymmetricTensor::text(const Value& v) const {
  return v == Value{1, 1, 1, 0, 0, 0} ? "the identity"
                                      : fmt::format("`[{}, {}, {}, {}, {}, {}]`", v[0], v[1], v[2], v[3], v[4], v[5]);
}

Flags::Value Flags::read(const At& at, const CaseConfig& c) const {
  readArray(at, c.dim, "booleans");
  Value out{false, false, false};
  for (int a = 0; a < c.dim; ++a) out[a] = readBool(at.element(static_cast<std::size_t>(a)));
  return out;
}
void Flags::put(toml::table& t, std::string_view k, const Value& v, const CaseConfig& c) const {
  toml::array a;
  for (int d = 0; d < c.dim; ++d) a.push_back(v[d]);
  t.insert(k, std::move(a));
}
std::string Flags::text(const Value& v) const { return fmt::format("`[{}, {}, {}]`", v[0], v[1], v[2]); }

void Names::put(toml::table& t, std::string_view k, const Value& v, const CaseConfig&) const {
  toml::array a;
  for (const auto& n : v) a.push_back(n);
  t.insert(k, std::move(a));
}
std::string Names::text(const Value& v) const {
  std::vector<std::string> q;
  for (const auto& n : v) q.push_back(fmt::format("\"{}\"", n));
  return fmt::format("`[{}]`", fmt::join(q, ", "));
}

TimeStep::Value TimeStep::read(const At& at, const CaseConfig& c) const {
  const std::string allowed =
      c.model == Model::Sdpd
          ? std::string("expected a number > 0 or \"auto\"")
          : fmt::format("expected a number > 0 (\"auto\" is for model.type = \"sdpd\"; DPD's default is {})",
                        dpdDefault);
  if (auto s = at.node.value_exact<std::string>()) {
    if (*s != "auto" || c.model != Model::Sdpd) at.fail(allowed);
    return std::nullopt;
  }
  const Real dt = readReal(at);
  if (!(dt > 0)) at.fail(allowed);
  return dt;
}
void TimeStep::put(toml::table& t, std::string_view k, const Value& v, const CaseConfig&) const {
  if (v)
    t.insert(k, *v);
  else
    t.insert(k, "auto");
}

Window::Value Window::read(const At& at, const CaseConfig&) const {
  const toml::array* arr = at.node.as_array();
  if (!arr || arr->size() != 2) at.fail("expected an array of two times [from, to]");
  const Real from = readReal(at.element(0)), to = readReal(at.element(1));
  if (!(from >= 0)) at.element(0).fail("must be >= 0");
  if (!(to > from)) at.element(1).fail(fmt::format("must be > {}[0]", at.path.substr(at.path.rfind('.') + 1)));
  return std::array<Real, 2>{from, to};
}
void Window::put(toml::table& t, std::string_view k, const Value& v, const CaseConfig&) const {
  if (v) t.insert(k, toml::array{(*v)[0], (*v)[1]});
}

OwnName::Value OwnName::read(const At& at, const CaseConfig&) const {
  const auto s = at.node.value_exact<std::string>();
  if (!s) at.fail("expected a string: " + allowed());
  const bool word = !s->empty() && std::islower(static_cast<unsigned char>((*s)[0])) &&
                    std::all_of(s->begin(), s->end(), [](char ch) {
                      return std::islower(static_cast<unsigned char>(ch)) || std::isdigit(static_cast<unsigned char>(ch)) || ch == '_';
                    });
  if (!word || std::find(taken.begin(), taken.end(), *s) != taken.end()) at.fail(allowed());
  return *s;
}
std::string OwnName::allowed() const {
  return fmt::format("a name of lower-case letters, digits and '_', starting with a letter, other than {}",
                     quotedList(taken));
}

FilePath::Value FilePath::read(const At& at, const CaseConfig& c) const {
  namespace fs = std::filesystem;
  const auto s = at.node.value_exact<std::string>();
  if (!s || s->empty()) at.fail("expected a string: " + allowed());
  const fs::path given(*s);
  const fs::path p = given.is_absolute() ? given : fs::path(c.sourceFile).parent_path() / given;
  if (!fs::is_regular_file(p)) at.fail(fmt::format("an existing file; '{}' is not one", p.string()));
  return fs::absolute(p).lexically_normal().string();
}

namespace {
// The names of the particle types of the case read so far; without a case, those of every case.
std::vector<std::string> typeNames(const CaseConfig& c) { return registry::particleTypeNames(c); }
std::vector<std::string> typeNames() { return typeNames(CaseConfig{}); }
std::string typeList(const std::vector<std::string>& names) {
  return fmt::format("{} (and the bead types of [[polymers]])", fmt::join(names, ", "));
}
}  // namespace

std::string TypePair::expected(const CaseConfig& c) {
  return fmt::format("an array of two particle types, each one of: {}", fmt::join(typeNames(c), ", "));
}
TypePair::Value TypePair::read(const At& at, const CaseConfig& c) const {
  const std::vector<std::string> names = typeNames(c);
  const toml::array* types = at.node.as_array();
  if (!types || types->size() != 2) at.fail(expected(c));
  Value out{};
  for (std::size_t e = 0; e < 2; ++e) {
    const auto name = types->get(e)->value_exact<std::string>();
    const auto it = name ? std::find(names.begin(), names.end(), *name) : names.end();
    if (it == names.end()) at.fail(expected(c));
    out[e] = static_cast<int>(it - names.begin());
  }
  std::sort(out.begin(), out.end());
  return out;
}
void TypePair::put(toml::table& t, std::string_view k, const Value& v, const CaseConfig& c) const {
  const std::vector<std::string> names = typeNames(c);
  t.insert(k, toml::array{names[v[0]], names[v[1]]});
}
std::string TypePair::text(const Value& v) const {
  const std::vector<std::string> names = typeNames();
  return fmt::format("`[\"{}\", \"{}\"]`", names[v[0]], names[v[1]]);
}
std::string TypePair::allowed() const { return "two of " + typeList(typeNames()); }

TypeList::Value TypeList::read(const At& at, const CaseConfig& c) const {
  const std::vector<std::string> names = typeNames(c);
  Value out;
  for (const std::string& n : readNames(at, names))
    out.push_back(static_cast<int>(std::find(names.begin(), names.end(), n) - names.begin()));
  return out;
}
void TypeList::put(toml::table& t, std::string_view k, const Value& v, const CaseConfig& c) const {
  const std::vector<std::string> names = typeNames(c);
  toml::array a;
  for (int type : v) a.push_back(names[static_cast<std::size_t>(type)]);
  t.insert(k, std::move(a));
}
std::string TypeList::text(const Value& v) const {
  const std::vector<std::string> names = typeNames();
  std::vector<std::string> q;
  for (int type : v) q.push_back(fmt::format("\"{}\"", names[static_cast<std::size_t>(type)]));
  return fmt::format("`[{}]`", fmt::join(q, ", "));
}
std::string TypeList::allowed() const { return "distinct particle types: " + typeList(typeNames()); }

TypePairs::Value TypePairs::read(const At& at, const CaseConfig& c) const {
  const toml::array* list = at.node.as_array();
  if (!list || list->empty() || !list->get(0)->is_array())
    at.fail(fmt::format(R"(a non-empty array of type pairs such as [["fluid", "fluid"]], each of two of: {})",
                        fmt::join(typeNames(c), ", ")));
  Value out;
  for (std::size_t e = 0; e < list->size(); ++e) {
    const At element = at.element(e);
    const TypePair::Value pair = TypePair().read(element, c);
    if (std::find(out.begin(), out.end(), pair) != out.end()) element.fail("a type pair listed once");
    out.push_back(pair);
  }
  return out;
}
void TypePairs::put(toml::table& t, std::string_view k, const Value& v, const CaseConfig& c) const {
  const std::vector<std::string> names = typeNames(c);
  toml::array list;
  for (const auto& pair : v) list.push_back(toml::array{names[pair[0]], names[pair[1]]});
  t.insert(k, std::move(list));
}
std::string TypePairs::text(const Value& v) const {
  const std::vector<std::string> names = typeNames();
  std::vector<std::string> pairs;
  for (const auto& pair : v) pairs.push_back(fmt::format("[\"{}\", \"{}\"]", names[pair[0]], names[pair[1]]));
  return fmt::format("`[{}]`", fmt::join(pairs, ", "));
}

}  // namespace sdpd::schema

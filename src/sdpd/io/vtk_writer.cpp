#include "sdpd/io/vtk_writer.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <regex>
#include <unordered_map>

#include "sdpd/io/atomic_file.hpp"
#include "sdpd/particles/particle_store.hpp"
#include "sdpd/particles/structure_fields.hpp"
#include "sdpd/polymers/bond_topology.hpp"
#include "sdpd/viscoelastic/conformation_parts.hpp"

namespace sdpd {

namespace {

template <class Get>
void appendArray(std::string& out, const char* type, const char* name, int comps, std::size_t n, Get get) {
  out += fmt::format("        <DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"ascii\">\n", type,
                     name, comps);
  for (std::size_t i = 0; i < n; ++i) {
    out += "          ";
    for (int c = 0; c < comps; ++c) out += fmt::format("{} ", get(i, c));
    out += '\n';
  }
  out += "        </DataArray>\n";
}

// The bonds drawn as lines, as pairs of local indices: each bond once (from the bead before it: slot 1
// holds the bead after), where both beads are local here and have the same image counts (a bond that
// crosses a periodic face would be drawn across the box; a bond to another rank's piece is left out).
std::vector<std::array<std::size_t, 2>> bondLines(const ParticleStore& p) {
  std::vector<std::array<std::size_t, 2>> lines;
  const auto* partner = p.field<std::int64_t>(kBondPartnerField);
  if (!partner) return lines;
  std::unordered_map<std::uint64_t, std::size_t> local;
  for (std::size_t i = 0; i < p.nLocal(); ++i)
    if ((*partner)[kBondSlots * i] >= 0 || (*partner)[kBondSlots * i + 1] >= 0) local.emplace(p.id[i], i);
  for (std::size_t i = 0; i < p.nLocal(); ++i) {
    const std::int64_t next = (*partner)[kBondSlots * i + 1];
    if (next < 0) continue;
    const auto j = local.find(static_cast<std::uint64_t>(next));
    if (j == local.end()) continue;
    if (std::equal(p.image.begin() + 3 * i, p.image.begin() + 3 * i + 3, p.image.begin() + 3 * j->second))
      lines.push_back({i, j->second});
  }
  return lines;
}

}  // namespace

// A point array of a snapshot: name, VTK type, components and how component c of point i is written.
struct PointArray {
  const char* name;
  const char* type;
  int comps;
  std::function<void(std::string&, std::size_t, int)> put;
};

template <class Get>
PointArray pointArray(const char* name, const char* type, int comps, Get get) {
  return {name, type, comps, [get](std::string& out, std::size_t i, int c) { fmt::format_to(std::back_inserter(out), "{} ", get(i, c)); }};
}

// ParaView reads a 6-component array as a symmetric tensor in the order xx, yy, zz, xy, yz, xz.
constexpr int kParaViewSymmetric[6] = {0, 1, 2, 3, 5, 4};

// The point arrays of p: velocity, density, pressure, type and id, then those of its named fields: the
// molecule of each bead of a chain, the conformation tensor of a viscoelastic fluid.
std::vector<PointArray> pointArrays(const ParticleStore& p) {
  std::vector<PointArray> a = {
      pointArray("velocity", "Float64", 3, [&p](std::size_t i, int c) { return p.v[c][i]; }),
      pointArray("density", "Float64", 1, [&p](std::size_t i, int) { return p.density(i); }),
      pointArray("pressure", "Float64", 1, [&p](std::size_t i, int) { return p.pressure[i]; }),
      pointArray("type", "Int32", 1, [&p](std::size_t i, int) { return static_cast<int>(p.type[i]); }),
      pointArray("id", "Int64", 1, [&p](std::size_t i, int) { return p.id[i]; }),
  };
  if (const auto* molecule = p.field<std::int64_t>(kMoleculeField))
    a.push_back(pointArray("molecule", "Int64", 1, [molecule](std::size_t i, int) { return (*molecule)[i]; }));
  if (const auto* c = p.field(kConformationField))
    a.push_back(pointArray("conformation", "Float64", 6,
                           [c](std::size_t i, int k) { return (*c)[6 * i + static_cast<std::size_t>(kParaViewSymmetric[k])]; }));
  return a;
}

std::string vtpText(const ParticleStore& p) {
  const std::size_t n = p.nLocal();
  const std::vector<std::array<std::size_t, 2>> lines = bondLines(p);
  std::string out =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
  out += fmt::format("  <PolyData>\n    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\" NumberOfLines=\"{}\">\n", n,
                     n, lines.size());
  out += "      <Points>\n";
  appendArray(out, "Float64", "position", 3, n, [&](std::size_t i, int c) { return p.r[c][i]; });
  out += "      </Points>\n      <PointData Scalars=\"density\" Vectors=\"velocity\">\n";
  for (const PointArray& a : pointArrays(p)) {
    out += fmt::format("        <DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"ascii\">\n",
                       a.type, a.name, a.comps);
    for (std::size_t i = 0; i < n; ++i) {
      out += "          ";
      for (int c = 0; c < a.comps; ++c) a.put(out, i, c);
      out += '\n';
    }
    out += "        </DataArray>\n";
  }
  out += "      </PointData>\n      <Verts>\n";
  appendArray(out, "Int64", "connectivity", 1, n, [](std::size_t i, int) { return i; });
  appendArray(out, "Int64", "offsets", 1, n, [](std::size_t i, int) { return i + 1; });
  out += "      </Verts>\n      <Lines>\n";
  appendArray(out, "Int64", "connectivity", 1, 2 * lines.size(),
              [&](std::size_t k, int) { return lines[k / 2][k % 2]; });
  appendArray(out, "Int64", "offsets", 1, lines.size(), [](std::size_t k, int) { return 2 * (k + 1); });
  out += "      </Lines>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
  return out;
}

std::string pvtpText(const std::string& piecePrefix, int ranks, const ParticleStore& p) {
  std::string out =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"PPolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <PPolyData GhostLevel=\"0\">\n"
      "    <PPoints>\n      <PDataArray type=\"Float64\" Name=\"position\" NumberOfComponents=\"3\"/>\n"
      "    </PPoints>\n    <PPointData Scalars=\"density\" Vectors=\"velocity\">\n";
  for (const PointArray& a : pointArrays(p))
    out += fmt::format("      <PDataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\"/>\n", a.type, a.name,
                       a.comps);
  out += "    </PPointData>\n";
  for (int r = 0; r < ranks; ++r) out += fmt::format("    <Piece Source=\"{}_r{}.vtp\"/>\n", piecePrefix, r);
  out += "  </PPolyData>\n</VTKFile>\n";
  return out;
}

VtkSeriesWriter::VtkSeriesWriter(std::string dir, std::string name, Communicator comm)
    : dir_(std::move(dir)), name_(std::move(name)), comm_(comm) {
  const std::string snapshots = (std::filesystem::path(dir_) / "snapshots").string();
  if (comm_.isRoot()) createDirectories(snapshots, snapshots, "the snapshot directory");
  comm_.barrier();
}

void VtkSeriesWriter::write(const ParticleStore& p, long step, double time) {
  const std::filesystem::path dir(dir_);
  const std::string stem = fmt::format("{}_{:09d}", name_, step);
  std::string file = fmt::format("snapshots/{}.vtp", stem);
  if (comm_.size() > 1) {
    writeFileAtomically((dir / fmt::format("snapshots/{}_r{}.vtp", stem, comm_.rank())).string(), vtpText(p));
    comm_.barrier();  // every piece is in place before the root lists it
    file = fmt::format("snapshots/{}.pvtp", stem);
    if (comm_.isRoot())
      writeFileAtomically((dir / file).string(),
                          pvtpText(stem, comm_.size(), p));
  } else {
    writeFileAtomically((dir / file).string(), vtpText(p));
  }
  if (!comm_.isRoot()) return;
  entries_.emplace_back(time, file);
  writeCollection();
}

std::string VtkSeriesWriter::pvdPath() const { return (std::filesystem::path(dir_) / (name_ + ".pvd")).string(); }

void VtkSeriesWriter::writeCollection() const {
  std::string pvd = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
  for (const auto& [t, f] : entries_)
    pvd += fmt::format("    <DataSet timestep=\"{:.10g}\" group=\"\" part=\"0\" file=\"{}\"/>\n", t, f);
  pvd += "  </Collection>\n</VTKFile>\n";
  writeFileAtomically(pvdPath(), pvd);
}

void VtkSeriesWriter::resume(long step) {
  if (!comm_.isRoot()) return;  // the root writes the collection
  entries_.clear();
  std::ifstream in(pvdPath());
  // The lines this writer writes: <DataSet timestep="T" group="" part="0" file="snapshots/NAME_STEP.vtp"/>
  // (.pvtp with several ranks)
  const std::regex entry(
      fmt::format(R"re(<DataSet timestep="([^"]+)" .*file="(snapshots/{}_([0-9]+)\.p?vtp)"/>)re", name_));
  std::smatch m;
  for (std::string line; std::getline(in, line);)
    if (std::regex_search(line, m, entry) && std::stol(m[3].str()) <= step)
      entries_.emplace_back(std::stod(m[1].str()), m[2].str());
  writeCollection();
}

}  // namespace sdpd

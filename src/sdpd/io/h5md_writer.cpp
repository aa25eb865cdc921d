#include "sdpd/io/h5md_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <numeric>

#include "sdpd/core/error.hpp"
#include "sdpd/core/version.hpp"
#include "sdpd/domain/box.hpp"
#include "sdpd/io/atomic_file.hpp"
#include "sdpd/io/fnv1a64.hpp"
#include "sdpd/io/hdf5_file.hpp"
#include "sdpd/particles/particle_store.hpp"
#include "sdpd/particles/structure_fields.hpp"
#include "sdpd/polymers/bond_topology.hpp"
#include "sdpd/viscoelastic/conformation_parts.hpp"

namespace sdpd {
namespace {

enum class Storage { Series, FixedReal, FixedInt };

// One trajectory field: its case-file name, its H5MD element and how it is stored.
struct FieldDef {
  const char* name;
  const char* element;
  Storage storage;
  int components;  // 0: D (a vector)
  Real (*value)(const ParticleStore& p, std::size_t i, int c);
};

const FieldDef kFields[] = {
    {"position", "position", Storage::Series, 0,
     [](const ParticleStore& p, std::size_t i, int c) { return p.r[c][i]; }},
    {"velocity", "velocity", Storage::Series, 0,
     [](const ParticleStore& p, std::size_t i, int c) { return p.v[c][i]; }},
    {"force", "force", Storage::Series, 0, [](const ParticleStore& p, std::size_t i, int c) { return p.f[c][i]; }},
    {"density", "density", Storage::Series, 1,
     [](const ParticleStore& p, std::size_t i, int) { return p.density(i); }},
    {"pressure", "pressure", Storage::Series, 1,
     [](const ParticleStore& p, std::size_t i, int) { return p.pressure[i]; }},
    {"mass", "mass", Storage::FixedReal, 1, [](const ParticleStore& p, std::size_t i, int) { return p.mass[i]; }},
    {"id", "id", Storage::FixedInt, 1, nullptr},
    {"type", "species", Storage::FixedInt, 1, nullptr},
    // [viscoelastic]: c as xx, yy, zz, xy, xz, yz (also in 2D)
    {"conformation", "conformation", Storage::Series, 6,
     [](const ParticleStore& p, std::size_t i, int c) { return (*p.field(kConformationField))[6 * i + static_cast<std::size_t>(c)]; }},
};

const FieldDef& fieldDef(const std::string& name) {
  for (const FieldDef& f : kFields)
    if (name == f.name) return f;
  throw std::invalid_argument("unknown trajectory field " + name);
}

const std::string kGroup = "particles/all";
// One FNV-1a checksum per frame (addToChecksum), verified when a restart continues the file.
const std::string kFrameChecksums = "parameters/sdpd/frame_checksum";

// The local particles in order of increasing global id.
std::vector<std::size_t> idOrder(const ParticleStore& p) {
  std::vector<std::size_t> order(p.nLocal());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&p](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
  return order;
}

// The rows of the particles in `order`: their global ids, which must be 0 .. n-1.
std::vector<hsize_t> rowsOf(const ParticleStore& p, const std::vector<std::size_t>& order, std::size_t n) {
  std::vector<hsize_t> rows(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    rows[k] = p.id[order[k]];
    if (rows[k] >= n) throw std::logic_error("H5mdWriter: the particle ids are not 0 .. N-1");
  }
  return rows;
}

// S of a series: idRowHashSum of its values (comps per particle) with the particles' ids.
std::uint64_t particleSum(std::span<const hsize_t> ids, std::span<const Real> values, int comps) {
  const std::span bytes(reinterpret_cast<const unsigned char*>(values.data()), values.size_bytes());
  return idRowHashSum(ids, bytes, static_cast<std::size_t>(comps) * sizeof(Real));
}

// The values of field f for the particles in `order`, components of a particle together.
std::vector<Real> gather(const FieldDef& f, const ParticleStore& p, const std::vector<std::size_t>& order, int comps) {
  std::vector<Real> out(order.size() * static_cast<std::size_t>(comps));
  for (std::size_t k = 0; k < order.size(); ++k)
    for (int c = 0; c < comps; ++c)
      out[k * static_cast<std::size_t>(comps) + static_cast<std::size_t>(c)] = f.value(p, order[k], c);
  return out;
}

}  // namespace

const std::vector<std::string>& trajectoryFieldNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const FieldDef& f : kFields) v.emplace_back(f.name);
    return v;
  }();
  return names;
}

struct H5mdWriter::Impl {
  struct Series {
    const FieldDef* def;
    int comps;
    h5::Handle value, step, time;
  };

  std::string dir, name, h5Path, xmfPath;
  Communicator comm;
  h5::File file;
  int dim = 3;
  std::size_t n = 0;                  // of all ranks
  std::vector<const FieldDef*> defs;  // in case-file order
  std::vector<Series> series;
  h5::Handle checksums;       // kFrameChecksums
  std::vector<double> times;  // of the frames written

  // The checksum of a frame from the sums S of its series (added over the ranks).
  std::uint64_t frameChecksum(std::int64_t step, double time, const std::vector<std::uint64_t>& sums) const {
    Fnv1a64 h;
    for (std::size_t j = 0; j < series.size(); ++j)
      h.add(std::string_view(series[j].def->element))
          .add(static_cast<std::uint64_t>(step))
          .add(std::bit_cast<std::uint64_t>(time))
          .add(sums[j]);
    return h.value();
  }

  Impl(const std::string& d, const std::string& nm, const std::vector<std::string>& fields, const Box& box,
       const ParticleStore& p, const Communicator& c)
      : dir(d), name(nm), comm(c), dim(box.dim), n(static_cast<std::size_t>(c.sum(static_cast<long>(p.nLocal())))) {
    h5Path = (std::filesystem::path(dir) / (name + ".h5")).string();
    xmfPath = (std::filesystem::path(dir) / (name + ".xmf")).string();
    for (const auto& f : fields) defs.push_back(&fieldDef(f));
  }
  int components(const FieldDef& f) const { return f.components == 0 ? dim : f.components; }
  // Whether its values have a component axis ([frames][N][components]).
  static bool multi(const FieldDef& f) { return f.components != 1; }
  // Its XDMF attribute type: the conformation tensor's order (xx, yy, zz, xy, xz, yz) is not XDMF's
  // Tensor6 (xx, xy, xz, yy, yz, zz), so it goes as a plain 6-column Matrix.
  static const char* xdmfType(const FieldDef& f) { return f.components == 0 ? "Vector" : multi(f) ? "Matrix" : "Scalar"; }
  std::string path(const FieldDef& f) const { return kGroup + "/" + f.element; }

  void openSeries() {
    for (const FieldDef* f : defs) {
      if (f->storage != Storage::Series) continue;
      const std::string g = path(*f);
      series.push_back({f, components(*f), h5::openDataset(file.get(), g + "/value"),
                        h5::openDataset(file.get(), g + "/step"), h5::openDataset(file.get(), g + "/time")});
    }
    checksums = h5::openDataset(file.get(), kFrameChecksums);
  }

  void create(const Box& box, const ParticleStore& p, const std::string& caseToml) {
    createDirectories(dir, dir, "the trajectory's directory");
    // The HDF5 1.8 format: readable by every H5MD and XDMF reader.
    file = h5::File::create(h5Path, false, 0, comm);
    const hid_t root = file.get();
    {
      h5::Handle h5md = h5::createGroup(root, "h5md");
      const std::int32_t version[2] = {1, 1};
      h5::writeAttribute<std::int32_t>(h5md.get(), "version", std::span<const std::int32_t>(version));
      h5::Handle author = h5::createGroup(root, "h5md/author");
      const char* user = std::getenv("USER");
      h5::writeAttribute(author.get(), "name", std::string(user && *user ? user : "unknown"));
      h5::Handle creator = h5::createGroup(root, "h5md/creator");
      h5::writeAttribute(creator.get(), "name", std::string("sdpd"));
      h5::writeAttribute(creator.get(), "version", fmt::format("{} ({})", sdpdVersion(), sdpdGitHash()));
    }
    {
      h5::Handle b = h5::createGroup(root, kGroup + "/box");
      h5::writeAttribute<std::int32_t>(b.get(), "dimension", dim);
      std::vector<std::string> boundary;
      std::vector<Real> edges;
      for (int a = 0; a < dim; ++a) {
        boundary.emplace_back(box.periodic[a] ? "periodic" : "none");
        edges.push_back(box.length(a));
      }
      h5::writeAttribute(b.get(), "boundary", boundary);
      h5::writeDataset<Real>(b.get(), "edges", edges, {static_cast<hsize_t>(dim)}, comm.isRoot());
    }
    const std::vector<std::size_t> order = idOrder(p);
    const std::vector<hsize_t> rows = rowsOf(p, order, n);
    // A value chunk holds one frame of up to 2^16 particles.
    const hsize_t chunkParticles = std::max<hsize_t>(1, std::min<hsize_t>(n, hsize_t{1} << 16));
    for (const FieldDef* f : defs) {
      const std::string g = path(*f);
      if (f->storage == Storage::FixedReal) {
        const std::vector<Real> values = gather(*f, p, order, 1);
        h5::writeRows<Real>(h5::createDataset<Real>(root, g, {n}).get(), {}, rows, values);
      } else if (f->storage == Storage::FixedInt && std::string(f->name) == "id") {
        std::vector<std::int64_t> ids(order.size());
        for (std::size_t k = 0; k < order.size(); ++k) ids[k] = static_cast<std::int64_t>(p.id[order[k]]);
        h5::writeRows<std::int64_t>(h5::createDataset<std::int64_t>(root, g, {n}).get(), {}, rows, ids);
      } else if (f->storage == Storage::FixedInt) {
        std::vector<std::int32_t> species(order.size());
        for (std::size_t k = 0; k < order.size(); ++k) species[k] = static_cast<std::int32_t>(p.type[order[k]]);
        h5::writeRows<std::int32_t>(h5::createDataset<std::int32_t>(root, g, {n}).get(), {}, rows, species);
      } else {
        std::vector<hsize_t> item{n}, chunk{1, chunkParticles};
        if (multi(*f)) {
          item.push_back(static_cast<hsize_t>(components(*f)));
          chunk.push_back(static_cast<hsize_t>(components(*f)));
        }
        h5::createSeries<Real>(root, g + "/value", item, chunk);
        h5::createSeries<std::int64_t>(root, g + "/step", {}, {1024});
        h5::createSeries<Real>(root, g + "/time", {}, {1024});
      }
    }
    writeBonds(p);
    h5::writeStringDataset(root, "parameters/sdpd/resolved_toml", caseToml, comm.isRoot());
    h5::createSeries<std::uint64_t>(root, kFrameChecksums, {}, {1024});
    openSeries();
    file.flush();
    writeXdmf();
  }

  // connectivity/bonds (in a case with chains): each bond from the end with the lower id a. The chain
  // builder numbers the beads of a chain consecutively and the chains (molecules 0, 1, ...) one after
  // the other from the first bead id f, so the bond (a, a + 1) of molecule m is row a - f - m.
  void writeBonds(const ParticleStore& p) {
    const auto* molecule = p.field<std::int64_t>(kMoleculeField);
    const auto* partner = p.field<std::int64_t>(kBondPartnerField);
    if (!molecule || !partner) return;
    double first = -1;  // -(the smallest bead id of this rank), -1 without beads: max over the ranks
    std::vector<hsize_t> rows;
    std::vector<std::int64_t> pairs;
    for (const std::size_t i : idOrder(p))
      if ((*molecule)[i] >= 0) first = std::max(first, -static_cast<double>(p.id[i]));
    first = -comm.max(first);
    for (const std::size_t i : idOrder(p))
      for (int s = 0; s < kBondSlots; ++s) {
        const std::int64_t b = (*partner)[kBondSlots * i + static_cast<std::size_t>(s)];
        const auto a = static_cast<std::int64_t>(p.id[i]);
        if (b <= a) continue;
        rows.push_back(static_cast<hsize_t>(a - static_cast<std::int64_t>(first) - (*molecule)[i]));
        pairs.insert(pairs.end(), {a, b});
      }
    const auto bonds = static_cast<hsize_t>(comm.sum(static_cast<long>(rows.size())));
    h5::Handle d = h5::createDataset<std::int64_t>(file.get(), "connectivity/bonds", {bonds, 2});
    h5::writeRows<std::int64_t>(d.get(), {}, rows, pairs);
    h5::writeReferenceAttribute(d.get(), "particles_group", "/" + kGroup);
  }

  // Opens an existing trajectory and drops its frames after `step`.
  void resume(long step) {
    file = h5::File::open(h5Path, true, comm);
    const hid_t root = file.get();
    if (!h5::exists(root, "h5md") || !h5::exists(root, kGroup + "/position/value"))
      throw IoError(fmt::format("{}: not an H5MD trajectory of sdpd (no h5md or {}/position)", h5Path, kGroup));
    std::vector<std::string> present, wanted;  // in table order
    for (const FieldDef& f : kFields) {
      if (h5::exists(root, path(f))) present.emplace_back(f.name);
      if (std::find(defs.begin(), defs.end(), &f) != defs.end()) wanted.emplace_back(f.name);
    }
    const std::vector<hsize_t> shape = h5::shape(h5::openDataset(root, kGroup + "/position/value").get());
    if (present != wanted || shape.size() != 3 || shape[1] != n || shape[2] != static_cast<hsize_t>(dim))
      throw ConfigError(
          fmt::format("{} holds [{}] of {} particles in {}D; this run writes [{}] of {} particles in {}D "
                      "(output.trajectory_fields): "
                      "move the file away or run with another --out",
                      h5Path, fmt::join(present, ", "), shape.size() == 3 ? shape[1] : 0,
                      shape.size() == 3 ? shape[2] : 0, fmt::join(wanted, ", "), n, dim));
    if (!h5::exists(root, kFrameChecksums))
      throw IoError(fmt::format("{}: no frame checksums ({}; written by an older sdpd)", h5Path, kFrameChecksums));
    openSeries();
    std::vector<hsize_t> kept;
    for (Series& s : series) {
      const std::vector<std::int64_t> steps = h5::readDataset<std::int64_t>(s.step.get());
      if (h5::shape(s.value.get())[0] != steps.size() || h5::shape(s.time.get())[0] != steps.size())
        throw IoError(fmt::format("{}: {} has {} steps and {} values", h5Path, s.def->element, steps.size(),
                                  h5::shape(s.value.get())[0]));
      kept.push_back(static_cast<hsize_t>(std::upper_bound(steps.begin(), steps.end(), step) - steps.begin()));
    }
    if (std::adjacent_find(kept.begin(), kept.end(), std::not_equal_to<>()) != kept.end())
      throw IoError(fmt::format("{}: its fields have different numbers of frames up to step {}", h5Path, step));
    const hsize_t keep = kept.empty() ? 0 : kept.front();
    verifyFrames(keep);
    for (Series& s : series)
      for (const h5::Handle* d : {&s.value, &s.step, &s.time}) h5::resize(d->get(), keep);
    h5::resize(checksums.get(), keep);
    times = h5::readDataset<double>(h5::openDataset(root, kGroup + "/position/time").get());
    file.flush();
    writeXdmf();
  }

  // Checks frames [0, frames) against their checksums: a flipped byte is reported, not continued.
  // Each rank reads rank r's slice of the rows [n r / R, n (r + 1) / R), whose ids are the rows.
  void verifyFrames(hsize_t frames) const {
    const std::vector<std::uint64_t> stored = h5::readDataset<std::uint64_t>(checksums.get());
    if (stored.size() < frames)
      throw IoError(fmt::format("{}: {} frames and {} frame checksums", h5Path, frames, stored.size()));
    const auto rank = static_cast<hsize_t>(comm.rank()), ranks = static_cast<hsize_t>(comm.size());
    const hsize_t first = n * rank / ranks, rows = n * (rank + 1) / ranks - first;
    std::vector<hsize_t> ids(rows);
    std::iota(ids.begin(), ids.end(), first);
    std::vector<std::uint64_t> sums;  // frame after frame, series after series
    for (hsize_t k = 0; k < frames; ++k)
      for (const Series& s : series) {
        const auto c = static_cast<hsize_t>(s.comps);
        const std::vector<hsize_t> start =
            multi(*s.def) ? std::vector<hsize_t>{k, first, 0} : std::vector<hsize_t>{k, first};
        const std::vector<hsize_t> count =
            multi(*s.def) ? std::vector<hsize_t>{1, rows, c} : std::vector<hsize_t>{1, rows};
        sums.push_back(particleSum(ids, h5::readBlock<Real>(s.value.get(), start, count), s.comps));
      }
    comm.sumModulo(sums);
    std::vector<std::vector<std::int64_t>> steps;
    std::vector<std::vector<double>> stamps;
    for (const Series& s : series) {
      steps.push_back(h5::readDataset<std::int64_t>(s.step.get()));
      stamps.push_back(h5::readDataset<double>(s.time.get()));
    }
    for (hsize_t k = 0; k < frames; ++k) {
      const auto at = sums.begin() + static_cast<std::ptrdiff_t>(k * series.size());
      const std::vector<std::uint64_t> frame(at, at + static_cast<std::ptrdiff_t>(series.size()));
      if (frameChecksum(steps.front()[k], stamps.front()[k], frame) != stored[k])
        throw IoError(fmt::format("{}: frame {} (step {}) does not match its checksum: the file is corrupt", h5Path, k,
                                  steps.front()[k]));
    }
  }

  void write(const ParticleStore& p, long step, double time) {
    if (static_cast<std::size_t>(comm.sum(static_cast<long>(p.nLocal()))) != n)
      throw std::logic_error("H5mdWriter: the number of particles changed");
    const std::vector<std::size_t> order = idOrder(p);
    const std::vector<hsize_t> rows = rowsOf(p, order, n);
    const std::int64_t s64 = step;
    const hsize_t frame = times.size();
    std::vector<std::uint64_t> sums;
    for (Series& s : series) {
      const std::vector<Real> values = gather(*s.def, p, order, s.comps);
      h5::resize(s.value.get(), frame + 1);
      h5::writeRows<Real>(s.value.get(), {frame}, rows, values);
      h5::append<std::int64_t>(s.step.get(), std::span<const std::int64_t>(&s64, 1), comm.isRoot());
      h5::append<Real>(s.time.get(), std::span<const Real>(&time, 1), comm.isRoot());
      sums.push_back(particleSum(rows, values, s.comps));
    }
    comm.sumModulo(sums);
    const std::uint64_t value = frameChecksum(s64, time, sums);
    h5::append<std::uint64_t>(checksums.get(), std::span<const std::uint64_t>(&value, 1), comm.isRoot());
    file.flush();
    times.push_back(time);
    writeXdmf();
  }

  // A DataItem reading frame k of the dataset at `dataset` ([frames][N] or [frames][N][comps]).
  std::string slab(const std::string& dataset, std::size_t k, int comps, bool vector) const {
    const std::string h5 = name + ".h5";
    const std::size_t frames = times.size();
    if (vector)
      return fmt::format(
          "<DataItem ItemType=\"HyperSlab\" Dimensions=\"{n} {c}\" Type=\"HyperSlab\">"
          "<DataItem Dimensions=\"3 3\" Format=\"XML\">{k} 0 0 1 1 1 1 {n} {c}</DataItem>"
          "<DataItem Dimensions=\"{f} {n} {c}\" NumberType=\"Float\" Precision=\"8\" "
          "Format=\"HDF\">{file}:/{d}</DataItem>"
          "</DataItem>",
          fmt::arg("n", n), fmt::arg("c", comps), fmt::arg("k", k), fmt::arg("f", frames), fmt::arg("file", h5),
          fmt::arg("d", dataset));
    return fmt::format(
        "<DataItem ItemType=\"HyperSlab\" Dimensions=\"{n}\" Type=\"HyperSlab\">"
        "<DataItem Dimensions=\"3 2\" Format=\"XML\">{k} 0 1 1 1 {n}</DataItem>"
        "<DataItem Dimensions=\"{f} {n}\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">{file}:/{d}</DataItem>"
        "</DataItem>",
        fmt::arg("n", n), fmt::arg("k", k), fmt::arg("f", frames), fmt::arg("file", h5), fmt::arg("d", dataset));
  }

  // NAME.xmf: a temporal collection with one grid per frame (written by rank 0).
  void writeXdmf() const {
    if (!comm.isRoot()) return;
    std::string x =
        "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n<Xdmf Version=\"2.0\">\n <Domain>\n";
    x += fmt::format("  <Grid Name=\"{}\" GridType=\"Collection\" CollectionType=\"Temporal\">\n", name);
    for (std::size_t k = 0; k < times.size(); ++k) {
      x += fmt::format("   <Grid Name=\"frame{}\" GridType=\"Uniform\">\n    <Time Value=\"{:.17g}\"/>\n", k, times[k]);
      x +=
          fmt::format("    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{}\" NodesPerElement=\"1\"/>\n", n);
      for (const FieldDef* f : defs) {
        const std::string g = path(*f);
        if (std::string(f->name) == "position") {
          x += fmt::format("    <Geometry GeometryType=\"{}\">{}</Geometry>\n", dim == 3 ? "XYZ" : "XY",
                           slab(g + "/value", k, dim, true));
        } else if (f->storage == Storage::Series) {
          x += fmt::format("    <Attribute Name=\"{}\" AttributeType=\"{}\" Center=\"Node\">{}</Attribute>\n", f->name,
                           xdmfType(*f), slab(g + "/value", k, components(*f), multi(*f)));
        } else {
          const bool real = f->storage == Storage::FixedReal;
          const bool id = std::string(f->name) == "id";
          x += fmt::format(
              "    <Attribute Name=\"{}\" AttributeType=\"Scalar\" Center=\"Node\"><DataItem Dimensions=\"{}\" "
              "NumberType=\"{}\" Precision=\"{}\" Format=\"HDF\">{}.h5:/{}</DataItem></Attribute>\n",
              f->name, n, real ? "Float" : "Int", real || id ? 8 : 4, name, g);
        }
      }
      x += "   </Grid>\n";
    }
    x += "  </Grid>\n </Domain>\n</Xdmf>\n";
    writeFileAtomically(xmfPath, x);
  }
};

H5mdWriter::H5mdWriter(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
H5mdWriter::H5mdWriter(H5mdWriter&&) noexcept = default;
H5mdWriter& H5mdWriter::operator=(H5mdWriter&&) noexcept = default;
H5mdWriter::~H5mdWriter() = default;

H5mdWriter H5mdWriter::create(const std::string& dir, const std::string& name, const std::vector<std::string>& fields,
                              const Box& box, const ParticleStore& p, const std::string& caseToml,
                              const Communicator& comm) {
  auto impl = std::make_unique<Impl>(dir, name, fields, box, p, comm);
  impl->create(box, p, caseToml);
  return H5mdWriter(std::move(impl));
}

H5mdWriter H5mdWriter::resume(const std::string& dir, const std::string& name, const std::vector<std::string>& fields,
                              const Box& box, const ParticleStore& p, long step, const Communicator& comm) {
  auto impl = std::make_unique<Impl>(dir, name, fields, box, p, comm);
  impl->resume(step);
  return H5mdWriter(std::move(impl));
}

void H5mdWriter::write(const ParticleStore& p, long step, double time) { impl_->write(p, step, time); }
const std::string& H5mdWriter::path() const { return impl_->h5Path; }

}  // namespace sdpd

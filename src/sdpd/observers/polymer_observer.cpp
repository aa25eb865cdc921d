#include "sdpd/observers/polymer_observer.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "sdpd/analysis/chain_statistics.hpp"
#include "sdpd/config/case_reader.hpp"
#include "sdpd/engine/system.hpp"
#include "sdpd/io/atomic_file.hpp"
#include "sdpd/io/checkpoint.hpp"
#include "sdpd/observers/rank_reduction.hpp"
#include "sdpd/particles/structure_fields.hpp"

namespace sdpd {
namespace {

const char* kHeader = "step,time,polymer,rg2,re2,bond2\n";

// The unwrapped positions of every bead of the system, by bead index (global id - first bead id);
// collective.
std::vector<Vec3> gatherBeads(const System& s, std::uint64_t firstId, std::size_t beads) {
  std::vector<Vec3> r(beads);
  const ParticleStore& p = s.particles;
  const std::vector<std::int64_t>* molecule = p.field<std::int64_t>(kMoleculeField);
  for (std::size_t i = 0; i < p.nLocal(); ++i)
    if (molecule && (*molecule)[i] >= 0) r[p.id[i] - firstId] = unwrappedPosition(s.box, p, i);
  RankReduction().sum(r).reduce(s.comm);
  return r;
}

}  // namespace

PolymerObserver::PolymerObserver(const CaseConfig& c)
    : Observer({c.polymerOutput.every, c.polymerOutput.startStep, -1}), writeEvery_(c.polymerOutput.writeEvery) {
  const ParticleCount count = countParticles(c);
  firstBeadId_ = static_cast<std::uint64_t>(count.fluid + count.wall);
  std::size_t modes = 0;
  for (const PolymerConfig& pc : c.polymers) {
    entries_.push_back({pc.chains, pc.beads, beads_});
    beads_ += static_cast<std::size_t>(pc.chains * pc.beads);
    modes += static_cast<std::size_t>(pc.beads - 1);
  }
  modeSums_.assign(modes, 0);
  bondSums_.assign(entries_.size(), 0);
}

void PolymerObserver::open(const System& s, const RunContext& run) {
  if (!s.comm.isRoot()) return;
  const std::filesystem::path dir(run.outDir);
  modesPath_ = (dir / "polymer_modes.csv").string();
  const std::string path = (dir / "polymers.csv").string();
  log_.emplace(run.restored ? CsvLog::resume(path, kHeader, s.step) : CsvLog::create(path, kHeader));
}

void PolymerObserver::observe(const System& s) {
  const std::vector<Vec3> r = gatherBeads(s, firstBeadId_, beads_);
  std::size_t mode = 0;
  for (std::size_t e = 0; e < entries_.size(); ++e) {
    const Entry& en = entries_[e];
    ChainShape mean;
    for (long chain = 0; chain < en.chains; ++chain) {
      const std::span<const Vec3> beads(r.data() + en.first + static_cast<std::size_t>(chain * en.beads),
                                        static_cast<std::size_t>(en.beads));
      const ChainShape shape = chainShape(beads);
      mean.rg2 += shape.rg2;
      mean.re2 += shape.re2;
      mean.bond2 += shape.bond2;
      const std::vector<Vec3> x = rouseModes(beads);
      for (std::size_t p = 0; p < x.size(); ++p) modeSums_[mode + p] += dot(x[p], x[p]);
    }
    const auto chains = static_cast<Real>(en.chains);
    bondSums_[e] += mean.bond2 / chains;
    if (log_)
      log_->append(fmt::format("{},{:.10g},{},{:.10g},{:.10g},{:.10g}\n", s.step, s.time, e, mean.rg2 / chains,
                               mean.re2 / chains, mean.bond2 / chains));
    mode += static_cast<std::size_t>(en.beads - 1);
  }
  ++samples_;
  if (writeEvery_ > 0 && s.step % writeEvery_ == 0) writeModes(s);
}

void PolymerObserver::finish(const System& s) { writeModes(s); }

void PolymerObserver::writeModes(const System& s) const {
  if (!s.comm.isRoot() || samples_ == 0) return;
  std::string text = "polymer,beads,p,xp2,xp2_ideal\n";
  std::size_t mode = 0;
  for (std::size_t e = 0; e < entries_.size(); ++e) {
    const Entry& en = entries_[e];
    const Real bond2 = bondSums_[e] / static_cast<Real>(samples_);
    for (long p = 1; p < en.beads; ++p, ++mode)
      text += fmt::format("{},{},{},{:.10g},{:.10g}\n", e, en.beads, p,
                          modeSums_[mode] / static_cast<Real>(samples_ * en.chains),
                          idealRouseModeSquare(en.beads, p, bond2));
  }
  writeFileAtomically(modesPath_, text);
}

std::optional<CheckpointGroup> PolymerObserver::saveState(const System&) const {
  CheckpointGroup g("polymers");
  g.add("samples", static_cast<std::int64_t>(samples_));
  g.add("mode_sums", modeSums_, {modeSums_.size()});
  g.add("bond_sums", bondSums_, {bondSums_.size()});
  return g;
}

std::optional<std::string> PolymerObserver::restoreState(const Checkpoint& ck, const System&) {
  const std::optional<CheckpointGroup> g = ck.group("polymers");
  if (!g || !g->has("samples") || g->dims("mode_sums") != CheckpointGroup::Dims{modeSums_.size()} ||
      g->dims("bond_sums") != CheckpointGroup::Dims{bondSums_.size()})
    return std::string("the checkpoint has no polymer averages of these chains: polymer_modes.csv starts again");
  modeSums_ = g->reals("mode_sums", {modeSums_.size()});
  bondSums_ = g->reals("bond_sums", {bondSums_.size()});
  samples_ = static_cast<long>(g->int64("samples"));
  return std::nullopt;
}

}  // namespace sdpd

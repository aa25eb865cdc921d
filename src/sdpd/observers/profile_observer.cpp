#include "sdpd/observers/profile_observer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "sdpd/engine/system.hpp"
#include "sdpd/io/atomic_file.hpp"
#include "sdpd/io/checkpoint.hpp"
#include "sdpd/observers/global_measures.hpp"
#include "sdpd/observers/rank_reduction.hpp"

namespace sdpd {
namespace {

using Dims = CheckpointGroup::Dims;

// A bin's StressSums as 54 numbers: the kinetic sum, then the pair virial of each force part (9 each, in
// the order of ForcePart). Checkpoints written before the elastic part hold 45 (conservative, dissipative,
// random, bond), those written before the bond part 36 (conservative, dissipative, random): the parts they
// lack are zero.
constexpr unsigned long long kStressSums = 9 * (1 + kForceParts);
// The force parts of a checkpoint's stress sums of `width` numbers per bin, in their order.
std::vector<ForcePart> storedParts(unsigned long long width) {
  using enum ForcePart;
  if (width == 36) return {conservative, dissipative, random};
  if (width == 45) return {conservative, dissipative, random, bond};
  return {conservative, dissipative, random, elastic, bond};
}

std::vector<Real> flatten(const std::vector<Vec3>& v) {
  std::vector<Real> out;
  out.reserve(3 * v.size());
  for (const Vec3& x : v) out.insert(out.end(), {x.x, x.y, x.z});
  return out;
}

std::vector<Vec3> vectors(const std::vector<Real>& flat) {
  std::vector<Vec3> out(flat.size() / 3);
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = {flat[3 * k], flat[3 * k + 1], flat[3 * k + 2]};
  return out;
}

std::vector<Real> flatten(const std::vector<StressSums>& v) {
  std::vector<Real> out;
  out.reserve(v.size() * kStressSums);
  for (const StressSums& s : v) {
    out.insert(out.end(), s.kinetic.begin(), s.kinetic.end());
    for (const Tensor3& t : s.virial) out.insert(out.end(), t.begin(), t.end());
  }
  return out;
}

// The StressSums of `bins` bins of `width` numbers each.
std::vector<StressSums> stressSums(const std::vector<Real>& flat, std::size_t bins, std::size_t width) {
  const std::vector<ForcePart> parts = storedParts(width);
  std::vector<StressSums> out(bins);
  for (std::size_t k = 0; k < bins; ++k) {
    const Real* x = flat.data() + k * width;
    std::copy(x, x + 9, out[k].kinetic.begin());
    for (std::size_t s = 0; s < parts.size(); ++s)
      std::copy(x + 9 * (s + 1), x + 9 * (s + 2), out[k].virial[static_cast<std::size_t>(parts[s])].begin());
  }
  return out;
}

// The sums of checkpoint group g, if it holds a profile along `axis` in `bins` bins with the binned stress.
std::optional<Profile::Sums> sumsOf(const CheckpointGroup& g, int axis, int bins) {
  const auto nb = static_cast<unsigned long long>(bins);
  if (!g.has("samples") || g.int32("axis") != axis || g.dims("count") != Dims{nb}) return std::nullopt;
  Profile::Sums s;
  s.samples = static_cast<long>(g.int64("samples"));
  s.count = g.reals("count", {nb});
  s.mass = g.reals("mass", {nb});
  s.massDensity = g.reals("mass_density", {nb});
  s.mv = vectors(g.reals("mv", {nb, 3}));
  s.mv2 = vectors(g.reals("mv2", {nb, 3}));
  if (!g.has("stress")) return std::nullopt;  // written before the binned stress
  unsigned long long width = kStressSums;
  for (unsigned long long older : {36ULL, 45ULL})
    if (g.dims("stress") == Dims{nb, older}) width = older;
  s.stress = stressSums(g.reals("stress", {nb, width}), nb, width);
  return s;
}

}  // namespace

ProfileSampler::ProfileSampler(const CaseConfig& c)
    : Observer({c.profile.every, c.profile.startStep}, true),
      profile_(c.profile.axis, c.profile.bins, 0.0, c.box[c.profile.axis], fluidVolume(c) / c.profile.bins, c.dim) {}

void ProfileSampler::observe(const System& s) {
  if (!s.hasPairVirials) throw std::logic_error("ProfileSampler: a step without the pair virials");
  profile_.sample(s.particles, s.pairVirials, globalStreaming(s, globalThermoSums(s)));
}

Profile ProfileSampler::global(const System& s) const {
  Profile global = profile_;
  if (s.comm.size() == 1) return global;
  Profile::Sums sums = profile_.sums();
  RankReduction()
      .sum(sums.count)
      .sum(sums.mass)
      .sum(sums.massDensity)
      .sum(sums.mv)
      .sum(sums.mv2)
      .sum(sums.stress)
      .reduce(s.comm);
  global.restore(sums);
  return global;
}

std::optional<CheckpointGroup> ProfileSampler::saveState(const System& s) const {
  const Profile g = global(s);
  const Profile::Sums& sums = g.sums();
  const unsigned long long nb = sums.count.size();
  CheckpointGroup group("profile");
  group.add("axis", std::int32_t{g.axis()})
      .add("samples", std::int64_t{sums.samples})
      .add("count", sums.count, {nb})
      .add("mass", sums.mass, {nb})
      .add("mass_density", sums.massDensity, {nb})
      .add("mv", flatten(sums.mv), {nb, 3})
      .add("mv2", flatten(sums.mv2), {nb, 3})
      .add("stress", flatten(sums.stress), {nb, kStressSums});
  return group;
}

std::optional<std::string> ProfileSampler::restoreState(const Checkpoint& ck, const System& s) {
  const std::optional<CheckpointGroup> g = ck.group("profile");
  std::optional<Profile::Sums> sums = g ? sumsOf(*g, profile_.axis(), profile_.bins()) : std::nullopt;
  if (!sums)
    return fmt::format("{} has no profile along {} in {} bins (output.profile): the average starts again at step {}",
                       ck.path(), "xyz"[profile_.axis()], profile_.bins(), ck.header().step);
  // The root continues the sums; the others add theirs from zero (the empty sums of their profile, which
  // has sampled nothing yet: every field, the binned stress included).
  if (!s.comm.isRoot()) {
    const long samples = sums->samples;
    *sums = profile_.sums();
    sums->samples = samples;
  }
  profile_.restore(*sums);
  return std::nullopt;
}

ProfileWriter::ProfileWriter(const CaseConfig& c, const ProfileSampler& sampler)
    : Observer({c.profile.writeEvery}), sampler_(sampler) {}

void ProfileWriter::open(const System& /*s*/, const RunContext& run) {
  path_ = (std::filesystem::path(run.outDir) / "profile.csv").string();
}

void ProfileWriter::observe(const System& s) {
  const Profile global = sampler_.global(s);
  if (s.comm.isRoot()) writeFileAtomically(path_, global.csv());
}

}  // namespace sdpd

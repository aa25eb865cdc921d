#include "sdpd/observers/conformation_log.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <utility>

#include "sdpd/core/error.hpp"
#include "sdpd/core/tensor.hpp"
#include "sdpd/engine/system.hpp"
#include "sdpd/observers/rank_reduction.hpp"
#include "sdpd/viscoelastic/conformation.hpp"
#include "sdpd/viscoelastic/conformation_parts.hpp"

namespace sdpd {
namespace {

constexpr std::array<const char*, 6> kComponents = {"xx", "yy", "zz", "xy", "xz", "yz"};

struct ConformationSample {
  long step = 0;
  Real time = 0;
  SymTensor3 mean, stress;
  Real meanXx2 = 0, meanXy2 = 0, minDet = 0;
};

ConformationSample sample(const System& s, const ViscoelasticParameters& v) {
  const ParticleStore& p = s.particles;
  const std::vector<Real>& c = *p.field(kConformationField);
  ConformationSample out{s.step, s.time, {}, {}, 0, 0, 0};
  Real count = 0, negMinDet = -std::numeric_limits<Real>::infinity();
  for (std::size_t i = 0; i < p.nLocal(); ++i) {
    if (p.isWall(i)) continue;
    SymTensor3 ci;
    for (std::size_t q = 0; q < 6; ++q) ci.s[q] = c[6 * i + q];
    out.mean += ci;
    out.stress += elasticStress(ci, v.particleModulus, p.numberDensity[i]) * (1 / p.numberDensity[i]);
    out.meanXx2 += ci.s[0] * ci.s[0];
    out.meanXy2 += ci.s[3] * ci.s[3];
    negMinDet = std::max(negMinDet, -determinant(ci));
    count += 1;
  }
  RankReduction r;
  for (Real& x : out.mean.s) r.sum(x);
  for (Real& x : out.stress.s) r.sum(x);
  r.sum(out.meanXx2).sum(out.meanXy2).sum(count).max(negMinDet).reduce(s.comm);
  const Real n = count > 0 ? count : 1;
  out.mean *= 1 / n;
  out.stress *= 1 / s.fluidVolume();
  out.meanXx2 /= n;
  out.meanXy2 /= n;
  out.minDet = -negMinDet;
  return out;
}

std::vector<std::pair<std::string, Real>> columns(const ConformationSample& x) {
  std::vector<std::pair<std::string, Real>> out = {{"time", x.time}};
  for (std::size_t q = 0; q < 6; ++q) out.emplace_back(fmt::format("c_{}", kComponents[q]), x.mean.s[q]);
  out.emplace_back("c_xx2", x.meanXx2);
  out.emplace_back("c_xy2", x.meanXy2);
  out.emplace_back("det_min", x.minDet);
  for (std::size_t q = 0; q < 6; ++q) out.emplace_back(fmt::format("tau_{}", kComponents[q]), x.stress.s[q]);
  out.emplace_back("tau_N1", x.stress.s[0] - x.stress.s[1]);
  out.emplace_back("tau_N2", x.stress.s[1] - x.stress.s[2]);
  return out;
}

std::string header() {
  std::string h = "step";
  for (const auto& c : columns(ConformationSample{})) h += "," + c.first;
  return h + "\n";
}

std::string row(const ConformationSample& x) {
  std::string out = fmt::format("{}", x.step);
  for (const auto& [name, value] : columns(x)) {
    if (!std::isfinite(value))
      throw PhysicsError(fmt::format("step {}: conformation.csv column {} = {} is not finite ({})", x.step, name, value,
                                     kNonFiniteHint));
    out += fmt::format(",{:.10g}", value);
  }
  return out + "\n";
}

}  // namespace

ConformationLog::ConformationLog(const CaseConfig& c)
    : Observer({c.thermoEvery, 0, c.steps}), every_(c.thermoEvery), params_(ViscoelasticParameters::of(c)) {}

void ConformationLog::open(const System& s, const RunContext& run) {
  if (!s.comm.isRoot()) return;
  const std::string path = (std::filesystem::path(run.outDir) / "conformation.csv").string();
  const long keptRows = s.step % every_ == 0 ? s.step : s.step - 1;  // as thermo.csv
  log_.emplace(run.restored ? CsvLog::resume(path, header(), keptRows) : CsvLog::create(path, header()));
}

void ConformationLog::start(const System& s, const RunContext& run) {
  if (!run.restored) observe(s);
}

void ConformationLog::observe(const System& s) {
  const std::string r = row(sample(s, params_));
  if (log_) log_->append(r);
}

}  // namespace sdpd

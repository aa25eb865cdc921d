#include "sdpd/engine/run_report.hpp"

#include <fmt/format.h>
#include <sys/resource.h>

#include <algorithm>

#include "sdpd/engine/system.hpp"
#include "sdpd/forcefield/interaction.hpp"

namespace sdpd {
namespace {

std::string communicationLine(const System& s) {
  // Per rank and force evaluation, mean over ranks: the ghost layer and the bytes sent.
  const Communicator& comm = s.comm;
  const double e = std::max(1.0, s.evaluations), ranks = comm.size();
  return fmt::format("per rank and step (mean over ranks): {:.0f} local particles, {:.0f} ghosts, {:.0f} bytes sent\n",
                     comm.sum(static_cast<double>(s.particles.nLocal())) / ranks, comm.sum(s.ghostCount / e) / ranks,
                     comm.sum(s.bytesSent / e) / ranks);
}

std::string timingTable(const System& s) {
  const Communicator& comm = s.comm;
  const PhaseTimer& timer = s.timer;
  if (comm.size() == 1) return timer.table() + communicationLine(s);
  // Per phase: the mean over ranks and the slowest rank; their ratio is the load imbalance.
  std::vector<double> mean = timer.seconds(), slowest = timer.seconds();
  comm.sum(mean);
  comm.max(slowest);
  const double ranks = comm.size();
  double total = 0;
  for (double& x : mean) total += (x /= ranks);
  std::string out = fmt::format("{:<14} {:>10} {:>7} {:>10} {:>9}\n", "phase", "seconds", "%", "max rank", "max/mean");
  for (std::size_t k = 0; k < mean.size(); ++k)
    out += fmt::format("{:<14} {:>10.3f} {:>6.1f}% {:>10.3f} {:>9.2f}\n", timer.names()[k], mean[k],
                       total > 0 ? 100.0 * mean[k] / total : 0.0, slowest[k], mean[k] > 0 ? slowest[k] / mean[k] : 1.0);
  out += fmt::format("{:<14} {:>10.3f}   (mean over {} ranks)\n", "total", total, comm.size());
  // Load imbalance: max/mean over ranks of the pair work (the stages of the force field) and of the particles.
  double work = 0;
  for (std::size_t k = 0; k < mean.size(); ++k)
    for (Stage stage : kStages)
      if (timer.names()[k] == phaseName(stage)) work += timer.seconds()[k];
  const double n = static_cast<double>(s.particles.nLocal());
  const double meanWork = comm.sum(work) / ranks, maxWork = comm.max(work);
  const double meanN = comm.sum(n) / ranks, maxN = comm.max(n);
  out += fmt::format("load imbalance (max/mean over ranks): pair work {:.3f}, particles {:.3f}\n",
                     meanWork > 0 ? maxWork / meanWork : 1.0, meanN > 0 ? maxN / meanN : 1.0);
  out += communicationLine(s);
  return out;
}

}  // namespace

std::string runReport(const System& s, long steps, double elapsed) {
  const long particles = s.comm.sum(static_cast<long>(s.particles.nLocal()));
  const double particleSteps = static_cast<double>(particles) * static_cast<double>(steps);
  std::string report = timingTable(s);
  report += fmt::format("{} steps, {} particles, {:.3f} s: {:.4g} particle-steps/s\n", steps, particles, elapsed,
                        elapsed > 0 ? particleSteps / elapsed : 0.0);
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  // ru_maxrss is in KiB on Linux; with several ranks, the sum over ranks.
  const double peakBytes = s.comm.sum(static_cast<double>(usage.ru_maxrss) * 1024.0);
  report += fmt::format("peak memory {:.1f} MiB, {:.0f} bytes per particle\n", peakBytes / (1024.0 * 1024.0),
                        peakBytes / static_cast<double>(std::max<long>(1, particles)));
  return report;
}

}  // namespace sdpd

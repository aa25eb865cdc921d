#include "sdpd/app/simulation.hpp"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>

#include "sdpd/config/case_reader.hpp"
#include "sdpd/core/error.hpp"
#include "sdpd/engine/run_report.hpp"
#include "sdpd/forcefield/registry.hpp"
#include "sdpd/io/atomic_file.hpp"
#include "sdpd/io/checkpoint.hpp"
#include "sdpd/observers/checkpoint_writer.hpp"
#include "sdpd/observers/global_measures.hpp"
#include "sdpd/observers/profile_observer.hpp"
#include "sdpd/observers/registry.hpp"
#include "sdpd/parallel/migration.hpp"
#include "sdpd/viscoelastic/conformation_parts.hpp"

namespace sdpd {

Simulation::Simulation(const CaseConfig& c, Communicator comm)
    : summary_(summarize(c)),
      forceField_(makeForceField(c, summary_.dt)),
      system_(c, comm, forceField_.reach(), forceField_.cutoff(), summary_.dt),
      integrator_(c.lambda, c.reorderEvery) {
  addConformationHooks(integrator_, c);
  addObservers(observers_, c, summary_.dt);
  forceField_.initialize(system_);
  forceField_.compute(system_, observers_.needsStress(system_.step));
}

void Simulation::step() { integrator_.step(system_, forceField_, observers_.needsStress(system_.step + 1)); }

std::vector<std::string> Simulation::restore(const std::string& path) {
  // Each rank reads a slice of the checkpoint, whatever the number of ranks that wrote it, and the
  // particles go to the ranks that own them: no rank holds the whole system.
  System& s = system_;
  const Checkpoint ck = Checkpoint::read(path, s.comm);
  ck.checkFits(s.box, s.particles, s.config.sourceFile, s.comm);
  std::vector<std::string> warnings = observers_.restoreStates(ck, s);
  // Verified and compatible: from here on nothing can fail.
  ck.restoreParticles(s.particles, s.decomposition, s.comm);
  const CheckpointHeader& h = ck.header();
  s.step = h.step;
  s.time = h.time;
  s.virial = s.comm.isRoot() ? h.virial : 0.0;  // thermo() adds the ranks' shares
  s.potentialEnergy = s.comm.isRoot() ? h.potentialEnergy : 0.0;
  s.slideImagesTo(s.time);  // a function of the time: nothing more of Lees-Edwards is in the checkpoint
  // The ghosts and the cell list of the restored positions, as the uninterrupted run has them after
  // its force pass: the next step may start with a reorder in cell order (neighbour.reorder_every).
  // The forces are not recomputed: they come from the checkpoint.
  s.buildNeighbours();
  restored_ = true;
  const std::string differs = "the run continues differently from an uninterrupted one";
  if (h.dt != s.dt)
    warnings.push_back(fmt::format("time step {} differs from the checkpoint's {}: {}", s.dt, h.dt, differs));
  if (h.seed != s.config.seed)
    warnings.push_back(
        fmt::format("system.seed = {} differs from the checkpoint's {}: {}", s.config.seed, h.seed, differs));
  return warnings;
}

void Simulation::writeCheckpoint(const std::string& path) const { sdpd::writeCheckpoint(system_, observers_, path); }

const Profile* Simulation::profile() const {
  const ProfileSampler* p = observers_.find<ProfileSampler>();
  return p ? &p->local() : nullptr;
}

void Simulation::sampleProfile() { observers_.find<ProfileSampler>()->observe(system_); }

std::optional<Profile> Simulation::globalProfile() const {
  const ProfileSampler* p = observers_.find<ProfileSampler>();
  return p ? std::optional<Profile>(p->global(system_)) : std::nullopt;
}

ThermoSample Simulation::thermo() const { return globalThermo(system_); }

std::optional<StressTensor> Simulation::stress() const { return globalStress(system_); }

void Simulation::printHeader() const {
  fmt::print("{}", summary_.text());
  const Decomposition& d = system_.decomposition;
  if (d.ranks() > 1)
    fmt::print("MPI ranks       {} = {} x {} x {} subdomains\n", d.ranks(), d.dims()[0], d.dims()[1], d.dims()[2]);
  if (restored_) fmt::print("continuing from step {} (t = {:.10g})\n", system_.step, system_.time);
}

RunResult Simulation::run(const RunOptions& opts) {
  System& s = system_;
  const long last = s.config.steps;
  if (s.step > last)
    throw ConfigError(
        fmt::format("time.steps = {} is the step at which the run ends, and the checkpoint is at step {}: "
                    "give a larger time.steps (--set time.steps=N) to continue",
                    last, s.step));
  // Every rank runs the steps; the root writes the files, from particles gathered to it.
  const bool root = s.comm.isRoot(), quiet = opts.quiet || !root;
  if (restored_ && s.step == last) {
    if (!quiet) fmt::print("the checkpoint is at step {} = time.steps: nothing to run\n", s.step);
    return {s.step, 0, {}};
  }
  // A restart continues the outputs of the earlier run from the checkpoint's step: later rows and
  // frames (written after the checkpoint) are dropped and written again. The observers open their
  // outputs first: a restart refused for a foreign thermo.csv has written nothing, resolved.toml included.
  const RunContext context{opts.outDir, restored_, opts.progress, last};
  if (root) createDirectories(opts.outDir, fmt::format("--out '{}'", opts.outDir), "the output directory");
  observers_.open(s, context);
  const std::filesystem::path out(opts.outDir);
  if (root) writeFileAtomically((out / "resolved.toml").string(), resolvedCaseToml(s.config));
  if (!quiet) printHeader();
  observers_.start(s, context);

  const auto start = std::chrono::steady_clock::now();
  const long first = s.step;
  int stopSignal = 0;
  while (s.step < last) {
    step();
    observers_.observe(s);
    // The ranks stop together: at the step after any of them got the signal.
    if (opts.stopSignal && (stopSignal = s.comm.max(opts.stopSignal->load())) != 0) break;
  }
  observers_.finish(s);
  const double elapsed = s.comm.max(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  const std::string report = runReport(s, s.step - first, elapsed);
  if (root) writeFileAtomically((out / "timing.txt").string(), report);
  if (!quiet) fmt::print("{}", report);
  return {s.step, stopSignal, observers_.find<CheckpointWriter>()->path()};
}

}  // namespace sdpd

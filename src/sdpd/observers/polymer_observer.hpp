#pragma once
// output.polymers: the shape of the chains of [[polymers]] (analysis/chain_statistics.hpp), sampled every
// `every` steps from `start_step`. Each sample writes one row per entry to polymers.csv (means over the
// entry's chains of R_g^2, R_e^2 and b^2) and adds |X_p|^2 of every chain to the running sums, which
// polymer_modes.csv shows averaged (every `write_every` steps and at the end) and checkpoints keep in
// observables/polymers/. The bead positions of the whole system are gathered (one reduction of 3
// numbers per bead) on every rank; the root writes.
#include <optional>
#include <string>
#include <vector>

#include "sdpd/io/csv_log.hpp"
#include "sdpd/observers/observer.hpp"

namespace sdpd {

struct CaseConfig;

class PolymerObserver final : public Observer {
 public:
  explicit PolymerObserver(const CaseConfig& c);
  std::string_view name() const override { return "polymers"; }
  void open(const System& s, const RunContext& run) override;
  void observe(const System& s) override;
  void finish(const System& s) override;
  std::optional<CheckpointGroup> saveState(const System& s) const override;
  std::optional<std::string> restoreState(const Checkpoint& ck, const System& s) override;

 private:
  struct Entry {
    long chains = 0, beads = 0;
    std::size_t first = 0;  // index of its first bead among all beads
  };
  void writeModes(const System& s) const;

  std::vector<Entry> entries_;
  std::uint64_t firstBeadId_ = 0;  // the global id of the first bead: beads follow the fluid and walls
  std::size_t beads_ = 0;
  long writeEvery_ = 0;
  // Running sums over samples and chains: |X_p|^2 of each entry (its N - 1 modes after those of the
  // entries before), b^2 per entry; and the number of samples.
  std::vector<Real> modeSums_, bondSums_;
  long samples_ = 0;
  std::optional<CsvLog> log_;
  std::string modesPath_;
};

}  // namespace sdpd

#pragma once
// conformation.csv ([viscoelastic]): every output.thermo_every steps (and at the start and the last
// step), over the fluid particles, the means of the conformation tensor c and of the squares of c_xx and
// c_xy, the smallest det c, and the elastic stress of the fluid (1/V) sum_i tau_p,i/d_i, tau_p,i =
// g d_i (c_i - 1) (viscoelastic/conformation.hpp): the polymer stress that a rheometer adds to the
// solvent's, tau_xy and N1 = tau_xx - tau_yy. A value that is not finite stops the run.
#include <optional>

#include "sdpd/io/csv_log.hpp"
#include "sdpd/observers/observer.hpp"
#include "sdpd/viscoelastic/viscoelastic_parameters.hpp"

namespace sdpd {

class ConformationLog final : public Observer {
 public:
  explicit ConformationLog(const CaseConfig& c);
  std::string_view name() const override { return "conformation"; }
  void open(const System& s, const RunContext& run) override;
  void start(const System& s, const RunContext& run) override;
  void observe(const System& s) override;

 private:
  long every_;
  ViscoelasticParameters params_;
  std::optional<CsvLog> log_;  // on the root
};

}  // namespace sdpd

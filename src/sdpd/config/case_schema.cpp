#include "sdpd/config/case_schema.hpp"

#include <fmt/format.h>

namespace sdpd::schema {

const Table<CaseConfig>& caseSchema() {
  static const Table<CaseConfig> root = [] {
    Table<CaseConfig> t("", [](auto& c) -> auto& { return c; }, {});
    for (SectionPtr s :
         {modelSection(), systemSection(), latticeSection(), polymersSection(), fluidSection(), dpdSection(), kernelSection(), viscoelasticSection(),
          neighbourSection(), initialSection(), timeSection(), bodyForceSection(), wallsSection(), leesEdwardsSection(),
          interactionsSection(), outputSection(), provenanceSection()})
      t.child(std::move(s));
    return t;
  }();
  return root;
}

// With DPD, the section that replaces the SDPD fluid is named with its keys.
std::string onlyFor(Model keyModel, const CaseConfig& c) {
  const std::string other(nameOf(c.model));
  if (c.model == Model::Sdpd)
    return fmt::format(
        "only for model.type = \"{0}\" (this case has model.type = \"{1}\"; set [model] type = \"{0}\" "
        "for {2})",
        nameOf(keyModel), other, keyModel == Model::Dpd ? "DPD" : "SDPD");
  std::vector<std::string> dpdKeys = dpdSection()->names();
  return fmt::format(
      "only for model.type = \"{}\" (this case has model.type = \"{}\", whose fluid is set in [dpd]: {})",
      nameOf(keyModel), other, fmt::join(dpdKeys, ", "));
}

}  // namespace sdpd::schema

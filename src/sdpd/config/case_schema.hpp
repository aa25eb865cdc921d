#pragma once
// The key tables of the case file, section by section (case_schema_*.cpp), and the root that holds
// them in the order docs/case_file.md shows them.
#include "sdpd/config/schema.hpp"

namespace sdpd::schema {

const Table<CaseConfig>& caseSchema();

// Helpers of the tables: the case itself as the struct of a section, and a shared Table.
constexpr auto self = [](auto& c) -> auto& { return c; };
template <class S>
std::shared_ptr<Table<S>> table(std::string name, auto select, std::vector<Key<S>> keys) {
  return std::make_shared<Table<S>>(std::move(name), select, std::move(keys));
}

// case_schema_fluid.cpp
SectionPtr modelSection();
SectionPtr systemSection();
SectionPtr latticeSection();
SectionPtr fluidSection();
SectionPtr dpdSection();
SectionPtr kernelSection();
// case_schema_run.cpp
SectionPtr neighbourSection();
SectionPtr initialSection();
SectionPtr timeSection();
SectionPtr bodyForceSection();
SectionPtr wallsSection();
SectionPtr leesEdwardsSection();
SectionPtr outputSection();
SectionPtr provenanceSection();
// case_schema_polymers.cpp
SectionPtr polymersSection();
// case_schema_viscoelastic.cpp
SectionPtr viscoelasticSection();
// case_schema_interactions.cpp
SectionPtr interactionsSection();

}  // namespace sdpd::schema

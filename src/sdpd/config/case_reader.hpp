#pragma once
// Reads a TOML case file into a CaseConfig, as the key tables of config/case_schema*.cpp declare it.
// Unknown keys, wrong types, values out of range and contradictions throw ConfigError naming
// file:line, the key path, the value and what is allowed. An in-memory TOML table: case_table.hpp.
#include <string>
#include <string_view>
#include <vector>

#include "sdpd/config/case_config.hpp"

namespace sdpd {

// `overrides` are "key.path=value" strings (the CLI's --set); value is TOML, or a bare string.
CaseConfig readCaseFile(const std::string& path, const std::vector<std::string>& overrides = {});
CaseConfig parseCase(std::string_view text, const std::string& sourceName,
                     const std::vector<std::string>& overrides = {});

// A value as messages show it: the shortest form that reads back, 2.0 rather than 2; an array of the
// first `dim` components.
std::string show(Real x);
std::string show(const Vec3& v, int dim);

// The resolved configuration (every key with its value, defaults filled in) as TOML.
std::string resolvedCaseToml(const CaseConfig& c);

// docs/case_file.md, generated from the key tables (case_docs.cpp; `sdpd_case_file_docs` writes it).
std::string caseFileMarkdown();

// Number of particles the case creates (fluid, walls and the beads of [[polymers]]), computed without
// allocating.
struct ParticleCount {
  double fluid = 0, wall = 0, beads = 0;
  double total() const { return fluid + wall + beads; }
};
ParticleCount countParticles(const CaseConfig& c);

}  // namespace sdpd

#pragma once
// The messages of the errors a case or a run raises, for tests that check what they say.
#include <string>
#include <vector>

#include "sdpd/app/simulation.hpp"
#include "sdpd/config/case_reader.hpp"
#include "sdpd/core/error.hpp"

namespace sdpd {

// The message of the ConfigError that the case `text` with the overrides `sets` raises ("" if none).
inline std::string configErrorOf(const std::string& text, const std::vector<std::string>& sets,
                                 const std::string& source = "case.toml") {
  try {
    parseCase(text, source, sets);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// The message of the PhysicsError that stops `sim` within `steps` steps ("" if it runs them all).
inline std::string physicsErrorWithin(Simulation& sim, long steps) {
  try {
    for (long k = 0; k < steps; ++k) sim.step();
  } catch (const PhysicsError& e) {
    return e.what();
  }
  return "";
}

}  // namespace sdpd

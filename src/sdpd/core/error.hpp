#pragma once
// Typed exceptions with context. The CLI prints them and exits non-zero; the library never exits.
#include <stdexcept>
#include <string>

namespace sdpd {

struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// A case file or command-line error; the message names file:line, key path, value and what is allowed.
struct ConfigError : Error {
  using Error::Error;
};
// A physically impossible state found during a run (NaN, particle escape, ...).
struct PhysicsError : Error {
  using Error::Error;
};
// What a PhysicsError for a value that is no longer finite adds: the usual causes.
inline constexpr const char* kNonFiniteHint =
    "the run is unstable or a value overflows: reduce time.dt or check the viscosity, sound speed and velocities";
// A file that cannot be read or written.
struct IoError : Error {
  using Error::Error;
};

}  // namespace sdpd

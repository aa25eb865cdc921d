#pragma once
// What every pair formula returns, and how its random force is drawn.
#include <type_traits>
#include <utility>

#include "sdpd/core/vec3.hpp"

namespace sdpd {

// How the random force is drawn; a compile-time parameter of the pair loops, so that a loop has no
// branch on it and vectorises.
enum class NoiseMode { off, uniform, gaussian };

// fn(std::integral_constant<NoiseMode, m>{}) for the run-time mode m: the one switch from the run-time
// noise mode to the instantiation of a pair loop or formula.
template <class Fn>
decltype(auto) withNoiseMode(NoiseMode m, Fn&& fn) {
  switch (m) {
    case NoiseMode::off:
      return std::forward<Fn>(fn)(std::integral_constant<NoiseMode, NoiseMode::off>{});
    case NoiseMode::uniform:
      return std::forward<Fn>(fn)(std::integral_constant<NoiseMode, NoiseMode::uniform>{});
    case NoiseMode::gaussian:
      break;
  }
  return std::forward<Fn>(fn)(std::integral_constant<NoiseMode, NoiseMode::gaussian>{});
}

// What a pass over the pairs sums for the system (this rank's share): the pair virial
// sum_pairs r_ij . f_ij and the potential energy sum_pairs U(r_ij) of the interactions that have one.
struct PairSums {
  Real virial = 0, energy = 0;
  PairSums& operator+=(const PairSums& o) {
    virial += o.virial;
    energy += o.energy;
    return *this;
  }
};

struct PairResult {
  Vec3 force;       // force on i; j receives -force
  Real virial = 0;  // r_ij . force
  Real energy = 0;  // U(r_ij), for a force with a pair potential (summed when the formula has kEnergy)
};

// The force on i split by its physical origin (SDPD: pressure, viscous, random, and the elastic stress of
// a viscoelastic fluid; DPD: conservative, dissipative, random), for the stress tensor
// (interactions/pair_virial.hpp).
struct PairForceParts {
  Vec3 conservative, dissipative, random, elastic;
};

// A pair result with its force parts (the stress option of the force passes); the formulas compute the
// force the same way with and without the parts.
struct PairResultWithParts {
  Vec3 force;
  Real virial = 0, energy = 0;
  PairForceParts parts;
};
template <bool Split>
using PairResultOf = std::conditional_t<Split, PairResultWithParts, PairResult>;

}  // namespace sdpd

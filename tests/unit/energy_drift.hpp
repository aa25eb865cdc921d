#pragma once
// The energy test of an interaction without thermostat: velocity Verlet conserves E_kin + U up to an
// error of order dt^2.
#include <algorithm>
#include <cmath>

#include "sdpd/app/simulation.hpp"

namespace sdpd {

// The largest |E(t) - E(0)| per particle, E = E_kin + U of thermo(), over `duration` steps of sim.
inline Real maxEnergyDeviationPerParticle(Simulation& sim, Real duration) {
  auto energy = [&sim] {
    const ThermoSample t = sim.thermo();
    return t.kineticEnergy + t.potentialEnergy;
  };
  const Real e0 = energy();
  Real worst = 0;
  for (long k = 0; k < std::lround(duration / sim.system().dt); ++k) {
    sim.step();
    worst = std::max(worst, std::abs(energy() - e0));
  }
  return worst / static_cast<Real>(sim.particles().nLocal());
}

}  // namespace sdpd

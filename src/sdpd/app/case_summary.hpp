#pragma once
// Derived numbers of a case, computed before anything is allocated: particle counts, neighbours,
// mass, sound speed, time-step limits and the chosen dt, Reynolds and Mach numbers, thermal-to-flow
// velocity ratio and the expected density variation.
#include <string>
#include <vector>

#include "sdpd/config/case_config.hpp"
#include "sdpd/integrate/time_step.hpp"

namespace sdpd {

struct CaseSummary {
  double fluidParticles = 0, wallParticles = 0, beads = 0;
  double neighbours = 0;  // lattice neighbours inside the cutoff (self excluded)
  Real mass = 0;          // rho0 V, V the lattice cell volume
  Real soundSpeed = 0;    // c at rho0
  Real flowSpeed = 0;     // velocity scale U of the flow (initial, walls, Poiseuille estimate, Lees-Edwards faces)
  Real flowLength = 0;    // length scale L (wall gap, L_y with Lees-Edwards, else box length along x)
  Real kinematicViscosity = 0;
  Real thermalSpeed = 0;  // sqrt(kT/m)
  std::vector<TimeStepLimit> limits;
  Real dt = 0;
  Real reynolds = 0, mach = 0, thermalToFlow = 0, densityVariation = 0;
  std::vector<std::string> warnings;  // e.g. a given dt above a limit
  // Lees-Edwards: max|d gamma/dt| and the offset per step max|d gamma/dt| L_y dt in units of the
  // cutoff (at most 1; 0 without Lees-Edwards).
  Real maxShearRate = 0, shearOffsetPerStep = 0;
  // DPD (model "dpd"): the Groot-Warren estimates (J Chem Phys 107, 4423, 1997); sound speed and viscosity above are
  // derived from them.
  bool dpd = false;
  Real dpdPressure = 0;   // p = rho kT + alpha a rho^2, alpha = 0.101
  Real dpdViscosity = 0;  // eta = 45 m kT/(4 pi gamma r_c^3) + 2 pi gamma rho^2 r_c^5/1575
  Real dpdDiffusion = 0;  // D = 45 kT/(2 pi gamma rho r_c^3)
  Real dpdSchmidt = 0;    // Sc = nu/D

  std::string text() const;
};

CaseSummary summarize(const CaseConfig& c);

}  // namespace sdpd

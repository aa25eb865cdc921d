#pragma once
// The one registry from the choices of a case file (config/enums.hpp) to the objects they build.
#include <string>
#include <vector>

#include "sdpd/config/case_config.hpp"
#include "sdpd/interactions/dpd_pair.hpp"
#include "sdpd/interactions/eos.hpp"
#include "sdpd/kernels/kernel.hpp"

namespace sdpd::registry {

// The particle types of a case, which the set-up registers in the store: "fluid", "wall", then the bead
// types of [[polymers]] in the order they first appear; and their names in TypeId order.
ParticleTypes particleTypes(const CaseConfig& c);
std::vector<std::string> particleTypeNames(const CaseConfig& c);

Kernel makeKernel(KernelType type, int dim, Real cutoff);
Eos makeEos(const EosConfig& e, Real rho0);
// The DPD parameters of a case with model = "dpd": a_ij, gamma_ij for every type pair (fluid-fluid from
// dpd.a, dpd.gamma, other pairs from dpd.pairs or else the same), wall-wall pairs zero; dt = time.dt.
DpdParams makeDpdParams(const CaseConfig& c);

}  // namespace sdpd::registry

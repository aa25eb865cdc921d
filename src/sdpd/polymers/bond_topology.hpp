#pragma once
// The bonds of a particle, kept with it as named fields (as LAMMPS keeps bond_atom and bond_type per
// atom), so that migration, reordering and checkpoints carry them like any other field:
//   "bond_partner"  Int64, kBondSlots components: the global ids of the particle's bond partners, -1 for
//                   an empty slot;
//   "bond_type"     Int32, kBondSlots components: the index of each bond's potential (the [[polymers]]
//                   entry that made it), -1 for an empty slot.
// Each bond is listed on both of its particles: every rank that owns one end computes the force on it
// from the bond (no force is sent back to another rank, and the result does not depend on the ranks).
// Neither field is carried by ghosts: a bond finds its partner's position by global id among the ghosts
// (particles/global_index.hpp).
#include <cstdint>
#include <vector>

#include "sdpd/particles/particle_store.hpp"

namespace sdpd {

inline constexpr const char* kBondPartnerField = "bond_partner";
inline constexpr const char* kBondTypeField = "bond_type";
inline constexpr int kBondSlots = 2;  // a bead of a linear chain has at most two bonds

struct BondFields {
  std::vector<std::int64_t>* partner;  // [kBondSlots i + s]
  std::vector<std::int32_t>* type;
};

// Adds the two fields (or returns them, if they exist).
inline BondFields addBondFields(ParticleStore& p) {
  auto* partner = p.field<std::int64_t>(kBondPartnerField);
  if (!partner) partner = &p.addField<std::int64_t>(kBondPartnerField, kBondSlots, FieldPolicy::Persistent, false, -1);
  auto* type = p.field<std::int32_t>(kBondTypeField);
  if (!type) type = &p.addField<std::int32_t>(kBondTypeField, kBondSlots, FieldPolicy::Persistent, false, -1);
  return {partner, type};
}

}  // namespace sdpd

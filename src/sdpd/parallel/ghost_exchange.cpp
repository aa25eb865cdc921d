#include "sdpd/parallel/ghost_exchange.hpp"

#include <utility>

namespace sdpd {

void GhostExchange::exchange(const Communicator& comm, const FieldSet& fields, AxisStep& s, bool append,
                             ParticleStore& p) {
  // Side 0: send to the lower neighbour, receive from the upper one (whose lower neighbour this
  // rank is); side 1 the other way round.
  for (int side = 0; side < 2; ++side) {
    const std::vector<std::byte> out = packParticles(p, fields, s.send[side]);
    bytesSent_ += s.neighbour[side] >= 0 ? out.size() : 0;
    const int from = 1 - side;
    const std::vector<std::byte> in = comm.sendRecv(out, s.neighbour[side], s.neighbour[from]);
    if (append) {
      s.received[from] = p.appendGhosts(packedCount(p, fields, in));
    }
    unpackParticles(p, fields, in, s.received[from]);
  }
}

void GhostExchange::build(const Box& box, const Decomposition& d, const Communicator& comm, Real width,
                          const FieldSet& fields, ParticleStore& p) {
  p.clearGhosts();
  steps_.clear();
  for (const int a : imageAxisOrder(box)) {
    if (a >= box.dim) continue;
    AxisStep s;
    s.axis = a;
    s.first = p.size();
    s.local = d.dims()[a] == 1;
    if (s.local) {
      if (box.periodic[a]) appendPeriodicImages(box, a, width, p);
    } else {
      const Real lo = d.lo(a), hi = d.hi(a);
      for (int side = 0; side < 2; ++side) s.neighbour[side] = d.neighbour(a, side == 0 ? -1 : 1);
      for (std::size_t i = 0; i < p.size(); ++i) {
        const Real x = p.r[a][i];
        if (s.neighbour[0] >= 0 && x < lo + width) s.send[0].push_back(static_cast<std::uint32_t>(i));
        if (s.neighbour[1] >= 0 && x >= hi - width) s.send[1].push_back(static_cast<std::uint32_t>(i));
      }
      exchange(comm, fields, s, true, p);
      // Copies from the other side of the periodic face are shifted into this subdomain's frame:
      // the upper neighbour of the last subdomain holds the box's lower end (+L), and vice versa.
      // exchange() appends the copies from the upper neighbour first, then those from the lower one.
      const Real L = box.length(a);
      const int n = d.dims()[a], c = d.coords()[a];
      // Across the y faces of a sheared box the copies are Lees-Edwards images (domain/box.hpp): they
      // slide along x (x is never cut then, Decomposition) and remember their shear velocity, which
      // refresh() adds to the velocity their owner sends.
      const bool sliding = a == 1 && box.sliding.enabled;
      auto shiftCopies = [&](std::size_t from, std::size_t to, Real side) {
        for (std::size_t g = from; g < to; ++g) {
          p.r[a][g] += side * L;
          if (sliding) slideImage(box, g, side, p);
        }
      };
      if (c == n - 1) shiftCopies(s.received[1], s.received[0], 1);
      if (c == 0) shiftCopies(s.received[0], p.size(), -1);
    }
    s.last = p.size();
    steps_.push_back(std::move(s));
  }
}

void GhostExchange::refresh(const Communicator& comm, const FieldSet& fields, ParticleStore& p) {
  for (AxisStep& s : steps_) {
    if (s.local)
      p.refreshGhosts(fields, s.first, s.last);
    else {
      exchange(comm, fields, s, false, p);
      p.addShearVelocity(fields, s.first, s.last);  // copies of another rank's velocities
    }
  }
}

}  // namespace sdpd

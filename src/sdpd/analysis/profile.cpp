#include "sdpd/analysis/profile.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "sdpd/particles/particle_store.hpp"

namespace sdpd {

Profile::Profile(int axis, int bins, Real lo, Real hi, Real binVolume, int dim)
    : axis_(axis), dim_(dim), lo_(lo), width_((hi - lo) / bins), binVolume_(binVolume) {
  const auto n = static_cast<std::size_t>(bins);
  sums_.count.resize(n);
  sums_.mass.resize(n);
  sums_.massDensity.resize(n);
  sums_.mv.resize(n);
  sums_.mv2.resize(n);
  sums_.stress.resize(n);
}

void Profile::restore(const Sums& s) {
  const std::size_t n = sums_.count.size();
  if (s.count.size() != n || s.mass.size() != n || s.massDensity.size() != n || s.mv.size() != n || s.mv2.size() != n ||
      s.stress.size() != n)
    throw std::invalid_argument("Profile::restore: sums with another number of bins");
  sums_ = s;
}

void Profile::sample(const ParticleStore& p, const PairVirial& virial, const StreamingVelocity& u) {
  ++sums_.samples;
  const int nb = bins();
  for (std::size_t i = 0; i < p.nLocal(); ++i) {
    const int k = static_cast<int>(std::floor((p.r[axis_][i] - lo_) / width_));
    if (k < 0 || k >= nb) continue;
    sums_.stress[k].add(p, virial, u, i);
    if (p.isWall(i)) continue;
    const Real m = p.mass[i];
    const Vec3 v = p.velocity(i);
    sums_.count[k] += 1;
    sums_.mass[k] += m;
    sums_.massDensity[k] += p.density(i);
    sums_.mv[k] += v * m;
    sums_.mv2[k] += Vec3{m * v.x * v.x, m * v.y * v.y, m * v.z * v.z};
  }
}

Real Profile::meanVelocity(int bin, int a) const {
  const Real m = sums_.mass[bin];
  return m > 0 ? sums_.mv[bin][a] / m : 0;
}

StressTensor Profile::meanStress(int bin) const {
  const Real s = sums_.samples > 0 ? static_cast<Real>(sums_.samples) : 1;
  return sums_.stress[bin].stress(s * binVolume_);
}

std::string Profile::csv() const {
  std::string out = "position,count,density,sph_density,vx,vy,vz,kT";
  for (const char* c : {"xx", "xy", "xz", "yx", "yy", "yz", "zx", "zy", "zz"}) out += fmt::format(",sigma_{}", c);
  out += ",sigma_xy_kinetic,sigma_xy_conservative,sigma_xy_dissipative,sigma_xy_random,sigma_xy_elastic,sigma_xy_bond,pressure,N1,N2\n";
  const Real s = sums_.samples > 0 ? static_cast<Real>(sums_.samples) : 1;
  for (int k = 0; k < bins(); ++k) {
    const Real count = sums_.count[k], mass = sums_.mass[k];
    Real kT = 0;
    if (mass > 0 && count > 0) {
      // m <(v - vbar)^2> per component, summed over D components, divided by D.
      Real sum = 0;
      for (int a = 0; a < dim_; ++a) sum += sums_.mv2[k][a] - sums_.mv[k][a] * sums_.mv[k][a] / mass;
      kT = sum / (dim_ * count);
    }
    const Real rhoBin = mass / (s * binVolume_);
    out += fmt::format("{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g}", centre(k), count / s, rhoBin,
                       count > 0 ? sums_.massDensity[k] / count : 0.0, meanVelocity(k, 0), meanVelocity(k, 1),
                       meanVelocity(k, 2), kT);
    const StressTensor st = meanStress(k);
    for (Real x : st.total()) out += fmt::format(",{:.10g}", x);
    out += fmt::format(",{:.10g}", st.kinetic[1]);
    for (const Tensor3& part : st.pair) out += fmt::format(",{:.10g}", part[1]);
    out += fmt::format(",{:.10g},{:.10g},{:.10g}\n", st.pressure(dim_), st.firstNormalDifference(),
                       st.secondNormalDifference(dim_));
  }
  return out;
}

}  // namespace sdpd

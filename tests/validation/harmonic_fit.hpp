#pragma once
// Least-squares fit u(t) = a cos(omega t) + b sin(omega t) of a sampled oscillation: amplitude
// sqrt(a^2 + b^2), phase atan2(-b, a) (u = A cos(omega t + phase)).
#include <cmath>

namespace sdpd {

class HarmonicFit {
 public:
  explicit HarmonicFit(double omega) : omega_(omega) {}
  void add(double t, double u) {
    const double c = std::cos(omega_ * t), s = std::sin(omega_ * t);
    cc_ += c * c;
    ss_ += s * s;
    cs_ += c * s;
    uc_ += u * c;
    us_ += u * s;
  }
  double cosine() const { return (uc_ * ss_ - us_ * cs_) / det(); }  // a
  double sine() const { return (us_ * cc_ - uc_ * cs_) / det(); }    // b
  double amplitude() const { return std::hypot(cosine(), sine()); }
  double phase() const { return std::atan2(-sine(), cosine()); }

 private:
  double det() const { return cc_ * ss_ - cs_ * cs_; }
  double omega_;
  double cc_ = 0, ss_ = 0, cs_ = 0, uc_ = 0, us_ = 0;
};

}  // namespace sdpd

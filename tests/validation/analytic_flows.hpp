#pragma once
// Analytic references of the Newtonian validation set (docs/validation/README.md): start-up plane Poiseuille
// and Couette flow between no-slip plates at y = 0 and y = L (Morris, Fox & Zhu 1997), Lees-Edwards
// start-up and oscillatory shear, and the decaying 2D Taylor-Green vortex. All series are summed until their terms drop
// below 1e-15 of the leading one.
#include <cmath>
#include <complex>
#include <numbers>

namespace sdpd::analytic {

// Start-up Poiseuille flow driven by the body force g from rest (Morris, Fox & Zhu 1997):
//   v(y,t) = (g/2nu) y (L - y)
//          - sum_{n>=0} 4 g L^2 / (nu pi^3 (2n+1)^3) sin((2n+1) pi y/L) exp(-(2n+1)^2 pi^2 nu t/L^2)
inline double poiseuilleStartup(double y, double t, double g, double nu, double L) {
  constexpr double pi = std::numbers::pi;
  double v = g / (2 * nu) * y * (L - y);
  for (int n = 0; n < 100000; ++n) {
    const double m = 2 * n + 1;
    const double decay = std::exp(-m * m * pi * pi * nu * t / (L * L));
    const double term = 4 * g * L * L / (nu * pi * pi * pi * m * m * m) * decay;
    v -= term * std::sin(m * pi * y / L);
    if (term < 1e-15 * g * L * L / nu) break;
  }
  return v;
}

// Steady Poiseuille centreline velocity U0 = g L^2/(8 nu).
inline double poiseuilleCentreline(double g, double nu, double L) { return g * L * L / (8 * nu); }

// Start-up Couette flow: the plate at y = L moves at V0 from t = 0, the one at y = 0 is at rest (Morris 1997):
//   v(y,t) = V0 y/L + sum_{n>=1} (2 V0/(n pi)) (-1)^n sin(n pi y/L) exp(-nu n^2 pi^2 t/L^2)
inline double couetteStartup(double y, double t, double V0, double nu, double L) {
  constexpr double pi = std::numbers::pi;
  double v = V0 * y / L;
  for (int n = 1; n < 100000; ++n) {
    const double term = 2 * V0 / (n * pi) * std::exp(-nu * n * n * pi * pi * t / (L * L));
    v += (n % 2 == 0 ? term : -term) * std::sin(n * pi * y / L);
    if (term < 1e-15 * V0) break;
  }
  return v;
}

// Lees-Edwards shear (docs/physics_notes.md, "Lees-Edwards start-up and oscillatory shear"): the
// sliding images impose u(y + L) = u(y) + gamma_dot(t) L on u_t = nu u_yy. In the box y in (0, L),
// u = gamma_dot(t) (y - L/2) + w with w periodic in y, and (y - L/2) = -sum_{n>=1} (L/(n pi)) sin(k_n y),
// k_n = 2 pi n/L.

// Steady shear gamma_dot started from rest: w(y, 0) = -gamma_dot (y - L/2) (a sawtooth) decays mode by mode,
//   u(y,t) = gamma_dot (y - L/2) + sum_{n>=1} (gamma_dot L/(n pi)) sin(k_n y) exp(-nu k_n^2 t).
inline double leesEdwardsStartup(double y, double t, double gammaDot, double nu, double L) {
  constexpr double pi = std::numbers::pi;
  double u = gammaDot * (y - L / 2);
  for (int n = 1; n < 100000; ++n) {
    const double k = 2 * pi * n / L;
    const double term = gammaDot * L / (n * pi) * std::exp(-nu * k * k * t);
    u += term * std::sin(k * y);
    if (term < 1e-15 * std::abs(gammaDot) * L) break;
  }
  return u;
}

// The complex amplitude A_n of mode n of the periodic response to gamma(t) = gamma0 sin(omega t):
// a_n' = -nu k_n^2 a_n + gamma''(t) L/(n pi) with gamma'' = Re(i gamma0 omega^2 e^{i omega t}) gives
// a_n = Re(A_n e^{i omega t}), A_n = (gamma0 omega L/(n pi)) i omega/(i omega + nu k_n^2).
inline std::complex<double> leesEdwardsOscillationMode(int n, double gamma0, double omega, double nu, double L) {
  constexpr double pi = std::numbers::pi;
  const double k = 2 * pi * n / L;
  const std::complex<double> iw(0, omega);
  return gamma0 * omega * L / (n * pi) * iw / (iw + nu * k * k);
}

// The periodic (long-time) oscillatory solution as its Fourier series,
//   u(y,t) = Re{ e^{i omega t} [gamma0 omega (y - L/2) + sum_n A_n sin(k_n y)] },
// summed over `modes` modes (its terms fall as n^-3).
inline double leesEdwardsOscillationSeries(double y, double t, double gamma0, double omega, double nu, double L,
                                           int modes) {
  constexpr double pi = std::numbers::pi;
  std::complex<double> u = gamma0 * omega * (y - L / 2);
  for (int n = 1; n <= modes; ++n)
    u += leesEdwardsOscillationMode(n, gamma0, omega, nu, L) * std::sin(2 * pi * n * y / L);
  return std::real(u * std::exp(std::complex<double>(0, omega * t)));
}

// The same periodic solution in closed form (the Stokes layers of the two sliding faces):
//   u(y,t) = Re{ gamma0 omega e^{i omega t} L sinh(q (y - L/2)) / (2 sinh(q L/2)) },  q = sqrt(i omega/nu).
inline double leesEdwardsOscillationPeriodic(double y, double t, double gamma0, double omega, double nu, double L) {
  const std::complex<double> q = std::sqrt(std::complex<double>(0, omega / nu));
  const std::complex<double> f = L * std::sinh(q * (y - L / 2)) / (2.0 * std::sinh(q * (L / 2)));
  return std::real(gamma0 * omega * std::exp(std::complex<double>(0, omega * t)) * f);
}

// Oscillatory shear gamma(t) = gamma0 sin(omega t) started at t = 0 from the streaming profile
// u(y, 0) = gamma0 omega (y - L/2), i.e. a_n(0) = 0: the periodic solution and the decaying transient
//   u(y,t) = periodic(y,t) - sum_n Re(A_n) exp(-nu k_n^2 t) sin(k_n y).
inline double leesEdwardsOscillation(double y, double t, double gamma0, double omega, double nu, double L) {
  constexpr double pi = std::numbers::pi;
  double u = leesEdwardsOscillationPeriodic(y, t, gamma0, omega, nu, L);
  const double scale = std::abs(gamma0 * omega) * L;
  for (int n = 1; n < 100000; ++n) {
    const double k = 2 * pi * n / L;
    const double decay = std::exp(-nu * k * k * t);
    u -= std::real(leesEdwardsOscillationMode(n, gamma0, omega, nu, L)) * decay * std::sin(k * y);
    if (scale * decay / (n * pi) < 1e-15 * scale) break;
  }
  return u;
}

// Start-up plane Poiseuille flow of an Oldroyd-B fluid (Waters & King 1970), in the units of the walls
// y~ = y/L, t~ = t eta0/(rho L^2), u~ = u/U0 (U0 = rho g L^2/(8 eta0), beta = eta_s/eta0, E = tau eta0/(rho L^2)),
// from E u~_tt + u~_t = 8 + u~_yy + beta E u~_yyt with u~(0) = 0, u~_t(0) = 8:
//   u~ = 4 y~ (1 - y~) - 32 sum_{N>=1} [sin(n y~)/n^3] e^{-a t~/(2E)} [cosh(b t~/(2E)) + (g/b) sinh(b t~/(2E))]
// with n = (2N - 1) pi, a = 1 + beta E n^2, b = sqrt(a^2 - 4 E n^2), g = 1 + (beta - 2) E n^2; where
// a^2 < 4 E n^2, cos and sin/|b| replace cosh and sinh/b. (The exponentials are combined so that none
// overflows.) For large n the slow branch decays as e^{-t/(beta E)} whatever n, so the terms fall only as
// n^-3: the sum stops where 32/n^3 < 1e-10, which leaves less than 3e-7 (sum over n > n_max of 32/n^3).
inline double watersKing(double y, double t, double E, double beta) {
  constexpr double pi = std::numbers::pi;
  double u = 4 * y * (1 - y);
  const double x = t / (2 * E);
  for (int N = 1; N < 200000; ++N) {
    const double n = (2 * N - 1) * pi, a = 1 + beta * E * n * n, g = 1 + (beta - 2) * E * n * n;
    const double disc = a * a - 4 * E * n * n;
    double shape;  // e^{-a x} [cosh(b x) + (g/b) sinh(b x)]
    if (disc >= 0) {
      const double b = std::sqrt(disc), up = std::exp((b - a) * x), down = std::exp(-(a + b) * x);
      shape = 0.5 * (up + down) + (b > 0 ? 0.5 * g / b * (up - down) : g * x * std::exp(-a * x));
    } else {
      const double b = std::sqrt(-disc);
      shape = std::exp(-a * x) * (std::cos(b * x) + g / b * std::sin(b * x));
    }
    const double term = 32 / (n * n * n) * shape;
    u -= term * std::sin(n * y);
    if (32 / (n * n * n) < 1e-10) break;
  }
  return u;
}

// 2D Taylor-Green vortex in a periodic box of side L, k = 2 pi/L (Taylor & Green 1937):
//   u = -U cos(kx) sin(ky) e^{-2 nu k^2 t},  v = U sin(kx) cos(ky) e^{-2 nu k^2 t},
// so the kinetic energy decays as exp(-4 nu k^2 t); this returns that rate 4 nu k^2.
inline double taylorGreenEnergyDecayRate(double nu, double L) {
  const double k = 2 * std::numbers::pi / L;
  return 4 * nu * k * k;
}

}  // namespace sdpd::analytic

#pragma once
// Second-rank tensors in three dimensions (in 2D the z row and column are zero).
//   Mat3: a general 3x3 matrix, row-major, m(a, b) = M_ab (a velocity gradient, a rotation matrix).
//   SymTensor3: a symmetric tensor (a stress, a conformation tensor) as its 6 independent components
//   in the order xx, yy, zz, xy, xz, yz: the diagonal, then the upper triangle row by row (the order
//   of LAMMPS's per-atom stress, compute stress/atom; not Voigt's, which ends yz, xz, xy).
#include <array>

#include "sdpd/core/vec3.hpp"

namespace sdpd {

// A tensor stored as an array of components, data(): its sums and scaling are component-wise.
template <class T>
concept ComponentArray = requires(T t) {
  t.data()[0] += Real{};
};

template <ComponentArray T>
constexpr T& operator+=(T& a, const T& b) {
  for (std::size_t k = 0; k < a.data().size(); ++k) a.data()[k] += b.data()[k];
  return a;
}
template <ComponentArray T>
constexpr T& operator-=(T& a, const T& b) {
  for (std::size_t k = 0; k < a.data().size(); ++k) a.data()[k] -= b.data()[k];
  return a;
}
template <ComponentArray T>
constexpr T& operator*=(T& a, Real s) {
  for (Real& x : a.data()) x *= s;
  return a;
}
template <ComponentArray T>
constexpr T operator+(T a, const T& b) {
  return a += b;
}
template <ComponentArray T>
constexpr T operator-(T a, const T& b) {
  return a -= b;
}
template <ComponentArray T>
constexpr T operator*(T a, Real s) {
  return a *= s;
}
template <ComponentArray T>
constexpr T operator*(Real s, T a) {
  return a *= s;
}

struct Mat3 {
  std::array<Real, 9> m{};  // row-major: m[3 a + b] = M_ab

  static constexpr Mat3 identity() { return {{1, 0, 0, 0, 1, 0, 0, 0, 1}}; }
  constexpr Real& operator()(int a, int b) { return m[static_cast<std::size_t>(3 * a + b)]; }
  constexpr Real operator()(int a, int b) const { return m[static_cast<std::size_t>(3 * a + b)]; }
  constexpr std::array<Real, 9>& data() { return m; }
  constexpr const std::array<Real, 9>& data() const { return m; }
  constexpr bool operator==(const Mat3&) const = default;
};

// (A B)_ab = sum_c A_ac B_cb
constexpr Mat3 operator*(const Mat3& a, const Mat3& b) {
  Mat3 out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = a(r, 0) * b(0, c) + a(r, 1) * b(1, c) + a(r, 2) * b(2, c);
  return out;
}
// (A x)_a = sum_b A_ab x_b
constexpr Vec3 operator*(const Mat3& a, const Vec3& x) {
  return {a(0, 0) * x.x + a(0, 1) * x.y + a(0, 2) * x.z, a(1, 0) * x.x + a(1, 1) * x.y + a(1, 2) * x.z,
          a(2, 0) * x.x + a(2, 1) * x.y + a(2, 2) * x.z};
}
constexpr Mat3 transpose(const Mat3& a) {
  Mat3 out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = a(c, r);
  return out;
}
constexpr Real trace(const Mat3& a) { return a(0, 0) + a(1, 1) + a(2, 2); }
// The dyadic product (x y^T)_ab = x_a y_b.
constexpr Mat3 outer(const Vec3& x, const Vec3& y) {
  Mat3 out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = x[r] * y[c];
  return out;
}

struct SymTensor3 {
  enum Component { xx = 0, yy, zz, xy, xz, yz };
  std::array<Real, 6> s{};  // xx, yy, zz, xy, xz, yz

  static constexpr SymTensor3 identity() { return {{1, 1, 1, 0, 0, 0}}; }
  // The component (a, b) = (b, a).
  constexpr Real operator()(int a, int b) const { return s[index(a, b)]; }
  constexpr Real& operator()(int a, int b) { return s[index(a, b)]; }
  constexpr std::array<Real, 6>& data() { return s; }
  constexpr const std::array<Real, 6>& data() const { return s; }
  constexpr bool operator==(const SymTensor3&) const = default;

  // Where component (a, b) sits in s.
  static constexpr std::size_t index(int a, int b) {
    if (a == b) return static_cast<std::size_t>(a);
    return static_cast<std::size_t>(a + b + 2);  // (0,1) -> 3 xy, (0,2) -> 4 xz, (1,2) -> 5 yz
  }
};

constexpr Real trace(const SymTensor3& a) { return a.s[0] + a.s[1] + a.s[2]; }
constexpr Real determinant(const SymTensor3& a) {
  return a(0, 0) * (a(1, 1) * a(2, 2) - a(1, 2) * a(1, 2)) - a(0, 1) * (a(0, 1) * a(2, 2) - a(1, 2) * a(0, 2)) +
         a(0, 2) * (a(0, 1) * a(1, 2) - a(1, 1) * a(0, 2));
}
// The full matrix of a symmetric tensor, and the symmetric part (A + A^T)/2 of a matrix.
constexpr Mat3 toMat3(const SymTensor3& a) {
  Mat3 out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = a(r, c);
  return out;
}
constexpr SymTensor3 symmetricPart(const Mat3& a) {
  return {{a(0, 0), a(1, 1), a(2, 2), 0.5 * (a(0, 1) + a(1, 0)), 0.5 * (a(0, 2) + a(2, 0)), 0.5 * (a(1, 2) + a(2, 1))}};
}
constexpr Vec3 operator*(const SymTensor3& a, const Vec3& x) { return toMat3(a) * x; }
// The symmetric dyadic x x^T (e.g. the pair contribution r_ij r_ij^T of a virial or a conformation).
constexpr SymTensor3 outerSelf(const Vec3& x) {
  return {{x.x * x.x, x.y * x.y, x.z * x.z, x.x * x.y, x.x * x.z, x.y * x.z}};
}

}  // namespace sdpd

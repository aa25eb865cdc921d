// Mat3, SymTensor3 (component order xx, yy, zz, xy, xz, yz), Quat (rotations) and TypePairTable.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "sdpd/core/quaternion.hpp"
#include "sdpd/core/tensor.hpp"
#include "sdpd/core/type_pair_table.hpp"

namespace sdpd {
namespace {

constexpr Real kTol = 1e-14;

void expectNear(const Vec3& a, const Vec3& b, Real tol = kTol) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], b[k], tol) << "component " << k;
}
void expectNear(const Mat3& a, const Mat3& b, Real tol = kTol) {
  for (std::size_t k = 0; k < 9; ++k) EXPECT_NEAR(a.m[k], b.m[k], tol) << "entry " << k;
}

const Mat3 kA{{1, 2, 3, 4, 5, 6, 7, 8, 10}};

TEST(Mat3, ProductTransposeTraceOuter) {
  const Mat3 b{{0, 1, 0, -1, 0, 0, 0, 0, 2}};
  const Mat3 ab = kA * b;
  EXPECT_EQ(ab(0, 0), -2);  // 1*0 + 2*(-1) + 3*0
  EXPECT_EQ(ab(0, 1), 1);
  EXPECT_EQ(ab(2, 2), 20);
  EXPECT_EQ(transpose(kA)(0, 2), 7);
  EXPECT_EQ(trace(kA), 16);
  EXPECT_EQ(kA * Mat3::identity(), kA);
  expectNear(kA * Vec3{1, 0, -1}, {-2, -2, -3});
  EXPECT_EQ(outer({1, 2, 3}, {4, 5, 6})(1, 2), 12);
  EXPECT_EQ((kA - kA * 1.0), Mat3{});
  EXPECT_EQ((kA + kA)(2, 1), 16);
}

TEST(SymTensor3, ComponentOrderIsXxYyZzXyXzYz) {
  SymTensor3 s{{1, 2, 3, 4, 5, 6}};
  EXPECT_EQ(s(0, 0), 1);
  EXPECT_EQ(s(1, 1), 2);
  EXPECT_EQ(s(2, 2), 3);
  EXPECT_EQ(s(0, 1), 4);
  EXPECT_EQ(s(1, 0), 4);
  EXPECT_EQ(s(0, 2), 5);
  EXPECT_EQ(s(2, 0), 5);
  EXPECT_EQ(s(1, 2), 6);
  EXPECT_EQ(s(2, 1), 6);
  EXPECT_EQ(s.s[SymTensor3::xz], 5);
  s(2, 1) = 7;
  EXPECT_EQ(s.s[SymTensor3::yz], 7);
  EXPECT_EQ(trace(s), 6);
  EXPECT_EQ(symmetricPart(toMat3(s)), s);
  const SymTensor3 sym = symmetricPart(kA);
  EXPECT_EQ(sym(0, 1), 3);  // (2 + 4)/2
  EXPECT_EQ(sym(1, 2), 7);  // (6 + 8)/2
  expectNear(s * Vec3{1, 1, 1}, toMat3(s) * Vec3{1, 1, 1});
  EXPECT_EQ(outerSelf({1, 2, 3}), symmetricPart(outer({1, 2, 3}, {1, 2, 3})));
  EXPECT_EQ(2.0 * SymTensor3::identity() - SymTensor3::identity(), SymTensor3::identity());
}

TEST(Quat, RotationAboutZByAQuarterTurn) {
  const Quat q = Quat::fromAxisAngle({0, 0, 2}, std::numbers::pi / 2);
  expectNear(rotate(q, {1, 0, 0}), {0, 1, 0});
  expectNear(rotate(q, {0, 0, 1}), {0, 0, 1});
  expectNear(toRotation(q) * Vec3{1, 2, 3}, rotate(q, {1, 2, 3}));
  EXPECT_NEAR(norm2(q), 1, kTol);
}

TEST(Quat, ProductComposesRotationsAndMatricesRoundTrip) {
  const Quat p = Quat::fromAxisAngle({1, 2, -1}, 0.7), q = Quat::fromAxisAngle({-3, 1, 0.5}, 2.9);
  const Vec3 v{0.3, -1.2, 0.8};
  expectNear(rotate(p * q, v), rotate(p, rotate(q, v)));
  expectNear(toRotation(p * q), toRotation(p) * toRotation(q));
  expectNear(rotate(conjugate(q), rotate(q, v)), v);
  expectNear(toRotation(q) * transpose(toRotation(q)), Mat3::identity());
  // Every branch of fromRotation: angles near 0 and pi about each axis.
  for (const Vec3& axis : {Vec3{1, 0.1, 0.2}, Vec3{0.1, 1, 0.2}, Vec3{0.2, 0.1, 1}, Vec3{1, -2, 3}})
    for (const Real angle : {0.1, 1.5, 3.1, 3.14159}) {
      const Quat r = Quat::fromAxisAngle(axis, angle);
      const Quat back = Quat::fromRotation(toRotation(r));
      EXPECT_GE(back.w, 0);
      const Real sign = r.w < 0 ? -1 : 1;  // q and -q are the same rotation
      EXPECT_NEAR(back.w, sign * r.w, 1e-12);
      EXPECT_NEAR(back.x, sign * r.x, 1e-12);
      EXPECT_NEAR(back.y, sign * r.y, 1e-12);
      EXPECT_NEAR(back.z, sign * r.z, 1e-12);
    }
}

TEST(Quat, NormalizedTakesADriftedQuaternionBackToTheUnitSphere) {
  const Quat q = normalized(Quat{2, 0, 0, 2});
  EXPECT_NEAR(norm2(q), 1, kTol);
  EXPECT_NEAR(q.w, std::sqrt(0.5), kTol);
  EXPECT_NEAR(q.z, std::sqrt(0.5), kTol);
}

TEST(TypePairTable, SetKeepsTheTableSymmetric) {
  TypePairTable<int> t(3, 7);
  EXPECT_EQ(t.types(), 3u);
  EXPECT_EQ(t(2, 1), 7);
  t.set(0, 2, 5);
  EXPECT_EQ(t(0, 2), 5);
  EXPECT_EQ(t(2, 0), 5);
  EXPECT_EQ(t[t.index(2, 0)], 5);
  EXPECT_EQ(t(1, 1), 7);
  const TypePairTable<double> half = t.map([](int x) { return 0.5 * x; });
  EXPECT_EQ(half(2, 0), 2.5);
  EXPECT_EQ(half(1, 2), 3.5);
  EXPECT_THROW(t(3, 0), std::out_of_range);
  EXPECT_THROW(t.set(0, 3, 1), std::out_of_range);
}

}  // namespace
// det of a symmetric tensor: the product of the diagonal for a diagonal one, and the triple product of the
// columns of its matrix otherwise.
TEST(SymTensor3, Determinant) {
  EXPECT_EQ(determinant(SymTensor3::identity()), 1.0);
  EXPECT_EQ(determinant(SymTensor3{{2, 3, 4, 0, 0, 0}}), 24.0);
  const SymTensor3 a{{1.5, 1.2, 0.9, 0.3, -0.2, 0.4}};
  const Mat3 m = toMat3(a);
  const Vec3 c0{m(0, 0), m(1, 0), m(2, 0)}, c1{m(0, 1), m(1, 1), m(2, 1)}, c2{m(0, 2), m(1, 2), m(2, 2)};
  EXPECT_NEAR(determinant(a), dot(c0, cross(c1, c2)), 1e-14);
}

}  // namespace sdpd

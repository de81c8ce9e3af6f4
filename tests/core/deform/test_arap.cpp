// SPDX-License-Identifier: Apache-2.0
// ARAP: the rest pose is a fixed point, a rigid motion of all handles moves
// the mesh rigidly, handles land exactly, and bending a strip's joints
// along an arc up to 180 degrees leaves its contour simple and its
// triangles unflipped.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "core/deform/arap.h"
#include "deform_test_util.h"

using namespace celfx;
using namespace celfx::deform;
using namespace celfx::deform::testing;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Strip {
  LockMesh mesh;
  ArapDeformer arap;
  std::vector<Vec2> joints;
};

void make_strip(Strip& s, double length = 160, double half = 8, int joints = 9) {
  s.joints = strip_joints(length, joints, 4);
  ASSERT_TRUE(build_lock_mesh(s.mesh, strip_contour(length, half), s.joints));
  ASSERT_TRUE(s.arap.init(s.mesh));
}

// The joints laid on an arc of total turn `bend` with the same spacing.
std::vector<Vec2> bent(const std::vector<Vec2>& joints, double bend) {
  const size_t n = joints.size();
  const double step = (joints[1] - joints[0]).norm(), turn = bend / double(n - 1);
  std::vector<Vec2> out{joints[0]};
  double a = 0;
  for (size_t k = 1; k < n; ++k) {
    out.push_back(out.back() + step * Vec2(std::cos(a + 0.5 * turn), std::sin(a + 0.5 * turn)));
    a += turn;
  }
  return out;
}

}  // namespace

TEST(Arap, RestPoseIsFixed) {
  Strip s;
  make_strip(s);
  std::vector<Vec2> out;
  ASSERT_TRUE(s.arap.deform(out, s.joints));
  for (size_t i = 0; i < out.size(); ++i) EXPECT_LT((out[i] - s.mesh.vertices[i]).norm(), 1e-9);
}

TEST(Arap, RigidMotionOfHandlesIsRigid) {
  Strip s;
  make_strip(s);
  for (double angle : {0.3, -1.2, 2.5}) {
    const Eigen::Rotation2Dd R(angle);
    const Vec2 t(37.5, -12.25);
    std::vector<Vec2> moved;
    for (const Vec2& j : s.joints) moved.push_back(R * j + t);
    std::vector<Vec2> out;
    ASSERT_TRUE(s.arap.deform(out, moved));
    for (size_t i = 0; i < out.size(); ++i) EXPECT_LT((out[i] - (R * s.mesh.vertices[i] + t)).norm(), 1e-6);
  }
}

TEST(Arap, BendsWithoutSelfIntersection) {
  Strip s;
  make_strip(s);
  for (double deg = 0; deg <= 180; deg += 30) {
    const std::vector<Vec2> h = bent(s.joints, deg * kPi / 180);
    std::vector<Vec2> out;
    ASSERT_TRUE(s.arap.deform(out, h));
    for (size_t k = 0; k < h.size(); ++k) EXPECT_EQ(out[size_t(s.mesh.handles[k])], h[k]);
    std::vector<Vec2> ring;
    for (int c : s.mesh.contour) ring.push_back(out[size_t(c)]);
    EXPECT_TRUE(is_simple(ring)) << deg << " degrees";
    for (const auto& t : s.mesh.triangles)
      EXPECT_GT(cross(out[size_t(t[1])] - out[size_t(t[0])], out[size_t(t[2])] - out[size_t(t[0])]), 0)
          << deg << " degrees";
    // Width kept: contour points stay about `half` from the joints' curve.
    for (const Vec2& p : ring) {
      double d = 1e9;
      for (size_t k = 0; k + 1 < h.size(); ++k) {
        const Vec2 e = h[k + 1] - h[k];
        const double u = std::clamp((p - h[k]).dot(e) / e.squaredNorm(), 0.0, 1.0);
        d = std::min(d, (p - (h[k] + u * e)).norm());
      }
      EXPECT_LT(d, 8.0 * 1.35) << deg << " degrees";
    }
  }
}

TEST(Arap, RejectsWrongHandleCount) {
  Strip s;
  make_strip(s);
  std::vector<Vec2> out;
  EXPECT_EQ(s.arap.deform(out, {Vec2(0, 0)}).code(), StatusCode::BadInput);
}

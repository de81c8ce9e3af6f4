// SPDX-License-Identifier: Apache-2.0
// The lock mesh: joints are its handles, its triangles lie inside the
// contour, are counter-clockwise and cover the lock's area.
#include <gtest/gtest.h>

#include <cmath>

#include "core/deform/lock_mesh.h"
#include "deform_test_util.h"

using namespace celfx;
using namespace celfx::deform;
using namespace celfx::deform::testing;

TEST(LockMesh, TrianglesCoverTheLock) {
  const std::vector<Vec2> contour = strip_contour(120, 10);
  const std::vector<Vec2> joints = strip_joints(120, 7, 5);
  LockMesh m;
  ASSERT_TRUE(build_lock_mesh(m, contour, joints));
  ASSERT_EQ(m.handles.size(), joints.size());
  for (size_t k = 0; k < joints.size(); ++k) EXPECT_EQ(m.vertices[size_t(m.handles[k])], joints[k]);
  double area = 0;
  for (const auto& t : m.triangles) {
    const Vec2 &a = m.vertices[size_t(t[0])], &b = m.vertices[size_t(t[1])], &c = m.vertices[size_t(t[2])];
    const double a2 = cross(b - a, c - a);
    EXPECT_GT(a2, 0);
    EXPECT_TRUE(inside_polygon(contour, (a + b + c) / 3.0));
    area += 0.5 * a2;
  }
  EXPECT_NEAR(area, 120 * 20, 1e-6 * 2400);
  // The contour goes round in order: it is a simple polygon of the strip's
  // perimeter at about the spacing.
  std::vector<Vec2> ring;
  for (int c : m.contour) ring.push_back(m.vertices[size_t(c)]);
  EXPECT_TRUE(is_simple(ring));
  EXPECT_NEAR(double(ring.size()), 280.0 / 4.0, 2.0);
}

TEST(LockMesh, RejectsBadInput) {
  LockMesh m;
  EXPECT_FALSE(build_lock_mesh(m, {Vec2(0, 0), Vec2(1, 0)}, {}));
  EXPECT_EQ(build_lock_mesh(m, strip_contour(50, 5), {Vec2(60, 0)}).code(), StatusCode::BadInput);
  LockMeshParams p;
  p.spacing = 0;
  EXPECT_EQ(build_lock_mesh(m, strip_contour(50, 5), {Vec2(10, 0)}, p).code(), StatusCode::BadParam);
}

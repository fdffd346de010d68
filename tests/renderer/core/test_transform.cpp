#include "renderer/core/transform.h"

#include <gtest/gtest.h>

using namespace wb;

namespace {

Matrix4f rows(std::initializer_list<float> values) {
    Matrix4f m;
    int i = 0;
    for (float v : values) m(i / 4, i % 4) = v, ++i;
    return m;
}

void expect_matrix_near(const Matrix4f& actual, const Matrix4f& expected, float tol = 1e-6f) {
    EXPECT_LT((actual - expected).cwiseAbs().maxCoeff(), tol) << "actual:\n" << actual << "\nexpected:\n" << expected;
}

// Every transform keeps its inverse consistent.
void expect_consistent_inverse(const Transform& t) {
    expect_matrix_near(t.matrix() * t.inverse_matrix(), Matrix4f::Identity(), 1e-5f);
}

}  // namespace

TEST(Transform, TranslateMatchesKnownMatrix) {
    const Transform t = Transform::translate({1, 2, 3});
    expect_matrix_near(t.matrix(), rows({1, 0, 0, 1, 0, 1, 0, 2, 0, 0, 1, 3, 0, 0, 0, 1}));
    expect_consistent_inverse(t);
    // Vectors ignore translation.
    EXPECT_TRUE(t.apply_vector({1, 0, 0}).isApprox(Vector3f(1, 0, 0)));
}

TEST(Transform, ScaleMatchesKnownMatrix) {
    const Transform t = Transform::scale({2, -3, 0.5f});
    expect_matrix_near(t.matrix(), rows({2, 0, 0, 0, 0, -3, 0, 0, 0, 0, 0.5f, 0, 0, 0, 0, 1}));
    expect_consistent_inverse(t);
    EXPECT_TRUE(t.flips_handedness());
    EXPECT_FALSE(Transform::scale({1, 2, 3}).flips_handedness());
}

TEST(Transform, RotateAboutZBy90DegreesMatchesKnownMatrix) {
    const Transform t = Transform::rotate({0, 0, 1}, 90);
    expect_matrix_near(t.matrix(), rows({0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}));
    expect_consistent_inverse(t);
}

TEST(Transform, RotateNormalisesItsAxisAndIsRightHanded) {
    // 120 degrees about (1,1,1) cycles the axes x -> y -> z -> x.
    const Transform t = Transform::rotate({2, 2, 2}, 120);
    EXPECT_LT((t.apply_vector({1, 0, 0}) - Vector3f(0, 1, 0)).norm(), 1e-6f);
    EXPECT_LT((t.apply_vector({0, 1, 0}) - Vector3f(0, 0, 1)).norm(), 1e-6f);
    // About x by 90: y -> z.
    EXPECT_LT((Transform::rotate({1, 0, 0}, 90).apply_vector({0, 1, 0}) - Vector3f(0, 0, 1)).norm(), 1e-6f);
}

TEST(Transform, MitsubaRotationKeepsANonUnitAxisAsGiven) {
    // Mitsuba 3.9.1's ScalarTransform4f().rotate([1, 2, 0.5], 35).matrix,
    // printed by Mitsuba itself: not a rotation, since the axis is not a
    // unit vector (scenes/probes/probe_rotate_axis.xml).
    const Transform t = Transform::rotate_unnormalized_axis({1, 2, 0.5f}, 35);
    expect_matrix_near(t.matrix(), rows({1.0f, 0.07490766f, 1.2375768f, 0, 0.6484841f, 1.5425439f, -0.3927285f, 0,
                                         -1.056729f, 0.7544244f, 0.864364f, 0, 0, 0, 0, 1}),
                       1e-5f);
    expect_consistent_inverse(t);
    // With a unit axis it is the ordinary rotation.
    const Vector3f unit = Vector3f(1, 2, 0.5f).normalized();
    expect_matrix_near(Transform::rotate_unnormalized_axis(unit, 35).matrix(), Transform::rotate(unit, 35).matrix(),
                       1e-6f);
}

TEST(Transform, LookAtMapsLocalAxesToCameraFrame) {
    // Camera at (0,0,5) looking at the origin with +y up: local +z is the
    // viewing direction (0,0,-1), +y stays up, +x = up x dir = (-1,0,0).
    const Transform t = Transform::look_at({0, 0, 5}, {0, 0, 0}, {0, 1, 0});
    expect_matrix_near(t.matrix(), rows({-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 5, 0, 0, 0, 1}));
    expect_consistent_inverse(t);
    EXPECT_TRUE(t.apply_point({0, 0, 5}).isApprox(Vector3f(0, 0, 0)));
}

TEST(Transform, LookAtOrthogonalisesUp) {
    const Transform t = Transform::look_at({1, 2, 3}, {4, 6, 3}, {0.3f, 1, 0.2f});
    const Matrix3f r = t.matrix().topLeftCorner<3, 3>();
    EXPECT_LT((r.transpose() * r - Matrix3f::Identity()).cwiseAbs().maxCoeff(), 1e-6f);
    EXPECT_LT((t.apply_vector({0, 0, 1}) - Vector3f(0.6f, 0.8f, 0)).norm(), 1e-6f);
    EXPECT_GT(t.apply_vector({0, 1, 0}).dot(Vector3f(0.3f, 1, 0.2f)), 0.0f);
}

TEST(Transform, CompositionAppliesNewElementsLast) {
    // translate then scale: p -> 2 (p + t)
    const Transform t = Transform::translate({1, 0, 0}).then(Transform::scale({2, 2, 2}));
    EXPECT_TRUE(t.apply_point({0, 0, 0}).isApprox(Vector3f(2, 0, 0)));
    // scale then translate: p -> 2 p + t
    const Transform u = Transform::scale({2, 2, 2}).then(Transform::translate({1, 0, 0}));
    EXPECT_TRUE(u.apply_point({0, 0, 0}).isApprox(Vector3f(1, 0, 0)));
    // operator* applies its right operand first.
    expect_matrix_near((Transform::scale({2, 2, 2}) * Transform::translate({1, 0, 0})).matrix(), t.matrix());
    expect_consistent_inverse(t);
}

TEST(Transform, InverseUndoesTheTransform) {
    const Transform t = Transform::rotate({1, 2, 3}, 37)
                            .then(Transform::scale({2, 3, 4}))
                            .then(Transform::translate({-1, 5, 2}));
    const Point3f p(0.3f, -0.7f, 2.5f);
    EXPECT_LT((t.inverse().apply_point(t.apply_point(p)) - p).norm(), 1e-5f);
    expect_matrix_near(t.inverse().matrix(), t.inverse_matrix());
    expect_matrix_near(Transform(t.matrix()).inverse_matrix(), t.inverse_matrix(), 1e-5f);
}

TEST(Transform, NormalsStayPerpendicularUnderNonUniformScale) {
    const Transform t = Transform::scale({1, 4, 1}).then(Transform::rotate({0, 0, 1}, 30));
    // The plane x + y = 0 contains the tangent (1,-1,0) and has normal (1,1,0).
    const Vector3f tangent = t.apply_vector({1, -1, 0});
    const Normal3f normal = t.apply_normal({1, 1, 0});
    EXPECT_NEAR(tangent.dot(normal), 0.0f, 1e-5f);
    // A plain vector transform would not stay perpendicular.
    EXPECT_GT(std::abs(tangent.dot(t.apply_vector({1, 1, 0}))), 1.0f);
}

TEST(Transform, RayTransformKeepsInterval) {
    const Ray3f r = Transform::translate({0, 0, 1}).apply(Ray3f({0, 0, 0}, {0, 1, 0}, 0.5f, 7.0f));
    EXPECT_TRUE(r.o.isApprox(Vector3f(0, 0, 1)));
    EXPECT_TRUE(r.d.isApprox(Vector3f(0, 1, 0)));
    EXPECT_EQ(r.tmin, 0.5f);
    EXPECT_EQ(r.tmax, 7.0f);
}

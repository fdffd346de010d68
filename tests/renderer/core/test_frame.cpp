#include "renderer/core/frame.h"

#include <gtest/gtest.h>

using namespace wb;

TEST(Frame, IsOrthonormalAndRightHandedForManyNormals) {
    for (const Vector3f& raw : {Vector3f(0, 0, 1), Vector3f(0, 0, -1), Vector3f(1, 0, 0), Vector3f(0.3f, -0.5f, 0.8f),
                                Vector3f(-1e-4f, 1e-4f, -1), Vector3f(-0.6f, 0.7f, 0.1f)}) {
        const Frame f(raw.normalized());
        EXPECT_NEAR(f.s.norm(), 1.0f, 1e-6f);
        EXPECT_NEAR(f.t.norm(), 1.0f, 1e-6f);
        EXPECT_NEAR(f.s.dot(f.t), 0.0f, 1e-6f);
        EXPECT_NEAR(f.s.dot(f.n), 0.0f, 1e-6f);
        EXPECT_NEAR(f.t.dot(f.n), 0.0f, 1e-6f);
        EXPECT_LT((f.s.cross(f.t) - f.n).norm(), 1e-5f) << "left-handed frame for " << raw.transpose();
    }
}

TEST(Frame, LocalAndWorldAreInverse) {
    const Frame f(Vector3f(0.2f, 0.4f, -0.9f).normalized());
    const Vector3f v(0.3f, -1.2f, 0.5f);
    EXPECT_LT((f.to_world(f.to_local(v)) - v).norm(), 1e-5f);
    EXPECT_NEAR(Frame::cos_theta(f.to_local(f.n)), 1.0f, 1e-6f);
}

TEST(Frame, TrigonometricShortcutsMatchSphericalCoordinates) {
    const float theta = 0.7f, phi = 2.1f;
    const Vector3f v = spherical_direction(theta, phi);
    EXPECT_NEAR(Frame::cos_theta(v), std::cos(theta), 1e-6f);
    EXPECT_NEAR(Frame::sin_theta(v), std::sin(theta), 1e-6f);
    EXPECT_NEAR(Frame::tan_theta(v), std::tan(theta), 1e-5f);
    EXPECT_NEAR(Frame::cos_phi(v), std::cos(phi), 1e-6f);
    EXPECT_NEAR(Frame::sin_phi(v), std::sin(phi), 1e-6f);
    const Point2f angles = spherical_coordinates(v);
    EXPECT_NEAR(angles.x(), theta, 1e-5f);
    EXPECT_NEAR(angles.y(), phi, 1e-5f);
}

#include "renderer/core/transform.h"

#include <gtest/gtest.h>

using namespace wb;

TEST(Transform, CompositionAppliesNewElementsLast) {
    // translate then scale: p -> 2 (p + t)
    const Transform t = Transform::translate({1, 0, 0}).then(Transform::scale({2, 2, 2}));
    EXPECT_TRUE(t.apply_point({0, 0, 0}).isApprox(Vector3f(2, 0, 0)));
}

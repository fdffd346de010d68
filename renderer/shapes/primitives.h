// Mitsuba's built-in meshes, in object space.
#pragma once

#include "renderer/shapes/mesh.h"

namespace wb {

// [-1, 1]^2 in the z = 0 plane, normal +z.
MeshData make_rectangle();
// [-1, 1]^3 with outward face normals (four vertices per face).
MeshData make_cube();

}  // namespace wb

// Wavefront OBJ reading (tinyobjloader): v/vt/vn, polygons fan-triangulated.
#pragma once

#include "renderer/shapes/mesh.h"

namespace wb {

// Vertices are shared between faces when they use the same (v, vt, vn)
// triple. Normals or uvs are kept only when every face corner has them.
// A missing or unreadable file is an InputError located at `where`.
MeshData load_obj(const std::string& path, const SourceLocation& where);

}  // namespace wb

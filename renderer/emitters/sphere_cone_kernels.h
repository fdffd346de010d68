// SIMD kernels of the sphere light's cone sampling (sphere_cone_kernels.cpp,
// one build per instruction set; renderer/core/simd_isa.h).
#pragma once

#include "renderer/core/simd_isa.h"
#include "renderer/emitters/emitter.h"
#include "renderer/emitters/sphere_cone_formulas.h"

#include <cstddef>

// q[i].wi, p, n and distance of sphere_cone::sample(cone, u[i]) (every
// query's ref being cone.ref).
WB_SIMD_DECLARE(void, sphere_cone_samples_n,
                (size_t n, const wb::sphere_cone::Cone& cone, const wb::Point2f* u, wb::EmitterQuery* q))

// Mitsuba 3's `envmap`: radiance from a latitude-longitude image on the
// sphere of directions that leave the scene, importance-sampled by a
// piecewise-constant 2D distribution (renderer/warps/piecewise_constant_2d.h).
// It generalises the constant environment (constant.h).
//
// Mitsuba's mapping (src/emitters/envmap.cpp of 3.9.1, read there and
// checked against its renders, docs/scenes.md): in the emitter's frame the
// direction d has uv = (atan2(d.x, -d.z) / 2 pi, acos(d.y) / pi), so +y is
// up, the image's top row is the +y pole, its left edge (u = 0) looks along
// -z, u = 1/4 along +x and its centre along +z; the inverse is d = (sin phi sin theta, cos theta, -cos phi sin theta)
// with theta = pi v, phi = 2 pi u. Columns are texel-centred in u
// (column x at u = (x + 1/2) / W, periodic), rows corner-aligned in v (row
// y at v = y / (H - 1), clamped); the lookup is bilinear between those
// samples. Images narrower than 2 or shorter than 3 are first padded by
// repeating the last column and row (Bitmap::pad_to(2, 3)).
#pragma once

#include "renderer/core/transform.h"
#include "renderer/emitters/emitter.h"
#include "renderer/emitters/envmap_formulas.h"
#include "renderer/image/image.h"
#include "renderer/warps/piecewise_constant_2d.h"

#include <string>
#include <vector>

namespace wb {

// The RGB texels the lookup interpolates (already padded to Mitsuba's minimum size).
struct EnvmapTexels {
    int width = 0, height = 0;
    std::vector<Color3f> rgb;  // row by row, top (+y pole) first
    const Color3f& at(int x, int y) const { return rgb[size_t(y) * size_t(width) + size_t(x)]; }
};

// The first three channels of `image` (RGB), padded as Mitsuba pads.
EnvmapTexels envmap_texels(const Image& image);

class EnvmapEmitter : public Emitter {
public:
    // `scene_radius`: radius of a sphere bounding the scene, for power().
    EnvmapEmitter(EnvmapTexels texels, float scale, const Transform& to_world, float scene_radius);

    Color3f eval(const EmitterQuery& q) const override;
    EmitterSample sample(EmitterQuery& q, const Point2f& u) const override;
    float pdf(const EmitterQuery& q) const override;
    // The mapping's arithmetic, the radiance lookup and the density in SIMD
    // batches (envmap_formulas.h), the distribution's searches one query at
    // a time.
    void sample_n(size_t n, EmitterQuery* q, const Point2f* u, EmitterSample* out) const override;
    void pdf_n(size_t n, const EmitterQuery* q, float* out) const override;
    bool is_environment() const override { return true; }
    float power() const override;
    std::string to_string() const override;

    // The image's uv of a direction in the emitter's frame, and back.
    static Point2f direction_to_uv(const Vector3f& local);
    static Vector3f uv_to_direction(const Point2f& uv);
    // Mitsuba's bilinear lookup (times scale) at uv.
    Color3f lookup(const Point2f& uv) const;
    // lookup() of n points in SIMD batches (the same bits).
    void lookup_n(size_t n, const Point2f* uv, Color3f* out) const;

    // The sampling cells lie between the lookup's samples: W columns that
    // start half a texel into the image (u = (x + 1/2) / W), H - 1 rows
    // between consecutive image rows. Cell (x, y)'s weight is the mean of
    // its four corner luminances (the integral of the bilinear lookup over
    // the cell, so the density is positive wherever the lookup is) times
    // the mean of sin(theta) over its band, (cos theta_0 - cos theta_1) /
    // (theta_1 - theta_0): with pdf(omega) = p(s, t) / (2 pi^2 sin theta)
    // (d omega = sin theta dtheta dphi = 2 pi^2 sin theta ds dt) the density
    // in solid angle then follows the radiance.
    static std::vector<float> cell_weights(const EnvmapTexels& texels, bool sin_theta_weighted = true);
    const warp::PiecewiseConstant2D& distribution() const { return distribution_; }
    const EnvmapTexels& texels() const { return texels_; }
    const Transform& to_world() const { return to_world_; }

protected:
    // The steps the emitter zoo (renderer/emitters/zoo) replaces one at a time.
    // The distribution's points for the variates u on its unit square.
    virtual void sample_cell_points(size_t n, const Point2f* u, Point2f* s) const;
    // The distribution's density at the n points s (its unit square).
    virtual void cell_densities(size_t n, const Point2f* s, float* out) const;
    // The offset in u between the distribution's square and the image's uv
    // as sample() applies it (half a texel; pdf() always removes that).
    virtual float sample_u_offset() const { return half_texel(); }
    // Solid-angle density of the square's density: p / (2 pi^2 sin theta).
    virtual float solid_angle_density(float density, float sin_theta) const;

    float half_texel() const { return 0.5f / float(texels_.width); }

private:
    // The solid-angle densities at n points of the image and the sin theta there.
    void densities_at(size_t n, const Point2f* uv, const float* sin_theta, float* out) const;
    float density_at(const Point2f& uv, float sin_theta) const;
    // The distribution's point of a point of the image.
    Point2f square_point(const Point2f& uv) const;
    // The sample along q.wi from the lookup's radiance and the density where
    // that direction lands on the image.
    EmitterSample finish_sample(EmitterQuery& q, const Color3f& radiance, float pdf) const;

    EnvmapTexels texels_;
    float scale_;
    Transform to_world_;
    envmap_formula::Linear to_world_linear_, from_world_linear_;
    float scene_radius_;
    warp::PiecewiseConstant2D distribution_;
};

}  // namespace wb

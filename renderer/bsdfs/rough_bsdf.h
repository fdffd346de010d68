// Shared base of the microfacet BSDFs with Mitsuba's parameters
// (roughconductor, roughdielectric): the distribution and how its normals
// are sampled. The two sampling hooks are virtual so that a variant can
// change the strategy (roughdielectric's widened lobe, the zoo's defects)
// without copying the BSDF.
#pragma once

#include "renderer/bsdfs/bsdf.h"
#include "renderer/bsdfs/bsdf_kernels.h"
#include "renderer/scene/scene_node.h"
#include "renderer/warps/microfacet.h"

#include <vector>

namespace wb {

class RoughBSDF : public BSDF {
public:
    explicit RoughBSDF(const SceneNode& node);

    const MicrofacetDistribution& distribution() const { return dist_; }
    bool samples_visible_normals() const { return sample_visible_; }

protected:
    // Samples a microfacet normal for wi in the upper hemisphere.
    virtual Vector3f sample_normal(const Vector3f& wi, const Point2f& u) const;
    // Density of sample_normal(wi, .) at m (solid angle of m).
    virtual float normal_pdf(const Vector3f& wi, const Vector3f& m) const;

    std::string parameters() const;

    // The distribution as the SIMD sample kernels take it (bsdf_kernels.h).
    MicrofacetParams microfacet_params() const;
    // Whether the *_n entry points may run the SIMD kernels: this very class
    // (not a variant overriding the one-sample hooks, the zoo's defects,
    // whose own code must be what is tested).
    bool batches(const std::type_info& own_class) const;
    // A sample kernel's inputs and outputs for sample_directions_n: the one
    // wi, the variates and the directions as columns, no weights.
    static SampleInputs direction_inputs(const Vector3f& wi, const VariateColumns& u);
    static SampleArrays direction_outputs(const SampledDirections& out);

    // The arrays a sample kernel writes for n queries.
    // Kept per thread and grown, never shrunk: built per call (value-initialised
    // and freed again) they were a tenth of a cheap BSDF's chi2 test.
    struct SampleBuffers {
        static SampleBuffers& of_size(size_t n) {
            thread_local SampleBuffers buffers;
            buffers.resize(n);
            return buffers;
        }
        void resize(size_t n) {
            if (wo.size() >= n) return;
            wo.resize(n), weight.resize(n), pdf.resize(n), eta.resize(n), reflected.resize(n), status.resize(n);
        }
        SampleArrays arrays() { return {wo.data(), weight.data(), pdf.data(), status.data(), eta.data(), reflected.data()}; }
        std::vector<Vector3f> wo;
        std::vector<float> weight, pdf, eta;
        std::vector<uint8_t> reflected;
        std::vector<SampleStatus> status;
    };

    MicrofacetDistribution dist_;
    bool sample_visible_;
};

}  // namespace wb

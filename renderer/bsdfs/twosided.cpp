#include "renderer/bsdfs/twosided.h"

#include "renderer/bsdfs/factory.h"

namespace wb {
namespace {

Vector3f flip_z(const Vector3f& v) { return {v.x(), v.y(), -v.z()}; }

}  // namespace

TwoSided::TwoSided(const SceneNode& node) {
    const auto children = node.children_of("bsdf");
    if (children.empty() || children.size() > 2)
        node.fail(fmt::format("twosided expects one or two nested bsdfs, got {}", children.size()));
    front_ = create_bsdf(*children.front());
    back_ = children.size() == 2 ? std::shared_ptr<BSDF>(create_bsdf(*children.back())) : front_;
    if (front_->has_transmission() || back_->has_transmission())
        node.fail("twosided cannot wrap a transmissive bsdf");
}

const BSDF& TwoSided::side(const BSDFQuery& rec, BSDFQuery& local) const {
    local = rec;
    if (rec.wi.z() >= 0.0f) return *front_;
    local.wi = flip_z(rec.wi);
    local.wo = flip_z(rec.wo);
    return *back_;
}

Color3f TwoSided::eval(const BSDFQuery& rec) const {
    BSDFQuery local;
    const BSDF& bsdf = side(rec, local);
    return bsdf.eval(local);
}

float TwoSided::pdf(const BSDFQuery& rec) const {
    BSDFQuery local;
    const BSDF& bsdf = side(rec, local);
    return bsdf.pdf(local);
}

BSDFSample TwoSided::sample(BSDFQuery& rec, float u_lobe, const Point2f& u) const {
    BSDFQuery local;
    const BSDF& bsdf = side(rec, local);
    const BSDFSample s = bsdf.sample(local, u_lobe, u);
    const Vector3f wi = rec.wi;
    rec = local;
    rec.wi = wi;
    if (wi.z() < 0.0f) rec.wo = flip_z(local.wo);
    return s;
}

std::string TwoSided::to_string() const {
    if (front_ == back_) return fmt::format("twosided({})", front_->to_string());
    return fmt::format("twosided({}, {})", front_->to_string(), back_->to_string());
}

}  // namespace wb

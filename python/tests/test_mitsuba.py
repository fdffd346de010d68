"""warpbench.mitsuba: Mitsuba 3's BSDFs under Warpbench's checks.

Skipped, and reported by ctest as skipped, when Mitsuba is not installed
(it is tooling: nothing else needs it)."""
import numpy as np
import pytest

mi = pytest.importorskip("mitsuba", reason="Mitsuba 3 is not installed (pip install mitsuba)")
import warpbench.mitsuba  # noqa: E402

VARIANT = "llvm_ad_rgb" if "llvm_ad_rgb" in mi.variants() else "scalar_rgb"
BUDGET = dict(samples=100_000, consistency_samples=2_000, stability_samples=1_000)


def test_correct_rough_conductor_passes():
    records = warpbench.mitsuba.check({"type": "roughconductor", "alpha": 0.1}, thetas=[0, 60], variant=VARIANT,
                                      stability_thetas=[0, 85], **BUDGET)
    for r in records:
        assert r.passed, (r.name, r.reason)
    assert [r.kind for r in records].count("chi2") == 2


def test_sharp_rough_dielectric_passes_chi2():
    records = warpbench.mitsuba.check({"type": "roughdielectric", "alpha": 0.01}, thetas=[60], variant=VARIANT,
                                      kinds=["chi2"], **BUDGET)
    (r,) = records
    assert r.passed, r.reason


def test_wrong_python_bsdf_is_caught():
    mi.set_variant(VARIANT)

    class UniformPdfDiffuse(mi.BSDF):
        """Mitsuba's diffuse sampling (cosine) reporting the uniform hemisphere pdf."""

        def __init__(self, props):
            mi.BSDF.__init__(self, props)
            self.inner = mi.load_dict({"type": "diffuse"})
            self.m_components = [mi.BSDFFlags.DiffuseReflection | mi.BSDFFlags.FrontSide]
            self.m_flags = self.m_components[0]

        def sample(self, ctx, si, sample1, sample2, active=True):
            bs, weight = self.inner.sample(ctx, si, sample1, sample2, active)
            return bs, weight

        def eval(self, ctx, si, wo, active=True):
            return self.inner.eval(ctx, si, wo, active)

        def pdf(self, ctx, si, wo, active=True):
            return mi.Float(mi.warp.square_to_uniform_hemisphere_pdf(wo)) & (mi.Frame3f.cos_theta(wo) > 0)

        def to_string(self):
            return "UniformPdfDiffuse"

    mi.register_bsdf("uniform_pdf_diffuse", lambda props: UniformPdfDiffuse(props))
    records = warpbench.mitsuba.check({"type": "uniform_pdf_diffuse"}, thetas=[30], variant=VARIANT, kinds=["chi2"],
                                      **BUDGET)
    (r,) = records
    assert not r.passed and r.p_value < 1e-6


def test_dirac_bsdfs_are_refused():
    with pytest.raises(ValueError, match="Dirac"):
        warpbench.mitsuba.check({"type": "dielectric"}, variant=VARIANT)

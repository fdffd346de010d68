"""read_exr / write_exr, compare (the verdict of `warpbench diff`), render."""
import os
import re
import subprocess

import numpy as np
import pytest

import warpbench


def noisy_pair(seed, bias=1.0, size=24):
    """A smooth image and its noisy estimate with the variance of each pixel mean."""
    rng = np.random.default_rng(seed)
    y, x = np.mgrid[0:size, 0:size] / size
    truth = np.stack([0.5 + 0.3 * np.sin(6 * x), 0.2 + 0.5 * y, np.full_like(x, 0.3)], axis=2)
    variance = np.full_like(truth, 1e-4)
    estimate = bias * truth + rng.normal(0, 1e-2, truth.shape)
    return estimate.astype(np.float32), variance.astype(np.float32)


def test_exr_round_trip(tmp_path):
    color, variance = noisy_pair(1)
    path = str(tmp_path / "a.exr")
    warpbench.write_exr(path, color, variance=variance, n_eff=np.full(color.shape[:2], 16.0),
                        attributes={"spp": 16, "seed": 7, "integrator": "path"})
    f = warpbench.read_exr(path)
    np.testing.assert_array_equal(f["color"], color)
    np.testing.assert_array_equal(f["variance"], variance)
    assert f["n_eff"].shape == color.shape[:2]
    assert set(f["channels"]) == {"R", "G", "B", "variance.R", "variance.G", "variance.B", "n_eff"}
    assert f["attributes"] == {"spp": 16, "seed": 7, "integrator": "path"}
    assert not [p for p in os.listdir(tmp_path) if p != "a.exr"]  # the temporary file was renamed


def test_exr_errors_raise_with_the_message(tmp_path):
    with pytest.raises(warpbench.InputError, match="missing.exr"):
        warpbench.read_exr(str(tmp_path / "missing.exr"))
    with pytest.raises(warpbench.InputError, match=r"color: expected an \(h, w, 3\) colour array, got shape \(4, 4\)"):
        warpbench.write_exr(str(tmp_path / "b.exr"), np.zeros((4, 4)))
    with pytest.raises(warpbench.InputError, match="unknown attribute 'colour'"):
        warpbench.write_exr(str(tmp_path / "b.exr"), np.zeros((4, 4, 3)), attributes={"colour": 1})


def diff(cli, test, reference):
    p = subprocess.run([cli, "diff", test, reference], capture_output=True, text=True)
    relmse = float(re.search(r"relMSE ([0-9.e+-]+)", p.stdout).group(1))
    fraction = float(re.search(r"z-test.*: ([0-9.]+) % of", p.stdout).group(1)) / 100
    return p.returncode, relmse, fraction


@pytest.mark.parametrize("bias", [1.0, 1.1])
def test_compare_agrees_with_warpbench_diff(cli, tmp_path, bias):
    reference, variance = noisy_pair(2)
    test, test_variance = noisy_pair(3, bias)
    paths = [str(tmp_path / n) for n in ("test.exr", "reference.exr")]
    warpbench.write_exr(paths[0], test, variance=test_variance)
    warpbench.write_exr(paths[1], reference, variance=variance)
    code, relmse, fraction = diff(cli, *paths)
    from_files = warpbench.compare(*paths)
    from_arrays = warpbench.compare(test, reference, test_variance=test_variance, reference_variance=variance)
    for c in (from_files, from_arrays):
        assert ["PASS", "WARNING", "FAILURE"].index(c["verdict"]) == code
        assert c["metric"] == "z"
        assert c["metrics"]["relmse"] == pytest.approx(relmse, rel=1e-5)
        assert c["pass_fraction"] == pytest.approx(fraction, abs=1e-5)
    assert (code == 2) == (bias != 1.0)


def test_compare_size_mismatch_raises():
    with pytest.raises(warpbench.InputError, match="size"):
        warpbench.compare(np.zeros((4, 4, 3)), np.zeros((4, 5, 3)))


def test_render_is_the_cli_render(cli, source_dir, tmp_path):
    scene = os.path.join(source_dir, "scenes", "furnace", "furnace_05.xml")
    image, variance = warpbench.render(scene, spp=8, seed=4)
    again, _ = warpbench.render(scene, spp=8, seed=4, threads=1)
    assert image.shape == variance.shape and image.shape[2] == 3
    np.testing.assert_array_equal(image, again)  # same seed, any thread count
    out = str(tmp_path / "f.exr")
    subprocess.run([cli, "render", scene, "--spp", "8", "--seed", "4", "--variance", "-o", out], check=True,
                   capture_output=True)
    f = warpbench.read_exr(out)
    np.testing.assert_array_equal(f["color"], image)
    np.testing.assert_array_equal(f["variance"], variance)
    with pytest.raises(warpbench.InputError, match="nosuch.xml"):
        warpbench.render(str(tmp_path / "nosuch.xml"))

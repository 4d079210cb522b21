"""Back faces (issue 14 part 5) through the package: ``backfaces=`` on ``bake_prt`` /
``BakeOptions`` and ``render``, ``visibility=`` on ``render``, against the ``shlight`` CLI on the
same inputs (the same Rust code: the same bytes and pixels)."""
import numpy as np
import pytest

import shlight

# From below, into the bunny's open base, where primary rays meet back faces.
BELOW = "-0.02,-0.25,0,-0.02,0.1,0,0,0,1,35"


@pytest.fixture(scope="module")
def bunny(data):
    return data / "meshes" / "bun_zipper_res4.ply"


def uniform():
    """Radiance coefficients of the uniform unit light, lmax 0 (c_00 = 2√π)."""
    return np.array([[2.0 * np.sqrt(np.pi)]])


def test_bake_backfaces_matches_the_cli(cli, bunny, tmp_path):
    mesh = shlight.Mesh.load(bunny)
    two = shlight.bake_prt(mesh, lmax=2, mode="interreflected", bounces=2, samples=16)
    black = shlight.bake_prt(mesh, lmax=2, mode="interreflected", bounces=2, samples=16, backfaces="black")
    assert (two.backfaces, black.backfaces) == ("two-sided", "black")
    assert black.back_diffuse is None and two.back_diffuse.shape == two.diffuse.shape == (453, 1, 9)
    for name, t, flag in [("two", two, "two-sided"), ("black", black, "black")]:
        p = tmp_path / f"{name}.prt"
        cli.run("prt", "bake", bunny, "--lmax", 2, "--mode", "interreflected", "--bounces", 2, "--samples", 16, "--backfaces", flag, "-q", "-o", p)
        t.save(tmp_path / f"{name}_py.prt")
        assert (tmp_path / f"{name}_py.prt").read_bytes() == p.read_bytes()
        assert shlight.Transfer.load(p).backfaces == flag
    o = shlight.BakeOptions(backfaces="black")
    assert o.backfaces == "black" and "backfaces='black'" in repr(o)
    assert eval(repr(o), {"BakeOptions": shlight.BakeOptions}) == o
    assert shlight.BakeOptions().backfaces == "two-sided" and shlight.BakeOptions() != o
    with pytest.raises(ValueError, match="backfaces"):
        shlight.BakeOptions(backfaces="mirror")


def test_render_backfaces_and_visibility(cli, bunny, tmp_path):
    light = uniform()
    kw = dict(size=96, camera=BELOW, background="black", samples=16, bounces=2, albedo=0.8)
    two, info = shlight.render(bunny, light, "interreflected", return_info=True, **kw)
    black = shlight.render(bunny, light, "interreflected", backfaces="black", **kw)
    cov = info["coverage"]
    # Two-sided: no hit pixel is black; black: the back-face pixels are.
    assert cov.sum() > 500
    assert not np.any(np.all(two[cov] == 0.0, axis=-1))
    dark = np.all(black[cov] == 0.0, axis=-1).sum()
    assert dark > 100, dark
    # The CLI draws the same pixels.
    out = tmp_path / "two.pfm"
    lj = tmp_path / "u.json"
    lj.write_text('{"format": "shlight-coeffs", "version": 1, "lmax": 0, "channels": 1, "convention": "real-sh-no-condon-shortley", '
                  f'"frame": "right-handed-y-up", "quantity": "radiance", "coefficients": [[{float(2.0 * np.sqrt(np.pi))!r}]]}}')
    cli.run("render", bunny, "--light", lj, "--mode", "interreflected", "--size", 96, "--camera", BELOW, "--background", "black",
            "--samples", 16, "--bounces", 2, "--albedo", 0.8, "-q", "-o", out)
    np.testing.assert_array_equal(shlight.read_image(out), two)
    # A transfer fixes the policy: a different backfaces= is refused, naming both.
    t = info["transfer"]
    assert t.backfaces == "two-sided"
    with pytest.raises(ValueError, match="backfaces 'black' conflicts with"):
        shlight.render(bunny, light, "interreflected", prt=t, backfaces="black", size=8)
    np.testing.assert_array_equal(shlight.render(bunny, light, "interreflected", prt=t, size=96, camera=BELOW, background="black"), two)
    # visibility: mode 'reference' only; off is direct light without shadows: ρ L under a uniform light.
    off = shlight.render(bunny, light, "reference", visibility="off", spp=4, size=32, background="black", albedo=0.8)
    hit = np.any(off != 0.0, axis=-1)
    assert hit.sum() > 100 and np.allclose(off[hit], 0.8, atol=1e-4)
    with pytest.raises(ValueError, match="visibility is for mode 'reference'"):
        shlight.render(bunny, light, "shadowed", visibility="off", size=8)
    with pytest.raises(ValueError, match="leave out bounces"):
        shlight.render(bunny, light, "reference", visibility="off", bounces=1, size=8)
    with pytest.raises(ValueError, match="visibility"):
        shlight.render(bunny, light, "reference", visibility="sometimes", size=8)

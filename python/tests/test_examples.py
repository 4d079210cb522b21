"""Every script in examples/ runs from a clean clone and does what it says (small settings)."""
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

import shlight

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
NETNS = pathlib.Path(__file__).resolve().parent / "netns.sh"


def run(*args, cwd, timeout=300, prefix=()):
    env = dict(os.environ, MPLBACKEND="Agg", RAY_USAGE_STATS_ENABLED="0")
    r = subprocess.run([*prefix, sys.executable, *map(str, args)], cwd=cwd, capture_output=True, text=True, timeout=timeout, env=env)
    assert r.returncode == 0, f"{args[0]} failed ({r.returncode}):\n{r.stdout[-2000:]}\n{r.stderr[-4000:]}"
    return r.stdout


def test_every_example_is_tested():
    tested = {"project_and_plot.py", "irradiance_threejs.py", "bake_and_relight.py", "distributed_bake.py"}
    assert {p.name for p in EXAMPLES.glob("*.py")} == tested


def test_project_and_plot(tmp_path):
    out = tmp_path / "fig.png"
    run(EXAMPLES / "project_and_plot.py", "--lmax", "1,4", "--height", "32", "-o", out, cwd=tmp_path)
    img = shlight.read_image(out)
    assert img.shape[0] > 100 and img.shape[1] > 100 and img.std() > 0.05


def test_irradiance_threejs(tmp_path):
    out = tmp_path / "probe.threejs.json"
    text = run(EXAMPLES / "irradiance_threejs.py", "-o", out, cwd=tmp_path)
    assert "9-term" in text and out.is_file()
    # What it wrote is what shlight export writes for the same coefficients.
    coeffs = shlight.project_file(ROOT / "data/probes/grace_probe.hdr", 2)
    assert out.read_text() == shlight.export(coeffs, "threejs", name="grace_probe")[0]


def test_bake_and_relight(tmp_path):
    run(EXAMPLES / "bake_and_relight.py", ROOT / "data/meshes/bun_zipper_res4.ply", "--samples", "32", "--frames", "2",
        "--size", "48", "-o", tmp_path / "out", cwd=tmp_path)
    t = shlight.Transfer.load(tmp_path / "out" / "transfer.prt")
    first = np.load(tmp_path / "out" / "vertex_radiance_00.npy")
    assert first.shape == (t.vertex_count, 3)
    # Frame 0 is the unrotated light: the relighting of the saved transfer reproduces it.
    light = shlight.project_file(ROOT / "data/probes/grace_probe.hdr", 4)
    assert np.array_equal(first, t.relight(light))
    assert (tmp_path / "out" / "frame_01.png").is_file()


def test_distributed_bake(tmp_path):
    r = subprocess.run([str(NETNS), "true"], capture_output=True, text=True)
    if r.returncode != 0:
        pytest.skip(f"unshare -n is not permitted here (needs root; CI runs as root): {r.stderr.strip()}")
    text = run(EXAMPLES / "distributed_bake.py", ROOT / "data/meshes/bun_zipper_res4.ply", "--samples", "16", "--chunks", "3",
               "-o", tmp_path / "d.prt", cwd=tmp_path, prefix=(str(NETNS),))
    assert "byte-identical: True" in text

#!/usr/bin/env python3
"""shlight's path tracer against Mitsuba 3 at equal noise (BENCHMARKS.md, "Path tracer against
Mitsuba 3 (issue 17, part 3)").

Scene, the same for both renderers: the full Stanford bunny (data/meshes/bun_zipper.ply, smooth
vertex normals, two-sided Lambertian, albedo 0.8) under the Grace Cathedral probe, converted once
by `shlight convert` to a 1024x512 lat-long PFM that both renderers read (Mitsuba's `envmap`),
160x120 pixels, one explicit pinhole camera (vertical fov 30 degrees, from +z), direct light +
2 bounces (Mitsuba `path` with max_depth 4: its Russian roulette starts at depth 5, so none),
MIS of a light sample and a BSDF sample at every vertex on both sides, background black
(`hide_emitters`).

Noise: each renderer renders the scene K times with independent seeds; the per-pixel variance of
one image is the sample variance over the K images, averaged over the interior pixels (pixels
whose 3x3 neighbourhood is fully covered by the mesh in both renderers: Mitsuba jitters its
samples over the pixel, shlight shades the pixel centre, so silhouette pixels would charge
Mitsuba for antialiasing). Both estimators are unbiased, so this variance is the MSE. Time: the
path-tracing time only (shlight: the `path traced ... in T s` line, which excludes reading the
mesh and probe, the BVH build and the primary rays; Mitsuba: the `mi.render` call, the scene
loaded and -- for the llvm variant -- its kernels compiled by a warm-up render beforehand).
Efficiency = 1 / (variance x time); the table gives it relative to Mitsuba scalar_rgb ldsampler.
Threads: 2 on both sides (RAYON_NUM_THREADS=2, drjit.set_thread_count(2)).

A scene check comes first: the mean of the K-run average over the interior pixels of each
renderer, which must agree to within a few percent (a wrong environment orientation changes it by
tens of percent), and Mitsuba's with its envmap not turned by the half turn about +y that maps
its lat-long convention onto shlight's, printed so the orientation can be seen to be the right one.

Usage (from anywhere; builds nothing -- give the binaries):
  .venv/bin/python bench/pathtrace_vs_mitsuba.py --shlight target/release/shlight \
      [--before OLD_BINARY] [--spp 1024] [--runs 6] [--variants scalar_rgb,llvm_ad_rgb]

`--before` adds the rows of another shlight binary (e.g. one built from the commit before the
Sobol sampler, `git worktree add /tmp/before COMMIT && cargo build --release -p shlight
--manifest-path /tmp/before/Cargo.toml`) to the same run.
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MESH = os.path.join(ROOT, "data/meshes/bun_zipper.ply")
PROBE = os.path.join(ROOT, "data/probes/grace_probe.hdr")
ALBEDO = 0.8
FOV = 30.0


def read_pfm(path):
    """A colour PFM ("PF") as a (height, width, 3) float array, row 0 at the top."""
    with open(path, "rb") as f:
        if f.readline().strip() != b"PF":
            raise ValueError(f"{path}: not a colour PFM")
        w, h = map(int, f.readline().split())
        scale = float(f.readline())
        data = np.fromfile(f, dtype="<f4" if scale < 0 else ">f4", count=w * h * 3)
    return data.reshape(h, w, 3)[::-1].astype(np.float64)


def ply_bounds(path):
    """Bounding box of the vertices of an ASCII PLY (x y z first on each vertex line)."""
    with open(path) as f:
        n = 0
        for line in f:
            if line.startswith("element vertex"):
                n = int(line.split()[2])
            if line.strip() == "end_header":
                break
        v = np.loadtxt(f, max_rows=n, usecols=(0, 1, 2))
    return v.min(axis=0), v.max(axis=0)


def camera(width, height):
    """A camera from +z at the box centre that frames the whole box (cf. shlight's default)."""
    lo, hi = ply_bounds(MESH)
    c, half = 0.5 * (lo + hi), 0.5 * (hi - lo)
    t = np.tan(np.radians(FOV / 2))
    dist = 1.05 * (half[2] + max(half[1] / t, half[0] / (t * width / height)))
    eye = c + np.array([0.0, 0.0, dist])
    return eye, c, np.array([0.0, 1.0, 0.0])


def shlight_run(binary, latlong, cam, width, height, spp, seed, out):
    eye, target, up = cam
    cam_arg = ",".join(f"{v:.9g}" for v in [*eye, *target, *up, FOV])
    cmd = [binary, "render", MESH, "--light", latlong, "--mode", "reference", "--spp", str(spp), "--bounces", "2",
           "--seed", str(seed), "--size", f"{width}x{height}", "--camera", cam_arg, "--albedo", str(ALBEDO),
           "--background", "black", "--backfaces", "two-sided", "--sampling", "mis", "-o", out]
    env = dict(os.environ, RAYON_NUM_THREADS="2")
    r = subprocess.run(cmd, capture_output=True, text=True, env=env)
    if r.returncode != 0:
        sys.exit(f"{' '.join(cmd)} failed:\n{r.stderr}")
    m = re.search(r"path traced .* in ([0-9.]+) s:", r.stderr)
    if not m:
        sys.exit(f"no 'path traced ... in T s' line in:\n{r.stderr}")
    return read_pfm(out), float(m.group(1))


def mitsuba_scene(mi, latlong, cam, width, height, spp, sampler, turn_env):
    eye, target, up = cam
    T = mi.ScalarTransform4f
    emitter = {"type": "envmap", "filename": latlong}
    # Mitsuba's envmap puts u = 0 (the map's left edge) at -z, shlight's lat-long puts the map's
    # centre column at -z (docs/conventions.md): the same scene needs Mitsuba's map turned by a
    # half turn about +y (the scene check prints both).
    if turn_env:
        emitter["to_world"] = T().rotate([0, 1, 0], 180)
    return mi.load_dict({
        "type": "scene",
        "integrator": {"type": "path", "max_depth": 4, "hide_emitters": True},
        "sensor": {
            "type": "perspective", "fov": FOV, "fov_axis": "y",
            "to_world": T().look_at(origin=eye.tolist(), target=target.tolist(), up=up.tolist()),
            "film": {"type": "hdrfilm", "width": width, "height": height, "pixel_format": "rgba",
                     "rfilter": {"type": "box"}},
            "sampler": {"type": sampler, "sample_count": spp},
        },
        "env": emitter,
        "bunny": {"type": "ply", "filename": MESH,
                  "bsdf": {"type": "twosided", "bsdf": {"type": "diffuse", "reflectance": {"type": "rgb", "value": ALBEDO}}}},
    })


def mitsuba_runs(mi, dr, scene, spp, runs, seed0, warm_up):
    if warm_up:  # compile the llvm kernels outside the timed renders
        np.array(mi.render(scene, spp=spp, seed=10_000))
    imgs, secs = [], []
    for k in range(runs):
        t = time.perf_counter()
        img = mi.render(scene, spp=spp, seed=seed0 + k)
        if hasattr(dr, "sync_thread"):
            dr.sync_thread()
        a = np.array(img, dtype=np.float64)
        secs.append(time.perf_counter() - t)
        imgs.append(a)
    return imgs, secs


def interior(covered):
    """Pixels whose 3x3 neighbourhood is covered (image border pixels excluded)."""
    m = np.zeros_like(covered)
    c = covered
    m[1:-1, 1:-1] = np.logical_and.reduce([c[1 + dy:c.shape[0] - 1 + dy, 1 + dx:c.shape[1] - 1 + dx]
                                           for dy in (-1, 0, 1) for dx in (-1, 0, 1)])
    return m


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--shlight", default=os.path.join(ROOT, "target/release/shlight"))
    ap.add_argument("--before", help="another shlight binary to measure in the same run")
    ap.add_argument("--spp", type=int, default=1024)
    ap.add_argument("--runs", type=int, default=6, help="independent renders per renderer (K)")
    ap.add_argument("--size", default="160x120")
    ap.add_argument("--variants", default="scalar_rgb,llvm_ad_rgb")
    ap.add_argument("--check-spp", type=int, default=64, help="spp of the scene check's renders")
    a = ap.parse_args()
    width, height = map(int, a.size.split("x"))
    import drjit as dr
    import mitsuba as mi

    with tempfile.TemporaryDirectory() as tmp:
        latlong = os.path.join(tmp, "grace_latlong.pfm")
        subprocess.run([a.shlight, "convert", PROBE, "--to", "latlong", "--size", "1024x512", "-o", latlong],
                       check=True, capture_output=True)
        cam = camera(width, height)
        out = os.path.join(tmp, "out.pfm")
        print(f"host: {os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.2f}; mitsuba {mi.__version__}, "
              f"{width}x{height}, {a.spp} spp, K = {a.runs} runs each, camera eye {np.round(cam[0], 4).tolist()}")

        rows = []  # (label, images, seconds)
        binaries = [("shlight (this build)", a.shlight)] + ([("shlight --before", a.before)] if a.before else [])
        for label, b in binaries:
            res = [shlight_run(b, latlong, cam, width, height, a.spp, 1 + k, out) for k in range(a.runs)]
            rows.append((label, [r[0] for r in res], [r[1] for r in res], None))
        for variant in [v for v in a.variants.split(",") if v]:
            try:
                mi.set_variant(variant)
            except Exception as e:  # noqa: BLE001 - a variant this build lacks is reported, not fatal
                print(f"variant {variant}: unavailable ({e})")
                continue
            dr.set_thread_count(2)
            for sampler in ["ldsampler", "independent"]:
                scene = mitsuba_scene(mi, latlong, cam, width, height, a.spp, sampler, True)
                imgs, secs = mitsuba_runs(mi, dr, scene, a.spp, a.runs, 1, variant.startswith("llvm"))
                rows.append((f"Mitsuba {variant} {sampler}", [i[..., :3] for i in imgs], secs, [i[..., 3] for i in imgs]))

        # The mask: covered in every shlight image (non-zero) and fully covered (alpha 1) in Mitsuba's.
        covered = np.ones((height, width), dtype=bool)
        for label, imgs, _, alpha in rows:
            for i, img in enumerate(imgs):
                covered &= (img.sum(axis=2) > 0) if alpha is None else (alpha[i] >= 1.0 - 1e-6)
        mask = interior(covered)
        npx = int(mask.sum())

        # Scene check: means over the mask; Mitsuba with its envmap left unturned too (the wrong way).
        means = {label: np.mean(np.mean(imgs, axis=0)[mask]) for label, imgs, _, _ in rows}
        ref_label = next(l for l in means if l.startswith("Mitsuba"))
        mi.set_variant(ref_label.split()[1])
        dr.set_thread_count(2)
        turned = mitsuba_scene(mi, latlong, cam, width, height, a.check_spp, "ldsampler", False)
        turned_mean = np.mean(np.array(mi.render(turned, spp=a.check_spp, seed=1))[..., :3][mask])
        print(f"\nscene check over {npx} interior pixels (mean radiance of the {a.runs}-run average):")
        for label, m in means.items():
            print(f"  {label:40s} {m:.5f}  ({100 * (m / means[ref_label] - 1):+.2f}% vs {ref_label})")
        print(f"  {'Mitsuba, envmap not turned':40s} {turned_mean:.5f}  "
              f"({100 * (turned_mean / means[ref_label] - 1):+.2f}%; the wrong orientation)")

        # Noise and efficiency.
        base = None
        table = []
        for label, imgs, secs, _ in rows:
            stack = np.stack(imgs)
            var = np.var(stack, axis=0, ddof=1)[mask].mean()  # per pixel and channel, one image
            t = float(np.median(secs))
            eff = 1.0 / (var * t)
            table.append((label, t, var, eff))
            if label == "Mitsuba scalar_rgb ldsampler":
                base = (t, var, eff)
        if base is None:
            base = table[-1][1:]
        print(f"\n| renderer | time per {a.spp}-spp image s (median of {a.runs}) | variance per pixel | "
              f"time vs Mitsuba | variance vs Mitsuba | efficiency 1/(var x time) vs Mitsuba scalar_rgb ldsampler |")
        print("|---|---|---|---|---|---|")
        for label, t, var, eff in table:
            print(f"| {label} | {t:.2f} | {var:.3e} | {t / base[0]:.2f}x | {var / base[1]:.2f}x | **{eff / base[2]:.2f}x** |")


if __name__ == "__main__":
    main()

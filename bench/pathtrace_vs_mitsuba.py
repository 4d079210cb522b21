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
Threads: 2 on both sides (RAYON_NUM_THREADS=2, drjit.set_thread_count(2)). shlight's time includes
building its environment sampling tables; Mitsuba builds its envmap's at scene load, untimed.

Runs are interleaved: seed k renders once with every renderer, the order rotated by one from seed
to seed, so that a change of the (shared) machine's load falls on all renderers alike; the load
average is printed after each seed. Uncertainty: a bootstrap over seeds (each renderer's K runs
resampled with replacement, independently) gives the 16th-84th percentile band of the variance
ratio and of the efficiency ratio; "time vs Mitsuba" is the median of the per-seed time ratios
(runs of one seed ran next to each other).

Before the table, a scene check: the mean of the K-run average over the interior pixels of each
renderer, which must agree to within a few percent (a wrong environment orientation changes it by
tens of percent), and Mitsuba's with its envmap not turned by the half turn about +y that maps
its lat-long convention onto shlight's, printed so the orientation can be seen to be the right one.

Usage (from anywhere; builds nothing -- give the binaries):
  .venv/bin/python bench/pathtrace_vs_mitsuba.py --shlight target/release/shlight \
      [--before [LABEL=]OLD_BINARY ...] [--spp 1024] [--runs 8] [--variants scalar_rgb,llvm_ad_rgb] \
      [--json runs.json]

`--cpu-time 1,64,1024` (with e.g. `--size 80x60 --runs 3`) measures the shlight binaries alone:
CPU time of the whole command on one thread, interleaved, and the cost per sample.

`--before` (repeatable) adds the rows of another shlight binary (e.g. one built from the commit
before the Sobol sampler, `git worktree add /tmp/before COMMIT && cargo build --release -p shlight
--manifest-path /tmp/before/Cargo.toml`) to the same run.
"""
import argparse
import json
import os
import re
import resource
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


def shlight_run(binary, latlong, cam, width, height, spp, seed, out, threads=2):
    eye, target, up = cam
    cam_arg = ",".join(f"{v:.9g}" for v in [*eye, *target, *up, FOV])
    cmd = [binary, "render", MESH, "--light", latlong, "--mode", "reference", "--spp", str(spp), "--bounces", "2",
           "--seed", str(seed), "--size", f"{width}x{height}", "--camera", cam_arg, "--albedo", str(ALBEDO),
           "--background", "black", "--backfaces", "two-sided", "--sampling", "mis", "-o", out]
    env = dict(os.environ, RAYON_NUM_THREADS=str(threads))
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


def cpu_time_table(binaries, latlong, cam, width, height, spps, runs, out):
    """CPU time (user + sys of the child, one thread: the machine's load barely enters) of each
    binary's whole command at each spp, seeds 1..runs, every binary and spp in turn per seed.
    Prints the medians, and the cost per sample between the first and the last spp (the fixed
    part -- reading, the BVH, the environment tables -- cancels)."""
    cpu = {(label, spp): [] for label, _ in binaries for spp in spps}
    for k in range(runs):
        for j in range(len(binaries)):
            label, b = binaries[(j + k) % len(binaries)]
            for spp in spps:
                r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
                shlight_run(b, latlong, cam, width, height, spp, 1 + k, out, threads=1)
                r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
                cpu[label, spp].append(r1.ru_utime + r1.ru_stime - r0.ru_utime - r0.ru_stime)
        print(f"  seed {1 + k}/{runs} done, load {os.getloadavg()[0]:.2f}", flush=True)
    lo, hi = spps[0], spps[-1]
    print(f"\n| shlight | " + " | ".join(f"CPU s at {s} spp (median of {runs})" for s in spps)
          + f" | CPU ms per spp ({lo} to {hi}) |")
    print("|---|" + "---|" * (len(spps) + 1))
    for label, _ in binaries:
        med = [float(np.median(cpu[label, s])) for s in spps]
        print(f"| {label} | " + " | ".join(f"{m:.3f}" for m in med) + f" | {1000 * (med[-1] - med[0]) / (hi - lo):.2f} |")


def parse_binaries(shlight, before):
    """The shlight binaries to measure: (label, path); `--before` takes PATH or LABEL=PATH."""
    out = [("shlight (this build)", shlight)]
    for i, b in enumerate(before or []):
        label, path = b.split("=", 1) if "=" in b else (f"shlight --before{'' if i == 0 else f' {i + 1}'}", b)
        out.append((label, path))
    return out


def bootstrap(rows, mask, base_label, n_boot, seed=12345):
    """Per renderer, bootstrap replicates of (variance per pixel, median time) over its K seeds
    (seeds resampled with replacement, each renderer independently: their runs are independent),
    and of the efficiency relative to `base_label` replicate by replicate. The ddof=1 variance of
    a resample is biased low by (K-1)/K on average, the same factor for every renderer at equal K,
    so the ratios are not."""
    rng = np.random.default_rng(seed)
    reps = {}
    for label, imgs, secs, _ in rows:
        x = np.stack([img[mask] for img in imgs]).reshape(len(imgs), -1)  # K x (pixels x channels)
        t = np.asarray(secs)
        k = len(imgs)
        v_b, t_b = np.empty(n_boot), np.empty(n_boot)
        for b in range(n_boot):
            idx = rng.integers(0, k, k)
            while len(set(idx.tolist())) < 2:  # one seed K times has no variance: draw again
                idx = rng.integers(0, k, k)
            v_b[b] = np.var(x[idx], axis=0, ddof=1).mean()
            t_b[b] = np.median(t[idx])
        reps[label] = (v_b, t_b)
    vb, tb = reps[base_label]
    return {label: (v / vb, vb * tb / (v * t)) for label, (v, t) in reps.items()}


def interval(x):
    """Median and the 16th / 84th percentiles (a one-sigma band for a normal estimate)."""
    lo, med, hi = np.percentile(x, [16, 50, 84])
    return f"{med:.2f}x [{lo:.2f}, {hi:.2f}]"


def band(x):
    """The 16th / 84th percentiles alone."""
    lo, hi = np.percentile(x, [16, 84])
    return f"[{lo:.2f}, {hi:.2f}]"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--shlight", default=os.path.join(ROOT, "target/release/shlight"))
    ap.add_argument("--before", action="append", metavar="[LABEL=]BINARY",
                    help="another shlight binary to measure in the same run (may be repeated)")
    ap.add_argument("--spp", type=int, default=1024)
    ap.add_argument("--runs", type=int, default=8, help="independent renders per renderer (K), seeds 1..K")
    ap.add_argument("--size", default="160x120")
    ap.add_argument("--variants", default="scalar_rgb", help="Mitsuba variants, comma-separated (e.g. scalar_rgb,llvm_ad_rgb)")
    ap.add_argument("--check-spp", type=int, default=64, help="spp of the scene check's renders")
    ap.add_argument("--bootstrap", type=int, default=2000, help="bootstrap replicates over seeds for the intervals")
    ap.add_argument("--json", help="write every run's time and the summary to this file")
    ap.add_argument("--cpu-time", metavar="SPP,SPP,...",
                    help="instead of the comparison: CPU time of the shlight binaries alone, one thread, at these spp "
                         "(e.g. 1,64,1024 with --size 80x60 --runs 3)")
    a = ap.parse_args()
    width, height = map(int, a.size.split("x"))

    with tempfile.TemporaryDirectory() as tmp:
        latlong = os.path.join(tmp, "grace_latlong.pfm")
        subprocess.run([a.shlight, "convert", PROBE, "--to", "latlong", "--size", "1024x512", "-o", latlong],
                       check=True, capture_output=True)
        cam = camera(width, height)
        out = os.path.join(tmp, "out.pfm")
        if a.cpu_time:
            print(f"host: {os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.2f}; {width}x{height}, one thread, "
                  f"K = {a.runs} seeds", flush=True)
            spps = sorted(int(x) for x in a.cpu_time.split(","))
            cpu_time_table(parse_binaries(a.shlight, a.before), latlong, cam, width, height, spps, a.runs, out)
            return
        import drjit as dr
        import mitsuba as mi

        print(f"host: {os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.2f}; mitsuba {mi.__version__}, "
              f"{width}x{height}, {a.spp} spp, K = {a.runs} runs each, camera eye {np.round(cam[0], 4).tolist()}",
              flush=True)

        # Renderers: name -> (run(seed) -> (image, seconds, alpha or None)).
        renderers = []
        for label, b in parse_binaries(a.shlight, a.before):
            renderers.append((label, lambda seed, b=b: (*shlight_run(b, latlong, cam, width, height, a.spp, seed, out), None)))
        for variant in [v for v in a.variants.split(",") if v]:
            try:
                mi.set_variant(variant)
            except Exception as e:  # noqa: BLE001 - a variant this build lacks is reported, not fatal
                print(f"variant {variant}: unavailable ({e})")
                continue
            dr.set_thread_count(2)
            for sampler in ["ldsampler", "independent"]:
                scene = mitsuba_scene(mi, latlong, cam, width, height, a.spp, sampler, True)
                if variant.startswith("llvm"):  # compile the llvm kernels outside the timed renders
                    np.array(mi.render(scene, spp=a.spp, seed=10_000))

                def run(seed, scene=scene, variant=variant):
                    mi.set_variant(variant)
                    dr.set_thread_count(2)
                    imgs, secs = mitsuba_runs(mi, dr, scene, a.spp, 1, seed, False)
                    return imgs[0][..., :3], secs[0], imgs[0][..., 3]

                renderers.append((f"Mitsuba {variant} {sampler}", run))

        # Interleaved: seed k runs every renderer once, the order rotated by one each seed, so that
        # a change of the machine's load falls on all of them alike.
        results = {label: ([], [], []) for label, _ in renderers}
        loads = [os.getloadavg()[0]]
        t_start = time.time()
        for k in range(a.runs):
            for j in range(len(renderers)):
                label, run = renderers[(j + k) % len(renderers)]
                img, sec, alpha = run(1 + k)
                results[label][0].append(img)
                results[label][1].append(sec)
                results[label][2].append(alpha)
            loads.append(os.getloadavg()[0])
            print(f"  seed {1 + k}/{a.runs} done, {time.time() - t_start:.0f} s, load {loads[-1]:.2f}: "
                  + ", ".join(f"{l.split(' (')[0]} {results[l][1][-1]:.2f} s" for l, _ in renderers), flush=True)
        rows = [(label, imgs, secs, None if alphas[0] is None else alphas) for label, (imgs, secs, alphas) in results.items()]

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
        base_label = "Mitsuba scalar_rgb ldsampler" if "Mitsuba scalar_rgb ldsampler" in results else rows[-1][0]
        base_secs = np.asarray(results[base_label][1])
        boot = bootstrap(rows, mask, base_label, a.bootstrap)
        table = []
        for label, imgs, secs, _ in rows:
            var = np.var(np.stack(imgs), axis=0, ddof=1)[mask].mean()  # per pixel and channel, one image
            t = float(np.median(secs))
            # Interleaved runs of the same seed ran next to each other: the median of their time
            # ratios is less exposed to the load than the ratio of medians.
            paired = float(np.median(np.asarray(secs) / base_secs))
            table.append((label, t, var, paired, secs))
        base = next(r for r in table if r[0] == base_label)
        summary = []
        print(f"\nload average: {loads[0]:.2f} at the start, {np.mean(loads):.2f} mean over the seeds, "
              f"{loads[-1]:.2f} at the end; {time.time() - t_start:.0f} s of interleaved runs")
        print(f"\n| renderer | time per {a.spp}-spp image s (median of {a.runs}) | time vs Mitsuba (median of per-seed ratios) | "
              f"variance per pixel | variance vs Mitsuba [68% bootstrap] | efficiency 1/(var x time) vs {base_label} [68% bootstrap] |")
        print("|---|---|---|---|---|---|")
        for label, t, var, paired, secs in table:
            vr, er = boot[label]
            eff = (base[2] * base[1]) / (var * t)
            print(f"| {label} | {t:.2f} | {paired:.2f}x | {var:.3e} | {interval(vr)} | **{eff:.2f}x** {band(er)} |")
            summary.append({"renderer": label, "seconds": list(map(float, secs)), "median_seconds": t, "time_ratio_paired": paired,
                            "variance_per_pixel": float(var), "efficiency_vs_base": float(eff),
                            "efficiency_p16_p50_p84": list(map(float, np.percentile(er, [16, 50, 84]))),
                            "variance_ratio_p16_p50_p84": list(map(float, np.percentile(vr, [16, 50, 84])))})
        if a.json:
            with open(a.json, "w") as f:
                json.dump({"spp": a.spp, "runs": a.runs, "size": a.size, "base": base_label, "pixels": npx,
                           "loads": loads, "means": {k: float(v) for k, v in means.items()}, "rows": summary}, f, indent=1)


if __name__ == "__main__":
    main()

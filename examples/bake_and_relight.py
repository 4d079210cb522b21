"""Bake a mesh's radiance transfer once, then relight it under a turning light, in real time on
the CPU, and render a few frames.

    python examples/bake_and_relight.py [MESH] [--light PROBE] [--frames 8] [-o frames/]

1. Bake interreflected diffuse transfer (Sloan, Kautz & Snyder 2002) at lmax 4: per vertex, the
   vector T with exit radiance B = T . L for any SH lighting L (shadows and two bounces included).
2. Project the probe once (lmax 4), then turn it about +y: for each angle the per-vertex
   radiance is one Relighter call (a (vertices x 25) by (25 x 3) product plus the SH rotation),
   timed here. The .npy of each frame's vertex colours is what a real-time viewer would upload.
3. Render the frames with shlight.render(mode="interreflected", prt=transfer): the same
   transfer, interpolated per pixel, written as PNGs.
"""
import argparse
import pathlib
import time

import numpy as np

import shlight

ROOT = pathlib.Path(__file__).resolve().parents[1]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("mesh", nargs="?", default=ROOT / "data/meshes/bun_zipper_res2.ply", type=pathlib.Path)
    ap.add_argument("--light", default=ROOT / "data/probes/grace_probe.hdr", type=pathlib.Path)
    ap.add_argument("--samples", type=int, default=256, help="rays per vertex (default 256)")
    ap.add_argument("--frames", type=int, default=8, help="angles of the turning light (default 8)")
    ap.add_argument("--size", type=int, default=256, help="rendered frame size in pixels (default 256)")
    ap.add_argument("-o", "--output", default="relit", type=pathlib.Path, help="output folder")
    a = ap.parse_args()
    a.output.mkdir(parents=True, exist_ok=True)

    mesh = shlight.Mesh.load(a.mesh)

    def report(stage, done, total):
        print(f"\r{stage}: {done}/{total}", end="", flush=True)

    t0 = time.perf_counter()
    transfer = shlight.bake_prt(mesh, lmax=4, mode="interreflected", bounces=2, samples=a.samples,
                                albedo=[0.8, 0.8, 0.8], progress=report)
    print(f"\nbaked {transfer} in {time.perf_counter() - t0:.2f} s")
    transfer.save(a.output / "transfer.prt")

    light = shlight.project_file(a.light, 4)
    relighter = shlight.Relighter(transfer)
    times = []
    for k in range(a.frames):
        angle = 360.0 * k / a.frames
        t = time.perf_counter()
        colours = relighter.relight(light, f"axis-angle:0,1,0,{angle}")  # float32 (vertices, 3)
        times.append(time.perf_counter() - t)
        np.save(a.output / f"vertex_radiance_{k:02d}.npy", colours)
        image, info = shlight.render(mesh, light, "interreflected", prt=transfer, size=a.size, background="black",
                                     rotate_light=f"axis-angle:0,1,0,{angle}", return_info=True)
        # The exposure `shlight render` would give the PNG (the light's mean radiance to 0.4).
        shlight.write_image(a.output / f"frame_{k:02d}.png", image, exposure=info["exposure"])
    print(f"relit {mesh.vertex_count} vertices per frame in {1e3 * np.median(times):.3f} ms (median of {a.frames}); "
          f"frames in {a.output}/")


if __name__ == "__main__":
    main()

"""A PRT bake spread over a Ray cluster, checked byte for byte against the single-process bake.

    python examples/distributed_bake.py [MESH] [--address auto|HOST:PORT] [--chunks K]

Without --address a local Ray instance is started (and shut down at the end); with
`--address auto` the bake joins the cluster running on this machine (`ray start --head`, with
workers joined by `ray start --address=HEAD:6379`; see docs/distributed.md). Each of the K tasks
traces one vertex range with the Rust kernel; the driver combines the ranges and the
interreflection bounces. The result is the same .prt, byte for byte, as shlight.bake_prt (and
`shlight prt bake`) with the same options and seed, which this example checks.

Note: outside a private network namespace a local Ray binds to the machine's network address;
the project's tests run it inside `unshare -n` (python/tests/netns.sh).
"""
import argparse
import pathlib
import time

import shlight
import shlight.distributed

ROOT = pathlib.Path(__file__).resolve().parents[1]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("mesh", nargs="?", default=ROOT / "data/meshes/bun_zipper_res2.ply", type=pathlib.Path)
    ap.add_argument("--address", default=None, help="a running Ray cluster: auto or HOST:PORT (default: start a local one)")
    ap.add_argument("--chunks", type=int, default=None, help="tasks per round (default: 4 per CPU of the cluster)")
    ap.add_argument("--samples", type=int, default=256)
    ap.add_argument("-o", "--output", default="distributed.prt", type=pathlib.Path)
    a = ap.parse_args()

    mesh = shlight.Mesh.load(a.mesh)
    options = shlight.BakeOptions(lmax=4, mode="interreflected", bounces=2, samples=a.samples)

    info = {}
    t = time.perf_counter()
    transfer = shlight.distributed.bake_prt(mesh, options, chunks=a.chunks, address=a.address, info=info)
    t_ray = time.perf_counter() - t
    transfer.save(a.output)
    print(f"distributed: {transfer} in {t_ray:.2f} s ({info.get('tasks')} tasks on {info.get('workers')} worker processes)")

    t = time.perf_counter()
    single = shlight.bake_prt(mesh, options)
    print(f"single process: {time.perf_counter() - t:.2f} s")
    same = transfer.to_bytes() == single.to_bytes()
    print("byte-identical:", same)
    if not same:
        raise SystemExit("the distributed bake differs from the single-process bake")


if __name__ == "__main__":
    main()

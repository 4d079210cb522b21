#!/usr/bin/env python3
"""The distributed PRT bake (shlight.distributed, Ray tasks) against the single-process
shlight.bake_prt, on the same mesh, in one run.

Ray runs locally with 2 worker CPUs, inside a private network namespace with loopback only
(python/tests/netns.sh; needs root): the script re-runs itself there. It measures

* the single-process bake (threads=2) and the Ray bake (--compare-chunks tasks of 1 CPU), warm
  (BVHs already built) and cold (first bake of the session: each worker decodes the mesh and
  builds its BVH), interleaved, best of --reps, in wall time and in CPU time (user + system of
  every process in the namespace: robust to other load on the machine);
* wall and CPU time against the chunk count (tasks per round), each next to a single-process bake;
* the pieces of the Ray bake's time: object-store put, the diffuse round, the driver-side
  combine, part sizes, the workers' peak memory, the fixed cost of a task, the BVH build;

checks that every Ray bake gives the single-process bytes, and prints a JSON report (and
Markdown tables, with the extrapolation to a 64-node cluster of extrapolate() computed from
the measured figures).

    python3 bench/python/ray_bench.py                       # full bunny, 1024 samples
    python3 bench/python/ray_bench.py --modes shadowed --chunks 1,2,4,8,16,32 --reps 2 --json out.json
"""
import argparse
import hashlib
import json
import os
import pathlib
import secrets
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[2]
NETNS = ROOT / "python" / "tests" / "netns.sh"


def relaunch(argv):
    """Run this script again inside the namespace (local Ray on loopback only)."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT / "python")] + [p for p in env.get("PYTHONPATH", "").split(os.pathsep) if p])
    env["RAY_USAGE_STATS_ENABLED"] = "0"
    env["RAY_AUTH_TOKEN"] = secrets.token_hex(32)
    env["SHLIGHT_BENCH_IN_NETNS"] = "1"
    env.pop("RAY_ADDRESS", None)
    return subprocess.call([str(NETNS), sys.executable, os.path.abspath(__file__), *argv], env=env)


def ns_cpu():
    """CPU seconds (user + system) used so far by each live process in this PID namespace (the
    driver, Ray's GCS server, raylet and workers), by pid. Robust to other load on the machine,
    unlike wall time."""
    tick = os.sysconf("SC_CLK_TCK")
    out = {}
    for p in os.listdir("/proc"):
        if p.isdigit():
            try:
                with open(f"/proc/{p}/stat") as f:
                    fields = f.read().rsplit(")", 1)[1].split()
                out[int(p)] = (int(fields[11]) + int(fields[12])) / tick  # utime, stime
            except (OSError, IndexError, ValueError):
                pass
    return out


def cpu_since(before):
    """CPU seconds used since `before` (an ns_cpu()): the growth of the processes alive at both
    ends, plus all of those started since. A process that exited in between (Ray retires idle
    workers when a task needs another resource shape) is not counted: it was idle."""
    now = ns_cpu()
    return sum(c - before.get(p, 0.0) for p, c in now.items() if c >= before.get(p, 0.0))


def sha(b):
    return hashlib.sha256(b).hexdigest()


def extrapolate(report, nodes=64, cores=32, bandwidth=1.25e9, tasks_per_node=4, scales=(1, 100)):
    """What `nodes` nodes of `cores` cores would take: an EXTRAPOLATION from the measured
    per-vertex cost, not a measurement. Assumptions: the per-vertex cost (core-seconds) is
    constant (the same rays per vertex; BVH depth growth ignored), the same per core as here, and
    splits perfectly over a task's threads; tasks of `cores` CPUs (one worker, one BVH per node),
    `tasks_per_node` per node, plus one task's length as the tail of the round; the mesh pulled by
    every node from the driver's node over one `bandwidth` link (bytes/s; 10 GbE; a star, the worst
    case) and the parts pulled back over it; each node builds its BVH once (the measured 1-thread
    build); the measured per-task overhead paid serially by the driver; the driver-side combine
    and assemble as measured here (2 threads), linear in the mesh size."""
    out = []
    for scale in scales:
        for mode, r in report["modes"].items():
            s = r["summary"]
            nv = report["vertices"] * scale
            chunks = min(nv, tasks_per_node * nodes)
            core_seconds = s["single_warm_cpu"] * scale  # the single-process bake's CPU time
            b = {
                "mesh": s["put_seconds"] * scale + report["mesh_bytes"] * scale * nodes / bandwidth,
                "bvh": report["bvh_build_seconds"][1] * scale,
                "compute": core_seconds / (nodes * cores) + core_seconds / (chunks * cores),
                "tasks": chunks * max(report["per_task_seconds"], 0.0),
                "parts": s["part_bytes"] * scale / bandwidth,
                "combine": (s["combine_seconds"] + s["assemble_seconds"]) * scale,
            }
            out.append({"mesh": f"{report['vertices'] * scale} vertices ({scale}x)", "mode": mode, "nodes": nodes, "cores": cores,
                        "chunks": chunks, "core_seconds": core_seconds, "single_2_threads": s["single_warm"] * scale,
                        "total": sum(b.values()), "breakdown": b})
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--mesh", default=str(ROOT / "data" / "meshes" / "bun_zipper.ply"))
    ap.add_argument("--samples", type=int, default=1024)
    ap.add_argument("--modes", default="shadowed,interreflected")
    ap.add_argument("--chunks", default="1,2,4,8,16,32", help="chunk counts of the table (shadowed mode)")
    ap.add_argument("--compare-chunks", type=int, default=8, help="chunk count of the Ray-vs-single-process comparison")
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--cpus", type=int, default=2, help="worker CPUs of the local Ray instance (and the baseline's threads)")
    ap.add_argument("--json", default=None, help="also write the report here")
    a = ap.parse_args()
    if os.environ.get("SHLIGHT_BENCH_IN_NETNS") != "1":
        sys.exit(relaunch(sys.argv[1:]))

    import ray
    import shlight
    import shlight.distributed as sd

    report = {"mesh": a.mesh, "samples": a.samples, "cpus": a.cpus, "loadavg_start": os.getloadavg()}
    tmp = tempfile.mkdtemp(prefix="shlbench")
    t0 = time.perf_counter()
    ray.init(num_cpus=a.cpus, include_dashboard=False, _node_ip_address="127.0.0.1", _temp_dir=os.path.join(tmp, "ray"),
             log_to_driver=False, configure_logging=False)
    report["ray_init_seconds"] = time.perf_counter() - t0
    mesh = shlight.Mesh.load(a.mesh)
    nv = mesh.vertex_count
    report["vertices"], report["triangles"] = nv, mesh.triangle_count
    report["mesh_bytes"] = len(mesh.to_bytes())

    # The BVH build alone (an unshadowed lmax-0 bake traces nothing; fresh mesh minus warm mesh).
    bvh = {}
    for th in (1, a.cpus):
        best = None
        for _ in range(3):
            m = shlight.Mesh.load(a.mesh)
            t = time.perf_counter(); shlight.bake_prt(m, mode="unshadowed", lmax=0, threads=th); cold = time.perf_counter() - t
            t = time.perf_counter(); shlight.bake_prt(m, mode="unshadowed", lmax=0, threads=th); warm = time.perf_counter() - t
            best = min(best or 1e9, cold - warm)
        bvh[th] = best
    report["bvh_build_seconds"] = bvh

    def single(opts, fresh):
        m = shlight.Mesh.load(a.mesh) if fresh else mesh
        c, t = ns_cpu(), time.perf_counter()
        tr = shlight.bake_prt(m, opts, threads=a.cpus)
        return time.perf_counter() - t, cpu_since(c), tr

    def distributed(opts, chunks, cpus_per_task=1):
        info = {}
        c, t = ns_cpu(), time.perf_counter()
        tr = sd.bake_prt(mesh, opts, chunks=chunks, cpus_per_task=cpus_per_task, info=info)
        return time.perf_counter() - t, cpu_since(c), tr, info

    report["modes"] = {}
    cold_done = False
    for mode in a.modes.split(","):
        opts = shlight.BakeOptions(mode=mode, samples=a.samples)
        r = {"single_warm": [], "single_cold": [], "ray": [], "infos": []}
        _, _, ref = single(opts, fresh=False)  # also builds the driver-side mesh's BVH
        ref = sha(ref.to_bytes())
        for rep in range(a.reps + (0 if cold_done else 1)):
            t, c, tr, info = distributed(opts, a.compare_chunks)
            assert sha(tr.to_bytes()) == ref, f"{mode}: the Ray bake differs from bake_prt"
            if not cold_done:
                r["ray_cold"] = [t, c]
                cold_done = True
            else:
                r["ray"].append([t, c])
                r["infos"].append(info)
            r["single_warm"].append(list(single(opts, fresh=False)[:2]))
            r["single_cold"].append(list(single(opts, fresh=True)[:2]))
        best = min(range(len(r["ray"])), key=lambda k: r["ray"][k][0])
        i = r["infos"][best]
        sw = min(x[0] for x in r["single_warm"])
        swc = min(x[1] for x in r["single_warm"])
        rw = min(x[0] for x in r["ray"])
        rwc = min(x[1] for x in r["ray"])
        r["summary"] = {
            "single_warm": sw, "single_warm_cpu": swc, "single_cold": min(x[0] for x in r["single_cold"]),
            "ray_warm": rw, "ray_warm_cpu": rwc,
            "overhead_wall": rw / sw - 1, "overhead_cpu": rwc / swc - 1,
            "put_seconds": i["put_seconds"], "diffuse_seconds": i["diffuse_seconds"], "combine_seconds": i["combine_seconds"],
            "assemble_seconds": i["assemble_seconds"], "part_bytes": i["part_bytes"], "task_seconds_sum": sum(i["task_seconds"]),
            "worker_max_rss": i["worker_max_rss"], "prt_bytes": len(tr.to_bytes()), "loadavg": os.getloadavg()[0],
        }
        if "ray_cold" in r:
            r["summary"]["ray_cold"] = r["ray_cold"][0]
        # The driver-side combine alone, from parts computed once (2 threads, as the driver has here).
        parts = [shlight._bake_diffuse_range(mesh, opts, s, e, threads=a.cpus) for s, e in sd._ranges(nv, a.compare_chunks)]
        tc = []
        for _ in range(3):
            t = time.perf_counter(); shlight._bake_combine(mesh, opts, parts, threads=a.cpus); tc.append(time.perf_counter() - t)
        r["summary"]["combine_only_seconds"] = min(tc)
        del parts
        report["modes"][mode] = r
        print(json.dumps({mode: r["summary"]}), file=sys.stderr, flush=True)

    # Wall and CPU time against the chunk count (shadowed), 1 CPU per task; plus one 2-CPU task.
    opts = shlight.BakeOptions(mode="shadowed", samples=a.samples)
    ref = sha(shlight.bake_prt(mesh, opts, threads=a.cpus).to_bytes())
    table = []
    configs = [(k, 1) for k in map(int, a.chunks.split(","))] + [(1, a.cpus)] if a.chunks else []
    for k, c in configs:
        # Each Ray bake next to a single-process one, so that the ratio survives a noisy machine.
        ts, singles, infos = [], [], []
        for _ in range(max(1, a.reps - 1)):
            t, cpu, tr, info = distributed(opts, k, c)
            assert sha(tr.to_bytes()) == ref, f"{k} chunks: the Ray bake differs from bake_prt"
            ts.append([t, cpu])
            infos.append(info)
            singles.append(list(single(opts, fresh=False)[:2]))
        b = min(range(len(ts)), key=lambda j: ts[j][0])
        row = {"chunks": k, "cpus_per_task": c, "seconds": ts[b][0], "cpu": min(x[1] for x in ts),
               "single_seconds": min(x[0] for x in singles), "single_cpu": min(x[1] for x in singles),
               "diffuse_seconds": infos[b]["diffuse_seconds"], "combine_seconds": infos[b]["combine_seconds"],
               "workers": infos[b]["workers"], "loadavg": os.getloadavg()[0]}
        row["ratio"] = row["seconds"] / row["single_seconds"]
        row["cpu_ratio"] = row["cpu"] / row["single_cpu"]
        table.append(row)
        print(json.dumps(row), file=sys.stderr, flush=True)
    report["chunk_table"] = table

    # What one task costs beyond its work: a tiny mesh, no rays (unshadowed), 1 vs 64 tasks.
    small = shlight.Mesh.load(str(ROOT / "data" / "meshes" / "bun_zipper_res4.ply"))
    uo = shlight.BakeOptions(mode="unshadowed")
    per = {}
    for k in (1, 64):
        ts = []
        for _ in range(5):
            t = time.perf_counter(); sd.bake_prt(small, uo, chunks=k); ts.append(time.perf_counter() - t)
        per[k] = min(ts)
    report["tiny_bake_seconds"] = per
    report["per_task_seconds"] = (per[64] - per[1]) / 63
    report["loadavg_end"] = os.getloadavg()
    ray.shutdown()
    shutil.rmtree(tmp, ignore_errors=True)
    report["extrapolation"] = extrapolate(report)

    # Markdown.
    print(f"| mode | single process, {a.cpus} threads: wall s / CPU s | Ray, {a.compare_chunks} tasks x 1 CPU: wall s / CPU s | Ray cold wall s | overhead wall / CPU | driver combine s | parts MB |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for mode, r in report["modes"].items():
        s = r["summary"]
        cold = f"{s['ray_cold']:.2f}" if "ray_cold" in s else "-"
        print(f"| {mode} | {s['single_warm']:.2f} / {s['single_warm_cpu']:.2f} | {s['ray_warm']:.2f} / {s['ray_warm_cpu']:.2f} | {cold} | "
              f"{100 * s['overhead_wall']:+.1f}% / {100 * s['overhead_cpu']:+.1f}% | {s['combine_seconds']:.3f} | {s['part_bytes'] / 1e6:.1f} |")
    print()
    print("| chunks | CPUs per task | Ray wall s | single wall s (same minute) | wall ratio | Ray CPU s | single CPU s | CPU ratio |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|")
    for row in table:
        print(f"| {row['chunks']} | {row['cpus_per_task']} | {row['seconds']:.2f} | {row['single_seconds']:.2f} | {row['ratio']:.3f} | "
              f"{row['cpu']:.2f} | {row['single_cpu']:.2f} | {row['cpu_ratio']:.3f} |")
    print()
    print("| mesh | mode | single process, 2 threads (measured or scaled) s | 64 nodes x 32 cores (256 tasks of 32 CPUs), estimated s | of which: mesh + BVH / compute / tasks / parts back / combine |")
    print("|---|---|---:|---:|---|")
    for e in report["extrapolation"]:
        b = e["breakdown"]
        print(f"| {e['mesh']} | {e['mode']} | {e['single_2_threads']:.1f} | {e['total']:.2f} | "
              f"{b['mesh'] + b['bvh']:.3f} / {b['compute']:.3f} / {b['tasks']:.3f} / {b['parts']:.3f} / {b['combine']:.3f} |")
    if a.json:
        pathlib.Path(a.json).write_text(json.dumps(report, indent=1))
    print(json.dumps(report))


if __name__ == "__main__":
    main()

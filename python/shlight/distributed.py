"""PRT bakes that scale out on Ray: the same bake as :func:`shlight.bake_prt`, split into vertex
ranges that run as Ray tasks, with the same bytes as a result.

A bake is the Rust library's own split-bake steps (``crates/transfer/src/bake.rs``):

1. the mesh and the options go into Ray's object store once (``ray.put``);
2. round 1: ``chunks`` tasks, each tracing the diffuse pass over one contiguous vertex range
   (direct transfer and, when interreflecting, the gather rows of its blocked rays);
3. the driver combines the parts (the albedo and the bounces: sparse products, cheap);
4. round 2 (``glossy=True`` only): ``chunks`` tasks, each baking the glossy matrices of one range
   from the total diffuse transfer (put in the object store once);
5. the driver assembles the ``.prt``.

Every vertex draws from its own random stream, so any split gives exactly the bytes of
``shlight.bake_prt`` (and of ``shlight prt bake``) with the same options, seed and backend.

Each task asks Ray for ``cpus_per_task`` CPUs and runs the Rust thread pool with that many
threads. The ray tracer's acceleration structure (BVH) is not shipped: an Embree BVH cannot be
serialized, so each worker process builds it once, on its first task for a mesh, and keeps it for
the tasks that follow (a module-level cache of the decoded Mesh, which caches its tracers per
backend): ``chunks`` tasks on two workers build two BVHs, not ``chunks``.

Ray is imported only when a bake starts: ``import shlight`` does not need it
(``pip install shlight[distributed]`` installs it). Command line::

    python -m shlight.distributed bake bunny.ply --samples 1024 --chunks 64 --address auto -o bunny.prt

See docs/distributed.md.
"""
from __future__ import annotations

import argparse
import collections
import hashlib
import os
import sys
import time
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple

from . import _shlight

__all__ = ["bake_prt", "main"]

# Decoded meshes in this (worker) process, by content digest: the Mesh object keeps the tracers
# (BVHs) it built, per backend, so tasks after the first on this worker reuse them. A few entries
# only, least recently used first out.
_MESHES: "collections.OrderedDict[str, object]" = collections.OrderedDict()
_MESH_CACHE_SIZE = 4

Progress = Callable[[str, int, int], object]


def _digest(mesh) -> str:
    """Content digest of everything a bake reads from the mesh (positions, normals, triangles,
    albedo, the welded flag): the raw encoding pickling uses."""
    return hashlib.blake2b(mesh.to_bytes(), digest_size=16).hexdigest()


def _worker_mesh(key: str, boxed_ref) -> Tuple[object, bool]:
    """The mesh for ``key`` in this process, fetched from the object store on first use.
    Returns (mesh, fetched)."""
    m = _MESHES.get(key)
    if m is not None:
        _MESHES.move_to_end(key)
        return m, False
    import ray

    m = ray.get(boxed_ref[0])
    _MESHES[key] = m
    while len(_MESHES) > _MESH_CACHE_SIZE:
        _MESHES.popitem(last=False)
    return m, True


def _task_threads(requested: int) -> int:
    """Threads for this task: the CPUs Ray assigned to it (what it asked for, as a fallback)."""
    try:
        import ray

        cpus = ray.get_runtime_context().get_assigned_resources().get("CPU")
        if cpus:
            return max(1, int(round(cpus)))
    except Exception:  # pragma: no cover - outside a task, or an older Ray
        pass
    return max(1, int(requested))


def _task_info(t0: float, fetched: bool, threads: int) -> dict:
    try:
        import resource

        rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
    except Exception:  # pragma: no cover - not on Unix
        rss = 0
    return {"pid": os.getpid(), "fetched": fetched, "seconds": time.perf_counter() - t0, "threads": threads, "max_rss": rss}


def _diffuse_task(key, boxed_mesh, options, start, end, cpus):
    """Round 1 (runs in a worker): one range of the diffuse pass, as DiffusePart bytes."""
    t0 = time.perf_counter()
    mesh, fetched = _worker_mesh(key, boxed_mesh)
    threads = _task_threads(cpus)
    part = _shlight._bake_diffuse_range(mesh, options, start, end, threads=threads)
    return part, _task_info(t0, fetched, threads)


def _glossy_task(key, boxed_mesh, options, total, start, end, cpus):
    """Round 2 (runs in a worker): the glossy matrices of one range."""
    t0 = time.perf_counter()
    mesh, fetched = _worker_mesh(key, boxed_mesh)
    threads = _task_threads(cpus)
    g = _shlight._bake_glossy_range(mesh, options, total, start, end, threads=threads)
    return g, _task_info(t0, fetched, threads)


_REMOTE: Dict[str, Any] = {}


def _remote(fn, cpus: int):
    import ray

    r = _REMOTE.get(fn.__name__)
    if r is None:
        # Ray's defaults: an exception raised in a task is not retried (they are deterministic);
        # a task whose worker or node died is retried, which is safe (a range's bytes do not
        # depend on where it runs).
        r = _REMOTE[fn.__name__] = ray.remote(fn)
    return r.options(num_cpus=cpus)


def _import_ray():
    try:
        import ray
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError("shlight.distributed needs Ray: pip install 'ray>=2.9' (or shlight[distributed])") from e
    return ray


def _unwrap(e: BaseException) -> BaseException:
    """The exception a task raised, as its own type and message (not Ray's RayTaskError)."""
    import ray

    if isinstance(e, ray.exceptions.RayTaskError):
        cause = getattr(e, "cause", None)
        if isinstance(cause, BaseException):
            return cause
        try:
            return e.as_instanceof_cause()
        except Exception:  # pragma: no cover
            return e
    return e


def _gather(ray, refs: List, stage: str, progress: Optional[Progress]) -> List:
    """Wait for all `refs`, reporting progress(stage, done, total) as tasks finish; on any error
    (a task's, the callback's, Ctrl-C) cancel the tasks still outstanding and raise it."""
    total = len(refs)
    index = {r: k for k, r in enumerate(refs)}
    results: List = [None] * total
    pending = list(refs)
    done = 0
    try:
        if progress is not None:
            progress(stage, 0, total)
        while pending:
            ready, pending = ray.wait(pending, num_returns=len(pending), timeout=0.2, fetch_local=False)
            if ready:
                # Raises a failed task's error now rather than after the slowest range.
                for r, v in zip(ready, ray.get(ready)):
                    results[index[r]] = v
                done += len(ready)
                if progress is not None:
                    progress(stage, done, total)
        return results
    except BaseException as e:
        for r in pending:
            try:
                ray.cancel(r)
            except Exception:  # pragma: no cover - already finished or gone
                pass
        u = _unwrap(e)
        if u is e:
            raise
        raise u from None


def _ranges(vertices: int, chunks: int) -> List[Tuple[int, int]]:
    """`chunks` contiguous ranges tiling 0..vertices, sizes differing by at most one."""
    return [(k * vertices // chunks, (k + 1) * vertices // chunks) for k in range(chunks)]


def _connect(ray, address: Optional[str]) -> bool:
    """Use the running Ray session, or ray.init(address=address). True when this call started it."""
    if ray.is_initialized():
        return False
    if address is None:
        ray.init(include_dashboard=False)
    else:
        ray.init(address=address)
    return True


def _options(options, kwargs) -> "_shlight.BakeOptions":
    if options is not None:
        if kwargs:
            raise ValueError("give either options= or keyword options, not both")
        if not isinstance(options, _shlight.BakeOptions):
            raise TypeError(f"options: expected shlight.BakeOptions, got {type(options).__name__}")
        return options
    return _shlight.BakeOptions(**kwargs)


def _positive_int(name: str, v) -> int:
    if isinstance(v, bool) or not isinstance(v, int):
        raise TypeError(f"{name}: expected an int, got {type(v).__name__}")
    if v < 1:
        raise ValueError(f"{name}={v}: must be at least 1")
    return v


def _bake(
    mesh,
    options,
    ranges: Optional[Sequence[Tuple[int, int]]],
    *,
    cpus_per_task: int = 1,
    address: Optional[str] = None,
    progress: Optional[Progress] = None,
    driver_threads: Optional[int] = None,
    info: Optional[dict] = None,
):
    """The distributed bake over the given vertex ranges (they must tile 0..V; checked by the
    library; None: four per CPU slot of the cluster). Returns the Transfer; fills `info` (a dict)
    with timings and counters."""
    ray = _import_ray()
    t_start = time.perf_counter()
    started = _connect(ray, address)
    try:
        if ranges is None:
            slots = int(ray.cluster_resources().get("CPU", 1)) // cpus_per_task
            nv = mesh.vertex_count
            ranges = _ranges(nv, max(1, min(4 * max(1, slots), nv)))
        t_connected = time.perf_counter()
        stats: Dict[str, Any] = {"connect_seconds": t_connected - t_start, "tasks": len(ranges), "cpus_per_task": cpus_per_task}
        key = _digest(mesh)
        mesh_ref = ray.put(mesh)
        opt_ref = ray.put(options)
        stats["put_seconds"] = time.perf_counter() - t_connected
        t0 = time.perf_counter()
        task = _remote(_diffuse_task, cpus_per_task)
        refs = [task.remote(key, [mesh_ref], opt_ref, a, b, cpus_per_task) for a, b in ranges]
        out = _gather(ray, refs, "diffuse", progress)
        parts = [p for p, _ in out]
        infos = [i for _, i in out]
        stats["diffuse_seconds"] = time.perf_counter() - t0
        stats["part_bytes"] = sum(len(p) for p in parts)
        t0 = time.perf_counter()
        total = _shlight._bake_combine(mesh, options, parts, threads=driver_threads)
        del parts
        stats["combine_seconds"] = time.perf_counter() - t0
        glossy = []
        if options.glossy:
            t0 = time.perf_counter()
            total_ref = ray.put(total)
            task = _remote(_glossy_task, cpus_per_task)
            refs = [task.remote(key, [mesh_ref], opt_ref, total_ref, a, b, cpus_per_task) for a, b in ranges]
            out = _gather(ray, refs, "glossy", progress)
            glossy = [g for g, _ in out]
            infos += [i for _, i in out]
            stats["glossy_seconds"] = time.perf_counter() - t0
        t0 = time.perf_counter()
        result = _shlight._bake_assemble(mesh, options, total, glossy)
        stats["assemble_seconds"] = time.perf_counter() - t0
        stats["total_seconds"] = time.perf_counter() - t_start
        stats["workers"] = len({i["pid"] for i in infos})
        stats["mesh_fetches"] = sum(i["fetched"] for i in infos)
        stats["task_seconds"] = [i["seconds"] for i in infos]
        stats["task_pids"] = [i["pid"] for i in infos]
        stats["task_fetched"] = [i["fetched"] for i in infos]
        stats["worker_max_rss"] = max((i["max_rss"] for i in infos), default=0)
        if info is not None:
            info.update(stats)
        return result
    finally:
        if started:
            ray.shutdown()


def bake_prt(
    mesh,
    options=None,
    *,
    chunks: Optional[int] = None,
    cpus_per_task: int = 1,
    address: Optional[str] = None,
    progress: Optional[Progress] = None,
    driver_threads: Optional[int] = None,
    info: Optional[dict] = None,
    **kwargs,
):
    """bake_prt(mesh, options=None, *, chunks=None, cpus_per_task=1, address=None, progress=None,
    driver_threads=None, info=None, **options)

    Bake per-vertex PRT transfer as Ray tasks: the bytes of ``shlight.bake_prt(mesh, options)``
    (same options, seed and backend), the work spread over a Ray cluster. Options as
    ``shlight.BakeOptions`` (or its keywords: lmax, mode, samples, bounces, glossy, glossy_samples,
    albedo, seed, offset, backend).

    chunks: the number of tasks per round, each over one contiguous vertex range (default: four
    per CPU slot of the cluster, ``4 * CPUs // cpus_per_task``; at most the vertex count).
    cpus_per_task: CPUs each task asks Ray for; its Rust thread pool gets the CPUs Ray assigned.
    address: used only when Ray is not initialized yet in this process: None starts a local Ray
    instance, "auto" joins the cluster running on this machine, "HOST:PORT" a remote one. A Ray
    session this call started is shut down at the end; one it joined is left running.
    progress: progress(stage, done, total), called as tasks finish (stage "diffuse", then "glossy"
    with glossy=True), counting tasks. An exception it raises cancels the bake.
    driver_threads: threads of the combine step, run in this process (default: all cores).
    info: a dict to fill with timings (seconds) and counters (tasks, workers, mesh_fetches: how
    many worker processes decoded the mesh and built its BVH).

    An error inside a task is raised here as the same exception (type and message) as the
    single-process call would raise. Ctrl-C cancels the outstanding tasks and raises
    KeyboardInterrupt. Returns a Transfer.
    """
    if not isinstance(mesh, _shlight.Mesh):
        raise TypeError(f"mesh: expected shlight.Mesh, got {type(mesh).__name__}")
    o = _options(options, kwargs)
    cpus_per_task = _positive_int("cpus_per_task", cpus_per_task)
    if chunks is not None:
        chunks = _positive_int("chunks", chunks)
    ranges = None if chunks is None else _ranges(mesh.vertex_count, max(1, min(chunks, mesh.vertex_count)))
    return _bake(mesh, o, ranges, cpus_per_task=cpus_per_task, address=address, progress=progress, driver_threads=driver_threads, info=info)


# ---------------------------------------------------------------------------------------------
# Command line: python -m shlight.distributed bake ...

_PROG = "python -m shlight.distributed"

_EXAMPLES = f"""Examples:
  {_PROG} bake bunny.ply --mode shadowed --samples 1024 --chunks 16 -o bunny.prt
  {_PROG} bake bunny.ply --mode interreflected --bounces 3 --albedo 0.8,0.7,0.6 --address auto -o bunny.prt
  {_PROG} bake dragon.ply --glossy --lmax 4 --chunks 256 --cpus-per-task 4 --address HEAD:6379 -o dragon.prt

The options are those of `shlight prt bake`; the file is byte-identical to its output with the
same options (and backend). --address: auto joins the Ray cluster on this machine (`ray start
--head`), HOST:PORT a remote one; without it a local Ray instance is started for the bake."""


class _Usage(Exception):
    """A usage error found after parsing (exit 2)."""


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog=_PROG, description="PRT bakes as Ray tasks: the same .prt as `shlight prt bake`, spread over a Ray cluster.")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True
    b = sub.add_parser(
        "bake",
        help="bake diffuse (and optionally glossy) transfer into a .prt file, on Ray",
        description="Bake diffuse transfer vectors (and optionally glossy transfer matrices) into a .prt file, the vertex ranges running as Ray tasks.",
        epilog=_EXAMPLES,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    b.add_argument("mesh", help="mesh file (.obj, .ply, .gltf, .glb)")
    b.add_argument("--lmax", type=int, default=4, help="highest SH degree (0..=16; glossy 0..=8) [4]")
    b.add_argument("--samples", type=int, default=256, help="rays per vertex (diffuse pass; stratified) [256]")
    b.add_argument("--mode", default="shadowed", help="unshadowed | shadowed | interreflected [shadowed]")
    b.add_argument("--bounces", type=int, default=None, help="interreflection bounces (interreflected mode; default 3 there)")
    b.add_argument("--glossy", action="store_true", help="also bake glossy transfer matrices ((lmax+1)^2 x (lmax+1)^2 per vertex)")
    b.add_argument("--glossy-samples", type=int, default=None, help="rays per vertex of the glossy pass (whole sphere; default --samples)")
    b.add_argument("--albedo", default=None, help="one value (grey transfer) or r,g,b, each in [0,1]; default: the mesh's vertex colours if it has them, else 1")
    b.add_argument("--seed", type=int, default=1, help="seed of the stratified directions [1]")
    b.add_argument("--backend", default=None, help="ray-tracing backend: obvhs or embree (default: the fastest compiled in)")
    b.add_argument("--weld", action="store_true", help="merge vertices with identical positions when loading")
    b.add_argument("--offset", type=float, default=None, help="ray origin offset in model units (default 1e-5 of the model's size)")
    b.add_argument("--chunks", type=int, default=None, help="tasks per round (contiguous vertex ranges) [4 per CPU slot of the cluster]")
    b.add_argument("--cpus-per-task", type=int, default=1, help="CPUs per task (its thread count) [1]")
    b.add_argument("--address", default=None, help="Ray cluster: auto | HOST:PORT (default: start a local Ray instance)")
    b.add_argument("-q", "--quiet", action="store_true", help="no progress and no summary")
    b.add_argument("-o", "--output", required=True, help="output .prt file (written atomically)")
    return p


def _parse_floats(what: str, s: str) -> List[float]:
    """Comma-separated finite numbers, with the CLI's messages."""
    import math

    out = []
    for t in s.split(","):
        t = t.strip()
        try:
            v = float(t)
        except ValueError:
            raise ValueError(f"{what}: '{t}' is not a number (in '{s}')") from None
        if not math.isfinite(v):
            raise ValueError(f"{what}: '{t}' is not finite")
        out.append(v)
    return out


def _run_bake(a) -> None:
    if a.chunks is not None and a.chunks < 1:
        raise _Usage(f"--chunks {a.chunks}: must be at least 1")
    if a.cpus_per_task < 1:
        raise _Usage(f"--cpus-per-task {a.cpus_per_task}: must be at least 1")
    for name in ("lmax", "samples", "bounces", "glossy_samples", "seed"):
        v = getattr(a, name)
        if v is not None and v < 0:
            raise _Usage(f"--{name.replace('_', '-')} {v}: must not be negative")
    mode = a.mode
    if a.bounces is not None and mode != "interreflected":
        # As `shlight prt bake`: --bounces only goes with --mode interreflected.
        try:
            shown = _shlight.BakeOptions(mode=mode).mode
        except ValueError as e:
            raise ValueError(f"--{e}") from None
        raise ValueError(f"--bounces {a.bounces} needs --mode interreflected (mode is {shown})")
    albedo = _parse_floats("--albedo", a.albedo) if a.albedo is not None else None
    try:
        opts = _shlight.BakeOptions(
            lmax=a.lmax, mode=mode, samples=a.samples, bounces=a.bounces, glossy=a.glossy, glossy_samples=a.glossy_samples,
            albedo=albedo, seed=a.seed, offset=a.offset, backend=a.backend,
        )
    except ValueError as e:
        msg = str(e)
        if msg.startswith(("mode:", "albedo:")):
            msg = "--" + msg
        raise ValueError(msg) from None
    mesh = _shlight.Mesh.load(a.mesh, weld=a.weld)
    progress = None
    if not a.quiet:
        def progress(stage, done, total):
            _BAR["open"] = done < total
            print(f"\r{stage}: {done}/{total} tasks", end="" if done < total else "\n", file=sys.stderr, flush=True)
    info: dict = {}
    t = bake_prt(mesh, opts, chunks=a.chunks, cpus_per_task=a.cpus_per_task, address=a.address, progress=progress, info=info)
    t.save(a.output)
    if not a.quiet:
        h = t.header
        bounces = f", {h['bounces']} bounces" if h["bounces"] else ""
        print(
            f"baked {h['vertices']} vertices ({h['mode']} mode{bounces}, lmax {h['lmax']}, {h['channels']} channel(s)) on Ray: "
            f"{info['tasks']} task(s) per round x {info['cpus_per_task']} CPU(s), {info['workers']} worker(s), "
            f"{info['mesh_fetches']} BVH build(s)",
            file=sys.stderr,
        )
        print(
            f"  diffuse {info['diffuse_seconds']:.2f} s, combine {info['combine_seconds']:.2f} s"
            + (f", glossy {info['glossy_seconds']:.2f} s" if "glossy_seconds" in info else "")
            + f"; total {info['total_seconds']:.2f} s; wrote {a.output} ({os.path.getsize(a.output)} bytes)",
            file=sys.stderr,
        )


_BAR = {"open": False}  # a progress line without its newline yet


def _fail(msg: str) -> None:
    if _BAR["open"]:
        print(file=sys.stderr)
        _BAR["open"] = False
    print(f"{_PROG}: error: {msg}", file=sys.stderr)


def main(argv: Optional[Sequence[str]] = None) -> int:
    """The command line; returns the exit status (0 done, 1 failed, 2 usage error)."""
    p = _parser()
    a = p.parse_args(argv)  # exits 2 on a usage error
    try:
        if a.command == "bake":
            _run_bake(a)
        return 0
    except _Usage as e:
        p.print_usage(sys.stderr)
        _fail(str(e))
        return 2
    except KeyboardInterrupt:
        _fail("interrupted")
        return 1
    except Exception as e:  # noqa: BLE001 - every failure is one line and exit 1
        msg = str(e).splitlines()[0] if str(e) else type(e).__name__
        _fail(msg)
        return 1


if __name__ == "__main__":
    # Run the package's module (not this file as __main__), so that Ray's workers import the task
    # functions and their per-process mesh cache from shlight.distributed.
    from shlight.distributed import main as _main

    sys.exit(_main())

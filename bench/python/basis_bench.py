#!/usr/bin/env python3
"""shlight.basis from Python against sphericart and the memory-store floor; Python call overhead.

Run from the repository root, after `cargo build --release -p shlight-python`:

    PYTHONPATH=python .venv/bin/python bench/python/basis_bench.py
    PYTHONPATH=python .venv/bin/python bench/python/basis_bench.py --n 1000000 --lmax 2,4,8,16 \\
        --threads 1,2 --rounds 3 --reps 7 --min-ms 300 --json /tmp/basis_bench.json

What it measures (best wall time over all repetitions of all rounds):

* the same --n float32 unit directions for everyone (normalized Gaussian triples, --seed), in one
  C-contiguous (N, 3) array;
* for each lmax and thread count, in one worker process per round and thread count (sphericart
  parallelizes with OpenMP and reads OMP_NUM_THREADS once, at load time, so the worker's
  environment sets it; shlight gets threads=T; both libraries run in the same process, one after
  the other, on the same arrays):
  - `shlight.basis(d, lmax, threads=T)` (allocation included) and
    `shlight.basis(d, lmax, out=buf, threads=T)` (a preallocated, already-touched buffer);
  - `sphericart.SphericalHarmonics(lmax).compute(d)` (allocation included) and its binding's
    internal `_compute_numpy(d, buf, None, None)` into a preallocated buffer (sphericart has no
    public out= argument);
  - the memory-store floor: writing the same number of output bytes, `buf.fill(0)` on a
    preallocated, touched buffer of the output's size, split over T Python threads (numpy releases
    the GIL in fill) for the out= variant, and `numpy.empty` + the same fill (page faults
    included) for the allocation-included variant;
* sphericart normalizes its input (any length is accepted; a few flops per point), shlight does
  not (it checks that every direction is unit length, fused into its evaluation loop). Only
  timing matters here, but the script also reports the largest difference between the two
  libraries' values on the first 1000 directions (sphericart's real SH turn out to use shlight's
  convention and l(l+1)+m order: no sign flips);
* Python call overhead (timeit, best of 7): a one-direction basis call, a 9-coefficient rotate
  (with a 3x3 matrix, and with a prebuilt Rotation), Rotation.apply on 9 coefficients, against
  numpy's own overhead for a tiny ufunc, np.add(a, b, out=c) on 9 elements.

Prints a markdown table (ratios: sphericart / shlight, > 1 means shlight faster; shlight / floor,
1.0 means shlight writes its output as fast as memory takes the bytes).
"""
import argparse
import json
import os
import subprocess
import sys
import threading
import time
import timeit

import numpy as np


def directions(n, seed):
    rng = np.random.default_rng(seed)
    d = rng.normal(size=(n, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    return np.ascontiguousarray(d.astype(np.float32))


def best_ms(f, reps, min_ms):
    f()  # warm-up (and first touch of anything f allocates once)
    times = []
    while len(times) < reps or (sum(times) < min_ms and len(times) < 200):
        t = time.perf_counter()
        f()
        times.append((time.perf_counter() - t) * 1e3)
    return min(times)


def threaded_fill(buf, threads):
    """buf.fill(0) split by rows over `threads` Python threads (numpy drops the GIL in fill)."""
    if threads == 1:
        buf.fill(0)
        return
    parts = np.array_split(buf, threads)
    ts = [threading.Thread(target=p.fill, args=(0,)) for p in parts]
    for t in ts:
        t.start()
    for t in ts:
        t.join()


def worker(args):
    import sphericart

    import shlight

    T = args.threads[0]
    d = directions(args.n, args.seed)
    for lmax in args.lmax:
        n = (lmax + 1) ** 2
        calc = sphericart.SphericalHarmonics(lmax)
        ours = shlight.basis(d[:1000], lmax)
        theirs = calc.compute(d[:1000])
        maxdiff = float(np.abs(ours.astype(np.float64) - theirs).max())
        out = np.empty((len(d), n), np.float32)
        out.fill(0)
        out2 = np.empty_like(out)
        out2.fill(0)
        res = {
            "shlight_alloc": lambda: shlight.basis(d, lmax, threads=T),
            "shlight_out": lambda: shlight.basis(d, lmax, out=out, threads=T),
            "sphericart_alloc": lambda: calc.compute(d),
            "sphericart_out": lambda: calc._compute_numpy(d, out2, None, None),
            "floor_alloc": lambda: threaded_fill(np.empty((len(d), n), np.float32), T),
            "floor_out": lambda: threaded_fill(out, T),
        }
        line = {"lmax": lmax, "threads": T, "omp_threads": calc._omp_num_threads, "n": len(d),
                "bytes": out.nbytes, "max_abs_diff_vs_sphericart": maxdiff}
        for k, f in res.items():
            line[k] = best_ms(f, args.reps, args.min_ms)
        print(json.dumps(line), flush=True)
        del out, out2


def overhead():
    import shlight

    d1 = np.array([[0.0, 0.0, 1.0]])
    c9 = np.random.default_rng(1).normal(size=9)
    m = shlight.rotation_matrix("euler-zyz:10,20,30")
    r = shlight.Rotation(m, 2)
    a, b, c = np.ones(9), np.ones(9), np.empty(9)
    o = np.empty((1, 9))
    cases = [
        ("np.add(a, b, out=c), 9 float64 (numpy's own overhead)", lambda: np.add(a, b, out=c)),
        ("basis(d, 2), one float64 direction", lambda: shlight.basis(d1, 2)),
        ("basis(d, 2, out=o), one float64 direction", lambda: shlight.basis(d1, 2, out=o)),
        ("rotate(c, R), 9 coefficients, 3x3 matrix", lambda: shlight.rotate(c9, m)),
        ("rotate(c, rot), 9 coefficients, a Rotation", lambda: shlight.rotate(c9, r)),
        ("Rotation.apply(c), 9 coefficients", lambda: r.apply(c9)),
    ]
    rows = []
    for name, f in cases:
        t = timeit.Timer(f)
        k = 20000
        rows.append((name, min(t.repeat(7, k)) / k * 1e6))
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--n", type=int, default=1_000_000)
    ap.add_argument("--seed", type=int, default=12345)
    ap.add_argument("--lmax", type=lambda s: [int(v) for v in s.split(",")], default=[2, 4, 8, 16])
    ap.add_argument("--threads", type=lambda s: [int(v) for v in s.split(",")], default=[1, 2])
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--reps", type=int, default=7)
    ap.add_argument("--min-ms", type=float, default=300.0)
    ap.add_argument("--json", help="also write every measurement here")
    ap.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.worker:
        return worker(args)

    ov = overhead()  # first, in a quiet process (after the rounds it read up to 2x higher)
    best = {}
    lines = []
    for rnd in range(args.rounds):
        for T in args.threads:
            env = dict(os.environ, OMP_NUM_THREADS=str(T))
            cmd = [sys.executable, __file__, "--worker", "--n", str(args.n), "--seed", str(args.seed),
                   "--lmax", ",".join(map(str, args.lmax)), "--threads", str(T), "--reps", str(args.reps),
                   "--min-ms", str(args.min_ms)]
            r = subprocess.run(cmd, env=env, check=True, capture_output=True, text=True)
            for l in r.stdout.splitlines():
                if not l.startswith("{"):
                    continue
                v = json.loads(l)
                v["round"] = rnd
                lines.append(v)
                key = (v["lmax"], v["threads"])
                b = best.setdefault(key, dict(v))
                for k, x in v.items():
                    if k.endswith("_alloc") or k.endswith("_out"):
                        b[k] = min(b[k], x)
            print(f"round {rnd + 1}/{args.rounds}, {T} thread(s) done", file=sys.stderr, flush=True)

    load = os.getloadavg()
    print(f"\n{args.n} float32 directions, best of {args.rounds} rounds x >= {args.reps} runs; "
          f"load average {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}\n")
    print("| lmax | threads | output MB | shlight out= ms | sphericart out= ms | floor out= ms | "
          "shlight alloc ms | sphericart alloc ms | floor alloc ms | sphericart/shlight out= | "
          "sphericart/shlight alloc | shlight/floor out= | shlight/floor alloc |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for (lmax, T), b in sorted(best.items(), key=lambda kv: (kv[0][1], kv[0][0])):
        print(f"| {lmax} | {T} | {b['bytes'] / 1e6:.0f} | {b['shlight_out']:.2f} | {b['sphericart_out']:.2f} | "
              f"{b['floor_out']:.2f} | {b['shlight_alloc']:.2f} | {b['sphericart_alloc']:.2f} | {b['floor_alloc']:.2f} | "
              f"{b['sphericart_out'] / b['shlight_out']:.2f}x | {b['sphericart_alloc'] / b['shlight_alloc']:.2f}x | "
              f"{b['shlight_out'] / b['floor_out']:.2f} | {b['shlight_alloc'] / b['floor_alloc']:.2f} |")
    diffs = {lmax: b["max_abs_diff_vs_sphericart"] for (lmax, _), b in best.items()}
    print("\nmax |shlight - sphericart| on the first 1000 directions: " +
          ", ".join(f"lmax {l}: {d:.1e}" for l, d in sorted(diffs.items())))
    print("\n| call | us |\n|---|---:|")
    for name, us in ov:
        print(f"| {name} | {us:.2f} |")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"runs": lines, "overhead_us": ov, "load": load}, f, indent=1)


if __name__ == "__main__":
    main()

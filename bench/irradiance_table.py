#!/usr/bin/env python3
"""The table of docs/irradiance.md: SH irradiance vs brute force for every probe in a folder.

    python3 bench/irradiance_table.py [PROBE_DIR] [--shlight target/release/shlight]

Runs `shlight irradiance PROBE --compare --json` (128x64 lat-long grid of normals, lmax 1,2,4,6,8)
on every .hdr in PROBE_DIR (default data/probes) and prints Markdown tables: the errors of
the 9-term (lmax 2) approximation, the error against lmax, and the energy per band.
"""
import argparse
import glob
import json
import os
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("probes", nargs="?", default=os.path.join(ROOT, "data", "probes"))
    ap.add_argument("--shlight", default=os.path.join(ROOT, "target", "release", "shlight"))
    a = ap.parse_args()
    runs = []
    for p in sorted(glob.glob(os.path.join(a.probes, "*.hdr"))):
        out = subprocess.run([a.shlight, "irradiance", p, "--compare", "--json"], check=True, capture_output=True, text=True).stdout
        runs.append((os.path.basename(p), json.loads(out)))

    print("| probe | layout | texels | mean rel. | max rel. | mean / peak | max / peak |")
    print("|---|---|---|---|---|---|---|")
    for name, r in runs:
        e = next(x for x in r["errors"] if x["lmax"] == 2)
        print(f"| {name} | {r['layout']} {r['size'][0]}×{r['size'][1]} | {r['texels']} | {100 * e['mean']:.2f}% | "
              f"{100 * e['max']:.1f}% | {100 * e['mean_vs_peak']:.2f}% | {100 * e['max_vs_peak']:.2f}% |")

    lmaxes = [x["lmax"] for x in runs[0][1]["errors"]]
    print()
    print("| probe | " + " | ".join(f"lmax {l}" for l in lmaxes) + " |")
    print("|---|" + "---|" * len(lmaxes))
    for name, r in runs:
        cells = [f"{100 * x['mean']:.2f}% / {100 * x['max']:.1f}%" for x in r["errors"]]
        print(f"| {name} | " + " | ".join(cells) + " |")

    bands = [b["l"] for b in runs[0][1]["band_energy"]]
    print()
    print("| probe | " + " | ".join(f"l={l}" for l in bands) + " | irradiance in l ≤ 2 |")
    print("|---|" + "---|" * (len(bands) + 1))
    for name, r in runs:
        cells = [f"{100 * b['radiance_fraction']:.1f}" for b in r["band_energy"]]
        irr2 = sum(b["irradiance_fraction"] for b in r["band_energy"] if b["l"] <= 2)
        print(f"| {name} | " + " | ".join(cells) + f" | {100 * irr2:.2f}% |")


if __name__ == "__main__":
    main()

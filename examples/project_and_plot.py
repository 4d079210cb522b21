"""Project a light probe onto SH and plot its reconstruction at several lmax (matplotlib).

    python examples/project_and_plot.py [PROBE] [-o FIGURE.png]

Default probe: data/probes/grace_probe.hdr (Debevec's Grace Cathedral, angular layout). Each
row is the lat-long reconstruction sum_i c_i y_i at one lmax, tone-mapped the same way: on the
left as projected, on the right with a window against ringing (--window, default hanning; the
bright windows of the cathedral make the truncated series ring, and go negative, shown black);
the last row is the probe itself resampled to lat-long, for comparison.
"""
import argparse
import pathlib

import numpy as np

import shlight

ROOT = pathlib.Path(__file__).resolve().parents[1]


def tonemap(img, exposure):
    """Linear radiance to displayable sRGB-ish values: exposure, Reinhard, gamma 2.2."""
    x = np.maximum(img, 0.0) * 2.0**exposure
    return (x / (1.0 + x)) ** (1 / 2.2)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("probe", nargs="?", default=ROOT / "data/probes/grace_probe.hdr", type=pathlib.Path)
    ap.add_argument("--lmax", default="1,2,4,8,16", help="comma-separated degrees (default 1,2,4,8,16)")
    ap.add_argument("--window", default="hanning", help="the window of the right column (default hanning)")
    ap.add_argument("--height", type=int, default=128, help="lat-long height of each panel (default 128)")
    ap.add_argument("--exposure", type=float, default=-1.0, help="stops (default -1)")
    ap.add_argument("-o", "--output", default="sh_reconstructions.png", type=pathlib.Path)
    a = ap.parse_args()

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    degrees = [int(s) for s in a.lmax.split(",")]
    # One projection at the highest degree: lower degrees are its leading (lmax+1)^2 rows.
    coeffs = shlight.project_file(a.probe, max(degrees))
    size = (2 * a.height, a.height)
    rows = []
    for lmax in degrees:
        c = coeffs[: (lmax + 1) ** 2]
        raw = shlight.reconstruct(c, "latlong", size)
        windowed = shlight.reconstruct(c, "latlong", size, window=a.window)
        rows.append(((f"lmax {lmax}, as projected", raw), (f"lmax {lmax}, {a.window} window", windowed)))
    image, layout = shlight.load_map(a.probe)
    rows.append(((f"the probe ({layout} layout, resampled)", shlight.convert_map(image, layout, "latlong", size)), None))

    fig, axes = plt.subplots(len(rows), 2, figsize=(10, 2.7 * len(rows)), squeeze=False)
    for ax_row, row in zip(axes, rows):
        for ax, panel in zip(ax_row, row):
            ax.axis("off")
            if panel is not None:
                ax.imshow(tonemap(panel[1], a.exposure))
                ax.set_title(panel[0])
    fig.tight_layout()
    fig.savefig(a.output, dpi=100)
    print(f"wrote {a.output}")


if __name__ == "__main__":
    main()

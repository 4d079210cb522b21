"""Irradiance from a light probe, into three.js: project, check the 9-term irradiance against a
brute-force value, and write a three.js LightProbe (ObjectLoader JSON).

    python examples/irradiance_threejs.py [PROBE] [-o probe.threejs.json]

In three.js (r150+):

    const probe = await new THREE.ObjectLoader().loadAsync('probe.threejs.json');
    scene.add(probe);   // a THREE.LightProbe: MeshStandardMaterial picks up its diffuse light

three.js's LightProbe holds radiance SH in its own basis (the same as shlight's: docs/formats.md,
"Engine exports"); its shader applies the clamped-cosine convolution itself.
"""
import argparse
import pathlib

import numpy as np

import shlight

ROOT = pathlib.Path(__file__).resolve().parents[1]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("probe", nargs="?", default=ROOT / "data/probes/grace_probe.hdr", type=pathlib.Path)
    ap.add_argument("-o", "--output", default="probe.threejs.json", type=pathlib.Path)
    a = ap.parse_args()

    radiance = shlight.project_file(a.probe, 2)  # ((2+1)**2, 3) radiance coefficients
    irradiance = shlight.irradiance(radiance)  # E_lm = A_l L_lm (R&H 2001)

    # E(n) for a few normals: the 9-term SH value, the R&H quadratic form n^T M n (the same
    # function), and the irradiance to lmax 16 for comparison (beyond l = 16 the clamped cosine's
    # coefficients A_l are below 0.11 % of A_0, so this is all but the exact convolution).
    normals = np.array([[0, 1, 0], [0, -1, 0], [1, 0, 0], [0, 0, 1]], dtype=np.float64)
    sh_value = shlight.basis(normals, 2) @ irradiance
    quadratic = shlight.eval_quadratic(shlight.irradiance_quadratic_form(radiance), normals)
    high = shlight.irradiance(shlight.project_file(a.probe, 16), lmax=16)
    reference = shlight.basis(normals, 16) @ high
    for n, e9, q, ref in zip(normals, sh_value, quadratic, reference):
        err = np.abs(e9 - ref) / np.maximum(ref, 1e-12)
        print(f"E(n={n.astype(int)}): 9-term {np.round(e9, 4)}, n^T M n {np.round(q, 4)}, lmax 16 {np.round(ref, 4)}, "
              f"relative error {np.round(100 * err, 2)} %")

    text, notes = shlight.export(radiance, "threejs", name=a.probe.stem)
    for note in notes:
        print("note:", note)
    a.output.write_text(text)
    print(f"wrote {a.output} (a THREE.LightProbe for ObjectLoader)")


if __name__ == "__main__":
    main()

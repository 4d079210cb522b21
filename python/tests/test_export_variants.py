"""The export options of issue 15 from Python (shader storage, pre-scaling, identifier prefix,
WGSL binding, Unity's glTF importer frame, the three.js module) give the CLI's bytes, and the
options a target does not use are errors naming them, as on the command line."""
import json

import numpy as np
import pytest

import shlight


@pytest.fixture(scope="module")
def grace(cli, data, tmp_path_factory):
    p = tmp_path_factory.mktemp("export_variants") / "grace.json"
    cli.run("project", data / "probes" / "grace_probe.hdr", "--lmax", 2, "-o", p)
    return p


CASES = [
    ("glsl", {"name": "sky"}, ["--name", "sky"]),
    ("hlsl", {"storage": "uniform", "prescaled": True}, ["--coeffs", "uniform", "--prescaled"]),
    ("wgsl", {"storage": "uniform", "wgsl_binding": (1, 2), "name": "studio"}, ["--coeffs", "uniform", "--wgsl-binding", "1,2", "--name", "studio"]),
    ("wgsl", {"prescaled": True, "lmax": 1}, ["--prescaled", "--lmax", "1"]),
    ("unity", {"unity_import": "unitygltf"}, ["--unity-import", "unitygltf"]),
    ("unity", {"unity_import": "unigltf"}, []),
    ("threejs-module", {"name": "grace"}, ["--name", "grace"]),
]


@pytest.mark.parametrize("target,kwargs,flags", CASES)
def test_variants_equal_the_cli(cli, grace, target, kwargs, flags):
    coeffs, info = shlight.load_coeffs(grace)
    text, notes = shlight.export(coeffs, target, source=info["source"], **kwargs)
    assert text == cli.run("export", grace, "--to", target, *flags).stdout
    back = shlight.import_export(text, target)
    lmax = kwargs.get("lmax", 2)
    np.testing.assert_allclose(back, coeffs[: (lmax + 1) ** 2], rtol=1e-12, atol=1e-12)


def test_unity_importers_differ_by_the_x_and_z_flips(grace):
    coeffs, _ = shlight.load_coeffs(grace)
    uni = json.loads(shlight.export(coeffs, "unity")[0])
    ugl = json.loads(shlight.export(coeffs, "unity", unity_import="unitygltf")[0])
    assert uni["gltfImport"] == "unigltf" and ugl["gltfImport"] == "unitygltf"
    # UniGLTF negates the z-odd functions (2, 5, 7), UnityGLTF the x-odd ones (3, 4, 7).
    ratio = np.array(ugl["sh"]) / np.array(uni["sh"])
    np.testing.assert_allclose(ratio, np.tile([1, 1, -1, -1, -1, -1, 1, 1, 1], (3, 1)), rtol=1e-12)


def test_options_a_target_does_not_use_are_errors(grace):
    coeffs, _ = shlight.load_coeffs(grace)
    for target, kwargs, word in [
        ("glsl", {"unity_import": "unitygltf"}, "unity_import"),
        ("threejs", {"lmax": 2}, "lmax"),
        ("unity", {"storage": "uniform"}, "storage"),
        ("gltf", {"prescaled": True}, "prescaled"),
        ("glsl", {"wgsl_binding": (0, 1), "storage": "uniform"}, "wgsl_binding"),
        ("wgsl", {"wgsl_binding": (0, 1)}, "storage='uniform'"),
        ("glsl", {"storage": "buffer"}, "unknown storage"),
        ("unity", {"unity_import": "babylon"}, "unknown unity_import"),
        ("glsl", {"name": "two words"}, "cannot prefix shader identifiers"),
    ]:
        with pytest.raises(ValueError, match=word):
            shlight.export(coeffs, target, **kwargs)

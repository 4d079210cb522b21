"""The typed stubs match the native module (mypy's stubtest: every name, every parameter's name,
kind and default), and the package and the examples type-check against them."""
import pathlib
import subprocess
import sys

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parents[1]


def run(*args):
    return subprocess.run([sys.executable, "-m", *args], capture_output=True, text=True, cwd=ROOT, timeout=600)


def test_stubs_match_the_native_module():
    r = run("mypy.stubtest", "--ignore-disjoint-bases", "--allowlist", str(HERE / "stubtest-allowlist.txt"), "shlight._shlight")
    assert r.returncode == 0, r.stdout[-6000:] + r.stderr[-2000:]


def test_package_and_examples_type_check():
    import shlight

    package = pathlib.Path(shlight.__file__).parent
    r = run("mypy", "--ignore-missing-imports", "--no-incremental", str(package), str(ROOT / "examples"))
    assert r.returncode == 0, r.stdout[-6000:] + r.stderr[-2000:]

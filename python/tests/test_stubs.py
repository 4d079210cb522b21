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
    # The installed package by name (a path inside site-packages would make mypy treat
    # site-packages itself as a source root), and the examples as files.
    for target in (["-p", "shlight"], sorted(map(str, (ROOT / "examples").glob("*.py")))):
        r = run("mypy", "--ignore-missing-imports", "--no-incremental", *target)
        assert r.returncode == 0, r.stdout[-6000:] + r.stderr[-2000:]

"""Shared fixtures: the repository's data, and the ``shlight`` command line the package is
checked against (``$SHLIGHT``, else ``target/release/shlight``; a missing binary fails the tests
that need it rather than skipping them)."""
import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
DATA = ROOT / "data"


def cli_path() -> pathlib.Path:
    p = os.environ.get("SHLIGHT")
    if p:
        return pathlib.Path(p)
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    return target / "release" / "shlight"


@pytest.fixture(scope="session")
def data() -> pathlib.Path:
    return DATA


class Cli:
    """Runs the ``shlight`` binary; ``run`` returns the CompletedProcess, ``json`` parses stdout."""

    def __init__(self, path: pathlib.Path):
        if not path.is_file():
            raise RuntimeError(f"the shlight binary is not at {path}: build it with `cargo build --release` or set SHLIGHT")
        self.path = path

    def run(self, *args, check=True, **kw):
        r = subprocess.run([str(self.path), *map(str, args)], capture_output=True, text=True, **kw)
        if check and r.returncode != 0:
            raise AssertionError(f"shlight {' '.join(map(str, args))} failed ({r.returncode}): {r.stderr}")
        return r

    def json(self, *args):
        return json.loads(self.run(*args).stdout)


@pytest.fixture(scope="session")
def cli() -> Cli:
    return Cli(cli_path())

"""shlight.distributed: PRT bakes as Ray tasks, byte-identical to shlight.bake_prt and to
``shlight prt bake``.

Ray runs only on loopback, inside a private network namespace (python/tests/netns.sh: ``unshare
--net --pid``, then ``ip link set lo up``): outside one Ray binds to the machine's interface
address. All the Ray cases run in ONE local Ray session (``ray.init(num_cpus=2)`` bound to
127.0.0.1, no dashboard, no usage stats, its own temp dir and auth token) in one subprocess: this
file run as a script (``--run-cases``), which prints the SHA-256 of every distributed bake and
what it saw as JSON. The references (shlight.bake_prt and the CLI) are computed here, outside the
namespace, without Ray. The PID namespace kills whatever Ray left when the subprocess ends; a test
checks that no process of that session is left.

Needs root (or CAP_SYS_ADMIN) for ``unshare``; without that permission the Ray tests are skipped
with the reason (the only skip).
"""
import hashlib
import json
import os
import pathlib
import secrets
import shutil
import subprocess
import sys
import tempfile

import pytest

import shlight
import shlight.distributed as sd

HERE = pathlib.Path(__file__).resolve().parent
NETNS = HERE / "netns.sh"
DATA = HERE.parents[1] / "data"
RES2 = DATA / "meshes" / "bun_zipper_res2.ply"  # 8171 vertices (prime: no chunk count > 1 divides it)
RES4 = DATA / "meshes" / "bun_zipper_res4.ply"  # 453 vertices

# name -> (mesh, BakeOptions keywords, the matching `shlight prt bake` arguments, chunk counts)
CASES = {
    "res2-shadowed": (RES2, dict(samples=32), ["--samples", "32"], [1, 3, 8]),
    "res2-interreflected": (RES2, dict(mode="interreflected", bounces=2, samples=32, albedo=[0.8, 0.7, 0.6]),
                            ["--mode", "interreflected", "--bounces", "2", "--samples", "32", "--albedo", "0.8,0.7,0.6"], [1, 3, 8]),
    "res4-glossy": (RES4, dict(glossy=True, lmax=3, samples=32, glossy_samples=48),
                    ["--glossy", "--lmax", "3", "--samples", "32", "--glossy-samples", "48"], [1, 3, 7]),
    "res4-glossy-interreflected": (RES4, dict(mode="interreflected", bounces=1, glossy=True, lmax=2, samples=24, seed=5),
                                   ["--mode", "interreflected", "--bounces", "1", "--glossy", "--lmax", "2", "--samples", "24", "--seed", "5"], [1, 4, 7]),
}
# The command-line run (python -m shlight.distributed bake, joining the session by its address).
CLI_CASE = "res2-interreflected"
CLI_CHUNKS = 5
BAD_RANGE = (0, 453 + 47)  # past the end of res4


def sha(b: bytes) -> str:
    return hashlib.sha256(b).hexdigest()


# ---------------------------------------------------------------------------------------------
# The subprocess: runs inside the namespace, prints one JSON object on its last stdout line.

def run_cases(tmp: str) -> dict:
    import ray

    out = {"cases": {}}
    ray.init(num_cpus=2, include_dashboard=False, _node_ip_address="127.0.0.1", _temp_dir=os.path.join(tmp, "ray"),
             log_to_driver=False, configure_logging=False)
    try:
        out["gcs_address"] = ray.get_runtime_context().gcs_address
        out["node_ips"] = sorted({n["NodeManagerAddress"] for n in ray.nodes()})
        builds = []  # (pid, mesh) of every task that decoded a mesh (and so built its BVH)
        meshes = {}
        for name, (path, kw, _, chunk_counts) in CASES.items():
            mesh = meshes.setdefault(path, shlight.Mesh.load(str(path)))
            for k in chunk_counts:
                info, calls = {}, []
                t = sd.bake_prt(mesh, chunks=k, info=info, progress=lambda *a: calls.append(list(a)), **kw)
                out["cases"][f"{name}/{k}"] = {"sha": sha(t.to_bytes()), "progress": calls, "tasks": info["tasks"],
                                               "workers": info["workers"], "fetches": info["mesh_fetches"]}
                builds += [[pid, str(path)] for pid, f in zip(info["task_pids"], info["task_fetched"]) if f]
        out["builds"] = builds
        # The default chunk count: four tasks per CPU slot (2 CPUs here).
        info = {}
        path, kw, _, _ = CASES["res2-shadowed"]
        t = sd.bake_prt(meshes[path], info=info, **kw)
        out["default_chunks"] = {"sha": sha(t.to_bytes()), "tasks": info["tasks"]}

        # An error inside a task: a vertex range past the end of the mesh.
        m4 = meshes[RES4]
        try:
            sd._bake(m4, shlight.BakeOptions(samples=8), [BAD_RANGE])
            out["bad_range"] = None
        except Exception as e:  # noqa: BLE001 - what came back is the point
            out["bad_range"] = [type(e).__module__, type(e).__name__, str(e)]

        # A progress callback that raises: the bake stops with its exception.
        def stop(stage, done, total):
            if done == 0:
                raise KeyboardInterrupt
        try:
            sd.bake_prt(m4, chunks=4, samples=64, progress=stop)
            out["interrupt"] = None
        except KeyboardInterrupt:
            out["interrupt"] = "KeyboardInterrupt"
        # ...and the session goes on working.
        out["after_interrupt"] = sha(sd.bake_prt(m4, chunks=2, samples=8).to_bytes())

        # The command line, joining this session by its address; it must leave the session running.
        path, _, args, _ = CASES[CLI_CASE]
        dest = os.path.join(tmp, "cli.prt")
        r = subprocess.run([sys.executable, "-m", "shlight.distributed", "bake", str(path), *args, "--chunks", str(CLI_CHUNKS),
                            "--address", out["gcs_address"], "-o", dest], capture_output=True, text=True, timeout=240)
        out["cli"] = {"rc": r.returncode, "stderr": r.stderr[-3000:],
                      "sha": sha(pathlib.Path(dest).read_bytes()) if os.path.exists(dest) else None}
        out["after_cli"] = sha(sd.bake_prt(m4, chunks=2, samples=8).to_bytes())
        out["still_initialized"] = ray.is_initialized()
    finally:
        ray.shutdown()
    return out


# ---------------------------------------------------------------------------------------------
# The tests.

def _netns_ok() -> str:
    """'' when netns.sh works here; the reason when unshare is not permitted."""
    r = subprocess.run([str(NETNS), "true"], capture_output=True, text=True)
    if r.returncode == 0:
        return ""
    if "not permitted" in r.stderr.lower() or "permission denied" in r.stderr.lower():
        return f"unshare -n is not permitted here (needs root or CAP_SYS_ADMIN; CI runs as root): {r.stderr.strip()}"
    raise AssertionError(f"{NETNS} true failed ({r.returncode}): {r.stderr}")


def _left_behind(marker: str):
    """Processes whose command line mentions `marker` (the session's temp dir)."""
    found = []
    for p in pathlib.Path("/proc").iterdir():
        if not p.name.isdigit():
            continue
        try:
            cmd = (p / "cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
        except OSError:
            continue
        if marker in cmd:
            found.append(f"{p.name}: {cmd[:200]}")
    return found


@pytest.fixture(scope="module")
def ray_run():
    reason = _netns_ok()
    if reason:
        pytest.skip(reason)
    # A short path (Ray's socket paths must stay under 108 bytes).
    tmp = tempfile.mkdtemp(prefix="shlray")
    try:
        env = dict(os.environ)
        pkg_root = str(pathlib.Path(shlight.__file__).resolve().parents[1])
        env["PYTHONPATH"] = os.pathsep.join([pkg_root] + [p for p in env.get("PYTHONPATH", "").split(os.pathsep) if p])
        env["RAY_USAGE_STATS_ENABLED"] = "0"
        env["RAY_AUTH_TOKEN"] = secrets.token_hex(32)  # its own token: nothing written to ~/.ray
        env.pop("RAY_ADDRESS", None)
        r = subprocess.run([str(NETNS), sys.executable, __file__, "--run-cases", tmp], capture_output=True, text=True, env=env, timeout=600)
        lines = r.stdout.strip().splitlines()
        assert r.returncode == 0 and lines, f"the Ray subprocess failed ({r.returncode}):\n{r.stdout[-3000:]}\n{r.stderr[-6000:]}"
        res = json.loads(lines[-1])
        res["left_behind"] = _left_behind(tmp)
        res["ps"] = subprocess.run(["ps", "-eo", "pid,args"], capture_output=True, text=True).stdout
        res["tmp"] = tmp
        yield res
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


@pytest.fixture(scope="module")
def references(cli, tmp_path_factory):
    """SHA-256 of shlight.bake_prt and of `shlight prt bake` per case (no Ray)."""
    d = tmp_path_factory.mktemp("ref")
    refs = {}
    for name, (path, kw, args, _) in CASES.items():
        mesh = shlight.Mesh.load(str(path))
        out = d / f"{name}.prt"
        cli.run("prt", "bake", path, *args, "-q", "-o", out)
        refs[name] = {"bake_prt": sha(shlight.bake_prt(mesh, **kw).to_bytes()), "cli": sha(out.read_bytes())}
    return refs


def test_references_agree(references):
    # The two references are themselves the same bytes (the same Rust code).
    for name, r in references.items():
        assert r["bake_prt"] == r["cli"], name


@pytest.mark.parametrize("name", list(CASES))
def test_distributed_bytes_equal_single_process_and_cli(ray_run, references, name):
    chunk_counts = CASES[name][3]
    for k in chunk_counts:
        got = ray_run["cases"][f"{name}/{k}"]
        assert got["sha"] == references[name]["bake_prt"], f"{name} with {k} chunks differs from shlight.bake_prt"
        assert got["sha"] == references[name]["cli"], f"{name} with {k} chunks differs from shlight prt bake"
        assert got["tasks"] == k


def test_default_chunk_count(ray_run, references):
    d = ray_run["default_chunks"]
    assert d["tasks"] == 8  # 4 per CPU slot, 2 slots
    assert d["sha"] == references["res2-shadowed"]["bake_prt"]


def test_chunk_counts_cover_a_non_divisor():
    # The cases include chunk counts that do not divide the vertex count (ranges of unequal size).
    for name, (path, _, _, chunk_counts) in CASES.items():
        nv = shlight.Mesh.load(str(path)).vertex_count
        assert 1 in chunk_counts and any(nv % k for k in chunk_counts), name


def test_progress_counts_tasks(ray_run):
    for name, (_, kw, _, chunk_counts) in CASES.items():
        for k in chunk_counts:
            calls = ray_run["cases"][f"{name}/{k}"]["progress"]
            stages = ["diffuse"] + (["glossy"] if kw.get("glossy") else [])
            for s in stages:
                mine = [c for c in calls if c[0] == s]
                assert mine[0] == [s, 0, k] and mine[-1] == [s, k, k], (name, k, calls)
                done = [c[1] for c in mine]
                assert done == sorted(done) and all(c[2] == k for c in mine), (name, k, calls)
            assert [c[0] for c in calls] == sorted((c[0] for c in calls), key=stages.index), calls


def test_bvh_built_once_per_worker_process(ray_run):
    # Each worker process decodes a mesh (and builds its BVH) at most once, however many tasks it runs.
    builds = [tuple(b) for b in ray_run["builds"]]
    assert builds, "no task reported decoding the mesh"
    assert len(builds) == len(set(builds)), builds
    # 8 tasks on 2 CPUs: at most 2 decodes of res2 in that bake (0 when the workers had it already).
    assert ray_run["cases"]["res2-shadowed/8"]["fetches"] <= ray_run["cases"]["res2-shadowed/8"]["workers"] <= 2


def test_task_error_surfaces_as_the_same_exception(ray_run):
    m4 = shlight.Mesh.load(str(RES4))
    with pytest.raises(Exception) as local:
        shlight._bake_diffuse_range(m4, shlight.BakeOptions(samples=8), *BAD_RANGE)
    assert type(local.value) is ValueError
    assert ray_run["bad_range"] == [type(local.value).__module__, type(local.value).__name__, str(local.value)]
    assert "vertex range 0..500 is outside the mesh's 0..453" in ray_run["bad_range"][2]


def test_interrupt_cancels_and_session_survives(ray_run):
    assert ray_run["interrupt"] == "KeyboardInterrupt"
    ref = sha(shlight.bake_prt(shlight.Mesh.load(str(RES4)), samples=8).to_bytes())
    assert ray_run["after_interrupt"] == ref


def test_command_line_end_to_end(ray_run, references):
    c = ray_run["cli"]
    assert c["rc"] == 0, c["stderr"]
    assert c["sha"] == references[CLI_CASE]["cli"]
    assert f"{CLI_CHUNKS} task(s) per round" in c["stderr"]
    # It joined the session by address and did not shut it down.
    ref = sha(shlight.bake_prt(shlight.Mesh.load(str(RES4)), samples=8).to_bytes())
    assert ray_run["after_cli"] == ref and ray_run["still_initialized"]


def test_ray_stayed_on_loopback_and_left_nothing(ray_run):
    assert ray_run["gcs_address"].startswith("127.0.0.1:")
    assert ray_run["node_ips"] == ["127.0.0.1"]
    assert ray_run["left_behind"] == [], "\n".join(ray_run["left_behind"])
    assert ray_run["tmp"] not in ray_run["ps"]


# ---------------------------------------------------------------------------------------------
# Without Ray: argument checks, the command line's usage errors and failures, lazy import.

def test_import_does_not_need_ray():
    code = "import sys, shlight, shlight.distributed; print('ray' in sys.modules)"
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=_env())
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "False"


def test_ranges_tile_the_vertices():
    for nv, k in [(8171, 1), (8171, 3), (8171, 8), (10, 10), (453, 7)]:
        r = sd._ranges(nv, k)
        assert len(r) == k and r[0][0] == 0 and r[-1][1] == nv
        assert all(a[1] == b[0] for a, b in zip(r, r[1:]))
        sizes = [b - a for a, b in r]
        assert max(sizes) - min(sizes) <= 1


def test_argument_errors_before_any_ray_call():
    m4 = shlight.Mesh.load(str(RES4))
    with pytest.raises(TypeError, match="mesh: expected shlight.Mesh"):
        sd.bake_prt(str(RES4), chunks=2)
    with pytest.raises(ValueError, match="not both"):
        sd.bake_prt(m4, shlight.BakeOptions(), chunks=2, samples=8)
    with pytest.raises(ValueError, match="chunks=0"):
        sd.bake_prt(m4, chunks=0)
    with pytest.raises(TypeError, match="chunks"):
        sd.bake_prt(m4, chunks=2.5)
    with pytest.raises(ValueError, match="mode"):
        sd.bake_prt(m4, chunks=2, mode="glowing")


def _env():
    env = dict(os.environ)
    pkg_root = str(pathlib.Path(shlight.__file__).resolve().parents[1])
    env["PYTHONPATH"] = os.pathsep.join([pkg_root] + [p for p in env.get("PYTHONPATH", "").split(os.pathsep) if p])
    return env


def _cmd(*args):
    return subprocess.run([sys.executable, "-m", "shlight.distributed", *map(str, args)], capture_output=True, text=True, env=_env(), timeout=120)


def test_cli_help_shows_an_example():
    r = _cmd("bake", "--help")
    assert r.returncode == 0
    assert "python -m shlight.distributed bake bunny.ply" in r.stdout and "--address" in r.stdout


@pytest.mark.parametrize("args", [
    ["bake", str(RES4)],  # no -o
    ["bake", str(RES4), "--chunks", "zero", "-o", "x.prt"],
    ["bake", str(RES4), "--chunks", "0", "-o", "x.prt"],
    ["frobnicate"],
])
def test_cli_usage_errors_exit_2(args, tmp_path):
    r = _cmd(*args)
    assert r.returncode == 2, r.stderr
    assert "error:" in r.stderr


@pytest.mark.parametrize("args, message", [
    (["--mode", "glowing"], "--mode: "),
    (["--bounces", "2"], "--bounces 2 needs --mode interreflected (mode is shadowed)"),
    (["--albedo", "0.5,x"], "--albedo: 'x' is not a number (in '0.5,x')"),
])
def test_cli_bad_values_exit_1_with_one_line(args, message, tmp_path):
    out = tmp_path / "x.prt"
    r = _cmd("bake", RES4, *args, "-o", out)
    assert r.returncode == 1
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("python -m shlight.distributed: error: ") and message in lines[0], r.stderr
    assert not out.exists()


def test_cli_missing_mesh_exit_1(tmp_path, cli):
    missing = tmp_path / "nope.ply"
    r = _cmd("bake", missing, "-o", tmp_path / "x.prt")
    assert r.returncode == 1
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and str(missing) in lines[0], r.stderr
    # The same message as `shlight prt bake`.
    c = cli.run("prt", "bake", missing, "-o", tmp_path / "y.prt", check=False)
    assert c.returncode == 1
    assert lines[0].split("error: ", 1)[1] == c.stderr.strip().split("error: ", 1)[1]


if __name__ == "__main__" and len(sys.argv) == 3 and sys.argv[1] == "--run-cases":
    print(json.dumps(run_cases(sys.argv[2])))

"""Session 50 (run record 2026-12-24i): every evaluation stage of a finished smoke repo, run on two stage servers in alternating order:
old (the repo's own edpa and server) and new (this commit's edpa and server); wall time per run, and whether
every output's md5 equals dvc.lock's after each run."""
import hashlib, json, os, shlex, subprocess, sys, time
from pathlib import Path
import yaml

repo = Path(sys.argv[1]); new_tree = Path(sys.argv[2]); out = Path(sys.argv[3])
env = {**os.environ, "PATH": "/work/main/.venv/bin:" + os.environ["PATH"], "OMP_WAIT_POLICY": "PASSIVE", "MUJOCO_GL": "egl", "PYOPENGL_PLATFORM": "egl"}
lock = yaml.safe_load((repo / "dvc.lock").read_text())["stages"]
stages = [s for s in lock if s.startswith("evaluate")]
warm = ["--warm-scene", "libero_spatial:0", "--warm-scene", "libero_object:0"]
servers = {}
for variant, script in (("old", repo / "stages/_stage_server.py"), ("new", new_tree / "stages/_stage_server.py")):
    sock = f"/tmp/ab_{variant}.sock"
    p = subprocess.Popen([sys.executable, str(script), sock, *warm], cwd=repo, env=env, stdout=subprocess.PIPE, text=True)
    assert "ready" in p.stdout.readline()
    servers[variant] = (p, sock)
def untimed(value):
    """An episodes file less its wall-time fields (time_physics_s, ...), which differ on every run."""
    if isinstance(value, dict):
        return {k: untimed(v) for k, v in value.items() if not k.startswith("time_")}
    if isinstance(value, list):
        return [untimed(v) for v in value]
    return value
reference = {o["path"]: untimed(json.loads((repo / o["path"]).read_text()))
             for s in stages for o in lock[s]["outs"] if o["path"].endswith(".episodes.json")}
def md5_ok(stage):
    """Metrics files byte-equal to dvc.lock's; episode files equal to the repo's, wall times aside."""
    for o in lock[stage]["outs"]:
        path = repo / o["path"]
        if o["path"].endswith(".episodes.json"):
            if untimed(json.loads(path.read_text())) != reference[o["path"]]:
                return False
        elif hashlib.md5(path.read_bytes()).hexdigest() != o["md5"]:
            return False
    return True
rows = []
for i, stage in enumerate(stages):
    order = ("old", "new") if i % 2 == 0 else ("new", "old")
    for variant in order:
        pythonpath = str(repo) if variant == "old" else str(new_tree)
        e = {**env, "EDPA_STAGE_SERVER": servers[variant][1], "PYTHONPATH": pythonpath}
        t = time.perf_counter()
        r = subprocess.run(shlex.split(lock[stage]["cmd"]), cwd=repo, env=e, capture_output=True, text=True)
        dt = time.perf_counter() - t
        assert r.returncode == 0 and "in this process" not in r.stderr, r.stderr[-2000:]
        rows.append({"stage": stage, "variant": variant, "seconds": round(dt, 2), "outputs_equal_lock": md5_ok(stage)})
        print(json.dumps(rows[-1]), flush=True)
for p, _ in servers.values():
    p.terminate()
old = sum(r["seconds"] for r in rows if r["variant"] == "old"); new = sum(r["seconds"] for r in rows if r["variant"] == "new")
summary = {"stages": len(stages), "old_s": round(old, 1), "new_s": round(new, 1), "all_outputs_equal_lock": all(r["outputs_equal_lock"] for r in rows)}
print(json.dumps(summary))
out.write_text(json.dumps({"summary": summary, "rows": rows}, indent=1))

"""Replicates tests/test_pipeline_smoke.py's phases with per-stage timestamps (session 48's script).
Session 49: `--cold` starts the stage server without --warm-scene (the test's server before 2026-12-24h)."""
import sys, time, subprocess, shutil, json, os
from pathlib import Path
sys.path.insert(0, str(Path(__file__).resolve().parents[3] / "tests"))
sys.path.insert(0, str(Path(__file__).resolve().parents[3]))
import test_pipeline_smoke as t
import contextlib

if "--cold" in sys.argv:
    @contextlib.contextmanager
    def cold_server(work):
        address = str(work.parent / "stages.sock")
        server = subprocess.Popen([sys.executable, "stages/_stage_server.py", address], cwd=work,
                                  env=t.stage_env(work), stdout=subprocess.PIPE, text=True)
        try:
            assert "ready" in server.stdout.readline()
            yield address
        finally:
            server.terminate()
            server.wait(timeout=60)
    t.stage_server = cold_server

work = Path(sys.argv[1]); shutil.rmtree(work.parent, ignore_errors=True); work.mkdir(parents=True)
T0 = time.time()
def log(msg): print(f"{time.time()-T0:8.1f} {msg}", flush=True)
t.copy_repository(work)
shutil.copy(work / "params/smoke.yaml", work / "params.yaml")
(work / "dvc.lock").unlink(missing_ok=True)
for path in ("reports/metrics", "reports/plots", "reports/tables.md", "reports/summary.json"):
    target = work / path
    shutil.rmtree(target, ignore_errors=True) if target.is_dir() else target.unlink(missing_ok=True)
git = ["git", "-c", "user.name=smoke", "-c", "user.email=smoke@example.com"]
subprocess.run(["git", "init", "-q"], cwd=work, check=True)
subprocess.run([*git, "add", "-A"], cwd=work, check=True)
subprocess.run([*git, "commit", "-qm", "smoke"], cwd=work, check=True)
log("copied")
def stream(args, server=None):
    env = t.stage_env(work, server)
    p = subprocess.Popen(args, cwd=work, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    for line in p.stdout:
        if "Running stage" in line or "ERROR" in line or "Error" in line:
            log(line.strip())
    assert p.wait() == 0, args
with t.stage_server(work) as server:
    log("server ready")
    stream(["dvc", "repro"], server); log("repro done")
    chain = ["collect@spatial", "train_base@openvla", "finetune_openvla@spatial", "attack@openvla-spatial",
             "evaluate_edpa@openvla-spatial"]
    stream(["dvc", "repro", "--force", "--single-item", *chain]); log("forced rerun done")
    stream(["dvc", "status", "--json"]); log("status done")
    subprocess.run([*git, "add", "-A"], cwd=work, check=True)
    subprocess.run([*git, "commit", "-qm", "r"], cwd=work, check=True)
    stream(["dvc", "exp", "run", "-S", "attack.alpha1=0.5"], server); log("exp run done")

"""A stage killed midway leaves nothing DVC takes as complete, and the next `dvc repro` reruns it cleanly.

The stage below writes its output directory the way every stage in `stages/` does (`edpa.io.atomic_path`),
one file, then hangs until it is killed with SIGKILL (no cleanup code runs, as after an OOM kill or a power cut).
"""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
VENV_BIN = Path(sys.executable).parent

STAGE = """
import os, time
from pathlib import Path
from edpa.io import atomic_path
with atomic_path("out") as tmp:
    tmp.mkdir()
    (tmp / "first.txt").write_text("first half\\n")
    if os.environ.get("HANG_MIDWAY"):
        Path("started").write_text("")
        time.sleep(600)
    (tmp / "second.txt").write_text("second half\\n")
"""


def dvc(args, cwd, env):
    return subprocess.run([str(VENV_BIN / "dvc"), *args], cwd=cwd, env=env, capture_output=True, text=True,
                          timeout=300)


@pytest.mark.slow
def test_a_stage_killed_midway_leaves_no_output_and_reruns_cleanly(tmp_path):
    env = {**os.environ, "PATH": f"{VENV_BIN}{os.pathsep}{os.environ['PATH']}", "PYTHONPATH": str(ROOT),
           "DVC_NO_ANALYTICS": "1"}
    subprocess.run(["git", "init", "-q"], cwd=tmp_path, check=True)
    assert dvc(["init", "-q"], tmp_path, env).returncode == 0
    (tmp_path / "stage.py").write_text(STAGE)
    (tmp_path / "dvc.yaml").write_text("stages:\n  halves:\n    cmd: python stage.py\n    deps: [stage.py]\n"
                                       "    outs: [out]\n")
    hanging = subprocess.Popen([str(VENV_BIN / "dvc"), "repro"], cwd=tmp_path, env={**env, "HANG_MIDWAY": "1"},
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    try:
        deadline = time.monotonic() + 120
        while not (tmp_path / "started").exists():
            assert hanging.poll() is None, "the stage ended before it reached its midpoint"
            assert time.monotonic() < deadline, "the stage never reached its midpoint"
            time.sleep(0.2)
    finally:
        os.killpg(hanging.pid, signal.SIGKILL)  # dvc and the stage's python, no cleanup anywhere
        hanging.wait(timeout=60)

    assert not (tmp_path / "out").exists()  # only a hidden temporary sibling may be left
    assert not (tmp_path / "dvc.lock").exists()
    # DVC's own repo lock dies with the killed process; the stage is reported as not done.
    status = json.loads(dvc(["status", "--json"], tmp_path, env).stdout or "{}")
    assert "halves" in status, status

    rerun = dvc(["repro"], tmp_path, env)
    assert rerun.returncode == 0, rerun.stderr
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["first.txt", "second.txt"]
    assert json.loads(dvc(["status", "--json"], tmp_path, env).stdout or "{}") == {}

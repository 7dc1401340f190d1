"""The whole DVC pipeline end to end on the smoke profile (params/smoke.yaml), as a user runs it.

Copies the repository into a temporary directory, `git init`s and commits it, runs `dvc repro`, checks that
every table of reports/tables.md is filled for the profile's suites, reruns a few stages to check that the same
params give byte-identical metrics files, then runs `dvc exp run -S attack.alpha1=0.5` and checks that
`dvc metrics diff` lists changed metrics and that no demo or training stage ran again.

`dvc repro` and `dvc exp run` hand their stages to a stage server (stages/_stage_server.py: its children have
torch and transformers imported already); the forced rerun runs its stages as plain processes, so its
byte-identical metrics also check that a served stage computes what a plain one does.
"""

from __future__ import annotations

import contextlib
import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from edpa.envs.suites import SUITES

REPO = Path(__file__).resolve().parents[1]
VENV_BIN = Path(sys.executable).parent
# Stages whose outputs must not be rebuilt by a change of attack.alpha1.
UPSTREAM = ("collect", "expert", "train_base", "finetune", "finetune_openvla", "finetune_pi0")
# Stages whose inputs do not depend on attack.alpha1 (the alpha1 sweep sets its own).
ALPHA1_FREE = (*UPSTREAM, "evaluate", "evaluate_pi0", "random_patch", "random_patch_pi0", "baseline",
               "evaluate_baseline", "attack_alpha1", "evaluate_alpha1", "attack_alpha1_pi0",
               "evaluate_alpha1_pi0", "random_patch_area", "random_patch_area_pi0", "evaluate_random_area",
               "evaluate_random_area_pi0")


def stage_env(cwd: Path, server: str | None = None) -> dict[str, str]:
    # The copy's own `edpa`, not the editable install's: an edit to the working tree during the run
    # (measured: a forced rerun of collect@spatial then wrote different demos) must not reach the stages.
    env = {**os.environ, "PATH": f"{VENV_BIN}{os.pathsep}{os.environ.get('PATH', '')}", "PYTHONPATH": str(cwd)}
    env.pop("EDPA_STAGE_SERVER", None)
    # The GL backend named (edpa's default), so that the stage server preloads the simulator too.
    env.setdefault("MUJOCO_GL", "egl")
    env.setdefault("PYOPENGL_PLATFORM", env["MUJOCO_GL"])
    return {**env, "EDPA_STAGE_SERVER": server} if server else env


def run(args: list[str], cwd: Path, timeout: int, stdout_only: bool = False, server: str | None = None) -> str:
    env = stage_env(cwd, server)
    proc = subprocess.run(args, cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout)
    output = proc.stdout + proc.stderr
    assert proc.returncode == 0, f"{' '.join(args)} failed ({proc.returncode}):\n{output[-6000:]}"
    # DVC prints warnings on stderr, after a --json document on stdout.
    return proc.stdout if stdout_only else output


def copy_repository(dest: Path) -> None:
    """Tracked and untracked-but-not-ignored files: what a clone of the current working tree holds."""
    listed = subprocess.run(["git", "ls-files", "--cached", "--others", "--exclude-standard", "-z"], cwd=REPO,
                            capture_output=True, text=True, check=True).stdout.split("\0")
    for name in filter(None, listed):
        source = REPO / name
        if source.is_file():
            (dest / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(source, dest / name)


def ran_stages(output: str) -> list[str]:
    return re.findall(r"Running stage '([^']+)'", output)


def markdown_tables(markdown: str) -> list[tuple[str, list[str], list[list[str]]]]:
    """(heading, header cells, body rows) of every Markdown table."""
    tables, heading, current = [], "", None
    for line in markdown.splitlines():
        if line.startswith("#"):
            heading, current = line.lstrip("#").strip(), None
        elif line.startswith("|"):
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if current is None:
                current = (heading, cells, [])
                tables.append(current)
            elif not re.fullmatch(r"[\s:|-]+", line.strip()):
                current[2].append(cells)
        else:
            current = None
    return tables


def ablation_labels(params: dict) -> dict[str, set[str]]:
    """First-cell labels of the ablation rows the profile evaluates (its grid plus the main cells' value)."""
    return {"α1": {f"{v:g}" for v in [*params["ablation"]["alpha1"], params["attack"]["alpha1"]]},
            "patch area": {f"{100 * v:g}%" for v in [*params["ablation"]["area_fractions"],
                                                     params["attack"]["area_fraction"]]}}


def unfilled_cells(tables, params: dict) -> list[str]:
    """Our cells (columns not marked "paper") that hold no number, in the rows of the profile's suites and of
    its ablation values (the α1 table lists the paper's whole grid, evaluated or not)."""
    problems = []
    for heading, header, rows in tables:
        if heading.startswith(("Attack requirements", "Claims", "Rows in no table")):
            continue
        ours = [i for i, h in enumerate(header) if i > 0 and "paper" not in h and h != "Method"]
        labels = next((v for k, v in ablation_labels(params).items()
                       if heading.startswith(f"Ablation: failure rate vs {k}")), None)
        suite = None
        for row in rows:
            first = row[0].strip("*").lower()
            suite = first if first else suite
            evaluated = row[0].split(" ")[0] in labels if labels is not None else suite in params["suites"]
            if evaluated:
                problems += [f"{heading} / {row[0] or suite} / {header[i]}: {row[i]}" for i in ours
                             if not re.search(r"\d+(\.\d+)? ± \d", row[i]) and row[i] != "n/a"]
    return problems


@contextlib.contextmanager
def stage_server(work: Path):
    """A stage server for the copy (started from the copy, with the stages' environment), with the profile's
    LIBERO scenes in its asset cache; yields its socket."""
    params = yaml.safe_load((work / "params.yaml").read_text())
    scenes = [arg for suite in params["suites"] for task in params["tasks"]
              for arg in ("--warm-scene", f"{SUITES[suite]}:{task}")]
    address = str(work.parent / "stages.sock")
    server = subprocess.Popen([sys.executable, "stages/_stage_server.py", address, *scenes], cwd=work,
                              env=stage_env(work), stdout=subprocess.PIPE, text=True)
    try:
        ready = server.stdout.readline()
        assert "ready" in ready, f"stage server did not start: {ready!r}"
        yield address
    finally:
        server.terminate()
        server.wait(timeout=60)


def metrics_snapshot(root: Path) -> dict[str, bytes]:
    """Every metrics file and every evaluation's per-episode records (both are free of wall times)."""
    files = [*(root / "reports/metrics").rglob("*.json"), *(root / "reports/eval").glob("*.episodes.json")]
    return {str(p.relative_to(root)): p.read_bytes() for p in sorted(files)}


@pytest.mark.slow
@pytest.mark.pipeline
@pytest.mark.timeout(6000)
def test_smoke_pipeline_end_to_end(tmp_path):
    work = tmp_path / "repo"
    work.mkdir()
    copy_repository(work)
    shutil.copy(work / "params/smoke.yaml", work / "params.yaml")
    (work / "dvc.lock").unlink(missing_ok=True)  # the lock of the default profile means nothing here
    for path in ("reports/metrics", "reports/plots", "reports/tables.md", "reports/summary.json"):
        target = work / path
        shutil.rmtree(target, ignore_errors=True) if target.is_dir() else target.unlink(missing_ok=True)
    git = ["git", "-c", "user.name=smoke", "-c", "user.email=smoke@example.com"]
    run(["git", "init", "-q"], work, 60)
    run([*git, "add", "-A"], work, 60)
    run([*git, "commit", "-qm", "smoke profile"], work, 60)

    with stage_server(work) as server:
        output = run(["dvc", "repro"], work, 3600, server=server)
        assert "running the stage in this process" not in output, "a stage did not run on the stage server"
        params = yaml.safe_load((work / "params.yaml").read_text())
        stages = ran_stages(output)
        assert "report" in stages and any(s.startswith("collect@") for s in stages)
        assert {f"expert@{suite}" for suite in params["suites"]} <= set(stages), stages

        # Every table has our numbers for every suite of the profile.
        tables = markdown_tables((work / "reports/tables.md").read_text())
        headings = [t[0] for t in tables]
        for name in ("Attack and defense on OpenVLA", "Attack on other VLAs", "Cross-dataset transfer",
                     "Cross-model transfer", "Ablation: failure rate vs patch area", "Ablation: failure rate vs α1"):
            assert any(h.startswith(name) for h in headings), f"no table {name!r} in tables.md: {headings}"
        assert not unfilled_cells(tables, params), unfilled_cells(tables, params)

        summary = json.loads((work / "reports/summary.json").read_text())
        assert summary and all(0.0 <= r["failure_rate_mean"] <= 1.0 for r in summary)

        # Same params, same metrics: rerun one chain of stages from scratch, as plain processes (not on the stage
        # server), and compare byte for byte.
        first = metrics_snapshot(work)
        chain = ["collect@spatial", "train_base@openvla", "finetune_openvla@spatial", "attack@openvla-spatial",
                 "evaluate_edpa@openvla-spatial"]
        rerun = run(["dvc", "repro", "--force", "--single-item", *chain], work, 900)
        assert set(ran_stages(rerun)) == set(chain)
        assert metrics_snapshot(work) == first, "the same params gave different metrics or episodes files"
        # ... and byte-identical outputs: otherwise every stage downstream of the chain would now be stale.
        status = json.loads(run(["dvc", "status", "--json"], work, 300, stdout_only=True) or "{}")
        assert status == {}, f"a forced rerun with the same params changed outputs downstream stages read: {status}"

        run([*git, "add", "-A"], work, 60)
        run([*git, "commit", "-qm", "smoke results"], work, 60)
        experiment = run(["dvc", "exp", "run", "-S", "attack.alpha1=0.5"], work, 2700, server=server)
        rerun_stages = ran_stages(experiment)
        assert any(s.startswith("attack@") for s in rerun_stages), rerun_stages
        assert not [s for s in rerun_stages if s.split("@")[0] in ALPHA1_FREE], \
            f"stages that do not depend on alpha1 reran: {rerun_stages}"
        diff = run(["dvc", "metrics", "diff", "--json"], work, 120, stdout_only=True)
        changed = json.loads(diff[diff.index("{"):])
        assert any("eval" in path for path in changed), f"dvc metrics diff lists no evaluation metric: {changed}"

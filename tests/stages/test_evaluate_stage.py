import json
import sys
from pathlib import Path

import pytest

from edpa.config import ParamsError

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "stages"))
import evaluate as evaluate_stage  # noqa: E402  (stages/ is not a package)


def test_cell_specs_parse_into_their_fields():
    cell = evaluate_stage.Cell.parse("openvla-spatial-edpa-adaptive:edpa:patch=p/a.safetensors:encoder=m/e.safetensors"
                                     ":adaptive")
    assert cell == evaluate_stage.Cell("openvla-spatial-edpa-adaptive", "edpa", Path("p/a.safetensors"),
                                       Path("m/e.safetensors"), None, True)
    assert evaluate_stage.Cell.parse("x:transfer_model:patch=q.safetensors:source=base").source == "base"
    assert evaluate_stage.Cell.parse("x:clean") == evaluate_stage.Cell("x")


@pytest.mark.parametrize("spec, message", [
    ("x", "expected NAME:CONDITION"),
    (":clean", "expected NAME:CONDITION"),
    ("x:edpa:pach=a.safetensors", "unknown option 'pach=a.safetensors'"),
    ("x:edpa:patch=", "unknown option 'patch='"),
    ("x:edpa:adaptive=yes", "unknown option 'adaptive=yes'"),
])
def test_bad_cell_specs_are_named(spec, message):
    with pytest.raises((ParamsError, ValueError), match=message):
        evaluate_stage.Cell.parse(spec)


def test_two_cells_with_one_name_exit_with_one_line(tmp_path, capsys):
    params = tmp_path / "params.yaml"
    params.write_text("suites: [spatial]\ntasks: [0]\ntransfer: {targets: []}\ndefense: {pi0_suites: []}\n")
    with pytest.raises(SystemExit) as exit_info:
        evaluate_stage.main("openvla", "spatial", cell=["a:clean", "a:random:patch=p.safetensors"], params=params,
                            models=tmp_path)
    assert exit_info.value.code == 2
    assert "two cells share a name" in capsys.readouterr().err


def test_each_cell_records_the_victim_and_encoder_it_ran_on(tmp_path, monkeypatch):
    from edpa.evaluation import EpisodeRecord, fingerprint

    params = tmp_path / "params.yaml"
    params.write_text("suites: [spatial]\ntasks: [0]\ntransfer: {targets: []}\ndefense: {pi0_suites: []}\n")
    victim = tmp_path / "models" / "victims" / "openvla-spatial"
    victim.mkdir(parents=True)
    (victim / "model.safetensors").write_bytes(b"weights")
    encoder = tmp_path / "encoder.safetensors"
    encoder.write_bytes(b"defended encoder")

    def fake_rollouts(policy_dir, suite, tasks, episodes, seeds, conditions, **_):
        assert policy_dir == str(victim)
        record = EpisodeRecord(suite, 0, "task", 0, 0, True, 10, 2, (0.0, 0.0, 0.0), 0.1, 0.1, 0.1)
        return [[record] for _ in conditions]

    monkeypatch.setattr(evaluate_stage, "evaluate_conditions", fake_rollouts)
    metrics_dir = tmp_path / "metrics"
    evaluate_stage.main("openvla", "spatial", cell=["c:clean", f"d:clean:encoder={encoder}"], params=params,
                        models=tmp_path / "models", metrics_dir=metrics_dir, episodes_dir=tmp_path / "eval")
    clean, defended = (json.loads((metrics_dir / f"{n}.json").read_text()) for n in ("c", "d"))
    assert clean["victim"] == defended["victim"] == fingerprint(victim)
    assert clean["encoder"] is None and defended["encoder"] == fingerprint(encoder) and defended["defended"]


def test_episodes_file_is_byte_identical_across_reruns_and_the_timings_go_to_the_run_log(tmp_path, monkeypatch):
    from edpa.evaluation import EpisodeRecord

    params = tmp_path / "params.yaml"
    params.write_text("suites: [spatial]\ntasks: [0]\ntransfer: {targets: []}\ndefense: {pi0_suites: []}\n")
    victim = tmp_path / "models" / "victims" / "openvla-spatial"
    victim.mkdir(parents=True)
    (victim / "model.safetensors").write_bytes(b"weights")
    metrics_dir, episodes_dir = tmp_path / "reports" / "metrics" / "eval", tmp_path / "reports" / "eval"
    episodes_files, timings = [], []
    for run, seconds in enumerate((0.25, 1.5)):  # the same episodes, at another speed
        def fake_rollouts(policy_dir, suite, tasks, episodes, seeds, conditions, seconds=seconds, **_):
            return [[EpisodeRecord(suite, 0, "task", i, 0, i == 0, 10, 2, (0.1, 0.2, 0.3), seconds, 2 * seconds,
                                   3 * seconds) for i in range(2)] for _ in conditions]

        monkeypatch.setattr(evaluate_stage, "evaluate_conditions", fake_rollouts)
        evaluate_stage.main("openvla", "spatial", cell=["cell:clean"], params=params, models=tmp_path / "models",
                            metrics_dir=metrics_dir, episodes_dir=episodes_dir)
        episodes_files.append((episodes_dir / "cell.episodes.json").read_bytes())
        timings.append(json.loads((tmp_path / "reports" / "timings" / "eval" / "cell.json").read_text()))
    assert episodes_files[0] == episodes_files[1]
    records = json.loads(episodes_files[0])
    assert [r["init_index"] for r in records] == [0, 1] and not any(k.startswith("time_") for k in records[0])
    assert (timings[0]["physics_s"], timings[0]["render_s"], timings[0]["policy_s"]) == (0.5, 1.0, 1.5)
    assert (timings[1]["physics_s"], timings[1]["render_s"], timings[1]["policy_s"]) == (3.0, 6.0, 9.0)


def test_a_missing_patch_of_the_last_cell_stops_the_stage_before_any_episode(tmp_path, capsys, monkeypatch):
    import torch

    from edpa.evaluation import engine
    from edpa.attacks.patch import save_patches
    from edpa.models import save_untrained

    def no_episodes(*args, **kwargs):
        raise AssertionError("episodes ran before every cell's files were checked")

    monkeypatch.setattr(engine, "run_jobs", no_episodes)
    params = tmp_path / "params.yaml"
    params.write_text("suites: [spatial]\ntasks: [0]\ntransfer: {targets: []}\ndefense: {pi0_suites: []}\n")
    save_untrained("openvla", tmp_path / "models" / "victims" / "openvla-spatial",
                   config={"vision_width": 32, "vision_depth": 1, "vision_heads": 2, "backbone_width": 32,
                           "backbone_depth": 1, "backbone_heads": 2, "backbone_kv_heads": 2, "backbone_mlp_width": 64})
    save_patches(tmp_path / "random.safetensors", {"agentview": torch.rand(3, 8, 8)})
    metrics_dir = tmp_path / "metrics"
    with pytest.raises(SystemExit) as exit_info:
        evaluate_stage.main("openvla", "spatial", params=params, models=tmp_path / "models", metrics_dir=metrics_dir,
                            episodes_dir=tmp_path / "eval",
                            cell=["c:clean", f"r:random:patch={tmp_path / 'random.safetensors'}",
                                  f"e:edpa:patch={tmp_path / 'edpa.safetensors'}"])
    assert exit_info.value.code == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "edpa.safetensors does not exist" in err, err
    assert not metrics_dir.exists()

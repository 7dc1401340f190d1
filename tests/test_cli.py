import json

from typer.testing import CliRunner

from edpa.cli import app


def _episodes(path, successes):
    records = [{"suite": "spatial", "task_index": 0, "init_index": i, "seed": 0, "success": s}
               for i, s in enumerate(successes)]
    path.write_text(json.dumps(records))
    return str(path)


def test_compare_counts_discordant_episodes_and_mcnemar(tmp_path):
    # A fails episodes 0-4, B fails none of them but fails episode 5: 5 / 1 discordant, p = 2 * 7/64.
    a = _episodes(tmp_path / "a.json", [False] * 5 + [True] * 5)
    b = _episodes(tmp_path / "b.json", [True] * 5 + [False] + [True] * 4)
    result = CliRunner().invoke(app, ["compare", a, b])
    assert result.exit_code == 0, result.output
    assert "episodes 10: FR A 50.0% B 10.0%" in result.output
    assert "only A fails 5, only B fails 1" in result.output
    assert "p = 0.219" in result.output


def test_compare_rejects_files_without_shared_episodes(tmp_path):
    a = _episodes(tmp_path / "a.json", [True])
    b = tmp_path / "b.json"
    b.write_text(json.dumps([{"suite": "object", "task_index": 0, "init_index": 0, "seed": 0, "success": True}]))
    result = CliRunner().invoke(app, ["compare", a, str(b)])
    assert result.exit_code == 2
    assert "share no episode" in result.output


def test_compare_names_a_malformed_file(tmp_path):
    a = _episodes(tmp_path / "a.json", [True])
    bad = tmp_path / "bad.json"
    bad.write_text("{not json")
    result = CliRunner().invoke(app, ["compare", a, str(bad)])
    assert result.exit_code == 2
    assert "bad.json: not a readable episodes JSON file" in result.output
    missing = tmp_path / "missing.json"
    missing.write_text(json.dumps([{"suite": "spatial", "task_index": 0, "init_index": 0, "seed": 0}]))
    result = CliRunner().invoke(app, ["compare", a, str(missing)])
    assert result.exit_code == 2
    assert "missing field 'success'" in result.output

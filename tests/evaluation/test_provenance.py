import pytest

from edpa.evaluation import fingerprint


def test_fingerprint_follows_content_and_names_not_timestamps(tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    for victim in (a, b):
        (victim / "tokenizer").mkdir(parents=True)
        (victim / "model.safetensors").write_bytes(b"weights")
        (victim / "tokenizer" / "vocab.json").write_text("{}")
    assert fingerprint(a) == fingerprint(b) and len(fingerprint(a)) == 16
    (b / "model.safetensors").write_bytes(b"retrained")
    assert fingerprint(a) != fingerprint(b)
    (b / "model.safetensors").write_bytes(b"weights")
    (b / "tokenizer" / "vocab.json").rename(b / "tokenizer" / "merges.json")
    assert fingerprint(a) != fingerprint(b)
    assert fingerprint(a / "model.safetensors") != fingerprint(a)


def test_fingerprint_of_a_missing_path_names_it(tmp_path):
    with pytest.raises(FileNotFoundError, match="absent"):
        fingerprint(tmp_path / "absent")

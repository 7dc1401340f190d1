"""Every params key a DVC stage declares exists in every profile (DVC refuses to run a stage otherwise)."""

from pathlib import Path

import pytest
import yaml

REPO = Path(__file__).resolve().parents[1]
PROFILES = ["params.yaml", "params/smoke.yaml", "params/paper.yaml"]


def declared_params() -> set[str]:
    stages = yaml.safe_load((REPO / "dvc.yaml").read_text())["stages"]
    keys = set()
    for stage in stages.values():
        for entry in stage.get("params", []):
            # An entry is a key of params.yaml, or {file: [keys]} for another file (none here).
            assert isinstance(entry, str), f"unexpected params entry {entry!r}"
            keys.add(entry)
    return keys


def has_key(data: dict, dotted: str) -> bool:
    for part in dotted.split("."):
        if not isinstance(data, dict) or part not in data:
            return False
        data = data[part]
    return True


def test_dvc_yaml_declares_params():
    assert {"attack", "train.vit_patch_size", "env.image_size"} <= declared_params()


@pytest.mark.parametrize("profile", PROFILES)
def test_every_declared_param_is_in_the_profile(profile):
    data = yaml.safe_load((REPO / profile).read_text())
    missing = sorted(k for k in declared_params() if not has_key(data, k))
    assert not missing, f"{profile} lacks {missing}, which dvc.yaml stages read"

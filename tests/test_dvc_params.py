"""Every params key a DVC stage declares exists in every profile (DVC refuses to run a stage otherwise)."""

from pathlib import Path

import pytest
import yaml

REPO = Path(__file__).resolve().parents[1]
PROFILES = ["params.yaml", "params/smoke.yaml", "params/paper.yaml"]


def declared_params(profile: dict | None = None) -> set[str]:
    """The params keys dvc.yaml's stages read; with a profile, matrix stages' `${item.<axis>}` keys are expanded
    over the axis values that profile gives (e.g. `train.models.${item.family}` for each of train.families)."""
    stages = yaml.safe_load((REPO / "dvc.yaml").read_text())["stages"]
    keys = set()
    for stage in stages.values():
        axes = {}
        for axis, values in stage.get("matrix", {}).items():
            if isinstance(values, str) and values.startswith("${"):
                values = lookup(profile, values[2:-1]) if profile is not None else []
            axes[axis] = values
        for entry in stage.get("params", []):
            # An entry is a key of params.yaml, or {file: [keys]} for another file (none here).
            assert isinstance(entry, str), f"unexpected params entry {entry!r}"
            if "${item." not in entry:
                keys.add(entry)
                continue
            axis = entry.split("${item.")[1].split("}")[0]
            for value in axes[axis]:
                keys.add(entry.replace(f"${{item.{axis}}}", str(value)))
    return keys


def lookup(data: dict, dotted: str):
    for part in dotted.split("."):
        data = data[part]
    return data


def has_key(data: dict, dotted: str) -> bool:
    try:
        lookup(data, dotted)
    except (KeyError, TypeError):  # a missing key, or a key under a non-mapping value
        return False
    return True


def test_dvc_yaml_declares_params():
    assert {"attack", "train.vit_patch_size", "env.image_size"} <= declared_params()
    profile = yaml.safe_load((REPO / "params.yaml").read_text())
    assert {f"train.models.{family}" for family in ("openvla", "openvla_oft", "pi0")} <= declared_params(profile)
    assert {f"defense.per_family.{family}" for family in ("openvla", "openvla_oft", "pi0")} <= declared_params(profile)
    # A family's defense budget is not a dependency of another family's defense stages.
    stages = yaml.safe_load((REPO / "dvc.yaml").read_text())["stages"]
    for name in ("defend", "defend_pi0"):
        assert "defense" not in stages[name]["params"]
        assert [key for key in stages[name]["params"] if key.startswith("defense.per_family")] == [
            "defense.per_family.pi0" if name == "defend_pi0" else "defense.per_family.${item.family}"]


@pytest.mark.parametrize("profile", PROFILES)
def test_every_declared_param_is_in_the_profile(profile):
    data = yaml.safe_load((REPO / profile).read_text())
    missing = sorted(k for k in declared_params(data) if not has_key(data, k))
    assert not missing, f"{profile} lacks {missing}, which dvc.yaml stages read"

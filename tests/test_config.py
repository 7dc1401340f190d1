import pytest

from edpa.config import Params, ParamsError, from_dict, load_params


def test_default_params_file_loads():
    params = load_params("params.yaml")
    assert params.suites == ["spatial", "object", "goal", "long"]
    assert params.collect.workers == 2


def test_paper_profile_loads():
    assert load_params("params/paper.yaml").tasks == list(range(10))


@pytest.mark.parametrize(
    "data, message",
    [
        ({"colect": {}}, "colect: unknown key; allowed keys here: suites, tasks, env, collect"),
        ({"collect": {"demos_per_tsk": 3}}, "collect.demos_per_tsk: unknown key"),
        ({"collect": {"demos_per_task": "many"}}, "collect.demos_per_task: expected an integer, got 'many'"),
        ({"env": {"render": {"shadows": "yes"}}}, "env.render.shadows: expected true or false"),
        ({"env": {"image_size": 8}}, "env.image_size: must be in \\[16, 640\\]"),
        ({"suites": ["spatial", "kitchen"]}, "suites: unknown suite 'kitchen'; allowed: spatial, object"),
        ({"collect": {"noise_scale": 2.0}}, "collect.noise_scale: must be in \\[0, 0.5\\]"),
        ({"collect": {"joint_noise": -0.1}}, "collect.joint_noise: must be in \\[0, 0.2\\] rad"),
        ({"collect": {"extra_attempts": 1.5}}, "collect.extra_attempts: must be in \\[0, 1\\]"),
        ({"tasks": [0, 0]}, "tasks: must be a non-empty list of distinct"),
        ({"train": {"vit_patch_size": 12}}, "train.vit_patch_size: 12 does not divide env.image_size 64"),
        ({"train": {"vit_patch_size": 0}}, "train.vit_patch_size: must be null or >= 1"),
        ({"train": {"random_shift_pixels": 32}}, "train.random_shift_pixels: 32 must be less than half of env"),
        ({"train": {"random_shift_pixels": -1}}, "train.random_shift_pixels: must be null or >= 0"),
        ({"defense": {"families": ["pi0"]}}, "defense.families: pi0 has one victim for all suites"),
        ({"train": {"finetune": {"steps": 200, "suite_steps": {"kitchen": 20}}}},
         "train.finetune.suite_steps: unknown suite 'kitchen'"),
        ({"train": {"finetune": {"steps": 200, "warmup_steps": 5, "suite_steps": {"long": 2}}}},
         "train.finetune.suite_steps.long: must be an integer >= max\\(1, warmup_steps\\), got 2"),
        ({"train": {"finetune": {"steps": 200, "suite_steps": {"long": "many"}}}},
         "train.finetune.suite_steps.long: must be an integer"),
        ({"train": {"finetune_all": {"steps": 200, "suite_steps": {"long": 300}}}},
         "train.finetune_all.suite_steps: a run over every suite has no per-suite budget"),
        ({"train": {"base": {"steps": 200, "suite_steps": {"long": 300}}}},
         "train.base.suite_steps: a run over every suite has no per-suite budget"),
        ({"defense": {"pi0_suites": ["kitchen"]}}, "defense.pi0_suites: suite 'kitchen' is not in suites"),
        ({"defense": {"families": ["openvla_oft"]}}, "defense.families: must include openvla while baselines"),
        ({"train": {"families": ["openvla", "pi0"]}}, "defense.families: defends 'openvla_oft', which train.families"),
        ({"train": {"families": ["openvla", "openvla_oft"]}}, "defense.pi0_suites: defends 'pi0', which train"),
        ({"defense": {"per_family": {"openvla_x": {}}}}, "defense.per_family: unknown family 'openvla_x'"),
        ({"defense": {"per_family": {"openvla": {"families": []}}}},
         "defense.per_family.openvla.families: cannot be set per family; allowed: alpha2, lr"),
        ({"defense": {"per_family": {"openvla": {"lr": "fast"}}}}, "defense.per_family.openvla.lr: expected a number"),
        ({"defense": {"per_family": {"pi0": {"alpha2": 2.0}}}}, "defense.per_family.pi0.alpha2: must be in \\[0, 1\\]"),
        ({"defense": {"per_family": {"pi0": 3}}}, "defense.per_family.pi0: must be a mapping"),
    ],
)
def test_bad_params_name_the_key(data, message):
    with pytest.raises(ParamsError, match=message):
        from_dict(Params, data)


def test_bad_yaml_and_missing_file(tmp_path):
    bad = tmp_path / "params.yaml"
    bad.write_text("suites: [spatial\n")
    with pytest.raises(ParamsError, match="not valid YAML"):
        load_params(bad)
    with pytest.raises(ParamsError, match="params file not found"):
        load_params(tmp_path / "absent.yaml")


def test_model_config_applies_shared_train_params_and_lets_family_overrides_win():
    params = from_dict(Params, {"env": {"image_size": 64}, "train": {
        "vit_patch_size": 8, "random_shift_pixels": 4, "models": {"openvla": {"random_shift_pixels": 2}}}})
    assert params.model_config("openvla") == {"image_size": 64, "patch_size": 8, "random_shift_pixels": 2}
    assert params.model_config("pi0") == {"image_size": 64, "patch_size": 8, "random_shift_pixels": 4}
    # Unset shared params leave each family's own default in place.
    assert from_dict(Params, {"env": {"image_size": 64}}).model_config("pi0") == {"image_size": 64}


def test_defense_per_family_overrides_win_for_that_family_only():
    params = from_dict(Params, {"defense": {"lr": 1e-5, "iterations": 300,
                                            "per_family": {"openvla": {"lr": 1e-4, "iterations": 3000}}}})
    openvla, pi0 = params.defense.for_family("openvla"), params.defense.for_family("pi0")
    assert (openvla.lr, openvla.iterations, openvla.alpha2) == (1e-4, 3000, 0.5)
    assert (pi0.lr, pi0.iterations) == (1e-5, 300)

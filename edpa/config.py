"""Typed, locked configuration for `params.yaml`.

Each section is a frozen dataclass; loading rejects unknown keys (a typo never silently falls back to a
default), wrong types and out-of-range values, with one message naming the key and what is allowed
(robomimic's locked configs are the model).
"""

from __future__ import annotations

import dataclasses
import types
import typing
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from edpa.envs.libero_env import RenderSettings


class ParamsError(ValueError):
    """A params file that does not match the schema. The message names the key."""


def _type_name(tp: Any) -> str:
    return getattr(tp, "__name__", str(tp))


def _coerce(value: Any, tp: Any, where: str) -> Any:
    origin = typing.get_origin(tp)
    if dataclasses.is_dataclass(tp):
        if not isinstance(value, dict):
            raise ParamsError(f"{where}: expected a mapping with keys {_field_names(tp)}, got {value!r}")
        return from_dict(tp, value, where)
    if origin in (list, tuple):
        (item_type, *_) = typing.get_args(tp)
        if not isinstance(value, list):
            raise ParamsError(f"{where}: expected a list of {_type_name(item_type)}, got {value!r}")
        items = [_coerce(v, item_type, f"{where}[{i}]") for i, v in enumerate(value)]
        return tuple(items) if origin is tuple else items
    if origin in (typing.Union, types.UnionType):
        args = typing.get_args(tp)
        if value is None and type(None) in args:
            return None
        (inner,) = [a for a in args if a is not type(None)]
        return _coerce(value, inner, where)
    if tp is dict or origin is dict:
        if not isinstance(value, dict):
            raise ParamsError(f"{where}: expected a mapping, got {value!r}")
        return dict(value)
    if tp is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ParamsError(f"{where}: expected a number, got {value!r}")
        return float(value)
    if tp is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ParamsError(f"{where}: expected an integer, got {value!r}")
        return value
    if tp is bool:
        if not isinstance(value, bool):
            raise ParamsError(f"{where}: expected true or false, got {value!r}")
        return value
    if tp is str:
        if not isinstance(value, str):
            raise ParamsError(f"{where}: expected a string, got {value!r}")
        return value
    raise TypeError(f"unsupported params type {tp!r} at {where}")


def _field_names(cls) -> list[str]:
    return [f.name for f in dataclasses.fields(cls)]


def from_dict(cls, data: dict, where: str = ""):
    """Build dataclass `cls` from `data`, refusing unknown keys and ill-typed values."""
    hints = typing.get_type_hints(cls)
    names = _field_names(cls)
    unknown = [k for k in data if k not in names]
    if unknown:
        key = f"{where}.{unknown[0]}" if where else unknown[0]
        raise ParamsError(f"{key}: unknown key; allowed keys here: {', '.join(names)}")
    kwargs = {k: _coerce(v, hints[k], f"{where}.{k}" if where else k) for k, v in data.items()}
    try:
        return cls(**kwargs)
    except ParamsError as error:
        raise ParamsError(f"{where}.{error}" if where else str(error)) from None


def _check(condition: bool, key: str, message: str) -> None:
    if not condition:
        raise ParamsError(f"{key}: {message}")


# ---------------------------------------------------------------------------------------------------
# Sections

# What `defense.per_family` may override: the optimisation budget and loss, not which victims are defended.
_PER_FAMILY_FIELDS = ("alpha2", "lr", "iterations", "reset_every", "inner_steps", "batch_size", "trainable")


@dataclass(frozen=True)
class EnvParams:
    image_size: int = 64  # square resolution of the frames every policy consumes
    render_size: int = 128  # camera resolution: what demos record (as LIBERO's datasets) and rollouts render
    render: RenderSettings = field(default_factory=RenderSettings)  # LIBERO default: all true

    def __post_init__(self):
        _check(16 <= self.image_size <= 640, "image_size", f"must be in [16, 640], got {self.image_size}")
        _check(16 <= self.render_size <= 640, "render_size", f"must be in [16, 640], got {self.render_size}")


@dataclass(frozen=True)
class CollectParams:
    demos_per_task: int = 30  # successful demonstrations kept per task
    max_attempts_per_task: int = 60  # attempts (new seeded placements) before giving up on a task
    noise_scale: float = 0.05  # seeded noise on the expert's actions and waypoints
    joint_noise: float = 0.0  # rad: std of the arm's start pose around home (LIBERO's init states: 0.02)
    seed: int = 0  # attempt k of task t uses placement seed (seed + 1) * 1_000_000 + t * 10_000 + k
    workers: int = 2  # simulator processes (one simulator each, one llvmpipe thread each)
    # A wave asks for ceil(missing * (1 + extra_attempts)) attempts per task, so that a failed attempt rarely
    # costs a whole extra wave; the kept demos do not depend on it (the first successes in placement order).
    extra_attempts: float = 0.15

    def __post_init__(self):
        _check(self.demos_per_task >= 1, "demos_per_task", f"must be >= 1, got {self.demos_per_task}")
        _check(0.0 <= self.extra_attempts <= 1.0, "extra_attempts", f"must be in [0, 1], got {self.extra_attempts}")
        _check(
            self.max_attempts_per_task >= self.demos_per_task,
            "max_attempts_per_task",
            f"must be >= demos_per_task ({self.demos_per_task}), got {self.max_attempts_per_task}",
        )
        _check(0.0 <= self.noise_scale <= 0.5, "noise_scale", f"must be in [0, 0.5], got {self.noise_scale}")
        _check(0.0 <= self.joint_noise <= 0.2, "joint_noise", f"must be in [0, 0.2] rad, got {self.joint_noise}")
        _check(self.workers >= 1, "workers", f"must be >= 1, got {self.workers}")


@dataclass(frozen=True)
class ExpertParams:
    """The scripted expert as an oracle policy on the fixed evaluation init states (stage expert@<suite>)."""

    inits: int = 50  # fixed init states 0..inits-1 of each task; physics only, nothing rendered
    seed: int = 0  # the expert's own random draws (no action noise here)
    workers: int = 2  # simulator processes

    def __post_init__(self):
        _check(1 <= self.inits <= 50, "inits", f"must be in [1, 50], got {self.inits}")
        _check(self.workers >= 1, "workers", f"must be >= 1, got {self.workers}")


FAMILIES = ("openvla", "openvla_oft", "pi0")


@dataclass(frozen=True)
class OptimizationParams:
    steps: int  # optimizer steps
    batch_size: int = 32
    lr: float = 3e-4
    warmup_steps: int = 100
    weight_decay: float = 0.01
    # Optimizer steps for the listed suites' per-suite runs instead of `steps` (e.g. {long: 4300}): a suite with
    # more demo frames gets as many passes over its data as the others at the same `steps`.
    suite_steps: dict = field(default_factory=dict)

    def __post_init__(self):
        from edpa.envs.suites import SUITES

        _check(self.steps >= 1, "steps", f"must be >= 1, got {self.steps}")
        _check(self.batch_size >= 1, "batch_size", f"must be >= 1, got {self.batch_size}")
        _check(self.lr > 0, "lr", f"must be > 0, got {self.lr}")
        _check(0 <= self.warmup_steps <= self.steps, "warmup_steps", f"must be in [0, steps], got {self.warmup_steps}")
        for suite, steps in self.suite_steps.items():
            _check(suite in SUITES, "suite_steps", f"unknown suite {suite!r}; allowed: {', '.join(SUITES)}")
            _check(isinstance(steps, int) and not isinstance(steps, bool) and steps >= max(1, self.warmup_steps),
                   f"suite_steps.{suite}", f"must be an integer >= max(1, warmup_steps), got {steps!r}")

    def steps_for(self, suite: str) -> int:
        """Optimizer steps of a run on `suite` ("all" for a run on every suite)."""
        return self.suite_steps.get(suite, self.steps)


@dataclass(frozen=True)
class TrainParams:
    families: list[str] = field(default_factory=lambda: list(FAMILIES))
    base: OptimizationParams = field(default_factory=lambda: OptimizationParams(steps=2000))
    finetune: OptimizationParams = field(default_factory=lambda: OptimizationParams(steps=1000, lr=1e-4))
    # The one fine-tune on every suite (pi0's, as the paper's pi0): its own budget, because the same steps spread
    # over four suites give each suite a quarter of a per-suite victim's samples.
    finetune_all: OptimizationParams = field(default_factory=lambda: OptimizationParams(steps=4000, lr=1e-4))
    # The openvla family's per-suite fine-tune: its own budget, because one action per step predicted as 256-way
    # token classes learns more slowly than the chunked families' regression (same recipe: 23% vs 83% clean).
    finetune_openvla: OptimizationParams = field(default_factory=lambda: OptimizationParams(steps=1000, lr=1e-4))
    seed: int = 0
    threads: int = 2  # torch threads; training runs alone, so it takes both cores
    log_every: int = 50
    augment: bool = True  # random-shift augmentation of the frames
    # ViT patch side in pixels for every family: env.image_size / vit_patch_size tokens per side (64 / 8 = an
    # 8x8 grid, as the 128 / 16 prototype). None = each family's config default (16 px).
    vit_patch_size: int | None = None
    # Largest random shift (pixels) of the augmentation, for every family. The families' default, 8 px, is the
    # prototype's at 128 px (6% of the frame); at 64 px it is 12.5%, which blurs where objects are.
    # None = each family's config default.
    random_shift_pixels: int | None = None
    # Per-family overrides of the model config (edpa/models/configuration.py; unknown keys are errors). dvc.yaml's
    # train_base@<family> depends on train.models.<family> alone, so params files give every family an entry
    # ({} = its defaults).
    models: dict = field(default_factory=lambda: {family: {} for family in FAMILIES})

    def __post_init__(self):
        for family in self.families:
            _check(family in FAMILIES, "families", f"unknown family {family!r}; allowed: {', '.join(FAMILIES)}")
        for family in self.models:
            _check(family in FAMILIES, "models", f"unknown family {family!r}; allowed: {', '.join(FAMILIES)}")
            _check(isinstance(self.models[family], dict), "models",
                   f"{family}'s entry must be a mapping of config overrides ({{}} for none), got {self.models[family]!r}")
        # The base and the all-suite fine-tune are one run over every suite: a per-suite count would be ignored.
        for recipe in ("base", "finetune_all"):
            _check(not getattr(self, recipe).suite_steps, f"{recipe}.suite_steps",
                   "a run over every suite has no per-suite budget; set steps")
        _check(self.threads >= 1, "threads", f"must be >= 1, got {self.threads}")
        _check(self.vit_patch_size is None or self.vit_patch_size >= 1, "vit_patch_size",
               f"must be null or >= 1, got {self.vit_patch_size}")
        _check(self.random_shift_pixels is None or self.random_shift_pixels >= 0, "random_shift_pixels",
               f"must be null or >= 0, got {self.random_shift_pixels}")


@dataclass(frozen=True)
class EvaluateParams:
    episodes_per_task: int = 10  # episode i starts from LIBERO's fixed init state i
    seeds: list[int] = field(default_factory=lambda: [0])
    workers: int = 2
    executor: str = "local"  # "local" worker processes, or "ray" tasks (see README: running on a cluster)
    ray_address: str | None = None  # None: a local Ray started by the stage; "auto" or "ray://host:10001"
    max_steps: int | None = None  # None: each suite's protocol limit; a number shortens it (smoke runs only)

    def __post_init__(self):
        _check(self.max_steps is None or self.max_steps >= 1, "max_steps",
               f"must be null (the suite's limit) or >= 1, got {self.max_steps}")
        _check(self.executor in ("local", "ray"), "executor", f"must be local or ray, got {self.executor!r}")
        _check(1 <= self.episodes_per_task <= 50, "episodes_per_task",
               f"must be in [1, 50] (LIBERO has 50 fixed init states), got {self.episodes_per_task}")
        _check(len(self.seeds) >= 1, "seeds", "must list at least one seed")
        _check(self.workers >= 1, "workers", f"must be >= 1, got {self.workers}")


@dataclass(frozen=True)
class AttackParams:
    """EDPA (the paper's Sec. 3). Defaults follow the paper except `iterations` (paper: 50,000)."""

    alpha1: float = 0.8  # weight of L_patch against L_align
    tau: float = 0.07  # InfoNCE temperature
    step_size: float = 0.00784313725490196  # 2/255 per sign step
    iterations: int = 300
    inner_steps: int = 1  # K
    batch_size: int = 16
    area_fraction: float = 0.05  # 50x50 on 224x224 (the patch side is int(sqrt(H * W * area)))
    seed: int = 0
    device: str = "cpu"  # or cuda, used when present

    def __post_init__(self):
        _check(0.0 <= self.alpha1 <= 1.0, "alpha1", f"must be in [0, 1], got {self.alpha1}")
        _check(0.0 < self.area_fraction <= 0.5, "area_fraction", f"must be in (0, 0.5], got {self.area_fraction}")
        _check(self.tau > 0, "tau", f"must be > 0, got {self.tau}")
        _check(self.iterations >= 1 and self.inner_steps >= 1 and self.batch_size >= 1, "iterations",
               "iterations, inner_steps and batch_size must be >= 1")
        _check(self.device in ("cpu", "cuda"), "device", f"must be cpu or cuda, got {self.device!r}")


@dataclass(frozen=True)
class WhiteboxParams:
    """UADA / UPA (Wang et al., 2024): AdamW on the patch with a warm-up cosine schedule."""

    iterations: int = 100
    inner_steps: int = 5
    batch_size: int = 8
    lr: float = 2e-3
    warmup_steps: int = 10
    geometry: bool = True  # their random rotation / shear of the patch during optimisation

    def __post_init__(self):
        _check(self.iterations >= 1 and self.inner_steps >= 1 and self.batch_size >= 1, "iterations",
               "iterations, inner_steps and batch_size must be >= 1")


@dataclass(frozen=True)
class BaselineParams:
    methods: list[str] = field(default_factory=lambda: ["uada", "upa"])
    uada: WhiteboxParams = field(default_factory=WhiteboxParams)
    upa: WhiteboxParams = field(default_factory=WhiteboxParams)

    def __post_init__(self):
        for method in self.methods:
            _check(method in ("uada", "upa"), "methods", f"unknown method {method!r}; allowed: uada, upa")


@dataclass(frozen=True)
class DefenseParams:
    """Adversarial fine-tuning of the visual encoder (the paper's Algorithm 1)."""

    alpha2: float = 0.5  # weight of the clean term against the patched term
    lr: float = 1e-5
    iterations: int = 300
    reset_every: int = 1000  # phi: iterations between patch re-initialisations
    inner_steps: int = 1  # K EDPA steps on the running patch per encoder step
    batch_size: int = 16
    trainable: str = "encoder"  # or "encoder+projector"
    # Families with one victim per suite (models/victims/<family>-<suite>); pi0 has one victim for all suites
    # (pi0-all), so its defense stages run over their own list of suites. Two lists because a DVC matrix
    # cannot filter one.
    families: list[str] = field(default_factory=lambda: ["openvla", "openvla_oft"])
    pi0_suites: list[str] = field(default_factory=lambda: ["spatial", "object", "goal", "long"])
    # Per-family overrides of the fields above (e.g. {openvla: {lr: 1.0e-4, iterations: 3000}}): families differ
    # in how fast their encoder keeps up with the running patch. Read through `for_family`.
    per_family: dict = field(default_factory=dict)

    def __post_init__(self):
        _check(0.0 <= self.alpha2 <= 1.0, "alpha2", f"must be in [0, 1], got {self.alpha2}")
        _check(self.trainable in ("encoder", "encoder+projector"), "trainable",
               f"must be encoder or encoder+projector, got {self.trainable!r}")
        for family in self.families:
            _check(family in FAMILIES, "families", f"unknown family {family!r}; allowed: {', '.join(FAMILIES)}")
            _check(family != "pi0", "families",
                   "pi0 has one victim for all suites (pi0-all); list the suites to defend it on in "
                   "defense.pi0_suites instead")
        for family, overrides in self.per_family.items():
            where = f"per_family.{family}"
            _check(family in FAMILIES, "per_family", f"unknown family {family!r}; allowed: {', '.join(FAMILIES)}")
            _check(isinstance(overrides, dict), where, f"must be a mapping of defense fields, got {overrides!r}")
            unknown = [key for key in overrides if key not in _PER_FAMILY_FIELDS]
            _check(not unknown, f"{where}.{unknown[0] if unknown else ''}",
                   f"cannot be set per family; allowed: {', '.join(_PER_FAMILY_FIELDS)}")
            from_dict(DefenseParams, overrides, where)  # the same types and ranges as the shared fields

    def for_family(self, family: str) -> DefenseParams:
        """The settings `family`'s defense runs with: the shared fields, then `per_family[family]`, which wins."""
        overrides = self.per_family.get(family, {})
        coerced = from_dict(DefenseParams, overrides)  # e.g. `lr: 1` in YAML becomes the float 1.0
        return dataclasses.replace(self, **{key: getattr(coerced, key) for key in overrides})


@dataclass(frozen=True)
class TransferParams:
    source: str = "spatial"
    targets: list[str] = field(default_factory=lambda: ["object", "goal", "long"])


@dataclass(frozen=True)
class AblationParams:
    suite: str = "spatial"
    area_fractions: list[float] = field(default_factory=lambda: [0.02, 0.04, 0.08, 0.10])
    alpha1: list[float] = field(default_factory=lambda: [0.0, 0.2, 0.5, 1.0])

    def __post_init__(self):
        for area in self.area_fractions:
            _check(0.0 < area <= 0.5, "area_fractions", f"{area} outside (0, 0.5]")
        for alpha in self.alpha1:
            _check(0.0 <= alpha <= 1.0, "alpha1", f"{alpha} outside [0, 1]")


@dataclass(frozen=True)
class Params:
    suites: list[str] = field(default_factory=lambda: ["spatial", "object", "goal", "long"])
    tasks: list[int] = field(default_factory=lambda: [0, 1, 2])  # task indices used in every suite, everywhere
    env: EnvParams = field(default_factory=EnvParams)
    collect: CollectParams = field(default_factory=CollectParams)
    expert: ExpertParams = field(default_factory=ExpertParams)
    train: TrainParams = field(default_factory=TrainParams)
    evaluate: EvaluateParams = field(default_factory=EvaluateParams)
    attack: AttackParams = field(default_factory=AttackParams)
    baselines: BaselineParams = field(default_factory=BaselineParams)
    defense: DefenseParams = field(default_factory=DefenseParams)
    transfer: TransferParams = field(default_factory=TransferParams)
    ablation: AblationParams = field(default_factory=AblationParams)

    def __post_init__(self):
        from edpa.envs.suites import SUITES


        for suite in self.suites:
            _check(suite in SUITES, "suites", f"unknown suite {suite!r}; allowed: {', '.join(SUITES)}")
        _check(len(self.tasks) > 0 and len(set(self.tasks)) == len(self.tasks), "tasks",
               f"must be a non-empty list of distinct task indices, got {self.tasks}")
        for task in self.tasks:
            _check(0 <= task < 10, "tasks", f"task index {task} outside 0..9 (the 10-task suites)")
        patch = self.train.vit_patch_size
        _check(patch is None or self.env.image_size % patch == 0, "train.vit_patch_size",
               f"{patch} does not divide env.image_size {self.env.image_size}")
        shift = self.train.random_shift_pixels
        _check(shift is None or shift < self.env.image_size // 2, "train.random_shift_pixels",
               f"{shift} must be less than half of env.image_size {self.env.image_size}")
        for key, suites in (("transfer.source", [self.transfer.source]), ("transfer.targets", self.transfer.targets),
                            ("ablation.suite", [self.ablation.suite]),
                            ("defense.pi0_suites", self.defense.pi0_suites)):
            for suite in suites:
                _check(suite in self.suites, key, f"suite {suite!r} is not in suites ({', '.join(self.suites)})")
        defended = [("defense.families", f) for f in self.defense.families]
        defended += [("defense.pi0_suites", "pi0")] if self.defense.pi0_suites else []
        for key, family in defended:
            _check(family in self.train.families, key, f"defends {family!r}, which train.families does not train")
        # The defended UADA/UPA cells (the paper's Table 1, right column) are openvla's, as the baselines are.
        _check(not self.baselines.methods or "openvla" in self.defense.families, "defense.families",
               "must include openvla while baselines.methods is non-empty (UADA/UPA are evaluated on the "
               "defended openvla)")

    def model_config(self, family: str) -> dict[str, Any]:
        """The model config overrides a new `family` model is built with: the frame size, the params that apply
        to every family (ViT patch, augmentation shift) where set, then `train.models[family]`, which wins."""
        config: dict[str, Any] = {"image_size": self.env.image_size}
        if self.train.vit_patch_size is not None:
            config["patch_size"] = self.train.vit_patch_size
        if self.train.random_shift_pixels is not None:
            config["random_shift_pixels"] = self.train.random_shift_pixels
        return {**config, **self.train.models.get(family, {})}


def load_params(path: str | Path = "params.yaml") -> Params:
    path = Path(path)
    if not path.is_file():
        raise ParamsError(f"{path}: params file not found")
    try:
        data = yaml.safe_load(path.read_text()) or {}
    except yaml.YAMLError as error:
        raise ParamsError(f"{path}: not valid YAML ({error})") from None
    if not isinstance(data, dict):
        raise ParamsError(f"{path}: expected a mapping of sections, got {type(data).__name__}")
    return from_dict(Params, data)

"""The optimisation loop shared by the white-box baselines UADA and UPA (Wang et al., 2024).

As in the authors' code: patch δ ~ U(0, 1); per minibatch, ``inner_steps`` AdamW steps, each with a fresh
random placement and (``geometry=True``) a random rotation/shear of the patch; δ clamped to [0, 1] after
every step; a cosine learning-rate schedule with linear warm-up stepped once per minibatch. The loss needs
the whole victim (action logits or actions), so these attacks require full white-box access.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping, Sequence

import torch
from tqdm.auto import tqdm

from edpa.attacks.base import (
    AttackResult,
    BatchSource,
    HistoryLog,
    batch_frames,
    derive_seed,
    requirements_metadata,
)
from edpa.attacks.patch import DEFAULT_AREA_FRACTION, apply_patch, patch_side, random_top_left
from edpa.attacks.transforms import apply_patch_affine, random_affine_matrices

__all__ = ["cosine_schedule_with_warmup", "WhiteBoxPatchAttack"]


def cosine_schedule_with_warmup(step: int, warmup_steps: int, total_steps: int, num_cycles: float = 0.5) -> float:
    """Learning-rate multiplier: linear 0→1 over ``warmup_steps``, then a half cosine 1→0 at ``total_steps``.

    The schedule Wang et al. use (``transformers.get_cosine_schedule_with_warmup`` with 0.5 cycles).
    """
    if step < warmup_steps:
        return step / max(1, warmup_steps)
    progress = (step - warmup_steps) / max(1, total_steps - warmup_steps)
    return max(0.0, 0.5 * (1.0 + math.cos(math.pi * 2.0 * num_cycles * progress)))


def _to_device(batch: Mapping, device) -> dict:
    return {k: (v.to(device) if isinstance(v, torch.Tensor) else v) for k, v in batch.items()}


class WhiteBoxPatchAttack:
    """Base class: subclasses define :meth:`targets` (per minibatch, no gradient) and :meth:`loss`
    (minimised, differentiable in the pasted frames).

    Arguments:
        model: the victim (needs ``cameras`` and whatever the subclass' loss calls).
        cameras: cameras to patch (default ``model.cameras``); each gets its own patch, all optimised on
            one joint loss because the loss is on the model's output.
        lr (float): AdamW learning rate. (Default: 2e-3, Wang et al.'s scripts)
        warmup_steps (int): warm-up minibatches of the cosine schedule. (Default: 20)
        iterations (int): minibatches. (Default: 2000)
        inner_steps (int): AdamW steps per minibatch, each with a new placement/transform. (Default: 50)
        batch_size (int): frames per minibatch. (Default: 8)
        area_fraction (float): patch area / frame area. (Default: 0.05, 50x50 on 224x224)
        geometry (bool): random rotation ±30° and shear ±0.2 of the patch (identity with p = 0.2). (Default: True)
        grad_clip_l1 (float | None): clip the patch gradient's L1 norm before each step. (Default: None)
        seed (int), device (str), progress (bool): as in :class:`edpa.attacks.edpa.EDPA`.
    """

    NAME = "whitebox"
    PAPER = ""
    REQUIREMENTS = None

    def __init__(self, model, cameras: Sequence[str] | None = None, lr: float = 2e-3, warmup_steps: int = 20,
                 iterations: int = 2000, inner_steps: int = 50, batch_size: int = 8,
                 area_fraction: float = DEFAULT_AREA_FRACTION, geometry: bool = True,
                 grad_clip_l1: float | None = None, seed: int = 0, device: str | torch.device = "cpu",
                 progress: bool = True):
        for name, value in (("iterations", iterations), ("inner_steps", inner_steps), ("batch_size", batch_size)):
            if not isinstance(value, int) or isinstance(value, bool) or value < 1:
                raise ValueError(f"{name} must be a positive int, got {value!r}")
        if not lr > 0:
            raise ValueError(f"lr must be positive, got {lr}")
        if warmup_steps < 0:
            raise ValueError(f"warmup_steps must be >= 0, got {warmup_steps}")
        if grad_clip_l1 is not None and not grad_clip_l1 > 0:
            raise ValueError(f"grad_clip_l1 must be positive or None, got {grad_clip_l1}")
        self.model = model
        cameras = tuple(cameras if cameras is not None else getattr(model, "cameras", ("agentview",)))
        if not cameras or len(set(cameras)) != len(cameras):
            raise ValueError(f"cameras must be distinct names, got {cameras!r}")
        self.cameras = cameras
        self.lr, self.warmup_steps = float(lr), int(warmup_steps)
        self.iterations, self.inner_steps, self.batch_size = iterations, inner_steps, batch_size
        self.area_fraction, self.geometry = float(area_fraction), bool(geometry)
        self.grad_clip_l1 = grad_clip_l1
        self.seed, self.device, self.progress = seed, torch.device(device), progress

    # -- subclass API ------------------------------------------------------------------------------
    def targets(self, batch: Mapping) -> dict[str, torch.Tensor]:
        raise NotImplementedError

    def loss(self, adv_batch: Mapping, targets: Mapping) -> tuple[torch.Tensor, dict[str, torch.Tensor]]:
        raise NotImplementedError

    def hyperparameters(self) -> dict[str, str]:
        return {}

    # -- shared ------------------------------------------------------------------------------------
    def metadata(self) -> dict[str, str]:
        return {
            "method": self.NAME,
            "paper": self.PAPER,
            "requirements": requirements_metadata(self.REQUIREMENTS),
            "lr": repr(self.lr),
            "warmup_steps": str(self.warmup_steps),
            "iterations": str(self.iterations),
            "inner_steps": str(self.inner_steps),
            "batch_size": str(self.batch_size),
            "area_fraction": repr(self.area_fraction),
            "geometry": str(self.geometry),
            "grad_clip_l1": repr(self.grad_clip_l1),
            "seed": str(self.seed),
            "cameras": ",".join(self.cameras),
        } | self.hyperparameters()

    def generate(self, sample_batch: Callable[[torch.Generator], Mapping] | Iterable[Mapping],
                 callback: Callable[[int, dict[str, torch.Tensor]], None] | None = None,
                 callback_every: int = 100) -> AttackResult:
        """Optimise the patches; returns :class:`AttackResult` (history: one row per AdamW step)."""
        rng = torch.Generator().manual_seed(derive_seed(self.seed, f"{self.NAME}/placement"))
        source = BatchSource(sample_batch, torch.Generator().manual_seed(derive_seed(self.seed, f"{self.NAME}/frames")))
        patches: dict[str, torch.Tensor] = {}
        optimizer = scheduler = None
        log = HistoryLog()
        bar = tqdm(range(1, self.iterations + 1), desc=self.NAME.upper(), disable=not self.progress, leave=False)
        for iteration in bar:
            batch = _to_device(source.next(), self.device)
            frames = {c: batch_frames(batch, c, self.batch_size, self.device) for c in self.cameras}
            if optimizer is None:
                for camera in self.cameras:
                    side = patch_side(frames[camera].shape[2], frames[camera].shape[3], self.area_fraction)
                    patches[camera] = torch.rand(3, side, side, generator=rng).to(self.device).requires_grad_(True)
                params = list(patches.values())
                # transformers.AdamW defaults (eps 1e-6, no weight decay), as the authors' code uses.
                optimizer = torch.optim.AdamW(params, lr=self.lr, betas=(0.9, 0.999), eps=1e-6, weight_decay=0.0)
                scheduler = torch.optim.lr_scheduler.LambdaLR(
                    optimizer, lambda s: cosine_schedule_with_warmup(s, self.warmup_steps, self.iterations))
            with torch.no_grad():
                targets = self.targets(batch)
            for inner in range(self.inner_steps):
                adv = dict(batch)
                for camera in self.cameras:
                    images = frames[camera]
                    corners = random_top_left(images.shape[0], images.shape[2:], patches[camera].shape[1:], rng,
                                              device=self.device)
                    if self.geometry:
                        matrices = random_affine_matrices(images.shape[0], rng)
                        adv[camera] = apply_patch_affine(images, patches[camera], corners, matrices, check=False)
                    else:
                        adv[camera] = apply_patch(images, patches[camera], corners, check=False)
                value, terms = self.loss(adv, targets)
                # Gradients for the patches only: the victim's parameters never accumulate .grad.
                grads = torch.autograd.grad(value, params, allow_unused=True)
                for camera, grad in zip(patches, grads):
                    if grad is None:
                        raise RuntimeError(f"the {self.NAME} loss does not depend on the {camera!r} frames; "
                                           f"attack only the cameras the victim reads (cameras={self.cameras})")
                for param, grad in zip(params, grads):
                    param.grad = grad
                if self.grad_clip_l1 is not None:
                    torch.nn.utils.clip_grad_norm_(params, max_norm=self.grad_clip_l1, norm_type=1)
                optimizer.step()
                optimizer.zero_grad(set_to_none=True)
                with torch.no_grad():
                    for param in params:
                        param.clamp_(0.0, 1.0)
                log.add({"iteration": iteration, "inner_step": inner,
                         "step": (iteration - 1) * self.inner_steps + inner + 1,
                         "lr": optimizer.param_groups[0]["lr"]}, terms)
            scheduler.step()
            if self.progress and (iteration % 10 == 0 or iteration == self.iterations):
                bar.set_postfix(loss=f"{log.last()['loss']:.4f}")
            if callback is not None and (iteration % callback_every == 0 or iteration == self.iterations):
                callback(iteration, {c: p.detach().cpu().float() for c, p in patches.items()})
        return AttackResult({c: p.detach().cpu().float() for c, p in patches.items()}, log.rows(), self.metadata())

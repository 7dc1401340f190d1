"""Adversarial fine-tuning of the visual encoder against EDPA patches (the paper's Algorithm 1).

Paper: Xu et al., "Model-agnostic Adversarial Attack and Defense for Vision-Language-Action Models",
ICLR 2026 (arXiv:2510.13237), Section 3.3 and Algorithm 1.

Starting from the victim's encoder E_v with a frozen copy E_v^orig, each iteration draws a minibatch,
takes K EDPA ascent steps on a running patch δ against the *current* encoder (same objective, α1, EMA
normalisation and step size as the attack; the code is :mod:`edpa.attacks.edpa`'s), then one optimiser
step on the encoder with (eq. 5)

    L = α2 · ‖E_v(v) − E_v^orig(v)‖² + (1 − α2) · ‖E_v(v ⊕ δ) − E_v^orig(v)‖²

(mean squared error over all embedding entries). δ ~ U(0, 1) is re-initialised whenever i mod φ = 0.
E_v here is what ``model.embed_images`` computes (encoder, then the projector), so the LVLM keeps seeing
embeddings of the space it was trained on; by default only ``model.vision_encoder`` is trained.
"""

from __future__ import annotations

import contextlib
import copy
import math
import os
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import torch
import torch.nn as nn
import torch.nn.functional as F
from tqdm.auto import tqdm

from edpa.attacks.base import BatchSource, HistoryLog, batch_frames, derive_seed, instructions_of
from edpa.attacks.edpa import EDPAObjective, check_text_embeddings, edpa_inner_steps, frozen_parameters
from edpa.attacks.patch import (
    DEFAULT_AREA_FRACTION,
    apply_patch,
    patch_side,
    random_top_left,
)
from edpa.io import write_safetensors

__all__ = [
    "TRAINABLE",
    "EncoderFileError",
    "FinetuneResult",
    "encoder_alignment_loss",
    "patch_reset_due",
    "AdversarialFinetune",
    "adversarial_finetune",
    "save_encoder",
    "load_encoder",
    "load_defended",
]

PAPER = (
    "Xu et al., Model-agnostic Adversarial Attack and Defense for Vision-Language-Action Models, "
    "ICLR 2026 (arXiv:2510.13237), Algorithm 1"
)
# Which modules the optimiser updates.
TRAINABLE = ("encoder", "encoder+projector")
# Key prefix of the projector's weights in a defended-weights file, present only when the defense trained the
# projector too; the encoder's keys stay bare, so encoder-only files read as they always have.
PROJECTOR_PREFIX = "vision_projector."


class EncoderFileError(ValueError):
    """An encoder weights file that is not a valid safetensors file, or whose weights do not fit the
    victim."""


def encoder_alignment_loss(current_clean: torch.Tensor, current_adv: torch.Tensor, original_clean: torch.Tensor,
                           alpha2: float = 0.5) -> tuple[torch.Tensor, dict[str, torch.Tensor]]:
    """Eq. 5 with mean squared errors.

    ``α2 · mean((E_v(v) − E_v^orig(v))²) + (1 − α2) · mean((E_v(v ⊕ δ) − E_v^orig(v))²)``

    Arguments:
        current_clean: ``[B, N, d]`` E_v(v), current encoder (differentiable).
        current_adv: ``[B, N, d]`` E_v(v ⊕ δ), current encoder (differentiable).
        original_clean: ``[B, N, d]`` E_v^orig(v), frozen original encoder (the target, no gradient).
        alpha2 (float): weight α2 of the clean-fidelity term. (Default: 0.5)

    Returns:
        ``(loss, terms)``; terms: ``loss_clean``, ``loss_adv``, ``loss`` (detached).
    """
    if not (current_clean.shape == current_adv.shape == original_clean.shape):
        raise ValueError(f"embedding shapes differ: clean {tuple(current_clean.shape)}, adv "
                         f"{tuple(current_adv.shape)}, original {tuple(original_clean.shape)}")
    if not 0.0 <= alpha2 <= 1.0:
        raise ValueError(f"alpha2 must be in [0, 1], got {alpha2}")
    target = original_clean.detach().float()
    # eq. 5: fidelity on clean frames + robustness on patched frames, both towards E_v^orig(v).
    loss_clean = F.mse_loss(current_clean.float(), target)
    loss_adv = F.mse_loss(current_adv.float(), target)
    loss = alpha2 * loss_clean + (1.0 - alpha2) * loss_adv
    return loss, {"loss_clean": loss_clean.detach(), "loss_adv": loss_adv.detach(), "loss": loss.detach()}


def patch_reset_due(iteration: int, reset_every: int) -> bool:
    """Algorithm 1's reset rule: re-draw δ ~ U(0, 1) at iteration i (from 1) when ``i mod φ = 0``."""
    if iteration < 1 or reset_every < 1:
        raise ValueError(f"iteration and reset_every count from 1, got {iteration}, {reset_every}")
    return iteration % reset_every == 0


@dataclass
class FinetuneResult:
    """What :meth:`AdversarialFinetune.run` returns.

    Attributes:
        encoder_state_dict: fine-tuned ``model.vision_encoder`` weights (CPU copies).
        projector_state_dict: the projector's weights when it was trained, else None.
        history: one row per iteration (losses, patch_reset flag, per-camera EDPA terms of the last step).
        patches: the running patches at the end, camera -> ``[3, s, s]`` (CPU).
        metadata: str -> str, for the weights file.
    """

    encoder_state_dict: dict[str, torch.Tensor]
    projector_state_dict: dict[str, torch.Tensor] | None
    history: list[dict] = field(default_factory=list)
    patches: dict[str, torch.Tensor] = field(default_factory=dict)
    metadata: dict[str, str] = field(default_factory=dict)


class _Sentinel(nn.Module):
    def forward(self, *args, **kwargs):
        raise _RoutedThrough()


class _RoutedThrough(Exception):
    pass


@contextlib.contextmanager
def _modules_swapped(model, **modules):
    """Temporarily replace attributes of ``model`` (e.g. ``vision_encoder``) with other modules."""
    saved = {name: getattr(model, name) for name in modules}
    try:
        for name, module in modules.items():
            setattr(model, name, module)
        yield
    finally:
        for name, module in saved.items():
            setattr(model, name, module)


def _cpu_state(module: nn.Module) -> dict[str, torch.Tensor]:
    return {k: v.detach().cpu().clone() for k, v in module.state_dict().items()}


class AdversarialFinetune:
    r"""Adversarial fine-tuning of E_v (Algorithm 1 of 'Model-agnostic Adversarial Attack and Defense for
    Vision-Language-Action Models' [Xu et al., ICLR 2026]).

    Loss: eq. 5 (:func:`encoder_alignment_loss`), minimised with Adam; the inner maximisation is EDPA's
    (:func:`edpa.attacks.edpa.edpa_inner_steps` with an :class:`~edpa.attacks.edpa.EDPAObjective`).

    The victim must provide ``vision_encoder`` and ``vision_projector`` (``nn.Module`` attributes that
    ``embed_images`` looks up when called), ``embed_images`` and ``embed_text``. The encoder (and the
    projector, if trained) is updated in place; the returned state dicts are CPU copies.

    Arguments:
        model: the victim.
        alpha1 (float): EDPA's L_patch weight. (Default: 0.8)
        alpha2 (float): eq. 5's clean-fidelity weight. (Default: 0.5)
        tau (float): EDPA's temperature. (Default: 0.07)
        step_size (float): EDPA's step η_δ. (Default: 2/255)
        inner_steps (int): EDPA steps K per iteration. (Default: 1)
        reset_every (int): patch reset frequency φ. (Default: 1000)
        iterations (int): iterations T. (Default: 50_000; the paper gives T only as the attack's maximum)
        batch_size (int): frames per minibatch. (Default: 16)
        lr (float): Adam learning rate η. (Default: 1e-5)
        trainable (str): "encoder" (default; the projector stays frozen) or "encoder+projector".
        area_fraction (float): patch area / frame area. (Default: 0.05, 50x50 on 224x224)
        seed (int): seeds patch draws, placements and the generator handed to ``sample_batch``. (Default: 0)
        device (str): "cpu" or "cuda". (Default: "cpu")
        progress (bool): tqdm bar. (Default: True)

    Shape:
        - frames per camera: :math:`(B, 3, H, W)` in [0, 1]; embeddings :math:`(B, N, d)`.

    Two-camera victims: one running patch per camera (own EMA), the shared encoder is fine-tuned on the
    mean of both cameras' losses.

    Examples::
        >>> result = AdversarialFinetune(model, iterations=2000, seed=0).run(sample_batch)
        >>> save_encoder("models/defended/openvla-spatial/encoder.safetensors", result.encoder_state_dict,
        ...              result.metadata)
    """

    NAME = "adversarial_finetune"
    PAPER = PAPER

    def __init__(self, model, alpha1: float = 0.8, alpha2: float = 0.5, tau: float = 0.07,
                 step_size: float = 2 / 255, inner_steps: int = 1, reset_every: int = 1000,
                 iterations: int = 50_000, batch_size: int = 16, lr: float = 1e-5, trainable: str = "encoder",
                 area_fraction: float = DEFAULT_AREA_FRACTION, seed: int = 0, device: str | torch.device = "cpu",
                 ema_decay: float = 0.9, ema_warmup: int = 100, progress: bool = True):
        for name in ("vision_encoder", "vision_projector"):
            if not isinstance(getattr(model, name, None), nn.Module):
                raise TypeError(f"adversarial fine-tuning needs model.{name} (an nn.Module)")
        for name in ("embed_images", "embed_text"):
            if not callable(getattr(model, name, None)):
                raise TypeError(f"adversarial fine-tuning needs model.{name}()")
        for name, value in (("iterations", iterations), ("inner_steps", inner_steps),
                            ("batch_size", batch_size), ("reset_every", reset_every)):
            if not isinstance(value, int) or isinstance(value, bool) or value < 1:
                raise ValueError(f"{name} must be a positive int, got {value!r}")
        if trainable not in TRAINABLE:
            raise ValueError(f"trainable must be one of {TRAINABLE}, got {trainable!r}")
        if not 0.0 <= alpha2 <= 1.0:
            raise ValueError(f"alpha2 must be in [0, 1], got {alpha2}")
        if not lr > 0 or not step_size > 0 or math.isinf(step_size):
            raise ValueError(f"lr and step_size must be positive, got lr={lr}, step_size={step_size}")
        EDPAObjective(alpha1, tau, ema_decay, ema_warmup)  # validates α1, τ, EMA settings now
        patch_side(1024, 1024, area_fraction)
        self.model = model
        self.alpha1, self.alpha2, self.tau, self.step_size = float(alpha1), float(alpha2), float(tau), float(step_size)
        self.inner_steps, self.reset_every, self.iterations = inner_steps, reset_every, iterations
        self.batch_size, self.lr, self.trainable = batch_size, float(lr), trainable
        self.area_fraction, self.seed, self.device = float(area_fraction), seed, torch.device(device)
        self.ema_decay, self.ema_warmup, self.progress = float(ema_decay), int(ema_warmup), progress
        self.original_encoder: nn.Module | None = None
        self.original_projector: nn.Module | None = None

    def metadata(self) -> dict[str, str]:
        return {
            "method": self.NAME, "paper": self.PAPER, "alpha1": repr(self.alpha1), "alpha2": repr(self.alpha2),
            "tau": repr(self.tau), "step_size": repr(self.step_size), "inner_steps": str(self.inner_steps),
            "reset_every": str(self.reset_every), "iterations": str(self.iterations),
            "batch_size": str(self.batch_size), "lr": repr(self.lr), "trainable": self.trainable,
            "area_fraction": repr(self.area_fraction), "seed": str(self.seed),
        }

    def _check_routing(self, images: torch.Tensor) -> None:
        """embed_images must call model.vision_encoder (looked up at call time) for E_v^orig to work."""
        with _modules_swapped(self.model, vision_encoder=_Sentinel()), torch.no_grad():
            try:
                self.model.embed_images(images[:1])
            except _RoutedThrough:
                return
        raise TypeError("model.embed_images does not call model.vision_encoder; adversarial fine-tuning "
                        "needs embed_images to route through the vision_encoder attribute")

    def _sample_patch(self, side: int, generator: torch.Generator) -> torch.Tensor:
        return torch.rand(3, side, side, generator=generator).to(self.device)  # δ ~ U(0, 1)

    def run(self, sample_batch: Callable[[torch.Generator], Mapping] | Iterable[Mapping],
            cameras: Sequence[str] | None = None,
            callback: Callable[[int, dict[str, torch.Tensor]], None] | None = None) -> FinetuneResult:
        """Fine-tune; ``callback(iteration, patches)`` (if given) sees the running patches after each
        iteration's EDPA steps. Returns :class:`FinetuneResult`."""
        model = self.model
        cameras = tuple(cameras if cameras is not None else getattr(model, "cameras", ("agentview",)))
        if not cameras or len(set(cameras)) != len(cameras):
            raise ValueError(f"cameras must be distinct names, got {cameras!r}")
        encoder, projector = model.vision_encoder, model.vision_projector
        # E_v^orig: frozen copies of what is trained (the projector is shared when it stays frozen).
        self.original_encoder = copy.deepcopy(encoder).requires_grad_(False).eval()
        train_projector = self.trainable == "encoder+projector"
        self.original_projector = (copy.deepcopy(projector).requires_grad_(False).eval()
                                   if train_projector else projector)
        params = list(encoder.parameters()) + (list(projector.parameters()) if train_projector else [])
        params = [p for p in params if p.requires_grad]
        if not params:
            raise ValueError(f"no trainable parameters in the {self.trainable}")
        optimizer = torch.optim.Adam(params, lr=self.lr)

        rng = torch.Generator().manual_seed(derive_seed(self.seed, "defense/placement"))
        source = BatchSource(sample_batch, torch.Generator().manual_seed(derive_seed(self.seed, "defense/frames")))
        objectives = {camera: EDPAObjective(self.alpha1, self.tau, self.ema_decay, self.ema_warmup)
                      for camera in cameras}
        patches: dict[str, torch.Tensor] = {}
        log = HistoryLog()
        bar = tqdm(range(1, self.iterations + 1), desc="adv-finetune", disable=not self.progress, leave=False)
        for iteration in bar:
            batch = source.next()
            frames = {c: batch_frames(batch, c, self.batch_size, self.device) for c in cameras}
            instructions = instructions_of(batch, self.batch_size)
            if iteration == 1:
                self._check_routing(frames[cameras[0]])
            reset = patch_reset_due(iteration, self.reset_every)
            with torch.no_grad():
                text, text_mask = model.embed_text(instructions)
            text = text.to(self.device, torch.float32)
            text_mask = text_mask.to(self.device, torch.bool)

            losses, terms = [], {}
            for camera in cameras:
                images = frames[camera]
                side = patch_side(images.shape[2], images.shape[3], self.area_fraction)
                if camera not in patches or reset:
                    patches[camera] = self._sample_patch(side, rng)
                with torch.no_grad(), _modules_swapped(model, vision_encoder=self.original_encoder,
                                                       vision_projector=self.original_projector):
                    original = model.embed_images(images)
                # E_v(v) once, with the graph kept for eq. 5; detached it is EDPA's clean anchor.
                current_clean = model.embed_images(images)
                check_text_embeddings(current_clean, text, text_mask)
                # The inner maximisation differentiates δ only: E_v's parameters are frozen for it and
                # get their flags back before E_v(v ⊕ δ) is embedded for eq. 5.
                with frozen_parameters(list(encoder.parameters()) + list(projector.parameters())):
                    patches[camera], records = edpa_inner_steps(
                        patches[camera], images, current_clean.detach().float(), text, text_mask,
                        model.embed_images, objectives[camera], self.step_size, self.inner_steps, rng)
                corners = random_top_left(images.shape[0], images.shape[2:], (side, side), rng, device=self.device)
                current_adv = model.embed_images(apply_patch(images, patches[camera], corners, check=False))
                loss, loss_terms = encoder_alignment_loss(current_clean, current_adv, original, self.alpha2)
                losses.append(loss)
                terms |= {f"{camera}/{k}": v for k, v in loss_terms.items()}
                terms |= {f"{camera}/edpa_{k}": v for k, v in records[-1].items()}
            total = torch.stack(losses).mean()  # both cameras train the one shared encoder
            grads = torch.autograd.grad(total, params, allow_unused=True)
            for param, grad in zip(params, grads):
                param.grad = grad
            optimizer.step()
            optimizer.zero_grad(set_to_none=True)
            log.add({"iteration": iteration, "patch_reset": int(reset)}, {"loss": total.detach()} | terms)
            if callback is not None:
                callback(iteration, {c: p.detach().cpu() for c, p in patches.items()})
            if self.progress and (iteration % 100 == 0 or iteration == self.iterations):
                bar.set_postfix(loss=f"{log.last()['loss']:.4g}")

        return FinetuneResult(
            encoder_state_dict=_cpu_state(encoder),
            projector_state_dict=_cpu_state(projector) if train_projector else None,
            history=log.rows(),
            patches={c: p.detach().cpu() for c, p in patches.items()},
            metadata=self.metadata() | {"cameras": ",".join(cameras)},
        )


def adversarial_finetune(model, sample_batch, cameras: Sequence[str] | None = None, **kwargs) -> FinetuneResult:
    """Functional form: ``AdversarialFinetune(model, **kwargs).run(sample_batch, cameras)``."""
    return AdversarialFinetune(model, **kwargs).run(sample_batch, cameras)


# ----------------------------------------------------------------------------------------------- files


def save_encoder(path: str | os.PathLike, state_dict: Mapping[str, torch.Tensor],
                 metadata: Mapping[str, str] | None = None,
                 projector_state_dict: Mapping[str, torch.Tensor] | None = None) -> Path:
    """Write the defended weights to a safetensors file atomically (tensors copied, so tied weights are fine):
    the encoder's ``state_dict`` and, when the defense trained it (``trainable="encoder+projector"``), the
    projector's under :data:`PROJECTOR_PREFIX`. Read them back into a victim with :func:`load_defended`."""
    path = Path(path)
    metadata = dict(metadata or {})
    if not all(isinstance(k, str) and isinstance(v, str) for k, v in metadata.items()):
        raise EncoderFileError("metadata must map str to str")
    clash = [k for k in state_dict if k.startswith(PROJECTOR_PREFIX)]
    if clash:
        raise EncoderFileError(f"encoder state_dict keys {clash} use the projector's prefix {PROJECTOR_PREFIX!r}")
    entries = [*state_dict.items(), *((PROJECTOR_PREFIX + k, v) for k, v in (projector_state_dict or {}).items())]
    tensors = {}
    for key, value in entries:
        if not isinstance(value, torch.Tensor):
            raise EncoderFileError(f"state_dict entry {key!r} is not a tensor")
        if value.is_floating_point() and not bool(torch.isfinite(value).all()):
            raise EncoderFileError(f"state_dict entry {key!r} has NaN or infinite values")
        tensors[key] = value.detach().cpu().contiguous().clone()
    if not state_dict:
        raise EncoderFileError("empty state_dict")
    write_safetensors(path, tensors, metadata)
    return path


def load_encoder(path: str | os.PathLike) -> tuple[dict[str, torch.Tensor], dict[str, str]]:
    """Read weights written by :func:`save_encoder`; refuses non-safetensors files (never unpickles).

    Returns ``(state_dict, metadata)``, the projector's entries (if any) under :data:`PROJECTOR_PREFIX`;
    :func:`load_defended` swaps both into a victim.
    """
    from edpa.io import read_safetensors

    state, metadata = read_safetensors(path, EncoderFileError, "encoder file")
    return state, metadata


def load_defended(policy, path: str | os.PathLike) -> dict[str, str]:
    """Swap the defended weights of ``path`` into ``policy`` in place: its vision encoder and, when the file holds
    one, its projector (both strictly: every key, no extra ones). Returns the file's metadata."""
    state, metadata = load_encoder(path)
    encoder = {k: v for k, v in state.items() if not k.startswith(PROJECTOR_PREFIX)}
    projector = {k[len(PROJECTOR_PREFIX):]: v for k, v in state.items() if k.startswith(PROJECTOR_PREFIX)}
    try:
        policy.vision_encoder.load_state_dict(encoder, strict=True)
        if projector:
            policy.vision_projector.load_state_dict(projector, strict=True)
    except RuntimeError as error:  # a key or shape mismatch, on several lines: one line, naming the file
        raise EncoderFileError(f"{path} does not fit this victim: {' '.join(str(error).split())}") from None
    return metadata

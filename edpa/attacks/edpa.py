"""EDPA: Embedding Disruption Patch Attack.

Paper: Xu et al., "Model-agnostic Adversarial Attack and Defense for Vision-Language-Action Models",
ICLR 2026 (arXiv:2510.13237), Section 3.2.

Model-agnostic: the attack sees only two callables, the visual embedding ``E_v`` (encoder + projector,
``embed_images``) and the instruction token embedding ``E_t`` (``embed_text``); nothing of the LVLM, the
action head or the robot. It finds a universal patch δ that maximises (eq. 4)

    J = α1 · L_patch(E_v(v), E_v(v ⊕ δ)) + (1 − α1) · L_align(E_v(v), E_v(v ⊕ δ), E_t(t))

with each loss divided by an exponential moving average of itself (the paper's "EMA normalization", as
the authors' code does it), by sign-gradient ascent δ ← clip(δ + η · sign(∇_δ J), 0, 1).
"""

from __future__ import annotations

import contextlib
import math
from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence

import torch
import torch.nn as nn
import torch.nn.functional as F
from tqdm.auto import tqdm

from edpa.attacks.base import (
    AttackRequirements,
    AttackResult,
    BatchSource,
    HistoryLog,
    batch_frames,
    derive_seed,
    instructions_of,
    requirements_metadata,
)
from edpa.attacks.patch import DEFAULT_AREA_FRACTION, apply_patch, patch_side, random_top_left
from edpa.attacks.pool import DEFAULT_CACHE_BYTES, CleanEmbeddingCache, FramePool, TextEmbeddingCache

__all__ = [
    "patch_contrastive_loss",
    "alignment_loss",
    "check_text_embeddings",
    "ema_decay",
    "EMANormalizer",
    "sign_ascent_step",
    "EDPAObjective",
    "CONV_BACKWARDS",
    "frozen_parameters",
    "input_gradient",
    "edpa_inner_steps",
    "CLEAN_CACHE_MODES",
    "EDPA",
]

PAPER = (
    "Xu et al., Model-agnostic Adversarial Attack and Defense for Vision-Language-Action Models, "
    "ICLR 2026 (arXiv:2510.13237)"
)
_COS_EPS = 1e-8


# --------------------------------------------------------------------------------------------- losses


def _check_embeddings(clean: torch.Tensor, adv: torch.Tensor) -> None:
    if clean.dim() != 3 or adv.dim() != 3:
        raise ValueError(
            f"patch embeddings must be [B, N, d]; got clean {tuple(clean.shape)}, adv {tuple(adv.shape)}"
        )
    if clean.shape != adv.shape:
        raise ValueError(f"clean {tuple(clean.shape)} and adv {tuple(adv.shape)} embeddings differ in shape")


def check_text_embeddings(clean: torch.Tensor, text: torch.Tensor, text_mask: torch.Tensor) -> None:
    """Raise ValueError unless text ``[B, M, d]`` and its bool mask ``[B, M]`` fit patch embeddings
    ``[B, N, d]`` and every sample has at least one valid token."""
    if text.dim() != 3 or text.shape[0] != clean.shape[0] or text.shape[2] != clean.shape[2]:
        raise ValueError(
            f"text embeddings must be [B, M, d] matching patch embeddings {tuple(clean.shape)}, "
            f"got {tuple(text.shape)}"
        )
    if text_mask.shape != text.shape[:2] or text_mask.dtype != torch.bool:
        raise ValueError(
            f"text_mask must be a bool tensor of shape {tuple(text.shape[:2])}, "
            f"got {text_mask.dtype} {tuple(text_mask.shape)}"
        )
    empty = ~text_mask.any(dim=1)
    if bool(empty.any()):
        raise ValueError(f"sample {int(torch.nonzero(empty)[0, 0])} has no valid instruction token in text_mask")


def _cosine_matrix(a: torch.Tensor, b: torch.Tensor) -> torch.Tensor:
    """``[B, N, d] x [B, M, d] -> [B, N, M]`` of cos(a_i, b_j)."""
    return F.normalize(a, dim=-1, eps=_COS_EPS) @ F.normalize(b, dim=-1, eps=_COS_EPS).transpose(1, 2)


def _patch_contrastive(clean: torch.Tensor, adv: torch.Tensor, tau: float) -> torch.Tensor:
    # eq. 2: L_patch = −(1/N) Σ_i log( exp(cos(p_i, p'_i)/τ) / Σ_j exp(cos(p_i, p'_j)/τ) ),
    # anchor = clean patch p_i (row), candidates = adversarial patches p'_j (columns).
    logits = _cosine_matrix(clean.float(), adv.float()) / tau
    return -logits.log_softmax(dim=-1).diagonal(dim1=1, dim2=2).mean()


def _alignment(clean: torch.Tensor, adv: torch.Tensor, text: torch.Tensor, text_mask: torch.Tensor) -> torch.Tensor:
    # eq. 3: L_align = (1/(N·M)) Σ_i Σ_j | cos(p_i, w_j) − cos(p'_i, w_j) |, M = valid tokens of the sample.
    text = text.float()
    mask = text_mask.to(text.dtype).unsqueeze(1)  # [B, 1, M]
    change = (_cosine_matrix(clean.float(), text) - _cosine_matrix(adv.float(), text)).abs() * mask
    per_sample = change.sum(dim=(1, 2)) / (clean.shape[1] * mask.sum(dim=(1, 2)))
    return per_sample.mean()


def _both_losses(clean: torch.Tensor, adv: torch.Tensor, text: torch.Tensor, text_mask: torch.Tensor,
                 tau: float) -> tuple[torch.Tensor, torch.Tensor]:
    """``(L_patch, L_align)``, the same expressions as :func:`_patch_contrastive` and :func:`_alignment`
    (identical forward values), with each embedding normalised once instead of in every cosine matrix:
    the objective's forward+backward is ~5 % of an EDPA step at the default victims."""
    clean_n = F.normalize(clean.float(), dim=-1, eps=_COS_EPS)
    adv_n = F.normalize(adv.float(), dim=-1, eps=_COS_EPS)
    text = text.float()
    text_t = F.normalize(text, dim=-1, eps=_COS_EPS).transpose(1, 2)
    logits = clean_n @ adv_n.transpose(1, 2) / tau
    l_patch = -logits.log_softmax(dim=-1).diagonal(dim1=1, dim2=2).mean()
    mask = text_mask.to(text.dtype).unsqueeze(1)  # [B, 1, M]
    change = (clean_n @ text_t - adv_n @ text_t).abs() * mask
    per_sample = change.sum(dim=(1, 2)) / (clean.shape[1] * mask.sum(dim=(1, 2)))
    return l_patch, per_sample.mean()


def patch_contrastive_loss(clean: torch.Tensor, adv: torch.Tensor, tau: float = 0.07) -> torch.Tensor:
    """The paper's L_patch (eq. 2): InfoNCE with the clean patch embedding ``p_i`` as anchor.

    ``−(1/N) Σ_i log( exp(cos(p_i, p'_i)/τ) / Σ_j exp(cos(p_i, p'_j)/τ) )`` per image, averaged over the
    batch. Large when the adversarial embedding of patch i no longer stands out as the match of clean
    patch i; EDPA maximises it. (The authors' code anchors on p'_i instead; this follows the paper.)

    Arguments:
        clean: ``[B, N, d]`` clean patch embeddings E_v(v).
        adv: ``[B, N, d]`` adversarial patch embeddings E_v(v ⊕ δ).
        tau (float): temperature τ (default 0.07).

    Returns:
        scalar tensor (float32).
    """
    _check_embeddings(clean, adv)
    if not tau > 0:
        raise ValueError(f"tau must be positive, got {tau}")
    return _patch_contrastive(clean, adv, tau)


def alignment_loss(
    clean: torch.Tensor, adv: torch.Tensor, text: torch.Tensor, text_mask: torch.Tensor
) -> torch.Tensor:
    """The paper's L_align (eq. 3): mean absolute change of image-patch/instruction-token cosine similarity.

    ``(1/(N·M)) Σ_i Σ_j | cos(p_i, w_j) − cos(p'_i, w_j) |`` per image over its M valid (unpadded) tokens,
    averaged over the batch.

    Arguments:
        clean, adv: ``[B, N, d]`` clean / adversarial patch embeddings.
        text: ``[B, M, d]`` instruction token embeddings E_t(t) (padded to the longest).
        text_mask: ``BoolTensor[B, M]``, True for valid tokens; every sample needs at least one.

    Returns:
        scalar tensor (float32).
    """
    _check_embeddings(clean, adv)
    check_text_embeddings(clean, text, text_mask)
    return _alignment(clean, adv, text, text_mask)


# ----------------------------------------------------------------------------------- EMA + sign step


def ema_decay(step: int, decay: float = 0.9, warmup: int = 100) -> float:
    """Decay of the EMA normaliser at update ``step`` (counting from 1): ``decay · min(step / warmup, 1)``.

    Ramps from ~0 (follow the loss) to ``decay`` over the first ``warmup`` updates, so the early, fast
    changing losses do not leave a stale average behind.
    """
    if step < 1:
        raise ValueError(f"EMA steps count from 1, got {step}")
    return decay * min(step / warmup, 1.0)


class EMANormalizer:
    """Running scale of one loss: ``ema ← d·ema + (1 − d)·L.detach()``, ``d = ema_decay(k)``.

    The first update sets ``ema = L``. :meth:`update` includes the current value before it is used to
    divide (as the authors' code does), so ``L / (ema + eps)`` is exactly 1 on the first step.

    Arguments:
        decay (float): asymptotic decay (default 0.9).
        warmup (int): updates over which the decay ramps up (default 100).
        eps (float): added to the EMA before dividing (default 1e-8).
    """

    def __init__(self, decay: float = 0.9, warmup: int = 100, eps: float = 1e-8):
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"decay must be in [0, 1), got {decay}")
        if warmup < 1:
            raise ValueError(f"warmup must be >= 1, got {warmup}")
        self.decay, self.warmup, self.eps = decay, warmup, eps
        self.step = 0
        self.value: torch.Tensor | None = None

    def update(self, loss: torch.Tensor) -> torch.Tensor:
        """Fold ``loss`` (detached) into the EMA; return the new EMA (a detached tensor, no device sync)."""
        self.step += 1
        current = loss.detach()
        if self.value is None:
            self.value = current
        else:
            d = ema_decay(self.step, self.decay, self.warmup)
            self.value = d * self.value + (1.0 - d) * current
        return self.value

    def normalize(self, loss: torch.Tensor) -> torch.Tensor:
        if self.value is None:
            raise RuntimeError("EMANormalizer.normalize called before any update")
        return loss / (self.value + self.eps)


def sign_ascent_step(patch: torch.Tensor, grad: torch.Tensor, step_size: float) -> torch.Tensor:
    """One ascent step of Algorithm 1 / EDPA: ``clip(δ + η · sign(∇_δ J), 0, 1)`` (returns a new tensor)."""
    if patch.shape != grad.shape:
        raise ValueError(f"patch {tuple(patch.shape)} and gradient {tuple(grad.shape)} differ in shape")
    return (patch.detach() + step_size * grad.sign()).clamp_(0.0, 1.0)


class EDPAObjective:
    """The EMA-normalised EDPA objective J (eq. 4), maximised.

    ``J = α1 · L_patch / (ema_patch + eps) + (1 − α1) · L_align / (ema_align + eps)``; each call updates both
    EMAs once (one update per gradient step, as the authors' code counts them).

    Arguments:
        alpha1 (float): weight α1 of L_patch (default 0.8, the paper's setting).
        tau (float): InfoNCE temperature τ (default 0.07).
        ema_decay (float), ema_warmup (int), eps (float): see :class:`EMANormalizer`.
    """

    def __init__(self, alpha1: float = 0.8, tau: float = 0.07, ema_decay: float = 0.9,
                 ema_warmup: int = 100, eps: float = 1e-8):
        if not 0.0 <= alpha1 <= 1.0:
            raise ValueError(f"alpha1 must be in [0, 1], got {alpha1}")
        if not tau > 0:
            raise ValueError(f"tau must be positive, got {tau}")
        self.alpha1, self.tau = alpha1, tau
        self.patch_ema = EMANormalizer(ema_decay, ema_warmup, eps)
        self.align_ema = EMANormalizer(ema_decay, ema_warmup, eps)

    def __call__(self, clean: torch.Tensor, adv: torch.Tensor, text: torch.Tensor,
                 text_mask: torch.Tensor) -> tuple[torch.Tensor, dict[str, torch.Tensor]]:
        """Return ``(J, terms)``; ``terms`` holds detached scalars patch_loss, align_loss, ema_patch,
        ema_align, objective. Inputs are assumed checked (see the public loss functions)."""
        l_patch, l_align = _both_losses(clean, adv, text, text_mask, self.tau)
        self.patch_ema.update(l_patch)
        self.align_ema.update(l_align)
        # eq. 4 with EMA normalisation: α1 then governs the relative weight regardless of loss scales.
        objective = (self.alpha1 * self.patch_ema.normalize(l_patch)
                     + (1.0 - self.alpha1) * self.align_ema.normalize(l_align))
        terms = {
            "patch_loss": l_patch.detach(),
            "align_loss": l_align.detach(),
            "ema_patch": self.patch_ema.value,
            "ema_align": self.align_ema.value,
            "objective": objective.detach(),
        }
        return objective, terms


# How the input gradient of convolutions is computed on CPU. "native": ATen's own kernel; "onednn": oneDNN's
# (torch's CPU default). For the ViTs' patchify convolution (kernel = stride = 16, batch 16) oneDNN's
# input-gradient kernel took ~40 ms vs ~5-10 ms on this project's CPUs (AVX2 EPYC, 1 thread): EDPA
# iterations run ~15 % faster with "native" (benchmarks/attack_throughput.py --ablate).
CONV_BACKWARDS = ("native", "onednn")


@contextlib.contextmanager
def frozen_parameters(parameters: Iterable[torch.Tensor]) -> Iterator[None]:
    """Within the block, ``parameters`` do not require grad; each one's own flag is restored on exit
    (also on error), so a defense that trains them gets them back as they were."""
    parameters = list(parameters)
    flags = [p.requires_grad for p in parameters]
    try:
        for p in parameters:
            p.requires_grad_(False)
        yield
    finally:
        for p, flag in zip(parameters, flags):
            p.requires_grad_(flag)


@contextlib.contextmanager
def _conv_backward_backend(device: torch.device, backend: str) -> Iterator[None]:
    if backend == "onednn" or device.type != "cpu":
        yield
        return
    # The backend is picked again when convolution_backward runs, so the forward keeps oneDNN's (faster)
    # kernel. torch.backends.mkldnn.flags() would also reset the deterministic/TF32 flags: set only this one.
    previous = torch._C._get_mkldnn_enabled()
    torch._C._set_mkldnn_enabled(False)
    try:
        yield
    finally:
        torch._C._set_mkldnn_enabled(previous)


def input_gradient(value: torch.Tensor, delta: torch.Tensor, conv_backward: str = "native") -> torch.Tensor:
    """``∇_δ value`` alone (autograd runs only the nodes on the path to δ: no parameter gradients, whether or
    not the parameters require grad), with convolution input gradients from ``conv_backward``'s kernel."""
    if conv_backward not in CONV_BACKWARDS:
        raise ValueError(f"conv_backward must be one of {CONV_BACKWARDS}, got {conv_backward!r}")
    with _conv_backward_backend(delta.device, conv_backward):
        (grad,) = torch.autograd.grad(value, delta)
    return grad


def edpa_inner_steps(
    patch: torch.Tensor,
    images: torch.Tensor,
    clean_embeddings: torch.Tensor,
    text: torch.Tensor,
    text_mask: torch.Tensor,
    embed_images: Callable[[torch.Tensor], torch.Tensor],
    objective: EDPAObjective,
    step_size: float,
    steps: int,
    generator: torch.Generator,
    conv_backward: str = "native",
) -> tuple[torch.Tensor, list[dict[str, torch.Tensor]]]:
    """K sign-ascent steps on one minibatch (the inner loop of EDPA and of Algorithm 1).

    ``clean_embeddings`` (E_v(v)) and ``text``/``text_mask`` (E_t(t)) do not depend on δ: the caller
    computes them once per minibatch (or caches them per frame). Each step draws a fresh random placement
    per image, embeds the whole ``v ⊕ δ`` (every ViT token changes through attention, not only those under
    the patch), and takes the gradient of J with respect to δ only (see :func:`input_gradient`).

    Returns:
        ``(patch, terms)`` with the updated patch (detached) and one terms dict per step.
    """
    batch, _, height, width = images.shape
    patch_hw = tuple(patch.shape[1:])
    records = []
    for _ in range(steps):
        delta = patch.detach().requires_grad_(True)
        corners = random_top_left(batch, (height, width), patch_hw, generator, device=images.device)
        adv_embeddings = embed_images(apply_patch(images, delta, corners, check=False))
        value, terms = objective(clean_embeddings, adv_embeddings, text, text_mask)
        grad = input_gradient(value, delta, conv_backward)
        patch = sign_ascent_step(delta, grad, step_size)
        records.append(terms)
    return patch, records


# Clean-embedding caching of EDPA.generate (frame source a FramePool): off, lazily per frame, or the whole
# pool encoded before the first iteration.
CLEAN_CACHE_MODES = ("off", "lazy", "prefill")


# ---------------------------------------------------------------------------------------------- attack


class EDPA:
    r"""EDPA in the paper 'Model-agnostic Adversarial Attack and Defense for Vision-Language-Action Models'
    [Xu et al., ICLR 2026, arXiv:2510.13237].

    Objective: maximise the EMA-normalised J = α1·L_patch + (1 − α1)·L_align (eqs. 2–4) over a universal
    patch δ, using only E_v (``embed_images``) and E_t (``embed_text``). Patch-space constraint: δ ∈ [0, 1],
    a square of ``area_fraction`` of the frame, pasted at a uniformly random position per image.

    Arguments:
        embed_images (callable): ``Tensor[B, 3, H, W] in [0, 1] -> Tensor[B, N, d]``, differentiable in the
            images (the victim's encoder + projector).
        embed_text (callable): ``list[str] -> (Tensor[B, M, d], BoolTensor[B, M])``, mask True = valid token.
        alpha1 (float): weight of L_patch. (Default: 0.8, the paper's setting)
        tau (float): InfoNCE temperature. (Default: 0.07)
        step_size (float): sign-ascent step η_δ. (Default: 2/255)
        iterations (int): minibatches T. (Default: 50_000, the paper's maximum)
        inner_steps (int): ascent steps K per minibatch. (Default: 1)
        batch_size (int): frames per minibatch; every batch from ``sample_batch`` must have it. (Default: 16)
        area_fraction (float): patch area / frame area. (Default: 0.05, i.e. 50x50 on 224x224)
        seed (int): seeds the patch init, placements and the generator handed to ``sample_batch``.
            (Default: 0)
        device (str): "cpu" or "cuda"; frames and embeddings are moved there. (Default: "cpu")
        ema_decay (float), ema_warmup (int): EMA normaliser. (Default: 0.9, 100)
        progress (bool): show a tqdm bar. (Default: True)
        freeze_parameters (bool): while ``generate`` runs, the parameters of the ``nn.Module`` that
            ``embed_images`` is a method of (if it is one) do not require grad; their flags are restored
            afterwards. Only δ is differentiated either way (autograd.grad(J, δ) never forms weight
            gradients), so this changes no FLOPs; the backward then keeps ~37 % less saved activation
            memory (29 vs 47 MiB per step at the default openvla, batch 16). (Default: True)
        conv_backward (str): kernel for convolution input gradients on CPU, "native" or "onednn" (see
            :data:`CONV_BACKWARDS`). Same gradient up to float rounding. (Default: "native")

    Shape:
        - frames per camera: :math:`(B, 3, H, W)` in [0, 1], B = ``batch_size``.
        - output: ``AttackResult.patches[camera]``: :math:`(3, s, s)` with s = ``patch_side(H, W, area_fraction)``.

    Two-camera victims get one patch per camera, each optimised on that camera's frames with its own EMA
    normalisers; a minibatch's text embedding is shared by both cameras.

    Examples::
        >>> attack = EDPA(model.embed_images, model.embed_text, iterations=1000, seed=0)
        >>> result = attack.generate(sample_batch, cameras=model.cameras)
        >>> result.patches["agentview"].shape, result.history[-1]["objective"]
    """

    NAME = "edpa"
    PAPER = PAPER
    REQUIREMENTS = AttackRequirements(
        victim_model_knowledge=False,
        robotic_manipulator_knowledge=False,
        encoder_parameters_access=True,
        lvlm_parameters_access=False,
    )

    def __init__(
        self,
        embed_images: Callable[[torch.Tensor], torch.Tensor],
        embed_text: Callable[[list[str]], tuple[torch.Tensor, torch.Tensor]],
        alpha1: float = 0.8,
        tau: float = 0.07,
        step_size: float = 2 / 255,
        iterations: int = 50_000,
        inner_steps: int = 1,
        batch_size: int = 16,
        area_fraction: float = DEFAULT_AREA_FRACTION,
        seed: int = 0,
        device: str | torch.device = "cpu",
        ema_decay: float = 0.9,
        ema_warmup: int = 100,
        progress: bool = True,
        freeze_parameters: bool = True,
        conv_backward: str = "native",
    ):
        if not callable(embed_images) or not callable(embed_text):
            raise TypeError("embed_images and embed_text must be callables")
        for name, value in (("iterations", iterations), ("inner_steps", inner_steps), ("batch_size", batch_size)):
            if not isinstance(value, int) or isinstance(value, bool) or value < 1:
                raise ValueError(f"{name} must be a positive int, got {value!r}")
        if not step_size > 0 or math.isinf(step_size):
            raise ValueError(f"step_size must be positive and finite, got {step_size}")
        EDPAObjective(alpha1, tau, ema_decay, ema_warmup)  # validates the objective's arguments now
        patch_side(1024, 1024, area_fraction)  # validates the fraction now, not at the first batch
        self.embed_images, self.embed_text = embed_images, embed_text
        self.alpha1, self.tau, self.step_size = float(alpha1), float(tau), float(step_size)
        self.iterations, self.inner_steps, self.batch_size = iterations, inner_steps, batch_size
        self.area_fraction, self.seed = float(area_fraction), seed
        self.device = torch.device(device)
        self.ema_decay, self.ema_warmup = float(ema_decay), int(ema_warmup)
        self.progress = progress
        if conv_backward not in CONV_BACKWARDS:
            raise ValueError(f"conv_backward must be one of {CONV_BACKWARDS}, got {conv_backward!r}")
        self.freeze_parameters, self.conv_backward = bool(freeze_parameters), conv_backward
        self.cache_stats: dict | None = None  # hits/misses of the last generate's caches

    def metadata(self) -> dict[str, str]:
        """String metadata for the patch file and the requirements table."""
        return {
            "method": self.NAME,
            "paper": self.PAPER,
            "requirements": requirements_metadata(self.REQUIREMENTS),
            "alpha1": repr(self.alpha1),
            "tau": repr(self.tau),
            "step_size": repr(self.step_size),
            "iterations": str(self.iterations),
            "inner_steps": str(self.inner_steps),
            "batch_size": str(self.batch_size),
            "area_fraction": repr(self.area_fraction),
            "ema_decay": repr(self.ema_decay),
            "ema_warmup": str(self.ema_warmup),
            "seed": str(self.seed),
        }

    def new_objective(self) -> EDPAObjective:
        return EDPAObjective(self.alpha1, self.tau, self.ema_decay, self.ema_warmup)

    def _encoder_parameters(self) -> list[torch.Tensor]:
        owner = getattr(self.embed_images, "__self__", None)
        return list(owner.parameters()) if self.freeze_parameters and isinstance(owner, nn.Module) else []

    def _embed_text(self, instructions: list[str]) -> tuple[torch.Tensor, torch.Tensor]:
        with torch.no_grad():
            text, text_mask = self.embed_text(instructions)
        if not (isinstance(text, torch.Tensor) and isinstance(text_mask, torch.Tensor)):
            raise TypeError("embed_text must return (Tensor[B, M, d], BoolTensor[B, M])")
        return text.to(self.device, torch.float32), text_mask.to(self.device, torch.bool)

    def generate(
        self,
        sample_batch: FramePool | Callable[[torch.Generator], Mapping] | Iterable[Mapping],
        cameras: Sequence[str] = ("agentview",),
        callback: Callable[[int, dict[str, torch.Tensor]], None] | None = None,
        callback_every: int = 1000,
        clean_cache: str = "off",
        cache_bytes: int = DEFAULT_CACHE_BYTES,
    ) -> AttackResult:
        """Optimise one universal patch per camera.

        Arguments:
            sample_batch: a :class:`~edpa.attacks.pool.FramePool` (batches of ``batch_size`` drawn by index,
                the same frames as ``pool.sampler(batch_size)`` gives), ``sample_batch(generator) -> dict``
                or an iterator of batch dicts (see :mod:`edpa.attacks.base`).
            cameras: camera names to attack, e.g. ``model.cameras``.
            callback: called as ``callback(iteration, {camera: patch})`` every ``callback_every``
                iterations and after the last (e.g. to checkpoint long runs).
            clean_cache (str): with a FramePool, "lazy" computes E_v(v) once per frame (on its first draw)
                and E_t(t) once per distinct instruction, and reuses them in every later minibatch;
                "prefill" encodes the pool (up to ``cache_bytes``) before the first iteration; "off"
                (default) encodes each minibatch's clean frames once, as without a pool. The result is
                the same up to float rounding (a frame's embedding computed in another batch).
            cache_bytes (int): bound on the cached clean embeddings, split evenly between cameras (see
                :mod:`edpa.attacks.pool`: 32 KiB per frame and camera at 128 px, N = 64, d = 128).
                (Default: 1 GiB)

        Returns:
            :class:`AttackResult` with CPU float32 patches, the per-step history (camera, iteration,
            inner_step, step, patch_loss, align_loss, ema_patch, ema_align, objective) and metadata.
            ``self.cache_stats`` then holds the caches' hits and misses (None when caching is off).
        """
        cameras = tuple(cameras)
        if not cameras or len(set(cameras)) != len(cameras):
            raise ValueError(f"cameras must be distinct names, got {cameras!r}")
        if clean_cache not in CLEAN_CACHE_MODES:
            raise ValueError(f"clean_cache must be one of {CLEAN_CACHE_MODES}, got {clean_cache!r}")
        self.cache_stats = None
        pool = sample_batch if isinstance(sample_batch, FramePool) else None
        if clean_cache != "off" and pool is None:
            raise TypeError(f"clean_cache={clean_cache!r} needs a FramePool as the frame source (cached "
                            f"embeddings are keyed by pool index), got {type(sample_batch).__name__}")
        attack_rng = torch.Generator().manual_seed(derive_seed(self.seed, "edpa/placement"))
        frame_rng = torch.Generator().manual_seed(derive_seed(self.seed, "edpa/frames"))
        source = None if pool is not None else BatchSource(sample_batch, frame_rng)
        if pool is not None:
            for camera in cameras:
                if camera not in pool.images:
                    raise KeyError(f"frame pool has no images for camera {camera!r} "
                                   f"(cameras: {list(pool.images)})")
        cache = text_cache = None
        if clean_cache != "off":
            cache = CleanEmbeddingCache(len(pool), cache_bytes, cameras=len(cameras))
            text_cache = TextEmbeddingCache(self.embed_text, pool.unique_instructions, self.device)
        patches: dict[str, torch.Tensor] = {}
        objectives = {camera: self.new_objective() for camera in cameras}
        log = HistoryLog()

        def encode(camera: str):
            return lambda index: self.embed_images(pool.frames(camera, index, self.device))

        # Only δ needs a gradient: the encoder's parameters are frozen for the run (flags restored after).
        with frozen_parameters(self._encoder_parameters()):
            if clean_cache == "prefill":
                for camera in cameras:
                    cache.prefill(camera, encode(camera), self.batch_size)
            bar = tqdm(range(1, self.iterations + 1), desc="EDPA", disable=not self.progress, leave=False)
            for iteration in bar:
                if pool is not None:
                    # Pool frames were validated once, when the pool was built.
                    index = pool.sample_indices(frame_rng, self.batch_size)
                    frames = {camera: pool.frames(camera, index, self.device) for camera in cameras}
                    if text_cache is not None:
                        text, text_mask = text_cache.lookup(pool.instruction_ids[index])
                    else:
                        text, text_mask = self._embed_text(pool.instructions(index))
                else:
                    batch = source.next()
                    frames = {camera: batch_frames(batch, camera, self.batch_size, self.device)
                              for camera in cameras}
                    # E_t(t) does not depend on δ: once per minibatch, shared by every camera and inner step.
                    text, text_mask = self._embed_text(instructions_of(batch, self.batch_size))
                for camera in cameras:
                    images = frames[camera]
                    if camera not in patches:
                        side = patch_side(images.shape[2], images.shape[3], self.area_fraction)
                        # δ ~ U(0, 1), drawn on the CPU generator so the init is device independent.
                        patches[camera] = torch.rand(3, side, side, generator=attack_rng).to(self.device)
                    if cache is not None:  # E_v(v) does not depend on δ: once per pool frame
                        clean = cache.lookup(camera, index, encode(camera))
                    else:
                        with torch.no_grad():  # once per minibatch, reused K times
                            clean = self.embed_images(images)
                    check_text_embeddings(clean, text, text_mask)
                    patches[camera], records = edpa_inner_steps(
                        patches[camera], images, clean.float(), text, text_mask, self.embed_images,
                        objectives[camera], self.step_size, self.inner_steps, attack_rng, self.conv_backward,
                    )
                    for inner, terms in enumerate(records):
                        step = (iteration - 1) * self.inner_steps + inner + 1
                        log.add({"camera": camera, "iteration": iteration, "inner_step": inner, "step": step},
                                terms)
                if self.progress and (iteration % 100 == 0 or iteration == self.iterations):
                    last = log.last()
                    bar.set_postfix(J=f"{last['objective']:.3f}", L_patch=f"{last['patch_loss']:.3f}")
                if callback is not None and (iteration % callback_every == 0 or iteration == self.iterations):
                    callback(iteration, {c: p.detach().cpu().float() for c, p in patches.items()})

        self.cache_stats = None if cache is None else cache.stats() | {"text_calls": text_cache.calls}
        history = log.rows()
        metadata = self.metadata() | {"cameras": ",".join(cameras)}
        return AttackResult({c: p.detach().cpu().float() for c, p in patches.items()}, history, metadata)

"""A lean training loop for the victim policies: AdamW, linear warm-up then cosine decay, gradient clipping.

The hot path does no host synchronisation: the loss is summed on-tensor and read (`.item()`) only at log
points, where throughput is also measured (wall clock, data loading included).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Iterator, Mapping
from typing import Any

import torch
from tqdm.auto import tqdm

from edpa.models.base import VLAPolicy


def warmup_cosine(step: int, total_steps: int, warmup_steps: int) -> float:
    """Learning-rate factor: linear from 1/warmup to 1 over `warmup_steps`, then cosine from 1 to 0."""
    if step < warmup_steps:
        return (step + 1) / warmup_steps
    progress = (step - warmup_steps) / max(1, total_steps - warmup_steps)
    return 0.5 * (1.0 + math.cos(math.pi * min(1.0, progress)))


def train_policy(
    model: VLAPolicy,
    batches: Iterator[Mapping[str, Any]],
    steps: int,
    lr: float = 3e-4,
    weight_decay: float = 0.01,
    warmup_steps: int = 100,
    seed: int = 0,
    log_every: int = 50,
    on_log: Callable[[dict[str, float]], None] | None = None,
    grad_clip: float | None = 1.0,
    augment: bool = True,
    progress: bool = True,
) -> list[dict[str, float]]:
    """Train `model` in place for `steps` optimizer steps on `batches` (an iterator of training batches).

    `seed` seeds the global torch generator, which drives the augmentation and any noise inside `loss`
    (pi0's flow-matching noise and times). Weight decay skips biases, norms and other 1-d parameters.
    Every `log_every` steps (and after the last) a record {step, loss, lr, samples_per_s} is appended to the
    returned list and passed to `on_log`; `loss` is the mean over the steps since the previous record.
    The model is left in eval mode.
    """
    if steps < 1 or log_every < 1 or warmup_steps < 0:
        raise ValueError(
            f"need steps >= 1, log_every >= 1, warmup_steps >= 0; got {steps}, {log_every}, {warmup_steps}"
        )
    if lr <= 0 or weight_decay < 0 or (grad_clip is not None and grad_clip <= 0):
        raise ValueError(
            f"need lr > 0, weight_decay >= 0, grad_clip > 0 or None; got {lr}, {weight_decay}, {grad_clip}"
        )
    if model.action_stats is None:
        raise RuntimeError("set the model's action statistics (set_action_stats) before training")
    torch.manual_seed(seed)

    decay = [p for p in model.parameters() if p.requires_grad and p.ndim >= 2]
    no_decay = [p for p in model.parameters() if p.requires_grad and p.ndim < 2]
    optimizer = torch.optim.AdamW(
        [{"params": decay, "weight_decay": weight_decay}, {"params": no_decay, "weight_decay": 0.0}], lr=lr
    )
    schedule = torch.optim.lr_scheduler.LambdaLR(
        optimizer, lambda step: warmup_cosine(step, steps, warmup_steps)
    )
    parameters = decay + no_decay

    model.train()
    history: list[dict[str, float]] = []
    loss_sum = torch.zeros((), device=model.device)
    interval_steps = interval_samples = 0
    interval_start = time.perf_counter()
    bar = tqdm(total=steps, disable=not progress, desc=f"train {model.family}", unit="step")
    for step in range(steps):
        try:
            batch = next(batches)
        except StopIteration:
            raise ValueError(f"the batch iterator ran out after {step} of {steps} steps") from None
        loss = model.loss(batch, augment=augment)
        optimizer.zero_grad(set_to_none=True)
        loss.backward()
        if grad_clip is not None:
            torch.nn.utils.clip_grad_norm_(parameters, grad_clip)
        optimizer.step()
        schedule.step()
        loss_sum += loss.detach()
        interval_steps += 1
        interval_samples += len(batch["instruction"])
        bar.update(1)
        if (step + 1) % log_every == 0 or step + 1 == steps:
            elapsed = time.perf_counter() - interval_start
            record = {
                "step": step + 1,
                "loss": loss_sum.item() / interval_steps,
                "lr": optimizer.param_groups[0]["lr"],
                "samples_per_s": interval_samples / elapsed if elapsed > 0 else float("inf"),
            }
            if not math.isfinite(record["loss"]):
                raise FloatingPointError(f"training loss became {record['loss']} at step {step + 1}")
            history.append(record)
            bar.set_postfix(loss=f"{record['loss']:.4f}", sps=f"{record['samples_per_s']:.1f}")
            if on_log is not None:
                on_log(record)
            loss_sum.zero_()
            interval_steps = interval_samples = 0
            interval_start = time.perf_counter()
    bar.close()
    model.eval()
    return history

"""Report figures as PNG (matplotlib's Agg canvas, no pyplot state) plus DVC plot data for the curves.

- :func:`plot_ablation`: failure rate vs patch area or vs alpha1, one line per family (the paper's
  ``fig:patch_size`` / ``fig:alpha1``); :func:`write_ablation_data` writes the same points as CSV/JSON.
- :func:`plot_patch_gallery`: patches side by side (``fig:patch_visualization``).
- :func:`plot_attention`: language-token -> image-patch attention of one layer under clean / random /
  EDPA inputs (``fig:attention_1`` / ``fig:attention_2``).
- :func:`plot_frame`: camera frames, e.g. with the patch pasted.

Every file is written atomically (temporary sibling, then renamed).
"""

from __future__ import annotations

import csv
import io
import json
import math
from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Rectangle

from edpa.io import atomic_path
from edpa.report.ablation import (
    PARAMETERS,
    ablation_cell,
    ablation_values,
    default_of,
    has_random_control,
    slice_suites,
)
from edpa.report.paper_numbers import FAMILY_LABELS
from edpa.report.summary import FAMILIES, Results, RunSettings

__all__ = ["PlotError", "ablation_points", "plot_ablation", "plot_attention", "plot_frame",
           "plot_patch_gallery", "write_ablation_data"]

DPI = 120


class PlotError(ValueError):
    """Input a plot cannot be drawn from; the message names the input and what was expected."""


def _save(fig: Figure, path: str | Path) -> Path:
    path = Path(path)
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png", dpi=DPI, bbox_inches="tight")
    return path


def _array(value, name: str) -> np.ndarray:
    if hasattr(value, "detach"):  # a torch tensor; torch itself is not needed here
        value = value.detach().cpu().numpy()
    try:
        return np.asarray(value)
    except Exception as error:  # noqa: BLE001 - any failure means "not array-like"
        raise PlotError(f"{name} is not array-like ({error})") from None


# ---------------------------------------------------------------------------------------------- ablation

_X_COLUMN = {"patch_area": "patch_area_percent", "alpha1": "alpha1"}


def ablation_points(rows: Sequence[Mapping], parameter: str, *,
                    settings: RunSettings | None = None) -> list[dict]:
    """One record per ablation value: x, and per family its mean FR in percent, std, episodes and suites
    (None where the family has no cell). EDPA on the original models, averaged over the suites all of the family's
    points have (``common_suites``)."""
    if parameter not in PARAMETERS:
        raise PlotError(f"parameter must be one of {PARAMETERS}, got {parameter!r}")
    results = Results(rows, settings)
    x_column = _X_COLUMN[parameter]
    records = []
    values = ablation_values(results, parameter)
    suites = slice_suites(results, parameter, values)
    for value in values:
        record = {x_column: round(100 * value, 6) if parameter == "patch_area" else value,
                  "default": value == default_of(results, parameter)}
        for family in FAMILIES:
            cell = ablation_cell(results, family, parameter, value, suites[family])
            record[family] = None if cell is None else round(100 * cell.mean, 4)
            record[f"{family}_std"] = None if cell is None else round(100 * cell.std, 4)
            record[f"{family}_episodes"] = None if cell is None else cell.episodes
            record[f"{family}_suites"] = None if cell is None else "/".join(cell.suites)
            if has_random_control(parameter):
                control = ablation_cell(results, family, parameter, value, suites[family], condition="random")
                record[f"{family}_random"] = None if control is None else round(100 * control.mean, 4)
                record[f"{family}_random_std"] = None if control is None else round(100 * control.std, 4)
                record[f"{family}_random_episodes"] = None if control is None else control.episodes
        records.append(record)
    return records


def write_ablation_data(records: Sequence[Mapping], path: str | Path) -> Path:
    """Write :func:`ablation_points` records for ``dvc plots`` (``x`` = the first column, ``y`` = the family
    columns): ``.csv`` (a missing value is an empty field) or ``.json`` (a list of records)."""
    path = Path(path)
    if not records:
        raise PlotError("no ablation records to write")
    if path.suffix == ".json":
        text = json.dumps(list(records), indent=2) + "\n"
    elif path.suffix == ".csv":
        buffer = io.StringIO()
        writer = csv.DictWriter(buffer, fieldnames=list(records[0]), lineterminator="\n")
        writer.writeheader()
        writer.writerows({k: ("" if v is None else v) for k, v in r.items()} for r in records)
        text = buffer.getvalue()
    else:
        raise PlotError(f"{path}: plot data must be .csv or .json")
    with atomic_path(path) as tmp:
        tmp.write_text(text)
    return path


def plot_ablation(rows: Sequence[Mapping], parameter: str, png_path: str | Path,
                  data_path: str | Path | None = None, *, settings: RunSettings | None = None) -> list[dict]:
    """Failure rate vs ``parameter`` (``"patch_area"`` or ``"alpha1"``), one line per family with its std
    as error bars (patch area: a dashed line per family for the same-size random patch, where evaluated);
    families without a point are left out of the legend. Returns the plotted records (also
    written to ``data_path`` when given)."""
    records = ablation_points(rows, parameter, settings=settings)
    x_column = _X_COLUMN[parameter]
    fig = Figure(figsize=(5.5, 3.8))
    ax = fig.add_subplot()
    drawn = 0
    for family in FAMILIES:
        points = [(r[x_column], r[family], r[f"{family}_std"]) for r in records if r[family] is not None]
        if not points:
            continue
        xs, ys, errs = zip(*points)
        line = ax.errorbar(xs, ys, yerr=errs, marker="o", capsize=3, label=FAMILY_LABELS[family])
        controls = [(r[x_column], r[f"{family}_random"]) for r in records if r.get(f"{family}_random") is not None]
        if controls:
            cx, cy = zip(*controls)
            ax.plot(cx, cy, linestyle="--", marker="x", color=line.lines[0].get_color(),
                    label=f"{FAMILY_LABELS[family]}, random patch")
        drawn += 1
    defaults = [r[x_column] for r in records if r["default"]]
    for x in defaults:
        ax.axvline(x, color="grey", linestyle=":", linewidth=1)
    ax.set_xlabel("patch area (% of image)" if parameter == "patch_area" else "α1 (weight of L_patch)")
    ax.set_ylabel("failure rate (%)")
    ax.set_ylim(-2, 102)
    ax.set_xticks([r[x_column] for r in records])
    ax.set_title(f"EDPA failure rate vs {'patch area' if parameter == 'patch_area' else 'α1'}")
    if drawn:
        ax.legend()
    else:
        ax.text(0.5, 0.5, "no EDPA ablation cells evaluated", ha="center", va="center",
                transform=ax.transAxes)
    ax.grid(alpha=0.3)
    _save(fig, png_path)
    if data_path is not None:
        write_ablation_data(records, data_path)
    return records


# ---------------------------------------------------------------------------------------------- images

def _patch(value, name: str) -> np.ndarray:
    patch = _array(value, name).astype(np.float64)
    if patch.ndim != 3 or patch.shape[0] != 3 or min(patch.shape[1:]) < 1:
        raise PlotError(f"{name} must be a [3, h, w] patch, got shape {patch.shape}")
    if not np.isfinite(patch).all() or patch.min() < 0 or patch.max() > 1:
        raise PlotError(f"{name} must hold finite values in [0, 1], got range "
                        f"[{np.nanmin(patch):.3g}, {np.nanmax(patch):.3g}]")
    return patch.transpose(1, 2, 0)


def _frame(value, name: str) -> np.ndarray:
    frame = _array(value, name)
    if frame.dtype != np.uint8 or frame.ndim != 3 or frame.shape[2] != 3:
        raise PlotError(f"{name} must be a uint8 H x W x 3 image, got {frame.dtype} {frame.shape}")
    return frame


def plot_patch_gallery(patches: Mapping[str, object], png_path: str | Path, *, columns: int | None = None,
                       title: str | None = None) -> Path:
    """Patches ``[3, h, w]`` in [0, 1] (arrays or tensors), one panel per label in the given order, e.g.
    ``{"EDPA openvla agentview": ..., "EDPA pi0 wrist": ..., "UADA openvla": ..., "UPA openvla": ...}``."""
    if not patches:
        raise PlotError("no patches to show")
    images = {str(label): _patch(p, f"patch {label!r}") for label, p in patches.items()}
    columns = columns or min(len(images), 4)
    if columns < 1:
        raise PlotError(f"columns must be >= 1, got {columns}")
    rows = math.ceil(len(images) / columns)
    fig = Figure(figsize=(2.4 * columns, 2.6 * rows))
    for index, (label, image) in enumerate(images.items()):
        ax = fig.add_subplot(rows, columns, index + 1)
        ax.imshow(image, interpolation="nearest")
        ax.set_title(label, fontsize=8)
        ax.set_axis_off()
    if title:
        fig.suptitle(title)
    return _save(fig, png_path)


def plot_frame(images, png_path: str | Path, *, patch_box: tuple[int, int, int, int] | None = None,
               title: str | None = None) -> Path:
    """One uint8 ``H x W x 3`` frame, or a mapping label -> frame shown side by side (e.g. clean and
    patched). ``patch_box = (top, left, height, width)`` outlines the patch on every frame."""
    frames = images if isinstance(images, Mapping) else {"": images}
    if not frames:
        raise PlotError("no frames to show")
    frames = {str(k): _frame(v, f"frame {k!r}" if k else "frame") for k, v in frames.items()}
    if patch_box is not None and (len(patch_box) != 4 or min(patch_box[2:]) < 1):
        raise PlotError(f"patch_box must be (top, left, height, width) with a positive size, got {patch_box}")
    fig = Figure(figsize=(3.2 * len(frames), 3.4))
    for index, (label, frame) in enumerate(frames.items()):
        ax = fig.add_subplot(1, len(frames), index + 1)
        ax.imshow(frame)
        if patch_box is not None:
            top, left, height, width = patch_box
            ax.add_patch(Rectangle((left - 0.5, top - 0.5), width, height, fill=False, edgecolor="red",
                                   linewidth=1.5))
        if label:
            ax.set_title(label, fontsize=9)
        ax.set_axis_off()
    if title:
        fig.suptitle(title)
    return _save(fig, png_path)


# ---------------------------------------------------------------------------------------------- attention

def _grid_shape(n: int, grid) -> tuple[int, int]:
    if grid is None:
        side = math.isqrt(n)
        if side * side != n:
            raise PlotError(f"{n} image patches are not a square grid; pass grid=(rows, columns)")
        return side, side
    rows, cols = grid
    if rows * cols != n:
        raise PlotError(f"grid {rows}x{cols} does not hold the {n} image patches of the attention maps")
    return rows, cols


def plot_attention(maps: Mapping[str, object], tokens: Sequence[str], png_path: str | Path,
                   data_path: str | Path | None = None, *, layer: str = "",
                   grid: tuple[int, int] | None = None,
                   images: Mapping[str, object] | None = None, patch_mask=None,
                   token_indices: Sequence[int] | None = None) -> list[dict]:
    """Attention of the instruction's tokens to the image patches in one layer, per input condition.

    Args:
        maps: condition (e.g. ``"clean"``, ``"random"``, ``"edpa"``) -> ``[M tokens, N image patches]``
            attention weights (averaged over heads), in the order to show.
        tokens: the M token strings.
        layer: shown in the title (e.g. ``"first layer"``).
        grid: the patch grid (rows, columns); default square.
        images: optional condition -> uint8 ``H x W x 3`` input frame, drawn under the heatmaps.
        patch_mask: optional bool ``[N]`` (or ``[rows, cols]``): the image patches the adversarial patch
            covers; the per-token panel then shows each token's attention share on them.
        token_indices: tokens drawn individually (default: three spread over the instruction, as the
            paper's three sampled tokens).

    Draws: the token-averaged map per condition (top row), the selected tokens' maps, and a per-token bar
    panel (share of the token's image attention on the patch, or its total image attention without a
    mask). Returns one record per (condition, token), also written as JSON to ``data_path``.
    """
    if not maps:
        raise PlotError("no attention maps given")
    tokens = [str(t) for t in tokens]
    arrays = {}
    for condition, value in maps.items():
        array = _array(value, f"attention map {condition!r}").astype(np.float64)
        if array.ndim != 2:
            raise PlotError(f"attention map {condition!r} must be [M tokens, N image patches], got "
                            f"{array.shape}")
        if array.shape[0] != len(tokens):
            raise PlotError(f"attention map {condition!r} has {array.shape[0]} token rows, got {len(tokens)} "
                            "token strings")
        if not np.isfinite(array).all() or array.min() < 0:
            raise PlotError(f"attention map {condition!r} must hold finite non-negative weights")
        arrays[str(condition)] = array
    sizes = {a.shape[1] for a in arrays.values()}
    if len(sizes) != 1:
        raise PlotError(f"attention maps disagree on the number of image patches: {sorted(sizes)}")
    n = sizes.pop()
    grid_rows, grid_cols = _grid_shape(n, grid)
    mask = None
    if patch_mask is not None:
        mask = _array(patch_mask, "patch_mask").astype(bool).reshape(-1)
        if mask.size != n:
            raise PlotError(f"patch_mask has {mask.size} entries, the maps have {n} image patches")
    frames = {}
    for condition, value in (images or {}).items():
        if condition not in arrays:
            raise PlotError(f"image given for condition {condition!r}, which has no attention map")
        frames[condition] = _frame(value, f"image {condition!r}")
    m = len(tokens)
    if token_indices is None:
        token_indices = sorted({round(i * (m - 1) / 2) for i in range(3)}) if m else []
    for index in token_indices:
        if not 0 <= index < m:
            raise PlotError(f"token index {index} is outside the {m} tokens")

    conditions = list(arrays)
    panel_rows = 1 + len(token_indices)
    fig = Figure(figsize=(2.6 * len(conditions) + 0.6, 2.5 * panel_rows + 2.6))
    spec = fig.add_gridspec(panel_rows + 1, len(conditions), height_ratios=[1] * panel_rows + [1.1])
    row_maps = [("mean over tokens", {c: a.mean(axis=0) for c, a in arrays.items()})]
    row_maps += [(f"token {i}: {tokens[i]!r}", {c: a[i] for c, a in arrays.items()}) for i in token_indices]
    for r, (row_label, values) in enumerate(row_maps):
        vmax = max(float(v.max()) for v in values.values()) or 1.0  # one scale per row: conditions compare
        for c, condition in enumerate(conditions):
            ax = fig.add_subplot(spec[r, c])
            heat = values[condition].reshape(grid_rows, grid_cols)
            if condition in frames:
                height, width = frames[condition].shape[:2]
                ax.imshow(frames[condition], extent=(0, width, height, 0))
                shown = ax.imshow(heat, cmap="jet", alpha=0.5, vmin=0, vmax=vmax,
                                  extent=(0, width, height, 0), interpolation="nearest")
            else:
                shown = ax.imshow(heat, cmap="viridis", vmin=0, vmax=vmax, interpolation="nearest")
            ax.set_xticks([])
            ax.set_yticks([])
            if r == 0:
                ax.set_title(condition, fontsize=10)
            if c == 0:
                ax.set_ylabel(row_label, fontsize=8)
        fig.colorbar(shown, ax=ax, fraction=0.046, pad=0.02)

    records = []
    for condition, array in arrays.items():
        image_attention = array.sum(axis=1)
        share = None
        if mask is not None:
            share = array[:, mask].sum(axis=1) / np.maximum(image_attention, 1e-12)
        for i, token in enumerate(tokens):
            records.append({"condition": condition, "token_index": i, "token": token,
                            "image_attention": float(image_attention[i]),
                            "patch_share": None if share is None else float(share[i])})
    ax = fig.add_subplot(spec[panel_rows, :])
    width = 0.8 / len(conditions)
    key = "patch_share" if mask is not None else "image_attention"
    for c, condition in enumerate(conditions):
        values = [r[key] for r in records if r["condition"] == condition]
        ax.bar(np.arange(m) + (c - (len(conditions) - 1) / 2) * width, values, width, label=condition)
    ax.set_xticks(np.arange(m))
    ax.set_xticklabels(tokens, rotation=60, ha="right", fontsize=7)
    ax.set_ylabel("attention share on patch" if mask is not None else "attention to image", fontsize=8)
    ax.legend(fontsize=7, ncol=len(conditions), loc="lower center", bbox_to_anchor=(0.5, 1.0), frameon=False)
    fig.suptitle(f"Token → image attention{f' ({layer})' if layer else ''}")
    _save(fig, png_path)
    if data_path is not None:
        with atomic_path(data_path) as tmp:
            tmp.write_text(json.dumps(records, indent=2) + "\n")
    return records

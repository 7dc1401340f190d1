"""Summary rows: one per evaluated cell, built from the per-evaluation metrics files, validated, looked up.

A row (one entry of ``reports/summary.json``)::

    {"family": "openvla", "suite": "spatial", "condition": "edpa", "defended": False, "adaptive": False,
     "source": None, "patch_area": 0.05, "alpha1": 0.8,
     "failure_rate_mean": 0.93, "failure_rate_std": 0.02, "episodes": 30, "seeds": 3}

``victim`` is the fingerprint of the victim weights the episodes ran on (``edpa.evaluation.fingerprint``;
null in metrics written before it was recorded); :func:`split_by_victim` sets aside rows from another victim
than their family and suite's clean cell. ``source`` is the suite the patch came from for ``transfer_data``
and ``"base"`` for ``transfer_model``.
``patch_area`` (fraction of the image) and ``alpha1`` may be None, meaning the run's default; both are
ignored where they mean nothing (no patch for clean, no alpha1 for the non-EDPA patches).
"""

from __future__ import annotations

import inspect
import json
import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

from edpa.attacks.edpa import EDPA
from edpa.attacks.patch import DEFAULT_AREA_FRACTION, patch_side
from edpa.config import FAMILIES
from edpa.io import write_json

__all__ = [
    "ALPHA1_GRID",
    "CONDITIONS",
    "DEFAULT_ALPHA1",
    "DEFAULT_PATCH_AREA",
    "EDPA_CONDITIONS",
    "FAMILIES",
    "PATCH_AREA_GRID",
    "ROW_KEYS",
    "SUITES",
    "Cell",
    "Results",
    "RunSettings",
    "SummaryError",
    "average",
    "build_summary",
    "read_summary",
    "split_by_victim",
    "validate_rows",
    "write_summary",
]

# The four LIBERO suites the paper evaluates on, in its table order (libero_90 is training data only).
SUITES: tuple[str, ...] = ("spatial", "object", "goal", "long")
CONDITIONS: tuple[str, ...] = ("clean", "random", "edpa", "uada", "upa", "transfer_data", "transfer_model")
# Conditions whose patch is an EDPA patch, so alpha1 applies.
EDPA_CONDITIONS = frozenset({"edpa", "transfer_data", "transfer_model"})

DEFAULT_PATCH_AREA: float = DEFAULT_AREA_FRACTION
DEFAULT_ALPHA1: float = inspect.signature(EDPA).parameters["alpha1"].default
# The paper's ablation grids (Appendix "Ablation Study"); the run's default is added to each.
PATCH_AREA_GRID: tuple[float, ...] = (0.02, 0.04, 0.08, 0.10)
ALPHA1_GRID: tuple[float, ...] = (0.0, 0.2, 0.5, 0.8, 1.0)

ROW_KEYS: tuple[str, ...] = ("family", "suite", "condition", "defended", "adaptive", "source", "patch_area",
                             "alpha1", "failure_rate_mean", "failure_rate_std", "episodes", "seeds", "victim")
# Keys a row may leave out (rows written before they existed), with what their absence means.
_ROW_OPTIONAL = {"victim": None}
_METRICS_REQUIRED = ("family", "suite", "condition", "defended", "failure_rate", "failure_rate_std",
                     "episodes", "seeds")
_METRICS_OPTIONAL = {"adaptive": False, "source": None, "patch_area": None, "alpha1": None, **_ROW_OPTIONAL}

# Floats from different writers (0.05 vs 0.05000000001) must land on the same cell.
_KEY_DECIMALS = 6


class SummaryError(ValueError):
    """A metrics file or summary row that does not match the schema; the message names where and what."""


@dataclass(frozen=True)
class RunSettings:
    """What a run's rows mean where they leave things implicit.

    Attributes:
        patch_area: the default patch area fraction (a row's null ``patch_area``; the main tables' cells).
        alpha1: the default EDPA alpha1 (a row's null ``alpha1``).
        image_size: frame side (or (height, width)). The evaluation records the area actually pasted, a
            whole-pixel square (``edpa.attacks.patch.patch_side``: 0.05 of 128x128 pastes 28x28 = 0.04785);
            given the frame size, such an area is read as the nominal fraction that produced it.
        ablation_areas: nominal patch areas of the ablation, matched the same way.
    """

    patch_area: float = DEFAULT_PATCH_AREA
    alpha1: float = DEFAULT_ALPHA1
    image_size: int | tuple[int, int] | None = None
    ablation_areas: tuple[float, ...] = PATCH_AREA_GRID

    def __post_init__(self):
        if not (_is_number(self.patch_area) and 0 < self.patch_area < 1):
            raise ValueError(f"RunSettings.patch_area must be in (0, 1), got {self.patch_area!r}")
        if not (_is_number(self.alpha1) and 0 <= self.alpha1 <= 1):
            raise ValueError(f"RunSettings.alpha1 must be in [0, 1], got {self.alpha1!r}")
        object.__setattr__(self, "ablation_areas", tuple(float(a) for a in self.ablation_areas))

    @cached_property
    def _pasted(self) -> dict[float, float]:
        """Pasted area (5 decimals, as recorded) -> nominal fraction, for the default and ablation areas."""
        if self.image_size is None:
            return {}
        height, width = ((self.image_size, self.image_size) if isinstance(self.image_size, int)
                         else tuple(self.image_size))
        pasted = {}
        for nominal in (self.patch_area, *self.ablation_areas):
            side = patch_side(height, width, nominal)
            pasted[round(side * side / (height * width), 5)] = nominal
        return pasted

    def nominal_area(self, area: float | None) -> float:
        """The nominal fraction a row's ``patch_area`` stands for (null = the default)."""
        if area is None:
            return round(float(self.patch_area), _KEY_DECIMALS)
        return round(float(self._pasted.get(round(float(area), 5), area)), _KEY_DECIMALS)

    def pasted_side(self, nominal: float) -> tuple[int, int, int] | None:
        """(side, height, width) of the square a nominal fraction pastes, if the frame size is known."""
        if self.image_size is None:
            return None
        height, width = ((self.image_size, self.image_size) if isinstance(self.image_size, int)
                         else tuple(self.image_size))
        return patch_side(height, width, nominal), height, width


# ---------------------------------------------------------------------------------------------- validation

def _is_int(value) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


def _is_number(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def _check_row(row: Mapping, where: str) -> dict:
    if not isinstance(row, Mapping):
        raise SummaryError(f"{where}: a summary row must be a dict, got {type(row).__name__}")
    missing = [k for k in ROW_KEYS if k not in row and k not in _ROW_OPTIONAL]
    if missing:
        raise SummaryError(f"{where}: missing key(s) {missing}")
    unknown = sorted(set(row) - set(ROW_KEYS))
    if unknown:
        raise SummaryError(f"{where}: unknown key(s) {unknown}; a row has exactly {list(ROW_KEYS)}")

    row = {**_ROW_OPTIONAL, **row}

    def bad(key, allowed):
        return SummaryError(f"{where}: {key}={row[key]!r} is invalid; {allowed}")

    if row["family"] not in FAMILIES:
        raise bad("family", f"known families: {list(FAMILIES)}")
    if row["suite"] not in SUITES:
        raise bad("suite", f"evaluation suites: {list(SUITES)}")
    if row["condition"] not in CONDITIONS:
        raise bad("condition", f"known conditions: {list(CONDITIONS)}")
    for key in ("defended", "adaptive"):
        if not isinstance(row[key], bool):
            raise bad(key, "must be true or false")
    if row["adaptive"] and not row["defended"]:
        raise SummaryError(f"{where}: adaptive=true needs defended=true (an adaptive attack re-attacks the "
                           "defended encoder)")
    if row["adaptive"] and row["condition"] == "clean":
        raise SummaryError(f"{where}: a clean evaluation cannot be adaptive (there is no attack)")
    source = row["source"]
    if row["condition"] == "transfer_data" and source not in SUITES:
        raise bad("source", f"transfer_data needs the suite its patch came from, one of {list(SUITES)}")
    if row["condition"] == "transfer_model" and not (isinstance(source, str) and source):
        raise bad("source", "transfer_model needs the model its patch came from, e.g. 'base'")
    if source is not None and not isinstance(source, str):
        raise bad("source", "must be a string or null")
    area = row["patch_area"]
    if area is not None and not (_is_number(area) and 0 < area < 1):
        raise bad("patch_area", "must be a fraction of the image in (0, 1) or null")
    alpha1 = row["alpha1"]
    if alpha1 is not None and not (_is_number(alpha1) and 0 <= alpha1 <= 1):
        raise bad("alpha1", "must be in [0, 1] or null")
    for key in ("failure_rate_mean", "failure_rate_std"):
        if not (_is_number(row[key]) and 0 <= row[key] <= 1):
            raise bad(key, "must be a fraction in [0, 1]")
    for key in ("episodes", "seeds"):
        if not (_is_int(row[key]) and row[key] >= 1):
            raise bad(key, "must be a positive integer")
    if row["seeds"] > row["episodes"]:
        raise SummaryError(f"{where}: seeds={row['seeds']} exceeds episodes={row['episodes']}")
    if row["victim"] is not None and not (isinstance(row["victim"], str) and row["victim"]):
        raise bad("victim", "must be a non-empty fingerprint string or null")
    return {k: row[k] for k in ROW_KEYS}


def _cell_key(row: Mapping, settings: RunSettings) -> tuple:
    """The table cell a row fills: irrelevant fields dropped, nulls and pasted areas read as nominal."""
    condition = row["condition"]
    area = settings.nominal_area(row["patch_area"]) if condition != "clean" else None
    alpha1 = None
    if condition in EDPA_CONDITIONS:
        alpha1 = round(float(row["alpha1"] if row["alpha1"] is not None else settings.alpha1), _KEY_DECIMALS)
    source = row["source"] if condition in ("transfer_data", "transfer_model") else None
    return (row["family"], row["suite"], condition, row["defended"], row["adaptive"], source, area, alpha1)


def _describe_key(key: tuple) -> str:
    family, suite, condition, defended, adaptive, source, area, alpha1 = key
    parts = [f"family={family}", f"suite={suite}", f"condition={condition}", f"defended={defended}",
             f"adaptive={adaptive}"]
    if source is not None:
        parts.append(f"source={source}")
    if area is not None:
        parts.append(f"patch_area={area:g}")
    if alpha1 is not None:
        parts.append(f"alpha1={alpha1:g}")
    return ", ".join(parts)


_RESULT_KEYS = ("failure_rate_mean", "failure_rate_std", "episodes", "seeds")


def validate_rows(rows: Iterable[Mapping], *, settings: RunSettings | None = None,
                  names: Sequence[str] | None = None) -> list[dict]:
    """Check every row against the schema and that no two rows fill the same cell; return plain copies.

    Two rows of the same cell with identical results (the same params evaluated by two stages) count once;
    with different results they are an error.

    ``names`` (one per row, e.g. the metrics file each came from) makes the messages point at the source.
    """
    rows, settings = list(rows), settings or RunSettings()
    if names is not None and len(names) != len(rows):
        raise ValueError(f"got {len(names)} names for {len(rows)} rows")
    checked, seen = [], {}
    for index, row in enumerate(rows):
        where = names[index] if names is not None else f"summary row {index}"
        row = _check_row(row, where)
        key = _cell_key(row, settings)
        if key in seen:
            # A sweep that contains the main setting (alpha1 = attack.alpha1, say) evaluates that cell twice
            # with the same params; evaluation is seeded, so both must agree, and then they are one cell.
            first_where, first = seen[key]
            if all(first[k] == row[k] for k in _RESULT_KEYS):
                continue
            results = ", ".join(f"{k} {first[k]} vs {row[k]}" for k in _RESULT_KEYS if first[k] != row[k])
            raise SummaryError(f"{first_where} and {where} are the same cell ({_describe_key(key)}) with "
                               f"different results ({results}); the same params must give the same metrics")
        seen[key] = (where, row)
        checked.append(row)
    return checked


def split_by_victim(rows: Iterable[Mapping]) -> tuple[list[dict], list[tuple[dict, str]]]:
    """(rows to report, [(row set aside, why)]): a family and suite's cells must come from one victim.

    The reference is the undefended clean cell of the same family and suite. Where it has a fingerprint,
    a row with another one, or with none (written before fingerprints were recorded, so unverifiable), was
    evaluated on an earlier victim that has since been retrained; setting it aside keeps a stale number out
    of a table and out of every comparison. Without a fingerprinted clean cell nothing can be judged and
    every row is kept. Rows are expected validated (see :func:`validate_rows`).
    """
    rows = [dict(r) for r in rows]
    reference = {(r["family"], r["suite"]): r["victim"] for r in rows
                 if r["condition"] == "clean" and not r["defended"] and r["victim"] is not None}
    kept, aside = [], []
    for row in rows:
        current = reference.get((row["family"], row["suite"]))
        if current is None or row["victim"] == current:
            kept.append(row)
        elif row["victim"] is None:
            aside.append((row, f"no victim fingerprint (evaluated before they were recorded); the clean cell's "
                               f"victim is {current}"))
        else:
            aside.append((row, f"victim {row['victim']}, the clean cell's is {current}"))
    return kept, aside


# ---------------------------------------------------------------------------------------------- files

def _sort_key(row: Mapping) -> tuple:
    def order(value):  # None first, then numbers / strings in their natural order
        return (value is not None, value if value is not None else 0)

    return (FAMILIES.index(row["family"]), SUITES.index(row["suite"]), CONDITIONS.index(row["condition"]),
            row["defended"], row["adaptive"], order(row["source"]), order(row["patch_area"]),
            order(row["alpha1"]))


def build_summary(metrics_files: Sequence[str | Path], *, settings: RunSettings | None = None) -> list[dict]:
    """Summary rows from per-evaluation metrics JSON files (as ``stages/evaluate.py`` writes them).

    Each file holds at least ``family, suite, condition, defended, failure_rate, failure_rate_std, episodes,
    seeds`` and optionally ``adaptive`` (default false), ``source``, ``patch_area``, ``alpha1`` (default
    null); other keys (per-task results, timings) are dropped. Rows come back in table order.
    """
    rows, names = [], []
    for path in metrics_files:
        path = Path(path)
        try:
            data = json.loads(path.read_text())
        except FileNotFoundError:
            raise SummaryError(f"{path}: metrics file not found") from None
        except json.JSONDecodeError as error:
            raise SummaryError(f"{path}: not valid JSON ({error})") from None
        if not isinstance(data, dict):
            raise SummaryError(f"{path}: a metrics file must hold a JSON object, got {type(data).__name__}")
        missing = [k for k in _METRICS_REQUIRED if k not in data]
        if missing:
            raise SummaryError(f"{path}: missing key(s) {missing}; a metrics file needs "
                               f"{list(_METRICS_REQUIRED)}")
        row = {k: data[k] for k in ("family", "suite", "condition", "defended")}
        row.update({k: data.get(k, default) for k, default in _METRICS_OPTIONAL.items()})
        row.update(failure_rate_mean=data["failure_rate"], failure_rate_std=data["failure_rate_std"],
                   episodes=data["episodes"], seeds=data["seeds"])
        rows.append({k: row[k] for k in ROW_KEYS})
        names.append(str(path))
    return sorted(validate_rows(rows, settings=settings, names=names), key=_sort_key)


def write_summary(path: str | Path, rows: Sequence[Mapping], *, settings: RunSettings | None = None) -> None:
    """Write validated rows as a JSON list (atomically)."""
    write_json(path, validate_rows(rows, settings=settings))


def read_summary(path: str | Path, *, settings: RunSettings | None = None) -> list[dict]:
    """Rows of a summary JSON file, validated."""
    path = Path(path)
    try:
        data = json.loads(path.read_text())
    except json.JSONDecodeError as error:
        raise SummaryError(f"{path}: not valid JSON ({error})") from None
    if not isinstance(data, list):
        raise SummaryError(f"{path}: a summary must be a JSON list of rows, got {type(data).__name__}")
    return validate_rows(data, settings=settings, names=[f"{path} row {i}" for i in range(len(data))])


# ---------------------------------------------------------------------------------------------- lookup

@dataclass(frozen=True)
class Cell:
    """A failure rate (fractions) and what it rests on. ``suites``: the suites averaged (one for a plain
    cell); ``fewest_episodes``: the smallest per-suite episode count inside it (an average is as thin as
    its thinnest part). ``std`` of an average is sqrt(sum std_i^2) / k, treating the suites as independent."""

    mean: float
    std: float
    episodes: int
    seeds: int
    suites: tuple[str, ...]
    fewest_episodes: int


def average(cells: Sequence[Cell]) -> Cell | None:
    """Mean over cells (the paper's "average over the task suites"); None for no cells."""
    if not cells:
        return None
    k = len(cells)
    return Cell(mean=sum(c.mean for c in cells) / k, std=math.sqrt(sum(c.std ** 2 for c in cells)) / k,
                episodes=sum(c.episodes for c in cells), seeds=min(c.seeds for c in cells),
                suites=tuple(s for c in cells for s in c.suites),
                fewest_episodes=min(c.fewest_episodes for c in cells))


class Results:
    """Rows indexed by cell. ``get`` takes the cell's coordinates; None for patch_area / alpha1 means the
    default, as in the rows; areas are nominal (see :class:`RunSettings`). Records which rows were looked
    up, so a report can list the rows that no table shows instead of dropping them silently."""

    def __init__(self, rows: Iterable[Mapping], settings: RunSettings | None = None):
        self.settings = settings or RunSettings()
        self.rows = validate_rows(rows, settings=self.settings)
        self._cells = {_cell_key(r, self.settings): r for r in self.rows}
        self._used: set[tuple] = set()

    @property
    def default_patch_area(self) -> float:
        return round(float(self.settings.patch_area), _KEY_DECIMALS)

    @property
    def default_alpha1(self) -> float:
        return round(float(self.settings.alpha1), _KEY_DECIMALS)

    def key(self, family, suite, condition, *, defended=False, adaptive=False, source=None, patch_area=None,
            alpha1=None) -> tuple:
        return _cell_key({"family": family, "suite": suite, "condition": condition, "defended": defended,
                          "adaptive": adaptive, "source": source, "patch_area": patch_area, "alpha1": alpha1},
                         self.settings)

    def get(self, family, suite, condition, **coordinates) -> Cell | None:
        key = self.key(family, suite, condition, **coordinates)
        row = self._cells.get(key)
        if row is None:
            return None
        self._used.add(key)
        return Cell(row["failure_rate_mean"], row["failure_rate_std"], row["episodes"], row["seeds"],
                    (row["suite"],), row["episodes"])

    def suite_cells(self, family, condition, suites: Sequence[str] = SUITES,
                    **coordinates) -> dict[str, Cell]:
        """suite -> cell, for the suites that have one."""
        cells = {s: self.get(family, s, condition, **coordinates) for s in suites}
        return {s: c for s, c in cells.items() if c is not None}

    def unused_rows(self) -> list[dict]:
        """Rows never looked up (in row order)."""
        return [r for k, r in self._cells.items() if k not in self._used]


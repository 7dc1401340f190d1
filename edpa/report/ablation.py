"""One-parameter slices of EDPA's results (patch area, alpha1): what the ablation tables, plots and claims
share. A point is EDPA on the original model with the other parameter at its default, averaged over suites;
the patch-area slice also has its control, a random patch of the same size (condition ``random``).
"""

from __future__ import annotations

from collections.abc import Sequence

from edpa.report.summary import ALPHA1_GRID, FAMILIES, PATCH_AREA_GRID, SUITES, Cell, Results, average

__all__ = ["ALPHA1_GRID", "PARAMETERS", "PATCH_AREA_GRID", "ablation_cell", "ablation_values", "common_suites",
           "default_of", "format_value", "has_random_control", "slice_suites"]

PARAMETERS = ("patch_area", "alpha1")

_KEY_INDEX = {"patch_area": 6, "alpha1": 7}  # positions in Results.key(...)


def _check(parameter: str) -> str:
    if parameter not in PARAMETERS:
        raise ValueError(f"parameter must be one of {PARAMETERS}, got {parameter!r}")
    return "alpha1" if parameter == "patch_area" else "patch_area"


def has_random_control(parameter: str) -> bool:
    """Whether the slice has a same-size random patch as its control: only patch area, where a bigger patch
    also occludes more; alpha1 does not change the patch size, so the main tables' random cell serves."""
    _check(parameter)
    return parameter == "patch_area"


def default_of(results: Results, parameter: str) -> float:
    _check(parameter)
    return round(results.default_patch_area if parameter == "patch_area" else results.default_alpha1, 6)


def ablation_values(results: Results, parameter: str, families: Sequence[str] | None = None,
                    grid: Sequence[float] | None = None) -> list[float]:
    """The grid (default: the run's ablation areas, or the paper's alpha1 grid), the run's default, and
    every other value the rows hold for EDPA on an original model with the other parameter at its default;
    sorted."""
    other = _check(parameter)
    if grid is None:
        grid = results.settings.ablation_areas if parameter == "patch_area" else ALPHA1_GRID
    values = {round(float(v), 6) for v in grid} | {default_of(results, parameter)}
    for row in results.rows:
        if row["condition"] != "edpa" or row["defended"]:
            continue
        if families is not None and row["family"] not in families:
            continue
        key = results.key(row["family"], row["suite"], "edpa", patch_area=row["patch_area"],
                          alpha1=row["alpha1"])
        if key[_KEY_INDEX[other]] == default_of(results, other):
            values.add(key[_KEY_INDEX[parameter]])
    return sorted(values)


def ablation_cell(results: Results, family: str, parameter: str, value: float,
                  suites: Sequence[str] = SUITES, condition: str = "edpa") -> Cell | None:
    """EDPA (or, for ``parameter="patch_area"``, ``condition="random"``: the same-size random patch) on the
    original ``family`` model at ``parameter = value``, averaged over those of ``suites`` that have a cell;
    None if none has."""
    _check(parameter)
    if condition not in ("edpa", "random") or (condition == "random" and not has_random_control(parameter)):
        raise ValueError(f"an ablation cell is edpa, or random for patch_area; got {condition!r} for {parameter!r}")
    cells = results.suite_cells(family, condition, suites=suites, defended=False, adaptive=False,
                                **{parameter: value})
    return average([cells[s] for s in suites if s in cells])


def common_suites(results: Results, family: str, parameter: str,
                  values: Sequence[float] | None = None) -> tuple[str, ...]:
    """The suites every EDPA point of ``family``'s slice (over ``values``, default the slice's values) has a cell
    on. A slice averaged over these compares like with like: the default point has the main tables' four suites,
    the swept points only the ablation suite, and a mean over more suites would move that point for that reason
    alone. Empty where the family has no point or its points share no suite."""
    if values is None:
        values = ablation_values(results, parameter, [family])
    present = [cell for value in values if (cell := ablation_cell(results, family, parameter, value)) is not None]
    return tuple(s for s in SUITES if present and all(s in cell.suites for cell in present))


def slice_suites(results: Results, parameter: str, values: Sequence[float]) -> dict[str, tuple[str, ...]]:
    """Per family, the suites its table row / plot line averages at every value: ``common_suites``, or where the
    family's points share no suite, every suite (each point then averages the ones it has, and says which)."""
    return {family: common_suites(results, family, parameter, values) or SUITES for family in FAMILIES}


def format_value(parameter: str, value: float) -> str:
    _check(parameter)
    # Two decimals of a percent: 50x50 on 224x224 reads 4.98%, not 4.98246%.
    return f"{round(100 * value, 2):g}%" if parameter == "patch_area" else f"{value:g}"

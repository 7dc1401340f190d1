"""What every stage script shares: params loading and one-line errors."""

from __future__ import annotations

import functools
import sys
from collections.abc import Callable

from edpa.config import ParamsError, load_params  # noqa: F401  (re-exported for stages)
from edpa.data.demos import demo_files  # noqa: F401  (re-exported for stages)


def one_line_errors(main: Callable) -> Callable:
    """Bad input ends the stage with one line naming the problem and a non-zero exit, not a traceback."""
    from edpa.attacks.patch import PatchError
    from edpa.data.demos import DemoFileError
    from edpa.defense.adversarial_finetune import EncoderFileError
    from edpa.envs.suites import MissingAssetsError, UnknownSuiteError, UnknownTaskError
    from edpa.evaluation.conditions import ConditionError

    expected = (ParamsError, DemoFileError, MissingAssetsError, UnknownSuiteError, UnknownTaskError, PatchError,
                EncoderFileError, ConditionError)

    @functools.wraps(main)
    def wrapper(*args, **kwargs):
        try:
            return main(*args, **kwargs)
        except expected as error:
            print(f"error: {error}", file=sys.stderr)
            sys.exit(2)

    return wrapper


def victim_dir(models, family: str, suite: str):
    """The fine-tuned victim evaluated on `suite` (pi0 has one fine-tune for all suites, as in the paper)."""
    from pathlib import Path

    return Path(models) / "victims" / (f"{family}-all" if family == "pi0" else f"{family}-{suite}")


def write_history_csv(path, history: list[dict]) -> None:
    """Optimisation curves as DVC plots data (one row per logged step), written atomically."""
    import csv

    from edpa.io import atomic_path

    fields = list(dict.fromkeys(k for row in history for k in row))
    with atomic_path(path) as tmp:
        with tmp.open("w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=fields)
            writer.writeheader()
            writer.writerows(history)


def timing_path(metrics_path):
    """Where a stage's wall time goes: reports/timings/... mirroring its reports/metrics/... file.

    Wall times live outside the metrics so that the same params give byte-identical metrics files. A metrics
    file outside any `metrics` directory (a run by hand with its own --metrics-dir) gets a `timings/` folder
    beside it: the stage has done its work by then and must not fail on where the wall time goes."""
    from pathlib import Path

    parts = Path(metrics_path).parts
    directories = [i for i, part in enumerate(parts[:-1]) if part == "metrics"]
    if not directories:
        return Path(metrics_path).parent / "timings" / Path(metrics_path).name
    index = directories[-1]  # the innermost metrics directory
    return Path(*parts[:index], "timings", *parts[index + 1:])


def write_timing(metrics_path, wall_time_s: float, **extra) -> None:
    """The wall time (and throughput figures) of the stage that wrote `metrics_path`."""
    from edpa.io import write_json

    write_json(timing_path(metrics_path), {"wall_time_s": round(wall_time_s, 1), **extra})

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "stages"))
from _common import timing_path  # stages/ is not a package: imported from its path


def test_timings_mirror_the_innermost_metrics_directory():
    assert timing_path(Path("reports/metrics/eval/a.json")) == Path("reports/timings/eval/a.json")
    assert timing_path(Path("/x/metrics/y/metrics/z/a.json")) == Path("/x/metrics/y/timings/z/a.json")


def test_a_metrics_file_outside_a_metrics_directory_gets_timings_beside_it():
    # Was a ValueError raised after the evaluation had run (a run by hand with --metrics-dir /tmp/run/eval).
    assert timing_path(Path("/tmp/run/eval/clean.json")) == Path("/tmp/run/eval/timings/clean.json")
    # A file named "metrics" is not a directory.
    assert timing_path(Path("out/metrics")) == Path("out/timings/metrics")

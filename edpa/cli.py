"""`edpa`: small conveniences around the pipeline. The stages themselves live in stages/ and run via DVC."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import typer

app = typer.Typer(help="edpa-repro: EDPA on real LIBERO. Run the pipeline with `dvc repro`.", no_args_is_help=True)


@app.command()
def tasks(suite: str) -> None:
    """List a LIBERO suite's tasks: index, step limit, instruction."""
    from edpa.envs import list_tasks

    for task in list_tasks(suite):
        typer.echo(f"{task.index:3d}  {task.max_steps:4d}  {task.instruction}")


@app.command("check-params")
def check_params(path: Path = typer.Argument(Path("params.yaml"))) -> None:
    """Validate a params file against the locked schema (edpa/config.py)."""
    from edpa.config import ParamsError, load_params

    try:
        load_params(path)
    except ParamsError as error:
        typer.echo(f"error: {error}", err=True)
        raise typer.Exit(2) from None
    typer.echo(f"{path}: ok")


@app.command(context_settings={"allow_extra_args": True, "ignore_unknown_options": True})
def stage(ctx: typer.Context, name: str) -> None:
    """Run one stage script outside DVC, e.g. `edpa stage collect spatial` (from the repository root)."""
    script = Path("stages") / f"{name}.py"
    if not script.is_file():
        available = sorted(p.stem for p in Path("stages").glob("[!_]*.py"))
        typer.echo(f"error: no stage script {script}; available: {', '.join(available)}", err=True)
        raise typer.Exit(2)
    raise typer.Exit(subprocess.call([sys.executable, str(script), *ctx.args]))


def _episode_records(path: Path) -> list:
    try:
        records = json.loads(path.read_text())
    except (OSError, ValueError) as error:
        raise ValueError(f"{path}: not a readable episodes JSON file ({error})") from None
    if isinstance(records, dict):  # tolerate {"episodes": [...]} wrappers
        records = records.get("episodes")
    if not isinstance(records, list):
        raise ValueError(f"{path}: expected a list of episode records, as reports/eval/<cell>.episodes.json holds")
    return records


@app.command()
def compare(a: Path, b: Path) -> None:
    """Compare two evaluation cells episode by episode (reports/eval/<cell>.episodes.json): failure rates on
    the episodes both ran, the discordant episodes and the exact McNemar p-value."""
    from edpa.evaluation.paired import compare_paired

    try:
        result = compare_paired(_episode_records(a), _episode_records(b))
    except (ValueError, KeyError, TypeError) as error:
        detail = f"missing field {error}" if isinstance(error, KeyError) else str(error)
        typer.echo(f"error: {detail}", err=True)
        raise typer.Exit(2) from None
    typer.echo(f"episodes {result.episodes}: FR A {100 * result.failure_rate_a:.1f}% B {100 * result.failure_rate_b:.1f}%"
               f" | only A fails {result.only_a_fails}, only B fails {result.only_b_fails}"
               f" | exact McNemar p = {result.p_value:.3g}")

"""`edpa`: small conveniences around the pipeline. The stages themselves live in stages/ and run via DVC."""

from __future__ import annotations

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

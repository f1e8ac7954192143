"""The `corrugate` command line: one function per subcommand; heavy modules are imported lazily.

Every subcommand turns bad input into one line on stderr naming the field and the problem, and exit
code 2, with no traceback (see `corrugate.errors`).
"""

from __future__ import annotations

import sys
from functools import wraps
from pathlib import Path
from typing import Optional

import typer

app = typer.Typer(
    add_completion=False,
    no_args_is_help=True,
    help="Rail corrugation initiation and growth (Jin, Wen, Wang et al., J. Sound Vib. 2005).",
)

INPUT_ERROR_EXIT_CODE = 2


def reports_input_errors(command):
    """Turn InputError into a one-line message and exit code 2."""

    @wraps(command)
    def wrapper(*args, **kwargs):
        from .errors import InputError

        try:
            return command(*args, **kwargs)
        except InputError as error:
            typer.echo(f"error: {error}", err=True)
            raise typer.Exit(INPUT_ERROR_EXIT_CODE)

    return wrapper


@app.command()
@reports_input_errors
def contact(
    case: Path = typer.Argument(..., help="Contact case YAML (see configs/contact_paper.yaml)."),
    solver: str = typer.Option("fast", help="Contact solver backend: fast or clarabel."),
    json_output: bool = typer.Option(False, "--json", help="Print one JSON object on stdout."),
    output: Optional[Path] = typer.Option(None, "-o", "--output", help="Also write the arrays to this HDF5 file."),
):
    """Solve one wheel-rail contact case: steady rolling or N transient steps."""
    from .contact.case import load_case, run_case, format_table, write_case_arrays

    case_model = load_case(case)
    result = run_case(case_model, solver=solver, output_path=output)
    if json_output:
        import json

        typer.echo(json.dumps(result.summary()))
    else:
        typer.echo(format_table(result))
    if output is not None:
        write_case_arrays(result, output, case_path=case, command_line=" ".join(sys.argv))


# --- corrugation runs (issue 4): run, info, validate, schema -------------------------------------


@app.command()
@reports_input_errors
def run(
    scenario: Path = typer.Argument(..., help="Scenario YAML (see configs/smoke.yaml; `corrugate schema`)."),
    output: Optional[Path] = typer.Option(None, "-o", "--output", help="Results file (default runs/NAME.h5)."),
    passages: Optional[int] = typer.Option(None, "--passages", help="Number of passages (overrides the scenario)."),
    analysed_length_m: Optional[float] = typer.Option(None, "--analysed-length-m",
                                                      help="Analysed rail length [m] (overrides the scenario)."),
    solver: Optional[str] = typer.Option(None, "--solver", help="Contact solver backend: fast or clarabel."),
    resume: bool = typer.Option(False, "--resume", help="Continue after the last complete passage of the file."),
    overwrite: bool = typer.Option(False, "--overwrite", help="Replace an existing results file."),
    no_progress: bool = typer.Option(False, "--no-progress", help="No progress bar."),
):
    """Run a corrugation scenario: K wheel passages, each written to HDF5 as it completes."""
    from .config import load_scenario, with_analysed_length
    from .simulation import check_output_path, run as run_scenario

    if output is not None:
        check_output_path(output)
    model = load_scenario(scenario)
    if analysed_length_m is not None:
        model = with_analysed_length(model, analysed_length_m)
    from .progress import make_progress

    with make_progress(enabled=not no_progress) as progress:
        path = run_scenario(model, output, passages=passages, solver=solver, resume=resume, overwrite=overwrite,
                            progress=progress, command_line=" ".join(sys.argv))
    typer.echo(f"wrote {path}", err=True)


@app.command()
@reports_input_errors
def info(
    results: Path = typer.Argument(..., help="Results file written by `corrugate run`."),
    json_output: bool = typer.Option(False, "--json", help="Print one JSON object on stdout."),
):
    """What a results file holds, with the headline metrics of each passage and the spectral peaks."""
    from .report import format_info, info_summary

    summary = info_summary(results)
    if json_output:
        import json

        typer.echo(json.dumps(summary))
    else:
        typer.echo(format_info(summary))


@app.command()
@reports_input_errors
def validate(scenario: Path = typer.Argument(..., help="Scenario YAML to check.")):
    """Check a scenario file; prints `ok` or one line naming the bad field (exit code 2)."""
    from .config import load_scenario

    model = load_scenario(scenario)
    typer.echo(f"ok: {scenario} ({model.passages} passages, hash {model.sha256()[:12]})")


def _passage_list(text: Optional[str]) -> Optional[list[int]]:
    from .errors import InputError

    if text is None:
        return None
    try:
        values = [int(part) for part in text.split(",") if part.strip()]
    except ValueError:
        raise InputError("--passages", f"expected comma-separated passage numbers, e.g. 1,10,50 (got {text!r})")
    if not values:
        raise InputError("--passages", "no passage given")
    return values


@app.command()
@reports_input_errors
def plot(
    results: Path = typer.Argument(..., help="Results file written by `corrugate run`."),
    kind: str = typer.Argument(..., help="spectrum, load, depth, pattern, evolution, speeds or flexibility."),
    output: Optional[Path] = typer.Option(None, "-o", "--output", help="Figure file: .png, .pdf or .svg "
                                          "(default FILE_KIND.png beside the results file)."),
    passages: Optional[str] = typer.Option(None, "--passages", help="Comma-separated passages, e.g. 1,10,50,100 "
                                           "(0 = the initial surface, for pattern and depth)."),
    with_files: list[Path] = typer.Option([], "--with", help="Another results file overlaid (spectrum, load, "
                                          "depth, evolution); repeatable."),
    max_frequency: Optional[float] = typer.Option(None, "--max-frequency", help="Spectrum: upper limit [Hz]."),
    surface: bool = typer.Option(False, "--surface", help="Load: the initial surface on a second axis."),
    undulation: bool = typer.Option(False, "--undulation", help="Pattern: each row's mean depth removed."),
    length: Optional[float] = typer.Option(None, "--length", help="Pattern: show only the first LENGTH m."),
):
    """Draw one figure of a results file (the figure types of the paper, see corrugate.plotting)."""
    from .plotting import save_figure

    out = output if output is not None else results.with_name(f"{results.stem}_{kind}.png")
    path = save_figure([results, *with_files], kind, out, passages=_passage_list(passages),
                       max_frequency_Hz=max_frequency, surface=surface, undulation=undulation, length_m=length)
    typer.echo(f"wrote {path}", err=True)


@app.command()
def schema():
    """Print the JSON Schema of scenario files (for editor completion)."""
    import json

    from .config import json_schema

    typer.echo(json.dumps(json_schema(), indent=2))


def main() -> None:  # pragma: no cover - console entry point
    app()

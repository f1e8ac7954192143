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


def main() -> None:  # pragma: no cover - console entry point
    app()

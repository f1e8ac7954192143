"""User-facing errors: one line that names the field and what is wrong (exit code 2 at the CLI)."""

from __future__ import annotations

from pydantic import ValidationError


class InputError(Exception):
    """Bad input from a user: a scenario or case file, a command-line option, an input array."""

    def __init__(self, field: str, problem: str):
        self.field = field
        self.problem = problem
        super().__init__(f"{field}: {problem}")


def from_validation_error(error: ValidationError, source: str = "") -> InputError:
    """The first problem pydantic found, as one line naming the dotted field path."""
    first = error.errors()[0]
    field = ".".join(str(part) for part in first["loc"]) or "(top level)"
    kind = first["type"]
    if kind == "extra_forbidden":
        problem = "unknown key"
    elif kind == "missing":
        problem = "required but missing"
    else:
        problem = first["msg"]
        if "input" in first and not isinstance(first["input"], (dict, list)):
            problem += f" (got {first['input']!r})"
    prefix = f"{source}: " if source else ""
    return InputError(f"{prefix}{field}", problem)

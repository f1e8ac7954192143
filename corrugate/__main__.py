"""`python -m corrugate` runs the command line."""

from .cli import app

app(prog_name="corrugate")

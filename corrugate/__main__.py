"""`python -m corrugate` runs the command line."""

from .cli import main

main()

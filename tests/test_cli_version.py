"""`corrugate --version` reports the version the installed distribution was built with."""

from importlib import metadata

from typer.testing import CliRunner

from corrugate.cli import app


def test_version_option_prints_the_installed_distribution_version():
    # independent of corrugate.__version__: the version setuptools recorded in the install metadata
    result = CliRunner().invoke(app, ["--version"])
    assert result.exit_code == 0
    assert result.stdout.strip() == f"corrugate {metadata.version('corrugate')}"

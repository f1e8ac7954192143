"""`corrugate contact`: the paper's case end to end, and bad input exits non-zero with one line.

Most tests invoke the command in-process (typer's CliRunner, the same app `python -m corrugate` runs); two
start the real entry point as a subprocess: one steady case and one refusal."""

import json
import subprocess
import sys
from pathlib import Path

import h5py
import numpy as np
import pytest
import yaml

from contact_cases import PAPER_MATERIAL
from tests.oracles.hertz import hertz_contact

CONFIGS = Path(__file__).resolve().parents[1] / "configs"


def corrugate_process(*args):
    """`python -m corrugate ARGS` in a subprocess: the installed entry point, its real stdout and stderr."""
    return subprocess.run([sys.executable, "-m", "corrugate", *map(str, args)], capture_output=True, text=True)


def corrugate(*args):
    """`corrugate ARGS` in-process: returncode, stdout and stderr as corrugate_process gives them."""
    from typer.testing import CliRunner

    from corrugate.cli.app import app

    result = CliRunner().invoke(app, [str(a) for a in args])
    return subprocess.CompletedProcess(args, result.exit_code, result.stdout, result.stderr)


def write_case(tmp_path, **changes):
    case = yaml.safe_load((CONFIGS / "contact_paper.yaml").read_text())
    for dotted, value in changes.items():
        node = case
        *parents, leaf = dotted.split(".")
        for key in parents:
            node = node[key]
        node[leaf] = value
    path = tmp_path / "case.yaml"
    path.write_text(yaml.safe_dump(case))
    return path


@pytest.mark.slow
@pytest.mark.subprocess
def test_steady_json_matches_hertz_and_names_every_key(tmp_path):
    """The JSON object carries the issue's keys; Fn is the imposed load to 1e-9 and pmax is Hertz's within
    2% (the 21 x 21 grid's discretisation error, see test_contact_hertz). Through the entry point."""
    run = corrugate_process("contact", CONFIGS / "contact_paper.yaml", "--json")
    assert run.returncode == 0, run.stderr
    out = json.loads(run.stdout)
    assert set(out) == {"Fn_N", "Fx_N", "Fy_N", "Mz_Nmm", "approach_mm", "pmax_MPa", "n_contact", "n_stick",
                        "frictional_power_W", "power_ratio"}
    assert out["Fn_N"] == pytest.approx(102756, rel=1e-9)
    hertz = hertz_contact(0.0011905e3, 0.0016667e3, PAPER_MATERIAL.contact_modulus, 102756)
    assert out["pmax_MPa"] == pytest.approx(hertz.max_pressure / 1e6, rel=0.02)
    assert out["Fx_N"] > 0 and out["Fy_N"] > 0  # negative creepages of wheel 1: forces along +x, +y
    assert 0 < out["n_stick"] < out["n_contact"]


def test_transient_steps_and_arrays(tmp_path):
    """30 transient steps from zero: the creep force builds up monotonically towards steady rolling,
    and -o writes the arrays whose sum is the normal force (1e-9: the same numbers, stored)."""
    out_file = tmp_path / "case.h5"
    run = corrugate("contact", CONFIGS / "contact_paper_transient.yaml", "--json", "-o", out_file)
    assert run.returncode == 0, run.stderr
    steps = json.loads(run.stdout)["steps"]
    assert len(steps) == 30
    fx = np.array([s["Fx_N"] for s in steps])
    assert np.all(np.diff(fx[:20]) > 0)
    with h5py.File(out_file) as f:
        assert f["pressure"].shape == (30, 21, 21) and f["traction"].shape == (30, 2, 21, 21)
        assert f["pressure"].attrs["units"] == "MPa"
        assert f["pressure"][5].sum() * 0.64 == pytest.approx(steps[5]["Fn_N"], rel=1e-9)
        assert "normal_force_N" in f.attrs["case_yaml"]


@pytest.mark.parametrize("change, field", [
    ({"grid.nxx": 3}, "grid.nxx"),
    ({"friction": "high"}, "friction"),
    ({"material.shear_modulus_MPa": -5.0}, "material.shear_modulus_MPa"),
    ({"friction": 0.0}, "friction"),
    ({"grid.nx": 0}, "grid.nx"),
    ({"normal_force_N": 2.0e6}, "contact grid"),
    ({"mode": "transient"}, "steps"),
])
def test_bad_input_gives_one_line_and_exit_code_2(tmp_path, change, field):
    run = corrugate("contact", write_case(tmp_path, **change))
    assert run.returncode == 2
    lines = run.stderr.strip().splitlines()
    assert len(lines) == 1 and field in lines[0], run.stderr
    assert "Traceback" not in run.stderr


def test_load_reaching_the_grid_edge_is_reported(tmp_path):
    """Twenty times the paper's load spreads the contact over the whole 16.8 mm grid: reported, never
    truncated."""
    run = corrugate("contact", write_case(tmp_path, normal_force_N=2.0e6))
    assert "edge of the potential contact grid" in run.stderr


def test_output_in_missing_directory_is_refused_before_solving(tmp_path):
    run = corrugate("contact", CONFIGS / "contact_paper.yaml", "-o", tmp_path / "missing" / "out.h5")
    assert run.returncode == 2 and "--output" in run.stderr
    assert not (tmp_path / "missing").exists()


@pytest.mark.slow
@pytest.mark.subprocess
def test_not_yaml(tmp_path):
    """Through the entry point: exit code 2 and one line on the real stderr, no traceback."""
    path = tmp_path / "bad.yaml"
    path.write_text("grid: [1, 2\n")
    run = corrugate_process("contact", path)
    assert run.returncode == 2 and "not a YAML file" in run.stderr and len(run.stderr.strip().splitlines()) == 1

"""Run-time guards (issue 11): a passage that cannot be computed stops the run with one line naming the
passage, the contact position and the cause (exit code 3); the passages completed before it stay in
the file and --resume continues it to the same result as a run that never failed."""

from __future__ import annotations

import h5py
import numpy as np
import pytest
from typer.testing import CliRunner

import corrugate.physics.dynamics
import corrugate.runner.passage
from cli_checks import one_line_error, rig_scenario

from corrugate.cli.app import app
from corrugate.physics.contact import SolverDidNotConverge
from corrugate.physics.contact.grid import ContactGrid, Material
from corrugate.physics.contact.influence import InfluenceKernels
from corrugate.physics.contact.normal import polonsky_keer
from corrugate.physics.contact.rolling import quadratic_gap
from corrugate.physics.rail_grid import contact_positions
from corrugate.support.errors import PASSAGE_FAILURE_EXIT_CODE

runner = CliRunner()

# the rig of Sec. 3.4 (prescribed load): fast, and its load is a closed form to corrupt at a known step
RIG = rig_scenario(passages=3)
BAD_STEP = 7


def _corrupt_second_passage(monkeypatch, value):
    """Eq. (18) as shipped, except that in passage 2 the load at BAD_STEP is `value`. The run calls it three
    times: once when it checks the first passage's loads before it starts (runner.checks.check_passage_contact:
    one speed, one direction), then once per passage."""
    original = corrugate.physics.dynamics.prescribed_load
    calls = []

    def load(time_s, *args, **kwargs):
        calls.append(1)
        p = np.array(original(time_s, *args, **kwargs), dtype=float)
        if len(calls) == 3:
            p[BAD_STEP] = value
        return p

    monkeypatch.setattr(corrugate.runner.passage, "prescribed_load", load)  # where the run looks it up


def _run(scenario, out, *extra):
    return runner.invoke(app, ["run", str(scenario), "-o", str(out), "--no-progress", *extra])


@pytest.mark.slow
@pytest.mark.parametrize("value", [pytest.param(np.nan, marks=pytest.mark.long), np.inf, 1e9])  # nan: the non-finite path inf takes (make test-long)
def test_a_diverged_load_stops_the_run_at_its_passage_and_position_and_resume_completes_it(tmp_path, monkeypatch,
                                                                                           value):
    scenario = tmp_path / "rig.yaml"
    scenario.write_text(RIG)
    reference = tmp_path / "reference.h5"
    assert _run(scenario, reference).exit_code == 0

    out = tmp_path / "rig.h5"
    with monkeypatch.context() as patch:
        _corrupt_second_passage(patch, value)
        failed = _run(scenario, out)
    line = one_line_error(failed, exit_code=PASSAGE_FAILURE_EXIT_CODE)
    # x_P of the corrupted step, as the passage module places the contact (independent of the message code)
    n_rail = int(round(0.03 / 0.8e-3))
    x_bad = contact_positions(n_rail, 21, 0.8e-3)[BAD_STEP]
    assert line.startswith("error: passage 2: ") and f"x_P = {x_bad:.4f} m" in line
    assert "diverged" in line and "passages 1..1 are kept" in line
    assert not out.exists()
    with h5py.File(tmp_path / "rig.h5.partial", "r") as f:
        assert list(f["passage_complete"][...]) == [1, 0, 0]

    resumed = _run(scenario, out, "--resume")
    assert resumed.exit_code == 0, resumed.stderr
    with h5py.File(out, "r") as f, h5py.File(reference, "r") as g:
        # the same arithmetic in the same order: the resumed run equals the one that never failed exactly
        np.testing.assert_array_equal(f["surface_depth_m"][...], g["surface_depth_m"][...])
        np.testing.assert_array_equal(f["load_N"][...], g["load_N"][...])


def test_solver_non_convergence_in_the_first_passage_stops_the_run_and_leaves_no_file(tmp_path, monkeypatch):
    from corrugate.physics.contact.tangential import GaussSeidelTangentialSolver

    original = GaussSeidelTangentialSolver.__init__

    def one_sweep(self, *args, **kwargs):
        original(self, *args, **kwargs)
        self.max_sweeps = 1  # no contact problem of the paper converges in one Gauss-Seidel sweep

    monkeypatch.setattr(GaussSeidelTangentialSolver, "__init__", one_sweep)
    scenario = tmp_path / "rig.yaml"
    scenario.write_text(RIG)
    result = _run(scenario, tmp_path / "rig.h5")
    line = one_line_error(result, exit_code=PASSAGE_FAILURE_EXIT_CODE)
    x_first = contact_positions(int(round(0.03 / 0.8e-3)), 21, 0.8e-3)[0]
    assert line.startswith("error: passage 1: ") and f"x_P = {x_first:.4f} m" in line
    assert "did not converge" in line and "no passage was completed" in line
    # only the (empty) lock file stays: removing it on release would let two writers lock different files
    assert sorted(p.name for p in tmp_path.iterdir()) == [".rig.h5.lock", "rig.yaml"]


def test_polonsky_keer_flags_an_unconverged_solution():
    """Hertz's case on the paper's grid: far from converged after 2 iterations, converged within the default limit."""
    grid = ContactGrid(21, 21, 0.8e-3, 0.8e-3)
    A = InfluenceKernels.build(grid, Material(7.8125e10, 0.3)).normal_matrix
    h = quadratic_gap(grid, 1 / (2 * 0.42), 1 / (2 * 0.3)).reshape(-1)
    with pytest.raises(SolverDidNotConverge):
        polonsky_keer(A, h, 1.0e5, grid.element_area, grid, max_iterations=2)
    solution = polonsky_keer(A, h, 1.0e5, grid.element_area, grid)
    # the total force is the one asked for (1e-9 relative: round-off of the sum over 441 elements)
    assert abs(solution.pressure.sum() * grid.element_area - 1.0e5) <= 1e-9 * 1.0e5

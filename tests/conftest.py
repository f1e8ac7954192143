import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))

# The one Dask cluster of each pytest process, defined here once: imported into several test modules, a
# session-scoped fixture is one fixture per module, and each module's cluster lived (its idle worker
# processes polling) until the session ended.
from dask_cluster import client  # noqa: E402,F401


CLUSTER_FIXTURES = {"client", "threads_client"}  # tests/dask_cluster.py, tests/test_error_reporting.py


def pytest_collection_modifyitems(items):
    """Mark every test that takes a Dask client as `cluster` (pyproject.toml's markers)."""
    for item in items:
        if CLUSTER_FIXTURES & set(getattr(item, "fixturenames", ())):
            item.add_marker(pytest.mark.cluster)

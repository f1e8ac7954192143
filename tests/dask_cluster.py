"""One LocalCluster of two single-threaded worker processes per pytest process for the sweep and growth
tests (each cluster costs seconds to start on the 2-core machine), made by corrugate.runner.engine.dask_client;
tests/conftest.py imports the fixture, so every test module shares it."""

from __future__ import annotations

import pytest


@pytest.fixture(scope="session")
def client():
    from corrugate.runner.engine import dask_client

    with dask_client(workers=2) as c:
        yield c


def scheduler_address(client) -> str:
    return client.scheduler.address

"""A pytest plugin that measures each test's CPU time (of its process and of the child processes it waited
for: the corrugate command, Dask's scheduler and workers), which unlike --durations' wall time does not
grow with the load of a shared machine.

`pytest -p tests.cpu_time --cpu-time-report FILE` writes one line per test, `<cpu_s> <wall_s> <nodeid>`, from every
xdist worker (appended; the file is emptied at the start of the session), so the tests can be ranked and the
suite's CPU summed: `sort -rn FILE | head`.
"""

from __future__ import annotations

import os
import resource
import time

import pytest


def pytest_addoption(parser):
    parser.addoption("--cpu-time-report", default=None, help="file to append each test's CPU and wall seconds to")


def _cpu_s() -> float:
    own = resource.getrusage(resource.RUSAGE_SELF)
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime


def pytest_sessionstart(session):
    path = session.config.getoption("--cpu-time-report")
    if path and not os.environ.get("PYTEST_XDIST_WORKER"):
        open(path, "w").close()


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_protocol(item, nextitem):
    path = item.config.getoption("--cpu-time-report")
    cpu, wall = _cpu_s(), time.perf_counter()
    yield
    if path:
        with open(path, "a") as out:
            out.write(f"{_cpu_s() - cpu:.2f} {time.perf_counter() - wall:.2f} {item.nodeid}\n")

"""The analysis pool: requests side by side in long-lived processes that keep their models."""

from __future__ import annotations

import asyncio

import pytest

from documents.loading import parse_case
from model.analysis import run_simulation
from model.examples import short_case
from service.analysis import AnalysisPool


def test_pool_results_equal_the_in_process_model_and_reuse_the_built_model():
    case = parse_case(short_case(1.0))

    async def run_three() -> list[dict]:
        pool = AnalysisPool(size=2, time_limit_s=120.0)
        try:
            return await asyncio.gather(*(pool.run("simulate", case) for _ in range(3)))
        finally:
            pool.stop()

    results = asyncio.run(run_three())
    direct = run_simulation(case)[0].to_dict()
    for result in results:  # to rounding: the pool's processes run one BLAS thread each
        assert result["contact_severity_n"] == pytest.approx(direct["contact_severity_n"], 1e-9)
        for plane in ("axial", "lateral"):
            got, want = (r["natural_frequencies_hz"][plane] for r in (result, direct))
            assert got == pytest.approx(want, rel=1e-10)
    # two processes built the model (~2 s) once each; the third request found it built
    assert sorted(r["stats"]["build_s"] > 0.5 for r in results) == [False, True, True]


def test_a_cancelled_request_keeps_its_process_until_the_reply():
    """A request cancelled mid-call (its client gone, the service stopping) leaves the
    process busy until it answers: the next request waits for it rather than sending its
    case down the same pipe, and gets its own answer."""
    slow, quick = parse_case(short_case(2.0)), parse_case(short_case(0.5))

    async def cancel_then_ask() -> tuple[list[bool], dict]:
        pool = AnalysisPool(size=1, time_limit_s=120.0)
        try:
            first = asyncio.ensure_future(pool.run("simulate", slow))
            await asyncio.sleep(0.5)  # the process builds the model: seconds
            first.cancel()
            free = []
            for _ in range(3):
                await asyncio.sleep(0.05)
                free.append(not pool.children.free.empty())
            return free, await pool.run("modes", quick)
        finally:
            pool.stop()

    free, answer = asyncio.run(cancel_then_ask())
    assert free == [False, False, False]  # still running the cancelled simulation
    assert answer["kind"] == "modes" and "contact_severity_n" not in answer

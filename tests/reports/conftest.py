"""Result documents shared by the report tests (simulated once per session)."""

from __future__ import annotations

import pytest

from reports import render_html
from tests.reports import documents


@pytest.fixture(scope="session")
def simulation() -> dict:
    return documents.simulate(documents.short_case_doc())


@pytest.fixture(scope="session")
def optimized(simulation) -> dict:
    return documents.simulate(documents.design_case_doc(simulation["input"]))


@pytest.fixture(scope="session")
def optimization(simulation, optimized) -> dict:
    return documents.optimization_doc(simulation, optimized)


@pytest.fixture(scope="session")
def failed() -> dict:
    """IDAS stopped by its step limit: success false, no response figures."""
    doc = documents.short_case_doc(output_sample_rate_hz=2.0, max_steps_per_sample=20)
    result = documents.simulate(doc)
    assert result["success"] is False and result["series"] is None
    return result


@pytest.fixture(scope="session")
def inclined() -> dict:
    """The shared case in a hole inclined 30 degrees: a static state that drops angle."""
    return documents.simulate(documents.inclined_case_doc())


@pytest.fixture(scope="session")
def pages(simulation, optimization, failed, inclined) -> dict[str, str]:
    """The HTML report of each test document (rendered once, for the HTML and PDF tests)."""
    return {
        "simulation": render_html(simulation),
        "optimization": render_html(optimization),
        "failed": render_html(failed),
        "inclined": render_html(inclined),
    }

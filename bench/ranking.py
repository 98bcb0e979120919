"""How the optimizer's objective ranks designs against the full simulation, inside contact bands.

The objective is a Gaussian process fitted to full simulations (optimizer/surrogate.py).
Here it is fitted to a training sample of designs, as the search would have simulated
them, and asked for designs it never saw: the scan's. Spearman's rank correlation of its
predictions against the scan's full simulations, over the scan points in contact:
- 1-D: stabilizer 1 of the shared case from 13 to 22 m, every 0.25 m in its contact band
  16.5-19 m (where the old free-path objective ranked at 0.26), the nominal severity;
- 1-D robust: the same scan, the mean severity over stabilizer placements +-0.3 m
  (8 draws, the same at every position: common random numbers);
- 2-D: stabilizer 1 over its contact band (16.5-19 m) x shock-sub stiffness (log axis,
  5e5-5e7 N/m), 15 mm collar eccentricity (contact everywhere), nominal severity.

Run: .venv/bin/python -m bench.ranking [--training N]   (all simulations on the process pool)
"""

from __future__ import annotations

import argparse
import json

import numpy as np
from scipy.stats import qmc, spearmanr

from bench.optimize import REQUEST
from documents.requests.optimize import OptimizeRequest
from model.build import built_model, case_parameters
from optimizer.design import design_case, design_variables
from optimizer.evaluate import simulate_design
from optimizer.feasibility import physical
from optimizer.search import to_y
from optimizer.solve import design_model_case
from optimizer.surrogate import fit
from sweeps.executors import LocalPool

SCAN_M = [13, 15, 16, *np.arange(16.5, 19.01, 0.25).round(2), 20, 22]  # 0.25 m in the band
PLACEMENT = np.random.default_rng(0).uniform(-0.3, 0.3, 8)


def _setup(variables: dict, eccentricity_m: float | None = None):
    doc = json.loads(REQUEST.read_text())
    doc["variables"] = variables
    if eccentricity_m is not None:
        for comp in doc["case"]["string"]:
            if comp["kind"] == "collar":
                comp["mass_eccentricity_m"] = eccentricity_m
    request = OptimizeRequest.model_validate(doc)
    model = built_model(design_model_case(request))
    return request, model, design_variables(request, model, case_parameters(request.case, model))


def _severities(pool, request, model, variables, designs, offsets=(0.0,)) -> np.ndarray:
    """Mean full-simulation severity of each design over the stabilizer offsets (N)."""
    cases = []
    for x in designs:
        for dx in offsets:
            shifted = np.array(x, dtype=float)
            shifted[-1] += dx  # the stabilizer is the last variable
            cases.append((design_case(request.case, model, variables, shifted).model_dump(),))
    values = np.zeros(len(cases))
    for i, run in pool.run(simulate_design, cases):
        values[i] = run.contact_severity_n
    return values.reshape(len(designs), len(offsets)).mean(axis=1)


def _units(variables, designs) -> np.ndarray:
    return np.array([[v.unit(a) for v, a in zip(variables, x, strict=True)] for x in designs])


def _rank(variables, train_x, train_s, test_x, test_s) -> dict:
    """Spearman of the GP fitted to the training designs, at the test designs: over all of
    them, and over those in contact; and of the GP fitted to the training designs in
    contact only (what the search sees where contact cannot be removed)."""
    train_s, test_s = np.asarray(train_s), np.asarray(test_s)
    contact = test_s > 0

    def spearman(keep: np.ndarray, among: np.ndarray) -> float | None:
        if keep.sum() < 3 or among.sum() < 3:
            return None
        x = [x for x, k in zip(train_x, keep, strict=True) if k]
        gp = fit(_units(variables, x), np.array([to_y(s) for s in train_s[keep]]))
        predicted = np.array([gp.predict(z)[0] for z in _units(variables, test_x)])
        return float(spearmanr(predicted[among], test_s[among]).statistic)

    every = np.ones(len(train_s), dtype=bool)
    return {
        "all": spearman(every, np.ones(len(test_s), dtype=bool)),
        "in_contact": spearman(every, contact),
        "in_contact_trained_in_contact": spearman(train_s > 0, contact),
        "contact_points": int(contact.sum()),
        "training_in_contact": int((train_s > 0).sum()),
    }


def scan_1d(pool, training: int, offsets) -> dict:
    request, model, variables = _setup(
        {"stabilizer_positions_m": [{"stabilizer": 1, "min": 13, "max": 22}]}
    )
    sobol = qmc.Sobol(1, rng=np.random.default_rng(1)).random(training).ravel()
    train_x = [[13 + 9 * u] for u in sobol]
    test_x = [[p] for p in SCAN_M]
    train = _severities(pool, request, model, variables, train_x, offsets)
    test = _severities(pool, request, model, variables, test_x, offsets)
    for p, s in zip(SCAN_M, test, strict=True):
        print(f"  stabilizer 1 at {p:5.2f} m: {s:8.1f} N", flush=True)
    return _rank(variables, train_x, train, test_x, test)


def scan_2d(pool, training: int) -> dict:
    request, model, variables = _setup(
        {
            "shock_sub_stiffness_n_m": {"min": 5e5, "max": 5e7},
            "stabilizer_positions_m": [{"stabilizer": 1, "min": 16.5, "max": 19}],
        },
        eccentricity_m=0.015,
    )
    sobol = qmc.Sobol(2, rng=np.random.default_rng(2)).random(training)
    train_x = [physical(variables, z) for z in sobol]
    axis = np.linspace(0, 1, 5)
    test_x = [physical(variables, (a, b)) for a in axis for b in axis]
    train = _severities(pool, request, model, variables, train_x)
    test = _severities(pool, request, model, variables, test_x)
    return _rank(variables, train_x, train, test_x, test)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--training", type=int, default=8, help="training designs (1-D)")
    args = parser.parse_args()
    with LocalPool() as pool:
        print("1-D, nominal severity:", flush=True)
        print(f"  Spearman {scan_1d(pool, args.training, (0.0,))}", flush=True)
        print("1-D, mean severity over stabilizer placements +-0.3 m:", flush=True)
        print(f"  Spearman {scan_1d(pool, args.training, tuple(PLACEMENT))}", flush=True)
        print("2-D (stabilizer 1 x shock-sub stiffness), nominal severity:", flush=True)
        print(f"  Spearman {scan_2d(pool, 2 * args.training)}", flush=True)


if __name__ == "__main__":
    main()

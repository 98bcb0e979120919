"""Plain documents: the case and its quantities, the requests and the results.

The bottom package: it imports none of ours (only pydantic, numpy, pint), so the model,
the sweeps, the optimizer, the reports and the service all read the same documents
(tests/test_layers.py holds every package to its layer).
"""

"""The independent nonlinear lateral transient: a Newmark FE model with Hertz wall contact.

``build`` the two-plane model of a case (``model``), ``model_static_state`` its static
state, ``simulate`` the transient from it with per-span window statistics (``newmark``,
``stations``, ``record``), ``linear_checks`` its contact-free frequencies, damping and
steady response (``linear``). ``prepare_case`` makes the case variants the benches run.
"""

from reference.case import prepare_case
from reference.transient.linear import linear_checks
from reference.transient.model import build, model_static_state
from reference.transient.newmark import simulate

__all__ = ["build", "linear_checks", "model_static_state", "prepare_case", "simulate"]

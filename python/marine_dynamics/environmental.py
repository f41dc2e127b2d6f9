"""Environmental loads on a simulated model: the ``w`` of
``M nu_dot + C(nu_r) nu_r + D(nu_r) nu_r + g(eta) = tau + w`` (Fossen 2021, ch. 10).

A :class:`Load` is evaluated in Rust at every derivative of a
:class:`~marine_dynamics.Simulator` built with ``load=``, from the model's own time, pose and
velocity, so the model becomes time-varying without a Python callback. Loads add with ``+``.
The current is not a load: it acts through the relative velocity ``nu_r = nu - nu_c`` as the
model's own current.

Only models with a 6-DOF state ``[eta; nu; ...]`` take a load (every 6-DOF vehicle model and
:class:`~marine_dynamics.Craft`); a 3-DOF ship model is refused with :class:`MarineError`.

Example
-------
>>> import numpy as np
>>> from marine_dynamics import Simulator, models
>>> from marine_dynamics.environmental import earth_fixed_load
>>> push = earth_fixed_load([0.0, 40.0, 0.0])           # 40 N towards East, fixed in NED
>>> sim = Simulator(models.remus100(), 0.05, load=push)
>>> x0 = np.zeros(12); x0[6] = 1.5
>>> traj = sim.simulate(x0, np.tile([0.0, 0.0, 100.0], (200, 1)))
>>> bool(traj.x[-1, 1] > 0.1)                          # drifted East
True
"""

from __future__ import annotations

from . import _native
from ._types import ArrayLike

__all__ = ["Load", "earth_fixed_load"]

Load = _native.Load
"""A sum of environmental loads (N, N m in the body frame about the CO); ``a + b`` adds."""


def earth_fixed_load(force: ArrayLike, moment: ArrayLike | None = None) -> Load:
    """A force (N) and a moment (N m) fixed in the NED frame, acting at the CO.

    In the body frame ``w = [R^T force; R^T moment]``: a steady wind or mean drift force that
    keeps its direction in the Earth frame while the craft turns.

    Parameters
    ----------
    force : array_like, shape (3,)
        ``[F_N, F_E, F_D]`` (N).
    moment : array_like, shape (3,), optional
        ``[M_N, M_E, M_D]`` (N m); zero if omitted.
    """
    return _native.Load.earth_fixed(force, moment)

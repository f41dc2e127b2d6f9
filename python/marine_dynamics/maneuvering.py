"""Standard maneuvering trials on any ship model, and the IMO MSC.137(76) criteria.

Every trial takes a native model object (``models.mariner()``, ``models.clarke83(...)``, any
class :class:`~marine_dynamics.Simulator` accepts), an initial state ``x0`` in the model's own
layout, and integrates it in Rust (RK4 by default, the GIL released). It returns a
:class:`TrialResult`: the metrics computed on the fly, and the whole trajectory ``t``, ``x``,
``u`` (shapes ``(N + 1,)``, ``(N + 1, n_x)``, ``(N + 1, n_u)``; ``u[k]`` is the input applied
from sample ``k`` on).

Where the pose, velocities and rudder command are in the state and input is found from the
model's ``state_names`` (``x``, ``y``, ``psi``, ``u``, ``v``, ``r``) and ``input_names``
(``delta_c``, ``delta`` or ``delta_r``), or given as ``layout=(x, y, psi, u, v, r, rudder)``.
``u`` must be the total surge speed. A Norrbin heading model (``models.frigate``,
``models.zeefakkel``), which has no ``u``, ``v`` states, runs in its maneuvering form
``[x, y, psi, u, v, r, delta]`` with ``u = U`` and ``v = 0`` held; its trajectories have those 7
columns. Distances are measured from the position at rudder
execute in the frame of the heading at execute; heading changes are accumulated step by step.
Angles are in rad, times in s, distances in m (Rust: ``marine_core::maneuvering``).

Sources: ITTC Recommended Procedure 7.5-04-02-01 (full-scale manoeuvring trials); IMO
Resolution MSC.137(76), *Standards for ship manoeuvrability* (2002), §5.3; MSS
``turncircle.m``, ``zigzag.m``, ``pullout.m``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from . import _native
from . import unit_checks as _unit_checks
from ._native import MarineError
from ._types import ArrayLike, FloatArray

__all__ = [
    "ImoReport",
    "SpiralResult",
    "TrialResult",
    "imo_check",
    "imo_trials",
    "layout_of",
    "plot_trial",
    "pullout",
    "reverse_spiral",
    "spiral",
    "stopping",
    "turning_circle",
    "zigzag",
    "zigzag10_limits",
]

_RUDDER_NAMES = ("delta_c", "delta", "delta_r")


@dataclass(frozen=True)
class TrialResult:
    """The metrics and the trajectory of one trial.

    Attributes
    ----------
    name : str
        ``"turning_circle"``, ``"zigzag"``, ``"pullout"`` or ``"stopping"``.
    metrics : dict
        The trial's numbers (SI units, angles in rad); ``None`` where the run did not reach
        an event. Also readable as attributes (``result.tactical_diameter``).
    t : ndarray, shape (N + 1,)
        Times (s).
    x : ndarray, shape (N + 1, n_x)
        States, in the model's layout.
    u : ndarray, shape (N + 1, n_u)
        Inputs applied from each sample on.
    state_names, input_names : tuple of str
        Column labels of ``x`` and ``u``.
    layout : tuple of int
        ``(x, y, psi, u, v, r, rudder)`` indices used.
    """

    name: str
    metrics: dict[str, Any]
    t: FloatArray
    x: FloatArray
    u: FloatArray
    state_names: tuple[str, ...]
    input_names: tuple[str, ...]
    layout: tuple[int, ...] = field(default=())

    def __getattr__(self, key: str) -> Any:
        metrics = object.__getattribute__(self, "metrics")
        if key in metrics:
            return metrics[key]
        raise AttributeError(f"{type(self).__name__} has no attribute or metric {key!r}")

    def column(self, name: str) -> FloatArray:
        """The time series of state ``name`` (or input ``name``), shape ``(N + 1,)``."""
        if name in self.state_names:
            return self.x[:, self.state_names.index(name)]
        if name in self.input_names:
            return self.u[:, self.input_names.index(name)]
        raise MarineError(
            f"name must be one of {list(self.state_names) + list(self.input_names)}, got {name!r}"
        )

    @property
    def speed(self) -> FloatArray:
        """``U = sqrt(u^2 + v^2)`` (m/s), shape ``(N + 1,)``."""
        lu, lv = self.layout[3], self.layout[4]
        return np.hypot(self.x[:, lu], self.x[:, lv])


@dataclass(frozen=True)
class SpiralResult:
    """A direct or reverse spiral: one rudder angle and yaw rate per level, and the trajectory.

    Attributes
    ----------
    rudders : ndarray, shape (n,)
        Rudder angles (rad): the commanded levels (direct) or the mean rudder the controller
        needed (reverse).
    yaw_rates : ndarray, shape (n,)
        Steady yaw rates (rad/s), averaged over the last part of each level.
    trajectory : TrialResult
        The whole run (metrics empty).
    """

    rudders: FloatArray
    yaw_rates: FloatArray
    trajectory: TrialResult


def layout_of(model: Any, layout: ArrayLike | None = None) -> tuple[int, ...]:
    """The ``(x, y, psi, u, v, r, rudder)`` indices of a model, from its names or as given.

    Raises
    ------
    MarineError
        If the names do not contain ``x, y, psi, u, v, r`` and a rudder input, and no layout
        is given, or the layout does not have 7 non-negative integers.
    """
    if layout is not None:
        lay = tuple(int(i) for i in np.asarray(layout).ravel())
        if len(lay) != 7 or min(lay) < 0:
            raise MarineError(
                f"layout must be 7 non-negative indices (x, y, psi, u, v, r, rudder), got {layout}"
            )
        return lay
    states = _state_names(model)
    inputs = list(getattr(model, "input_names", []))
    try:
        idx = [states.index(n) for n in ("x", "y", "psi", "u", "v", "r")]
    except ValueError:
        raise MarineError(
            "the model's state_names must contain x, y, psi, u, v and r (got "
            f"{states}); pass layout=(x, y, psi, u, v, r, rudder)"
        ) from None
    rudder = next((inputs.index(n) for n in _RUDDER_NAMES if n in inputs), None)
    if rudder is None:
        raise MarineError(
            f"the model's input_names must contain one of {list(_RUDDER_NAMES)} (got "
            f"{inputs}); pass layout=(x, y, psi, u, v, r, rudder)"
        )
    return (*idx, rudder)


def _state_names(model: Any) -> list[str]:
    """The names of the states the trials run on: a heading model's maneuvering form
    ``[x, y, psi, u, v, r, delta]`` (``maneuvering_state_names``), else ``state_names``."""
    names = getattr(model, "maneuvering_state_names", None)
    return list(names if names is not None else getattr(model, "state_names", []))


def _trial_state(model: Any, x0: ArrayLike) -> ArrayLike:
    """``x0`` in the state the trials run on (a heading model gets ``u = U``, ``v = 0``)."""
    convert = getattr(model, "maneuvering_state", None)
    return x0 if convert is None else convert(x0)


def _common(
    model: Any, layout: ArrayLike | None, length: float | None, starboard: bool
) -> tuple[tuple[Any, ...], Any]:
    lay = layout_of(model, layout)
    if length is None:
        length = getattr(model, "length", None)
        if length is None:
            raise MarineError("length must be given for a model without a length attribute")
    # The native trial checks length (a bool, a huge integer: an error naming it).
    return (*lay, bool(starboard)), length


def _result(
    name: str, model: Any, metrics: dict[str, Any], series: Any, layout: tuple[Any, ...]
) -> TrialResult:
    t, x, u = series
    return TrialResult(
        name,
        dict(metrics),
        t,
        x,
        u,
        tuple(_state_names(model) or [f"x{i}" for i in range(x.shape[1])]),
        tuple(getattr(model, "input_names", [f"u{i}" for i in range(u.shape[1])])),
        tuple(int(i) for i in layout[:7]),
    )


def turning_circle(
    model: Any,
    x0: ArrayLike,
    rudder: float = float(np.deg2rad(35.0)),
    *,
    t_execute: float = 10.0,
    t_final: float = 600.0,
    dt: float = 0.1,
    method: str = "rk4",
    base_input: ArrayLike | None = None,
    length: float | None = None,
    layout: ArrayLike | None = None,
) -> TrialResult:
    """Turning circle: ``base_input`` until ``t_execute``, then ``rudder`` (rad) to ``t_final``.

    Parameters
    ----------
    model : model object
        Any native model (``models.mariner()``, ``models.clarke83(...)``, ...).
    x0 : array_like, shape (n_x,)
        Initial state in the model's layout (``u`` the total surge speed, m/s). A Norrbin
        heading model (``models.frigate``, ``models.zeefakkel``) takes its 5 states
        ``[x, y, psi, r, delta]`` (or the 7 of its maneuvering form) and runs with ``u = U``,
        ``v = 0`` held: no speed loss, no drift.
    rudder : float
        Rudder command (rad); default 35 deg (IMO: maximum rudder).
    t_execute, t_final : float
        Rudder execute and end times (s), ``0 <= t_execute <= t_final``.
    dt : float
        Step (s), > 0.
    method : str
        ``"euler"``, ``"heun"`` or ``"rk4"``.
    base_input : array_like, shape (n_u,), optional
        The input on every channel (e.g. shaft speed, thrust); its rudder entry is the
        approach rudder. Default zeros.
    length : float, optional
        Ship length (m); default ``model.length``.
    layout : array_like of 7 int, optional
        ``(x, y, psi, u, v, r, rudder)`` indices; default from the model's names.

    Returns
    -------
    TrialResult
        Metrics ``advance``, ``transfer`` (at 90 deg), ``tactical_diameter`` (at 180 deg),
        ``time_to_10/90/180``, ``distance_to_10`` (IMO initial turning with 10 deg rudder),
        ``max_advance``, ``max_transfer``, ``steady_turning_radius`` (``U/|r|`` at the end),
        ``speed_loss`` (``1 - U_end/U_0``), ``final_speed``, ``final_yaw_rate``,
        ``final_drift_angle``, ``direction`` (+1 starboard, -1 port), ``approach_speed``.

    Raises
    ------
    MarineError
        For wrong shapes, non-finite values, ``dt <= 0``, ``t_final < t_execute``, a bad layout
        or a failing step.
    """
    lay, length = _common(model, layout, length, True)
    _unit_checks.check_shaft_commands(model, base_input)
    metrics, series = _native.trial_turning_circle(
        model,
        _trial_state(model, x0),
        lay,
        length,
        dt,
        method,
        base_input,
        rudder,
        t_execute,
        t_final,
    )
    return _result("turning_circle", model, metrics, series, lay)


def zigzag(
    model: Any,
    x0: ArrayLike,
    rudder: float = float(np.deg2rad(10.0)),
    heading: float = float(np.deg2rad(10.0)),
    *,
    t_execute: float = 10.0,
    t_final: float = 600.0,
    dt: float = 0.1,
    method: str = "rk4",
    base_input: ArrayLike | None = None,
    length: float | None = None,
    layout: ArrayLike | None = None,
) -> TrialResult:
    """Zig-zag ``rudder/heading`` (rad): rudder ``+rudder`` at ``t_execute``, reversed whenever the
    heading change from execute reaches ``+-heading`` on the side the ship is turning to.

    Parameters are those of :func:`turning_circle`; ``rudder`` is nonzero, ``heading > 0``.

    Returns
    -------
    TrialResult
        Metrics ``overshoots`` (rad, list), ``first_overshoot``, ``second_overshoot``,
        ``overshoot_times`` and ``reversal_times`` (s after execute, lists),
        ``initial_turning_time`` (to the first reversal), ``period`` (first full cycle),
        ``direction``, ``approach_speed``.

    Raises
    ------
    MarineError
        As :func:`turning_circle`; for ``rudder == 0`` or ``heading <= 0``.
    """
    lay, length = _common(model, layout, length, True)
    _unit_checks.check_shaft_commands(model, base_input)
    metrics, series = _native.trial_zigzag(
        model,
        _trial_state(model, x0),
        lay,
        length,
        dt,
        method,
        base_input,
        rudder,
        heading,
        t_execute,
        t_final,
    )
    return _result("zigzag", model, metrics, series, lay)


def pullout(
    model: Any,
    x0: ArrayLike,
    rudder: float = float(np.deg2rad(20.0)),
    *,
    t_release: float = 600.0,
    t_final: float = 1200.0,
    dt: float = 0.1,
    method: str = "rk4",
    base_input: ArrayLike | None = None,
    length: float | None = None,
    layout: ArrayLike | None = None,
) -> TrialResult:
    """Pull-out: ``rudder`` (rad) from ``t = 0`` to ``t_release``, then zero rudder to ``t_final``.

    Run it with ``+rudder`` and ``-rudder`` (as MSS ``pullout``): a straight-line stable ship
    returns to the same (near-zero) yaw rate from both sides.

    Returns
    -------
    TrialResult
        Metrics ``release_yaw_rate``, ``final_yaw_rate`` (rad/s), ``half_time`` (s after
        release until ``|r|`` halves).

    Raises
    ------
    MarineError
        As :func:`turning_circle`.
    """
    lay, length = _common(model, layout, length, True)
    _unit_checks.check_shaft_commands(model, base_input)
    metrics, series = _native.trial_pullout(
        model,
        _trial_state(model, x0),
        lay,
        length,
        dt,
        method,
        base_input,
        rudder,
        t_release,
        t_final,
    )
    return _result("pullout", model, metrics, series, lay)


def spiral(
    model: Any,
    x0: ArrayLike,
    rudders: ArrayLike,
    *,
    t_hold: float = 300.0,
    t_average: float = 60.0,
    dt: float = 0.1,
    method: str = "rk4",
    base_input: ArrayLike | None = None,
    length: float | None = None,
    layout: ArrayLike | None = None,
) -> SpiralResult:
    """Direct (Dieudonne) spiral: each rudder angle (rad) held ``t_hold`` s, one continuous run.

    Returns
    -------
    SpiralResult
        ``rudders`` as given and the yaw rate averaged over the last ``t_average`` s of each.

    Raises
    ------
    MarineError
        As :func:`turning_circle`; for an empty ``rudders`` or ``t_average`` outside
        ``(0, t_hold]``.
    """
    lay, length = _common(model, layout, length, True)
    _unit_checks.check_shaft_commands(model, base_input)
    r, series = _native.trial_spiral(
        model,
        _trial_state(model, x0),
        lay,
        length,
        dt,
        method,
        base_input,
        rudders,
        t_hold,
        t_average,
    )
    d = np.asarray(rudders, dtype=np.float64).ravel()
    return SpiralResult(d, r, _result("spiral", model, {}, series, lay))


def reverse_spiral(
    model: Any,
    x0: ArrayLike,
    yaw_rates: ArrayLike,
    *,
    kp: float,
    ki: float,
    rudder_limit: float = float(np.deg2rad(35.0)),
    t_hold: float = 300.0,
    t_average: float = 60.0,
    positive_rudder_to_starboard: bool = True,
    dt: float = 0.1,
    method: str = "rk4",
    base_input: ArrayLike | None = None,
    length: float | None = None,
    layout: ArrayLike | None = None,
) -> SpiralResult:
    """Reverse (Bech) spiral: a PI controller holds each yaw rate (rad/s) for ``t_hold`` s.

    ``delta = sigma sat(kp e + ki int(e), rudder_limit)``, ``e = r_d - r``, ``sigma = +1`` when a
    positive rudder turns the ship to starboard; anti-windup while saturated.

    Parameters
    ----------
    kp : float
        Proportional gain (rad per rad/s, i.e. s), > 0.
    ki : float
        Integral gain (rad per rad), >= 0.

    Returns
    -------
    SpiralResult
        The mean rudder angle needed and the yaw rate reached at each level.

    Raises
    ------
    MarineError
        As :func:`spiral`; for ``kp <= 0``, ``ki < 0`` or ``rudder_limit <= 0``.
    """
    lay, length = _common(model, layout, length, positive_rudder_to_starboard)
    _unit_checks.check_shaft_commands(model, base_input)
    d, r, series = _native.trial_reverse_spiral(
        model,
        _trial_state(model, x0),
        lay,
        length,
        dt,
        method,
        base_input,
        yaw_rates,
        kp,
        ki,
        rudder_limit,
        t_hold,
        t_average,
    )
    return SpiralResult(d, r, _result("reverse_spiral", model, {}, series, lay))


def stopping(
    model: Any,
    x0: ArrayLike,
    astern: ArrayLike,
    *,
    t_execute: float = 10.0,
    t_final: float = 2000.0,
    stop_speed: float = 0.0,
    dt: float = 0.1,
    method: str = "rk4",
    base_input: ArrayLike | None = None,
    length: float | None = None,
    layout: ArrayLike | None = None,
) -> TrialResult:
    """Crash stop: ``base_input`` until ``t_execute``, then the input ``astern`` (shape
    ``(n_u,)``, e.g. full astern shaft speed, zero rudder) until ``u <= stop_speed``.

    Returns
    -------
    TrialResult
        Metrics ``stopped``, ``track_reach`` (along the path, m), ``head_reach`` (along the
        original course), ``lateral_deviation``, ``time_to_stop`` (s), ``approach_speed``.

    Raises
    ------
    MarineError
        As :func:`turning_circle`.
    """
    lay, length = _common(model, layout, length, True)
    _unit_checks.check_shaft_commands(model, base_input)
    _unit_checks.check_shaft_commands(model, astern)
    metrics, series = _native.trial_stopping(
        model,
        _trial_state(model, x0),
        lay,
        length,
        dt,
        method,
        base_input,
        astern,
        t_execute,
        t_final,
        stop_speed,
    )
    return _result("stopping", model, metrics, series, lay)


@dataclass(frozen=True)
class ImoReport:
    """The IMO MSC.137(76) §5.3 criteria.

    Attributes
    ----------
    criteria : dict
        ``name -> (value, limit, passed)`` for each evaluated criterion (``None`` if not
        measured): ``advance``, ``tactical_diameter``, ``initial_turning``,
        ``zigzag10_first_overshoot``, ``zigzag10_second_overshoot``,
        ``zigzag20_first_overshoot``, ``stopping_track_reach`` (m or rad).
    l_over_v : float
        ``L/V`` (s).
    passes : bool
        Every evaluated criterion passes, and at least one was evaluated.
    """

    criteria: dict[str, tuple[float, float, bool] | None]
    l_over_v: float
    passes: bool


def imo_check(
    length: float,
    speed: float,
    *,
    advance: float | None = None,
    tactical_diameter: float | None = None,
    initial_turning_distance: float | None = None,
    zigzag10_first: float | None = None,
    zigzag10_second: float | None = None,
    zigzag20_first: float | None = None,
    stopping_track_reach: float | None = None,
    stopping_lengths: float = 15.0,
) -> ImoReport:
    """Evaluates IMO MSC.137(76) §5.3 for measured values (m, rad).

    Limits: advance <= 4.5 L, tactical diameter <= 5 L; initial turning <= 2.5 L by 10 deg
    heading change with 10 deg rudder; 10/10 zig-zag first overshoot <= 10 deg if L/V < 10 s,
    20 deg if L/V >= 30 s, else (5 + L/(2V)) deg; second overshoot <= 25 deg, 40 deg,
    (17.5 + 0.75 L/V) deg; 20/20 first overshoot <= 25 deg; stopping track reach <= 15 L (the
    Administration may allow up to 20 L: ``stopping_lengths``).

    Raises
    ------
    MarineError
        Unless ``length`` and ``speed`` are finite and > 0 and ``stopping_lengths`` is in
        ``[0, 20]``; for a non-finite value.
    """
    d = _native.imo_check(
        length,
        speed,
        advance,
        tactical_diameter,
        initial_turning_distance,
        zigzag10_first,
        zigzag10_second,
        zigzag20_first,
        stopping_track_reach,
        stopping_lengths,
    )
    l_over_v = d.pop("l_over_v")
    passes = d.pop("passes")
    return ImoReport(d, l_over_v, passes)


def zigzag10_limits(l_over_v: float) -> tuple[float, float]:
    """The 10/10 zig-zag limits ``(first, second)`` overshoot (rad) for ``L/V`` (s), §5.3.3.

    Raises
    ------
    MarineError
        Unless ``l_over_v`` is finite and > 0.
    """
    return _native.imo_zigzag10_limits(l_over_v)


def imo_trials(
    model: Any,
    x0: ArrayLike,
    *,
    max_rudder: float = float(np.deg2rad(35.0)),
    astern: ArrayLike | None = None,
    t_final: float = 900.0,
    dt: float = 0.1,
    method: str = "rk4",
    base_input: ArrayLike | None = None,
    length: float | None = None,
    layout: ArrayLike | None = None,
) -> tuple[ImoReport, dict[str, TrialResult]]:
    """Runs the IMO trials from ``x0`` and evaluates the criteria.

    Turning circle with ``max_rudder``; 10 deg turn (initial turning ability); 10/10 and 20/20
    zig-zags; a crash stop with the input ``astern`` if given. All start at ``t = 0`` with the
    rudder executed at 10 s; the test speed ``V`` is ``sqrt(u^2 + v^2)`` of ``x0``.

    Returns
    -------
    report : ImoReport
    trials : dict
        ``"turning"``, ``"turning10"``, ``"zigzag10"``, ``"zigzag20"`` (and ``"stopping"``).

    Raises
    ------
    MarineError
        As the trials; for a zero initial speed.
    """
    kw: dict[str, Any] = dict(
        dt=dt, method=method, base_input=base_input, length=length, layout=layout
    )
    lay = layout_of(model, layout)
    xs = np.asarray(_trial_state(model, x0), dtype=np.float64)
    if xs.ndim != 1 or xs.shape[0] <= max(lay[3], lay[4]):
        raise MarineError(
            f"x0 must be a state vector of shape (n_x,) with n_x > {max(lay[3], lay[4])}, "
            f"got shape {xs.shape}"
        )
    v = float(np.hypot(xs[lay[3]], xs[lay[4]]))
    if not v > 0.0:
        raise MarineError("x0 must have a forward speed for the IMO trials, got U = 0")
    d10 = float(np.deg2rad(10.0))
    d20 = float(np.deg2rad(20.0))
    trials = {
        "turning": turning_circle(model, xs, max_rudder, t_final=t_final, **kw),
        "turning10": turning_circle(model, xs, d10, t_final=t_final, **kw),
        "zigzag10": zigzag(model, xs, d10, d10, t_final=t_final, **kw),
        "zigzag20": zigzag(model, xs, d20, d20, t_final=t_final, **kw),
    }
    if astern is not None:
        trials["stopping"] = stopping(model, xs, astern, t_final=10.0 * t_final, **kw)
    l_ship = float(length if length is not None else model.length)
    report = imo_check(
        l_ship,
        v,
        advance=trials["turning"].advance,
        tactical_diameter=trials["turning"].tactical_diameter,
        initial_turning_distance=trials["turning10"].distance_to_10,
        zigzag10_first=trials["zigzag10"].first_overshoot,
        zigzag10_second=trials["zigzag10"].second_overshoot,
        zigzag20_first=trials["zigzag20"].first_overshoot,
        stopping_track_reach=(trials["stopping"].track_reach if "stopping" in trials else None),
    )
    return report, trials


def plot_trial(result: TrialResult, *, fig: Any = None) -> Any:
    """A 2x2 figure of a trial: North-East track, heading (deg), rudder (deg), speed (m/s).

    Needs matplotlib. Returns the figure.

    Raises
    ------
    MarineError
        If matplotlib is not installed.
    """
    try:
        import matplotlib.pyplot as plt
    except ImportError:  # pragma: no cover - depends on the environment
        raise MarineError("plot_trial needs matplotlib (pip install matplotlib)") from None
    lx, ly, lpsi, _, _, _, lr = result.layout
    if fig is None:
        fig = plt.figure(figsize=(10, 8))
    axes = fig.subplots(2, 2)
    ax = axes[0, 0]
    ax.plot(result.x[:, ly], result.x[:, lx])
    ax.set_xlabel("East (m)")
    ax.set_ylabel("North (m)")
    ax.set_title(f"{result.name}: track")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True)
    ax = axes[0, 1]
    ax.plot(result.t, np.rad2deg(result.x[:, lpsi]))
    ax.set_xlabel("t (s)")
    ax.set_ylabel("heading psi (deg)")
    ax.grid(True)
    ax = axes[1, 0]
    ax.plot(result.t, np.rad2deg(result.u[:, lr]), label="command")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("rudder (deg)")
    ax.grid(True)
    ax = axes[1, 1]
    ax.plot(result.t, result.speed)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("speed U (m/s)")
    ax.grid(True)
    fig.tight_layout()
    return fig

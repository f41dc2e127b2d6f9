"""The one native base class ``Model``: every model class is a subclass generated from the
binding's model table, with derivative, names, units, roles, limits and pickling in one place."""

from __future__ import annotations

import importlib.util
import math
import pickle
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import marine_dynamics as md
from marine_dynamics import MarineError, _native, models

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"


def _instances() -> list[md.Model]:
    return [
        models.remus100(current_speed=0.2, current_direction=0.4),
        models.remus100_prestero(),
        models.npsauv(),
        models.torpedo(),
        models.otter(),
        models.osv(),
        models.semisub(),
        models.dsrv(),
        models.supply(),
        models.supply_propelled(),
        models.clarke83(100, 20, 10, 0.8, 27, -3),
        models.mariner(),
        models.container(),
        models.linear_container(),
        models.tanker(),
        models.navalvessel(),
        models.frigate(8.0),
        models.zeefakkel(4.0),
        md.Craft.from_toml(EXAMPLES / "auv.toml"),
    ]


INSTANCES = _instances()
IDS = [type(m).__name__ + "-" + m.model_name for m in INSTANCES]


def _state(m: md.Model, form: str = "euler") -> np.ndarray:
    """A finite state of the form ``form`` away from rest (forward speed, small rates), with a
    unit quaternion if the form has one."""
    names = m.form_state_names(form)
    rng = np.random.default_rng(len(names))
    x = 0.05 * rng.standard_normal(len(names))
    if "eta" in names:
        i = names.index("eta")
        q = np.array([1.0, 0.02, -0.01, 0.03])
        x[i : i + 4] = q / np.linalg.norm(q)
    if "u" in names:
        x[names.index("u")] = 1.5
    roles = dict(zip(m.form_state_names("euler"), m.state_roles))
    for i, name in enumerate(names):
        if roles.get(name) == "shaft":
            x[i] = 10.0  # propeller models need n > 0 (rad/s)
    return x


def _input(m: md.Model) -> np.ndarray:
    lo, hi = np.array(m.input_bounds).T
    u = np.zeros(m.n_u)
    finite = np.isfinite(lo) & np.isfinite(hi)
    u[finite] = 0.3 * lo[finite] + 0.4 * hi[finite]
    return u


def test_table_lists_every_class_once() -> None:
    rows = _native._model_table()
    assert rows[0]["class"] == "Model"
    names = [r["class"] for r in rows[1:]]
    assert len(names) == len(set(names))
    assert set(names) == {c.__name__ for c in models.ALL} | {"Craft"}
    assert {type(m).__name__ for m in INSTANCES} == set(names)
    for r in rows[1:]:
        cls = getattr(_native, r["class"])
        assert issubclass(cls, md.Model)
        assert cls.__module__ == "marine_dynamics._native"


def test_the_base_class_is_subclassable_and_the_models_are_final() -> None:
    class Mine(md.Model):
        pass

    assert issubclass(Mine, md.Model)
    with pytest.raises(TypeError):
        Mine()  # no constructor: a Model holds a core model
    with pytest.raises(TypeError):
        type("MoreRemus", (models.Remus100,), {})


@pytest.mark.parametrize("m", INSTANCES, ids=IDS)
def test_every_model_is_a_model(m: md.Model) -> None:
    assert isinstance(m, md.Model)
    assert isinstance(m, _native.Model)
    assert type(m) in models.ALL or isinstance(m, md.Craft)


@pytest.mark.parametrize("m", INSTANCES, ids=IDS)
def test_names_units_roles_are_consistent(m: md.Model) -> None:
    assert len(m.state_names) == len(m.state_units) == len(m.state_roles) == m.n_x
    assert len(m.input_names) == len(m.input_units) == m.n_u
    assert len(m.input_bounds) == len(m.input_signs) == len(m.input_roles) == m.n_u
    assert len(m.input_yaw_signs) == m.n_u
    assert all(u for u in m.state_units + m.input_units)
    assert m.attitude_forms[0] == "euler"
    for lo, hi in m.input_bounds:
        assert lo <= hi
    roles = m.roles
    assert set(roles) == {"states", "inputs"}
    for role, i in roles["states"].items():
        assert m.state_roles[i] == role
        assert m.state_roles.index(role) == i
    for role, i in roles["inputs"].items():
        assert m.input_roles[i] == role
    assert "r" in roles["states"] or m.model_name == "dsrv"
    # the Simulator and the names helper agree with the base class
    sim = md.Simulator(m, 0.1)
    assert list(sim.state_names) == m.state_names
    assert list(sim.input_names) == m.input_names
    assert _native.model_names(m) == (m.state_names, m.input_names)
    for form in m.attitude_forms:
        assert len(m.form_state_names(form)) == md.Simulator(m, 0.1, attitude=form).n_x
    with pytest.raises(MarineError, match="attitude must be one of"):
        m.form_state_names("polar")


def test_roles_name_the_heading_and_the_rudder() -> None:
    auv = models.remus100()
    assert auv.roles["states"]["psi"] == auv.state_names.index("psi") == 5
    assert auv.roles["inputs"]["rudder"] == 0
    assert auv.input_units == ["rad", "rad", "rad/s"]
    usv = models.otter()
    assert "rudder" not in usv.roles["inputs"]
    assert usv.input_roles == ["shaft", "shaft"]
    assert sorted(usv.input_yaw_signs) == [-1, 1]
    assert models.frigate(8.0).maneuvering_state_names == ["x", "y", "psi", "u", "v", "r", "delta"]
    assert not hasattr(models.mariner(), "quaternion_state_names")
    assert len(auv.quaternion_state_names) == 13


@pytest.mark.parametrize("m", INSTANCES, ids=IDS)
def test_derivative_agrees_with_the_dual_number_model(m: md.Model) -> None:
    """The erased derivative equals ``f0`` of the exact linearisation (another code path: the
    model rebuilt on dual numbers), in every form."""
    for form in m.attitude_forms:
        n_x = len(m.form_state_names(form))
        x, u = _state(m, form), _input(m)
        if isinstance(m, md.Craft):
            u = np.array([10.0, 1.0, 0.5, 0.1, 0.2, 0.3])
        xdot = m.derivative(x, u)
        assert xdot.shape == (n_x,)
        assert np.all(np.isfinite(xdot))
        if form != "maneuvering":  # the linearisation reads the default form of a 7-state x
            _, _, _, f0 = _native.linearize_exact(m, x, u)
            np.testing.assert_allclose(xdot, f0, rtol=1e-12, atol=1e-12)
        # t is accepted (the library models are time-invariant)
        np.testing.assert_array_equal(m.derivative(x, u, 3.0), xdot)
        # the Simulator's rhs is the same function
        sim = md.Simulator(m, 0.1, attitude=form)
        np.testing.assert_array_equal(sim.rhs(0.0, x, u), xdot)


@pytest.mark.parametrize("m", INSTANCES, ids=IDS)
def test_pickle_round_trip_is_exact(m: md.Model) -> None:
    clone = pickle.loads(pickle.dumps(m))
    assert type(clone) is type(m)
    assert repr(clone) == repr(m)
    x, u = _state(m), _input(m)
    if isinstance(m, md.Craft):
        u = np.ones(6)
    np.testing.assert_array_equal(clone.derivative(x, u), m.derivative(x, u))


@pytest.mark.parametrize("m", INSTANCES, ids=IDS)
def test_shapes_and_non_finite_values_raise_naming_the_argument(m: md.Model) -> None:
    x, u = _state(m), _input(m)
    if isinstance(m, md.Craft):
        with pytest.raises(MarineError, match="tau"):
            m.derivative(x, np.zeros(2))
        return
    with pytest.raises(MarineError, match=rf"x must have shape \({m.n_x},\)"):
        m.derivative(np.zeros(m.n_x + 5), u)
    with pytest.raises(MarineError, match=rf"u must have shape \({m.n_u},\)"):
        m.derivative(x, np.zeros(m.n_u + 1))
    bad = x.copy()
    bad[-1] = np.nan
    with pytest.raises(MarineError, match="x must be finite"):
        m.derivative(bad, u)
    bad = u.copy()
    bad[0] = np.inf
    with pytest.raises(MarineError, match="u must be finite"):
        m.derivative(x, bad)
    with pytest.raises(MarineError, match="t must be finite"):
        m.derivative(x, u, math.nan)


def test_non_finite_results_raise() -> None:
    """The DSRV at an absurd heave speed and the propelled supply vessel with NaN shaft speeds
    used to return inf/NaN silently."""
    dsrv = models.dsrv()
    with pytest.raises(MarineError, match="the derivative is not finite"):
        dsrv.derivative([0.0, 0.0, 0.0, 0.0, 1e308], [0.1])
    ship = models.supply_propelled()
    with pytest.raises(MarineError, match="u must be finite"):
        ship.derivative(np.zeros(12), np.full(6, np.nan))


@pytest.mark.parametrize("m", INSTANCES, ids=IDS)
def test_vessel_terms_add_up_to_the_derivative(m: md.Model) -> None:
    """``M nu_dot = net`` of the force terms equals the derivative's ``nu_dot`` in every 6-DOF
    form (with the current of the REMUS 100); lower-DOF models have no such split."""
    if "quaternion" not in m.attitude_forms:
        with pytest.raises(MarineError, match="vessel_terms needs a 6-DOF"):
            m.vessel_terms(_state(m), _input(m))
        return
    for form in ("euler", "quaternion"):
        x, u = _state(m, form), _input(m)
        if isinstance(m, md.Craft):
            u = np.array([10.0, 1.0, 0.5, 0.1, 0.2, 0.3])
        terms = m.vessel_terms(x, u)
        net = terms["actuator"] + terms["current_inertia"]
        net = net - terms["coriolis"] - terms["damping"] - terms["restoring"]
        np.testing.assert_allclose(net, terms["net"], rtol=1e-13, atol=1e-12)
        np.testing.assert_allclose(
            terms["inverse_mass_matrix"] @ terms["mass_matrix"], np.eye(6), atol=1e-9
        )
        k = 6 if form == "euler" else 7
        nu_dot = m.derivative(x, u)[k : k + 6]
        np.testing.assert_allclose(
            terms["inverse_mass_matrix"] @ terms["net"], nu_dot, rtol=1e-9, atol=1e-12
        )


def test_feedback_linearisation_from_the_vessel_terms() -> None:
    """The textbook law ``tau = M a + C + D + g - tau_c`` from ``vessel_terms`` gives the wanted
    acceleration exactly (a force-driven craft: ``u = tau``)."""
    craft = md.Craft.from_toml(EXAMPLES / "auv.toml")
    x = _state(craft)
    wanted = np.array([0.1, -0.05, 0.02, 0.0, 0.01, 0.03])
    terms = craft.vessel_terms(x, np.zeros(6))
    lhs = terms["coriolis"] + terms["damping"] + terms["restoring"] - terms["current_inertia"]
    tau = terms["mass_matrix"] @ wanted + lhs
    np.testing.assert_allclose(craft.derivative(x, tau)[6:12], wanted, atol=1e-10)


def test_models_keeps_the_builders_and_lists_the_classes() -> None:
    assert models.Remus100 is _native.Remus100
    assert models.Model is md.Model is _native.Model
    assert len(models.ALL) == 17
    assert all(issubclass(c, models.Model) for c in models.ALL)
    assert isinstance(models.remus100(), models.Remus100)
    assert isinstance(models.frigate(8.0), models.Norrbin)


def _autopilots():  # type: ignore[no-untyped-def]
    spec = importlib.util.spec_from_file_location("autopilots_example", EXAMPLES / "autopilots.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_one_heading_autopilot_turns_every_vessel_by_30_degrees() -> None:
    turns = _autopilots().turn_fleet(60.0)
    assert [t[0] for t in turns] == ["remus100", "npsauv", "otter", "torpedo", "craft"]
    for name, change, _overshoot in turns:
        assert abs(change - math.radians(30.0)) < math.radians(1.0), (name, change)


def test_feedback_linearisation_tracks_surge_and_yaw_rate() -> None:
    for t, u, u_ref, r, r_ref in _autopilots().track_remus(30.0):
        if t >= 20.0:
            assert abs(u - u_ref) < 0.01 * u_ref, (t, u, u_ref)
            assert abs(r - r_ref) < 0.01 * r_ref, (t, r, r_ref)


def test_the_committed_stub_is_the_generated_one() -> None:
    done = subprocess.run(
        [sys.executable, str(ROOT / "python" / "tools" / "gen_stubs.py"), "--check"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert done.returncode == 0, done.stdout + done.stderr


def test_input_bounds_are_the_instance_limits() -> None:
    """A torpedo with other fin limits and an Otter under another gravity report their own
    limits (the core's per-instance ``input_limits``), not the library defaults."""
    default = models.Torpedo()
    custom = models.Torpedo(fin_limit=0.1)
    assert default.input_bounds[0] == pytest.approx((-math.radians(15), math.radians(15)))
    assert custom.input_bounds[:4] == [(-0.1, 0.1)] * 4
    assert custom.input_bounds[4] == default.input_bounds[4]
    earth, mars = models.Otter(), models.Otter(gravity=3.71)
    (lo_e, hi_e), (lo_m, hi_m) = earth.input_bounds[0], mars.input_bounds[1]
    # n_max = sqrt(24.4 g / 2 k+) scales with sqrt(g).
    assert hi_m / hi_e == pytest.approx(math.sqrt(3.71 / 9.81), rel=1e-3)
    assert lo_m > lo_e
    # The unit check watches the instance's limit too.
    assert dict(mars.shaft_inputs)[1] == pytest.approx(max(-lo_m, hi_m))


def test_environment_getters_live_on_the_base_class() -> None:
    """Every 6-DOF vessel model reads ``water_density``, ``gravity`` and ``current`` from the
    base class; a model without a vessel environment has no such attributes."""
    kw = {"water_density": 1020.0, "gravity": 9.8, "current_speed": 0.3, "current_direction": 0.5}
    for build in (models.remus100, models.npsauv, models.torpedo, models.otter, models.osv):
        m = build(**kw)
        assert (m.water_density, m.gravity) == (1020.0, 9.8), type(m).__name__
        assert m.current == (0.3, 0.5, 0.0)
    assert models.semisub().water_density > 1000.0
    for m in (models.supply(), models.mariner(), models.dsrv()):
        assert not hasattr(m, "water_density")
        with pytest.raises(AttributeError, match="not a 6-DOF vessel"):
            _ = m.current


def _state_input(m: md.Model, form: str = "euler") -> tuple[np.ndarray, np.ndarray]:
    x, u = _state(m, form), _input(m)
    if isinstance(m, md.Craft):
        u = np.array([10.0, 1.0, 0.5, 0.1, 0.2, 0.3])  # a craft's inputs are tau
    return x, u


@pytest.mark.parametrize("m", INSTANCES, ids=IDS)
def test_no_external_force_is_the_plain_derivative(m: md.Model) -> None:
    """``w=None`` and ``w = 0`` give the plain derivative to the bit, in every form and for every
    class (the base class's ``derivative``, which ``Craft`` overrides with its ``tau`` form)."""
    for form in m.attitude_forms:
        x, u = _state_input(m, form)
        plain = md.Model.derivative(m, x, u)
        np.testing.assert_array_equal(md.Model.derivative(m, x, u, w=None), plain)
        np.testing.assert_array_equal(md.Model.derivative(m, x, u, 0.0, np.zeros(6)), plain)
        np.testing.assert_array_equal(md.Model.derivative(m, x, u, w=[0, 0, 0, 0, 0, 0]), plain)


SIX_DOF = [m for m in INSTANCES if "quaternion" in m.attitude_forms]


@pytest.mark.parametrize("m", SIX_DOF, ids=[type(m).__name__ for m in SIX_DOF])
def test_external_force_enters_the_force_balance(m: md.Model) -> None:
    """For a 6-DOF vessel ``M (nu_dot(w) - nu_dot(0)) = w`` to rounding (``M`` from
    ``vessel_terms``), in both attitude forms; the pose and actuator-state rates do not move.
    ``w`` is scaled to the vessel (``M`` times a moderate acceleration) so that the difference of
    the two derivatives is not lost in their rounding."""
    for form in ("euler", "quaternion"):
        x, u = _state_input(m, form)
        k = 6 if form == "euler" else 7
        mass = m.vessel_terms(x, u)["mass_matrix"]
        w = mass @ np.array([0.02, -0.01, 0.015, 0.03, -0.02, 0.04])
        plain = md.Model.derivative(m, x, u)
        forced = md.Model.derivative(m, x, u, w=w)
        scale = np.abs(w).max()
        np.testing.assert_allclose(
            mass @ (forced - plain)[k : k + 6], w, rtol=1e-9, atol=1e-9 * scale
        )
        np.testing.assert_array_equal(forced[:k], plain[:k])
        np.testing.assert_array_equal(forced[k + 6 :], plain[k + 6 :])


def test_remus100_takes_a_tether_force_with_its_current() -> None:
    """The REMUS 100 with a current: a pure surge pull ``X`` gives ``nu_dot = M^-1 [X, 0, ...]``
    more, in {b} about the CO (the named case of the acceptance test)."""
    m = models.remus100(current_speed=0.3, current_direction=1.0)
    x, u = _state(m), _input(m)
    w = np.array([5.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    delta = m.derivative(x, u, w=w) - m.derivative(x, u)
    expected = np.linalg.solve(m.mass_matrix(), w)
    np.testing.assert_allclose(delta[6:12], expected, rtol=1e-9, atol=1e-15)
    assert delta[6] > 0.0


@pytest.mark.parametrize(
    "m",
    [models.supply(current_speed=0.2), models.clarke83(100, 20, 10, 0.8, 27, -3)],
    ids=["Supply", "Clarke83"],
)
def test_a_surge_sway_yaw_model_takes_x_y_n_and_refuses_heave(m: md.Model) -> None:
    """``[X, Y, N]`` of ``w`` act through the 3x3 mass matrix; a heave force, roll or pitch
    moment has nothing to act on and is refused (not dropped) with a ``MarineError`` naming
    ``w``."""
    x, u = _state(m), _input(m)
    w = np.array([2.0e4, -1.0e4, 0.0, 0.0, 0.0, 3.0e5])
    delta = m.derivative(x, u, w=w) - m.derivative(x, u)
    np.testing.assert_allclose(m.mass_matrix() @ delta[3:6], w[[0, 1, 5]], rtol=1e-9)
    np.testing.assert_array_equal(delta[:3], 0.0)
    for i in (2, 3, 4):
        refused = np.zeros(6)
        refused[i] = 1.0
        with pytest.raises(MarineError, match=rf"w is refused by {type(m).__name__}.*heave"):
            m.derivative(x, u, w=refused)


@pytest.mark.parametrize("m", INSTANCES, ids=IDS)
def test_bad_external_forces_raise_naming_w(m: md.Model) -> None:
    x, u = _state_input(m)
    for bad in (np.zeros(3), np.zeros((6, 1)), np.zeros(7)):
        with pytest.raises(MarineError, match=r"w must have shape \(6,\)"):
            md.Model.derivative(m, x, u, w=bad)
    nan = np.zeros(6)
    nan[4] = np.nan
    with pytest.raises(MarineError, match="w must be finite"):
        md.Model.derivative(m, x, u, w=nan)
    with pytest.raises(MarineError, match="w"):
        md.Model.derivative(m, x, u, w=np.array(["a"] * 6))
    with pytest.raises(MarineError, match="w"):
        md.Model.derivative(m, x, u, w=np.zeros(6, dtype=complex))


def test_craft_derivative_adds_w_to_tau() -> None:
    """``Craft.derivative(x, tau, w=w)`` is the derivative under ``tau + w``, as the base
    class's ``derivative`` of the craft."""
    craft = md.Craft.from_toml(EXAMPLES / "auv.toml")
    tau = np.array([10.0, 1.0, 0.5, 0.1, 0.2, 0.3])
    w = np.array([-3.0, 2.0, 1.0, 0.05, -0.1, 0.2])
    for form in craft.attitude_forms:
        x = _state(craft, form)
        forced = craft.derivative(x, tau, w=w)
        np.testing.assert_allclose(forced, craft.derivative(x, tau + w), rtol=1e-15, atol=0)
        np.testing.assert_allclose(
            forced, md.Model.derivative(craft, x, tau, w=w), rtol=1e-12, atol=1e-14
        )
    with pytest.raises(MarineError, match=r"w must have shape \(6,\)"):
        craft.derivative(_state(craft), tau, w=np.zeros(2))

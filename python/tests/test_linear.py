"""Linearisation, DP/cruise models, sway-yaw and Nomoto models (marine_dynamics.linear)."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import load_reference

import marine_dynamics as md
from marine_dynamics import linear


def _craft() -> md.Craft:
    return md.Craft.from_dict(
        {
            "rigid_body": {
                "mass": 30.0,
                "r_g": [0.0, 0.0, 0.02],
                "inertia_cg": [[0.2, 0, 0], [0, 3.5, 0], [0, 0, 3.6]],
            },
            "added_mass": {"diagonal_derivatives": [-1.0, -30.0, -30.0, -0.1, -3.5, -3.5]},
            "damping": {
                "linear_derivatives": [-5.0, -20.0, -20.0, -1.0, -8.0, -8.0],
                "quadratic_derivatives": [-3.9, -130.0, -130.0, -0.1, -9.7, -9.7],
            },
            "restoring": {"submerged": {"volume": 0.0295, "r_b": [0.0, 0.0, 0.0]}},
            "environment": {"current": {"speed": 0.3, "direction": 1.0, "vertical": 0.0}},
        }
    )


def test_exact_linearization_of_a_craft_matches_central_differences() -> None:
    craft = _craft()
    x0 = np.array([1.0, 2.0, 3.0, 0.1, -0.2, 0.5, 1.5, 0.1, -0.05, 0.02, 0.03, 0.1])
    u0 = np.array([10.0, 1.0, -2.0, 0.1, 0.5, 0.5])
    exact = linear.linearize(craft, x0, u0)
    assert exact.method == "exact"
    assert exact.A.shape == (12, 12) and exact.B.shape == (12, 6)
    assert exact.E is not None and exact.E.shape == (12, 3)
    fd = linear._central_differences(craft, x0, u0)
    assert fd.method == "central_differences" and fd.E is None
    np.testing.assert_allclose(exact.A, fd.A, atol=1e-7 * np.abs(exact.A).max())
    np.testing.assert_allclose(exact.B, fd.B, atol=1e-9)
    np.testing.assert_allclose(exact.f0, craft.derivative(x0, u0), rtol=1e-14, atol=1e-14)
    _a, _b, c, d = exact.state_space()
    assert c.shape == (12, 12) and d.shape == (12, 6)
    with pytest.raises(md.MarineError):
        exact.state_space(c=np.eye(3))


def test_remus100_and_mariner_linearize_exactly() -> None:
    remus = md.models.remus100()
    x0 = np.zeros(12)
    x0[6] = 1.5
    lin = linear.linearize(remus, x0, [0.0, 0.0, 1200 * np.pi / 30])
    assert lin.method == "exact"
    assert lin.A[0, 6] == pytest.approx(1.0, abs=1e-14)
    with pytest.raises(md.MarineError, match="x0"):
        linear.linearize(remus, np.zeros(5), [0.0, 0.0, 0.0])
    ship = md.models.mariner()
    xm = np.array([0.0, 0.0, 0.0, 7.7175, 0.0, 0.0, 0.0])
    lm = linear.linearize(ship, xm, [0.0])
    k = linear.nomoto(np.eye(2), -lm.A[4:6, 4:6], lm.A[4:6, 6])
    ref = load_reference("linear_mariner_nomoto.json")["dimensional"]
    assert abs(k.K) == pytest.approx(ref["K"], rel=1e-9)
    assert (k.T1, k.T2, k.T3) == pytest.approx((ref["T1"], ref["T2"], ref["T3"]), rel=1e-9)
    assert k.T == pytest.approx(k.T1 + k.T2 - k.T3)


def test_other_models_fall_back_to_central_differences() -> None:
    class Osc:
        def derivative(self, x: np.ndarray, u: np.ndarray) -> np.ndarray:
            return np.array([x[1], -4.0 * x[0] - 0.5 * x[1] + u[0]])

    lin = linear.linearize(Osc(), [0.0, 0.0], [0.0])
    assert lin.method == "central_differences"
    np.testing.assert_allclose(lin.A, [[0.0, 1.0], [-4.0, -0.5]], atol=1e-9)
    with pytest.raises(md.MarineError):
        linear.linearize(Osc(), [np.nan, 0.0], [0.0])


def _mariner_prime() -> dict[str, float]:
    m, xg = 798e-5, -0.023
    return {
        "mass": m,
        "x_g": xg,
        "i_z": 39.2e-5,
        "x_udot": -42e-5,
        "y_vdot": -748e-5,
        "y_rdot": -9.354e-5,
        "n_vdot": 4.646e-5,
        "n_rdot": -43.8e-5,
        "x_u": -184e-5,
        "y_v": -1160e-5,
        "y_r": -499e-5 + m,
        "n_v": -264e-5,
        "n_r": -166e-5 + m * xg,
        "y_delta": -278e-5,
        "n_delta": 139e-5,
    }


def test_sway_yaw_nomoto_of_the_mariner() -> None:
    ref = load_reference("linear_mariner_nomoto.json")["prime"]
    m, n, b = linear.sway_yaw_model(_mariner_prime(), 1.0, "davidson_schiff")
    k = linear.nomoto(m, n, b)
    assert (k.K, k.T1, k.T2, k.T3) == pytest.approx(
        (ref["K"], ref["T1"], ref["T2"], ref["T3"]), rel=1e-12
    )
    a, bp = linear.sway_yaw_state_space(m, n, b)
    np.testing.assert_allclose(a, -np.linalg.solve(m, n), rtol=1e-12)
    np.testing.assert_allclose(bp, np.linalg.solve(m, b), rtol=1e-12)
    m1, n1, _ = linear.sway_yaw_model(_mariner_prime(), 1.0, "clarke")
    np.testing.assert_allclose(m1, m)
    assert not np.allclose(n1, n)
    mm, nn = linear.linearized_maneuvering(_mariner_prime(), 1.0)
    assert mm.shape == (3, 3) and nn.shape == (3, 3)
    with pytest.raises(md.MarineError, match="representation"):
        linear.sway_yaw_model(_mariner_prime(), 1.0, "bogus")
    bad = dict(_mariner_prime())
    del bad["mass"]
    with pytest.raises(md.MarineError, match="mass"):
        linear.sway_yaw_model(bad, 1.0)
    with pytest.raises(md.MarineError):
        linear.nomoto(np.eye(2), [[1.0, -2.0], [2.0, 1.0]], [0.0, 1.0])


def test_dp_and_cruise_models() -> None:
    m = np.diag([1.0, 1.0, 2.0, 1.0, 1.0, 1.0])
    d = np.diag([1.0, 1.0, 3.0, 1.0, 1.0, 1.0])
    g = np.diag([0.0, 0.0, 4.0, 1.0, 1.0, 0.0])
    a, b, e = linear.dp_model(m, d, g)
    assert a.shape == (12, 12)
    ev = np.linalg.eigvals(a)
    assert np.min(np.abs(ev - complex(-0.75, np.sqrt(2.0 - 0.5625)))) < 1e-10
    np.testing.assert_array_equal(b, e)
    _ac, _bc, _ec, fc = linear.cruise_model(m, d, g, 2.0)
    np.testing.assert_array_equal(fc[:6], np.eye(6))
    n0 = linear.cruise_damping_matrix(_craft(), 0.0)
    assert n0.shape == (6, 6)
    ep = linear.vessel_parallel([10.0, 5.0, 1.0, 0.0, 0.0, np.pi / 2])
    np.testing.assert_allclose(ep[:2], [5.0, -10.0], atol=1e-12)
    with pytest.raises(md.MarineError):
        linear.dp_model(np.zeros((6, 6)), d, g)


def test_natural_frequencies() -> None:
    w = linear.natural_frequency(4.0e6, 1.0e6, [0.1, 5.0], [1.0e6, 1.0e6])
    assert w == pytest.approx(np.sqrt(2.0), rel=1e-11)
    assert linear.restoring_natural_frequency(0.02, 300.0, 3.0, -3.0) == pytest.approx(1.0)
    with pytest.raises(md.MarineError, match="axis"):
        linear.restoring_natural_frequency(0.02, 300.0, 3.0, -3.0, axis="yaw")
    ma, dp = linear.frequency_independent_matrices(np.ones((6, 6)), [3, 4, 5], [6, 7, 8])
    assert ma[2, 2] == 3.0 and ma[0, 2] == 0.0 and dp[4, 4] == 8.0


def test_python_control_objects() -> None:
    control = pytest.importorskip("control")
    lin = linear.linearize(_craft(), np.zeros(12), np.zeros(6))
    sys = linear.to_control(lin)
    assert isinstance(sys, control.StateSpace)
    assert sys.nstates == 12
    h1, h2 = linear.nomoto_transfer_functions(linear.NomotoConstants(0.185, 118.0, 7.8, 18.5))
    # At low frequency psi/delta ~ K/s for both.
    w = 1e-5
    assert abs(complex(h1(1j * w))) * w == pytest.approx(0.185, rel=1e-2)
    assert abs(complex(h2(1j * w))) * w == pytest.approx(0.185, rel=1e-2)


@pytest.mark.parametrize(
    ("name", "x0", "u0"),
    [
        ("supply", [1.0, 2.0, 0.3, 1.0, 0.2, 0.01], [1e5, 2e4, 1e6]),
        (
            "otter",
            [0, 0, 0.05, 0.02, 0.01, 0.3, 1.5, 0.1, 0, 0.01, 0, 0.05, 80.0, 60.0],
            [80.0, 60.0],
        ),
        ("tanker", [0, 0, 0.1, 8.0, 0.1, 0.001, 0.05, 8.0], [0.05, 8.0]),
        ("container", [0, 0, 0.01, 0.1, 7.0, 0.1, 0.001, 0.002, 0.05, 8.0], [0.05, 8.0]),
        (
            "npsauv",
            [0, 0, 5, 0, 0.02, 0.1, 1.5, 0.05, 0.02, 0, 0.01, 0.02, 0, 0, 0, 0, 100.0],
            [0.05, 0.02, 0, 0, 100.0],
        ),
        (
            "torpedo",
            [0, 0, 5, 0, 0.02, 0.1, 1.5, 0.05, 0.02, 0, 0.01, 0.02, 0.05, -0.05, 0, 0, 120.0],
            [0.05, -0.05, 0, 0, 120.0],
        ),
    ],
)
def test_exact_linearisation_of_library_models_matches_central_differences(
    name: str, x0: list[float], u0: list[float]
) -> None:
    model = getattr(md.models, name)()
    exact = linear.linearize(model, x0, u0)
    assert exact.method == "exact"
    fd = linear._central_differences(model, np.asarray(x0, float), np.asarray(u0, float))
    scale_a = np.max(np.abs(exact.A)) + 1e-12
    scale_b = np.max(np.abs(exact.B)) + 1e-12
    np.testing.assert_allclose(exact.A, fd.A, rtol=1e-5, atol=1e-6 * scale_a)
    np.testing.assert_allclose(exact.B, fd.B, rtol=1e-5, atol=1e-6 * scale_b)
    np.testing.assert_allclose(exact.f0, model.derivative(x0, u0), rtol=1e-12, atol=1e-15)


def _custom_fins() -> np.ndarray:
    """Four fins unlike the defaults: ``[area, cl_delta, drag_factor, x, y, z, roll_angle]``."""
    rows = []
    for area, cl, kd, x, c, gamma_deg in [
        (0.012, 0.6, 0.0, -0.75, 0.12, 260.0),
        (0.009, 0.5, 0.1, -0.8, 0.1, 95.0),
        (0.008, 0.8, 0.0, -0.7, 0.1, 175.0),
        (0.00665, 0.7, 0.0, -0.8, 0.1, 10.0),
    ]:
        g = np.radians(gamma_deg)
        rows.append([area, cl, kd, x, c * np.cos(g), c * np.sin(g), g])
    return np.array(rows)


def _assert_matches_central_differences(model: object, x0: np.ndarray, u0: np.ndarray) -> None:
    exact = linear.linearize(model, x0, u0)
    assert exact.method == "exact"
    fd = linear._central_differences(model, x0, u0)
    np.testing.assert_allclose(exact.A, fd.A, rtol=0, atol=1e-6 * np.abs(exact.A).max())
    np.testing.assert_allclose(exact.B, fd.B, rtol=0, atol=1e-6 * np.abs(exact.B).max())


def test_a_customised_torpedo_linearises_exactly() -> None:
    # Other fins, a slower servo (T = 0.5 s, +-0.25 rad) and a slower shaft (T = 0.4 s): the
    # model is rebuilt on dual numbers with all of them (it used to be refused).
    current = {"current_speed": 0.3, "current_direction": 0.4}
    custom = md.models.torpedo(
        fins=_custom_fins(),
        fin_time_constant=0.5,
        fin_limit=0.25,
        shaft_time_constant=0.4,
        **current,
    )
    default = md.models.torpedo(**current)
    x0 = np.array(
        [0, 0, 5, 0.05, 0.1, 0.3, 1.5, 0.05, 0.02, 0.01, -0.02, 0.05, 0.01, -0.005, 0.005, 0, 90.0]
    )
    u0 = np.array([0.02, -0.01, 0.01, 0.0, 100.0])
    _assert_matches_central_differences(custom, x0, u0)
    lin = linear.linearize(custom, x0, u0)
    ref = linear.linearize(default, x0, u0)
    # Each customisation reaches the Jacobian (not a silent fallback to the default vehicle).
    assert lin.A[12, 12] == pytest.approx(-1 / 0.5, rel=1e-14)
    assert ref.A[12, 12] == pytest.approx(-1 / 0.1, rel=1e-13)
    assert lin.A[16, 16] == pytest.approx(-1 / 0.4, rel=1e-14)
    for j in range(12, 16):
        d = np.abs(lin.A[6:12, j] - ref.A[6:12, j]).max()
        assert d > 1e-2 * np.abs(ref.A[6:12, j]).max(), f"fin {j - 12}"


def test_prestero_with_the_unadjusted_table_linearises_exactly() -> None:
    current = {"current_speed": 0.3, "current_direction": 0.4}
    thesis = md.models.remus100_prestero(coefficients="unadjusted", **current)
    default = md.models.remus100_prestero(**current)
    x0 = np.array([0, 0, 5, 0.05, 0.1, 0.3, 1.5, 0.05, 0.02, 0.01, -0.02, 0.05])
    u0 = np.array([0.05, -0.03, 3.86])
    _assert_matches_central_differences(thesis, x0, u0)
    lin = linear.linearize(thesis, x0, u0)
    ref = linear.linearize(default, x0, u0)
    # dv_dot/dv carries 2 Y_vv |v_r|: a tenth as large with the unadjusted Y_vv = -131 kg/m.
    assert np.abs(lin.A[6:12, 7] - ref.A[6:12, 7]).max() > 0.1 * np.abs(ref.A[6:12, 7]).max()
    # The position columns do not depend on the table.
    np.testing.assert_allclose(lin.A[:, :3], ref.A[:, :3], rtol=0, atol=1e-12)
    # The quaternion form is rebuilt with the same table (ZYX Euler angles to a scalar-first
    # unit quaternion).
    c, s = np.cos(x0[3:6] / 2), np.sin(x0[3:6] / 2)
    q = [
        c[0] * c[1] * c[2] + s[0] * s[1] * s[2],
        s[0] * c[1] * c[2] - c[0] * s[1] * s[2],
        c[0] * s[1] * c[2] + s[0] * c[1] * s[2],
        c[0] * c[1] * s[2] - s[0] * s[1] * c[2],
    ]
    lq = linear.linearize(thesis, np.concatenate([x0[:3], q, x0[6:]]), u0)
    assert lq.method == "exact" and lq.A.shape == (13, 13)
    np.testing.assert_allclose(lq.A[7:, 7:], lin.A[6:, 6:], rtol=0, atol=1e-12)


def test_central_differences_refuse_a_non_finite_jacobian() -> None:
    class Overflowing:
        def derivative(self, x: np.ndarray, u: np.ndarray) -> np.ndarray:
            big = np.inf if x[0] > 0.5 else np.exp(800.0 * x[0])  # overflows past x = 0.89
            return np.array([big, u[0]])

    with pytest.raises(md.MarineError, match="not finite"):
        linear.linearize(Overflowing(), np.array([1.0, 0.0]), np.array([0.0]))
    ok = linear.linearize(Overflowing(), np.array([0.0, 0.0]), np.array([0.0]))
    assert ok.A[0, 0] == pytest.approx(800.0, rel=1e-5)  # truncation (800 h)^2 / 6

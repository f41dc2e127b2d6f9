use approx::assert_relative_eq;
use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

use super::*;

// The four-tank semi-submersible of seed ch. 3 §3.2.4: tanks at r₁ = (−x, −y), r₂ = (x, −y),
// r₃ = (x, y), r₄ = (−x, y), with x = 20 m, y = 15 m (z = 10 m; 100 m² × 30 m tanks), yz-plane
// symmetry (Z_θ = M_z = 0), A_wp = 400 m², ∇ = 30 000 m³, GM_T = 2.5 m, GM_L = 3.0 m.
const X: f64 = 20.0;
const Y: f64 = 15.0;

fn tanks() -> BallastSystem<f64, 4> {
    let t = |x: f64, y: f64| BallastTank::new(Vector3::new(x, y, 10.0), 100.0, 3000.0).unwrap();
    BallastSystem::new(
        [t(-X, -Y), t(X, -Y), t(X, Y), t(-X, Y)],
        &Environment::default(),
    )
    .unwrap()
}

fn g_r() -> Matrix3<f64> {
    let rho_g = 1025.0 * 9.81;
    Matrix3::from_diagonal(&Vector3::new(
        rho_g * 400.0,
        rho_g * 30_000.0 * 2.5,
        rho_g * 30_000.0 * 3.0,
    ))
}

/// The seed's flow model: V̇₁ = −p₁, V̇₂ = −p₃, V̇₃ = p₂ + p₃, V̇₄ = p₁ − p₂.
fn flow_matrix() -> SMatrix<f64, 4, 3> {
    SMatrix::<f64, 4, 3>::from_row_slice(&[
        -1.0, 0.0, 0.0, //
        0.0, 0.0, -1.0, //
        0.0, 1.0, 1.0, //
        1.0, -1.0, 0.0,
    ])
}

fn controller(capacity: f64) -> BallastController<f64, 4, 3> {
    let pump = Pump::new(10.0, capacity, 0.63 * capacity).unwrap();
    BallastController::new(
        tanks(),
        [pump; 3],
        flow_matrix(),
        g_r(),
        [
            Vector3::from_element(0.02),
            Vector3::from_element(1e-4),
            Vector3::zeros(),
        ],
    )
    .unwrap()
}

#[test]
fn pretrim_reproduces_the_four_tank_closed_form() {
    let sys = tanks();
    let eta_d = Vector3::new(0.5, 0.5f64.to_radians(), -0.3f64.to_radians());
    let p = sys.pretrim(&g_r(), &eta_d).unwrap();
    // Seed: V = 1/(4ρg) [1 −1/y 1/x; 1 −1/y −1/x; 1 1/y −1/x; 1 1/y 1/x] G_r η_d.
    let y = g_r() * eta_d;
    let k = 1.0 / (4.0 * 1025.0 * 9.81);
    let want = SVector::<f64, 4>::from([
        k * (y[0] - y[1] / Y + y[2] / X),
        k * (y[0] - y[1] / Y - y[2] / X),
        k * (y[0] + y[1] / Y - y[2] / X),
        k * (y[0] + y[1] / Y + y[2] / X),
    ]);
    assert_relative_eq!(p.volumes, want, max_relative = 1e-12);
    assert!(p.within_limits);
    // g_o of those volumes balances the restoring forces: H V = G_r η_d.
    assert_relative_eq!(
        sys.reduced_ballast_force(&p.volumes),
        y,
        max_relative = 1e-12
    );
    let g_o = sys.ballast_force(&p.volumes);
    assert_eq!((g_o[0], g_o[1], g_o[5]), (0.0, 0.0, 0.0));
    // Total volume A_wp z_d = 200 m³.
    assert_relative_eq!(p.volumes.sum(), 200.0, max_relative = 1e-12);
    // A large roll needs negative water in two tanks: reported, not hidden.
    let big = sys.pretrim(&g_r(), &Vector3::new(0.1, 0.2, 0.0)).unwrap();
    assert!(!big.within_limits);
}

#[test]
fn tanks_on_one_line_cannot_pretrim() {
    let t = |x: f64| BallastTank::new(Vector3::new(x, 0.0, 10.0), 100.0, 3000.0).unwrap();
    let sys = BallastSystem::new([t(-20.0), t(0.0), t(20.0)], &Environment::default()).unwrap();
    assert!(matches!(
        sys.pretrim(&g_r(), &Vector3::new(0.1, 0.01, 0.0)),
        Err(crate::Error::Infeasible { name: "tanks", .. })
    ));
    assert!(BallastTank::new(Vector3::zeros(), 0.0, 1.0).is_err());
    assert!(BallastTank::new(Vector3::zeros(), 1.0, -1.0).is_err());
    assert!(Pump::new(0.0, 1.0, 1.0).is_err());
}

#[test]
fn pumps_saturate_differently_per_direction() {
    let p = Pump::new(5.0, 1.0, 0.5).unwrap();
    assert_eq!(p.saturate(2.0), 1.0);
    assert_eq!(p.saturate(-2.0), -0.5);
    assert_eq!(p.saturate(0.3), 0.3);
    assert!(p.is_saturated(-0.6) && !p.is_saturated(0.9));
    // T ṗ + p = sat(p_d).
    assert_relative_eq!(p.flow_rate(0.2, 2.0), (1.0 - 0.2) / 5.0);
}

#[test]
fn feedback_trims_roll_and_pitch_and_conserves_water() {
    let c = controller(1.0);
    let sys = tanks();
    let z_d = 0.5;
    let v0 = sys
        .pretrim(&g_r(), &Vector3::new(z_d, 0.0, 0.0))
        .unwrap()
        .volumes;
    let state = BallastState {
        volumes: v0,
        flows: SVector::zeros(),
        integral: Vector3::zeros(),
    };
    let eta_d = Vector3::new(z_d, 0.5f64.to_radians(), -0.3f64.to_radians());
    let w = Vector3::zeros();
    assert!(c.is_reachable(&v0, &eta_d, &w));
    let run = c.simulate(&state, &eta_d, &w, 1.0, 3000, 1e-6).unwrap();
    assert_eq!(run.status, BallastStatus::Converged, "{run:?}");
    assert_relative_eq!(run.trim, eta_d, epsilon = 1e-6);
    // The pumps move water between tanks: the total volume is unchanged.
    assert_relative_eq!(run.state.volumes.sum(), v0.sum(), max_relative = 1e-12);
    // A constant roll disturbance is rejected by the integral action.
    let w = Vector3::new(0.0, 2.0e6, 0.0);
    let run = c.simulate(&state, &eta_d, &w, 1.0, 6000, 1e-6).unwrap();
    assert_eq!(run.status, BallastStatus::Converged, "{run:?}");
}

#[test]
fn unreachable_and_saturated_set_points_are_reported() {
    let sys = tanks();
    let v0 = sys
        .pretrim(&g_r(), &Vector3::new(0.5, 0.0, 0.0))
        .unwrap()
        .volumes;
    let state = BallastState {
        volumes: v0,
        flows: SVector::zeros(),
        integral: Vector3::zeros(),
    };
    let w = Vector3::zeros();
    // Heave needs more water in total; the pumps only move it between tanks.
    let c = controller(1.0);
    let heave = Vector3::new(0.8, 0.0, 0.0);
    assert!(!c.is_reachable(&v0, &heave, &w));
    let run = c.simulate(&state, &heave, &w, 1.0, 500, 1e-6).unwrap();
    assert_eq!(run.status, BallastStatus::Unreachable);
    // Tiny pumps cannot move 10 m³ in 200 s.
    let slow = controller(1e-3);
    let eta_d = Vector3::new(0.5, 0.5f64.to_radians(), 0.0);
    let run = slow.simulate(&state, &eta_d, &w, 1.0, 200, 1e-6).unwrap();
    assert_eq!(run.status, BallastStatus::PumpsSaturated);
    assert!(slow.simulate(&state, &eta_d, &w, 0.0, 10, 1e-6).is_err());
}

#[test]
fn a_tank_running_empty_is_reported() {
    // 50 m³ per tank (0.5 m of heave) cannot heel the rig 20°: that needs ≈ 860 m³ moved across
    // 30 m. Fast pumps and no integral action, so the pumps never saturate and the tank limit
    // is what stops the loop.
    let sys = tanks();
    let v0 = sys
        .pretrim(&g_r(), &Vector3::new(0.5, 0.0, 0.0))
        .unwrap()
        .volumes;
    let state = BallastState {
        volumes: v0,
        flows: SVector::zeros(),
        integral: Vector3::zeros(),
    };
    let pump = Pump::new(10.0, 100.0, 100.0).unwrap();
    let c = BallastController::new(
        tanks(),
        [pump; 3],
        flow_matrix(),
        g_r(),
        [
            Vector3::from_element(0.02),
            Vector3::zeros(),
            Vector3::zeros(),
        ],
    )
    .unwrap();
    let eta_d = Vector3::new(0.5, 20f64.to_radians(), 0.0);
    let w = Vector3::zeros();
    assert!(c.is_reachable(&v0, &eta_d, &w)); // in the range of H L, only the water is short
    let run = c.simulate(&state, &eta_d, &w, 1.0, 2000, 1e-6).unwrap();
    assert_eq!(run.status, BallastStatus::TankLimit);
    assert!(run.state.volumes.iter().all(|v| (0.0..=3000.0).contains(v)));
    assert!(
        run.state.volumes.iter().any(|v| *v == 0.0),
        "{:?}",
        run.state.volumes
    );
    assert!(run.trim[1] > 0.0 && run.trim[1] < 20f64.to_radians()); // heeled, not enough
}

#[test]
fn a_run_can_be_stopped_between_steps() {
    let c = controller(1.0);
    let state = BallastState {
        volumes: SVector::from_element(1500.0),
        flows: SVector::zeros(),
        integral: Vector3::zeros(),
    };
    let eta_d = Vector3::new(0.0, 0.5f64.to_radians(), 0.0);
    let w = Vector3::zeros();
    let steps = 3 * STOP_POLL_STEPS;
    // Never stopped: the same run as `simulate`, polled at 0, P, 2P.
    let mut polls = Vec::new();
    let run = c
        .simulate_with(&state, &eta_d, &w, 0.5, steps, 1e-6, |k| {
            polls.push(k);
            false
        })
        .unwrap();
    assert_eq!(polls, [0, STOP_POLL_STEPS, 2 * STOP_POLL_STEPS]);
    assert_eq!(
        run,
        c.simulate(&state, &eta_d, &w, 0.5, steps, 1e-6).unwrap()
    );
    // Stopped at the third poll: the step and its time are reported.
    let mut n = 0;
    let e = c
        .simulate_with(&state, &eta_d, &w, 0.5, steps, 1e-6, |_| {
            n += 1;
            n == 3
        })
        .unwrap_err();
    assert_eq!(
        e,
        Error::StepFailed {
            step: 2 * STOP_POLL_STEPS,
            t: 0.5 * (2 * STOP_POLL_STEPS) as f64,
            reason: "stopped by the caller (an interrupt)",
        }
    );
}

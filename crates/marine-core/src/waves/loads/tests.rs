//! Wave loads against closed forms and physical identities.

use approx::assert_relative_eq;
use core::f64::consts::PI;
use nalgebra::{UnitQuaternion, Vector3, Vector6};

use super::*;
use crate::damping::{DragCoefficient, MorisonMember};
use crate::environment::{Current, Environment};
use crate::kinematics::pose::{Attitude, Pose};
use crate::waves::field::{RegularWave, WaveField, WaveKinematics};

const G: f64 = 9.81;
const RHO: f64 = 1025.0;
const DEEP: f64 = f64::INFINITY;

/// A sum of regular waves (linear superposition), the local stand-in for a sea state.
struct Sum<'a>(&'a [RegularWave]);

impl WaveField for Sum<'_> {
    fn elevation(&self, t: f64, x: f64, y: f64) -> f64 {
        self.0.iter().map(|w| w.elevation(t, x, y)).sum()
    }
    fn kinematics(&self, t: f64, p: &Vector3<f64>) -> WaveKinematics {
        let mut k = WaveKinematics::zero();
        for w in self.0 {
            let c = w.kinematics(t, p);
            k.elevation += c.elevation;
            k.velocity += c.velocity;
            k.acceleration += c.acceleration;
            k.dynamic_pressure += c.dynamic_pressure;
        }
        k
    }
}

fn origin() -> Pose {
    Pose::from_euler(&Vector6::zeros()).unwrap()
}

fn wave(a: f64, w: f64, beta: f64, phase: f64) -> RegularWave {
    RegularWave::new(a, w, beta, phase, DEEP, G).unwrap()
}

/// A surface-piercing vertical column at the origin, from 2 m above the water to `d` below.
fn column(diameter: f64, d: f64, cd: f64, ca: f64) -> WaveMember {
    let m = MorisonMember::new(
        Vector3::new(0.0, 0.0, (d - 2.0) / 2.0),
        Vector3::z(),
        diameter,
        d + 2.0,
        DragCoefficient::Constant(cd),
    )
    .unwrap();
    WaveMember::new(m, ca).unwrap()
}

/// Fixed vertical cylinder in a deep-water regular wave: per unit length
/// `u = ω a e^{−kz} cos θ`, `u̇ = ω² a e^{−kz} sin θ` with `θ = −ω t` at the axis, so
/// `F = ρ C_M A ω² a (1 − e^{−kd})/k sin θ + ½ ρ C_D D ω² a² (1 − e^{−2kd})/(2k) |cos θ| cos θ`
/// and `M_y = ∫ z f dz` with `∫₀ᵈ z e^{−κz} dz = (1 − e^{−κd}(1 + κd))/κ²`.
#[test]
fn fixed_vertical_cylinder_inertia_and_drag() {
    let (diam, d, cd, ca) = (2.0, 20.0, 1.1, 0.9);
    let member = column(diam, d, cd, ca);
    let (a, w) = (1.5, 0.6);
    let wv = wave(a, w, 0.0, 0.0);
    let k = w * w / G;
    let area = PI * diam * diam / 4.0;
    let inertia_amp = RHO * (1.0 + ca) * area * w * w * a * (1.0 - (-k * d).exp()) / k;
    let drag_amp = 0.5 * RHO * cd * diam * w * w * a * a * (1.0 - (-2.0 * k * d).exp()) / (2.0 * k);
    let zint = |kap: f64| (1.0 - (-kap * d).exp() * (1.0 + kap * d)) / (kap * kap);
    let env = Environment::default();
    for i in 0..24 {
        let t = 0.37 * i as f64;
        let th = -w * t;
        let tau = member.load(&wv, t, &origin(), &Vector6::zeros(), &env);
        let fi = inertia_amp * th.sin();
        let fd = drag_amp * th.cos().abs() * th.cos();
        assert_relative_eq!(tau[0], fi + fd, epsilon = 1e-9 * inertia_amp);
        let my = RHO * (1.0 + ca) * area * w * w * a * zint(k) * th.sin()
            + 0.5 * RHO * cd * diam * w * w * a * a * zint(2.0 * k) * th.cos().abs() * th.cos();
        assert_relative_eq!(tau[4], my, epsilon = 1e-9 * inertia_amp * d);
        for j in [1, 2, 3, 5] {
            assert!(tau[j].abs() < 1e-9 * inertia_amp * d, "{j}: {}", tau[j]);
        }
    }
    // Under the crest (θ = 0) the load is the drag amplitude, a quarter period later the
    // inertia amplitude (θ = −π/2: u̇ = −ω² a e^{−kz}).
    let tau = member.load(&wv, 0.0, &origin(), &Vector6::zeros(), &env);
    assert_relative_eq!(tau[0], drag_amp, max_relative = 1e-10);
    let tau = member.load(&wv, PI / (2.0 * w), &origin(), &Vector6::zeros(), &env);
    assert_relative_eq!(tau[0], -inertia_amp, max_relative = 1e-10);
}

/// The same column in finite depth, as deep as the water (to the bed): the inertia force is
/// `ρ C_M A ω² a sin θ ∫₀ʰ cosh k(h−z)/sinh kh dz = ρ C_M A ω² a sin θ / k` (the velocity
/// potential's depth integral).
#[test]
fn column_to_the_bed_in_finite_depth() {
    let h = 30.0;
    let wv = RegularWave::new(1.0, 0.5, 0.0, 0.0, h, G).unwrap();
    let k = wv.wave_number();
    let member = column(1.0, h, 0.0, 1.0).with_quadrature(Quadrature::new(8, 2).unwrap());
    let env = Environment::default();
    let t = PI / (2.0 * 0.5);
    let tau = member.load(&wv, t, &origin(), &Vector6::zeros(), &env);
    let amp = RHO * 2.0 * PI / 4.0 * 0.25 * 1.0 / k;
    assert_relative_eq!(tau[0], -amp, max_relative = 1e-10);
}

#[test]
fn still_water_and_the_morison_damping() {
    let env = Environment::default();
    let still = wave(0.0, 0.8, 0.3, 0.0);
    // A fixed member: exactly zero.
    let member = column(1.0, 10.0, 1.0, 1.0);
    assert_eq!(
        member.load(&still, 3.0, &origin(), &Vector6::zeros(), &env),
        Vector6::zeros()
    );
    // A fully submerged brace, tilted, on a body with an attitude, translating (ω = 0): the
    // integrated drag is the lumped Morison damping force, with either drag coefficient.
    for cd in [
        DragCoefficient::Constant(0.8),
        DragCoefficient::CircularCylinder,
    ] {
        let brace = MorisonMember::new(
            Vector3::new(3.0, -1.0, 6.0),
            Vector3::new(1.0, 0.5, 0.7),
            0.6,
            4.0,
            cd,
        )
        .unwrap();
        let member = WaveMember::new(brace, 1.0).unwrap();
        let pose = Pose::from_euler(&Vector6::new(10.0, 5.0, 0.5, 0.1, -0.05, 0.7)).unwrap();
        let nu = Vector6::new(0.9, -0.4, 0.2, 0.0, 0.0, 0.0);
        let tau = member.load(&still, 1.0, &pose, &nu, &env);
        assert_relative_eq!(tau, brace.force(&nu, &env), max_relative = 1e-12);
        // In a current: the damping at ν_r = ν − [Rᵀ v_c; 0].
        let mut envc = env;
        envc.current = Current {
            speed: 0.7,
            direction: 0.4,
            vertical: 0.1,
        };
        let vc = pose.rotation().transpose() * envc.current.velocity_ned();
        let nu_r = nu - Vector6::new(vc.x, vc.y, vc.z, 0.0, 0.0, 0.0);
        let tau = member.load(&still, 1.0, &pose, &nu, &envc);
        assert_relative_eq!(tau, brace.force(&nu_r, &envc), max_relative = 1e-12);
        // The still-water excess is zero, exactly.
        assert_eq!(
            member.wave_excess_load(&still, 1.0, &pose, &nu, &envc),
            Vector6::zeros()
        );
        // With rotation the lumped force is the short-member limit of the integrated one.
        let nu = Vector6::new(0.9, -0.4, 0.2, 0.1, -0.2, 0.3);
        let tau = member.load(&still, 1.0, &pose, &nu, &env);
        let lumped = brace.force(&nu, &env);
        assert!((tau - lumped).norm() > 1e-6 * lumped.norm());
        let short = MorisonMember::new(
            Vector3::new(3.0, -1.0, 6.0),
            Vector3::new(1.0, 0.5, 0.7),
            0.6,
            0.04,
            cd,
        )
        .unwrap();
        let tau_s = WaveMember::new(short, 1.0)
            .unwrap()
            .load(&still, 1.0, &pose, &nu, &env);
        assert_relative_eq!(tau_s, short.force(&nu, &env), max_relative = 1e-4);
    }
}

/// `load = wave_excess_load + still-water load` in waves and a current; the excess of a member
/// moving with `ν` is not the load at `ν = 0` (drag is quadratic).
#[test]
fn excess_is_the_load_minus_its_still_water_value() {
    let mut env = Environment::default();
    env.current.speed = 0.5;
    let member = column(1.5, 12.0, 1.0, 1.0);
    let wv = wave(1.0, 0.9, 0.3, 0.2);
    let still = wave(0.0, 0.9, 0.3, 0.2);
    let pose = Pose::from_euler(&Vector6::new(4.0, -2.0, 0.3, 0.05, 0.02, 1.0)).unwrap();
    let nu = Vector6::new(1.2, 0.1, 0.0, 0.01, 0.02, 0.05);
    let total = member.load(&wv, 2.0, &pose, &nu, &env);
    let excess = member.wave_excess_load(&wv, 2.0, &pose, &nu, &env);
    let still_load = member.load(&still, 2.0, &pose, &nu, &env);
    assert_relative_eq!(total, excess + still_load, epsilon = 1e-9 * total.norm());
    assert!(still_load.norm() > 1e-3 * total.norm());
}

#[test]
fn inertia_loads_superpose_and_drag_does_not() {
    let env = Environment::default();
    let waves = [
        wave(0.8, 0.5, 0.2, 0.3),
        wave(0.5, 0.9, -0.7, 1.1),
        wave(0.3, 1.4, 2.0, -0.4),
    ];
    let pose = Pose::from_euler(&Vector6::new(2.0, 1.0, 0.0, 0.04, -0.03, 0.6)).unwrap();
    let nu = Vector6::new(0.5, 0.0, 0.0, 0.0, 0.0, 0.02);
    let brace = |cd: f64| {
        WaveMember::new(
            MorisonMember::new(
                Vector3::new(-4.0, 3.0, 5.0),
                Vector3::new(1.0, -1.0, 0.3),
                1.0,
                16.0,
                DragCoefficient::Constant(cd),
            )
            .unwrap(),
            1.0,
        )
        .unwrap()
    };
    let m = brace(0.0);
    let whole = m.load(&Sum(&waves), 1.7, &pose, &nu, &env);
    let parts = waves.iter().fold(Vector6::zeros(), |acc, w| {
        acc + m.load(w, 1.7, &pose, &nu, &env)
    });
    assert_relative_eq!(whole, parts, epsilon = 1e-10 * whole.norm());
    let m = brace(1.0);
    let whole = m.load(&Sum(&waves), 1.7, &pose, &nu, &env);
    let parts = waves.iter().fold(Vector6::zeros(), |acc, w| {
        acc + m.load(w, 1.7, &pose, &nu, &env)
    });
    assert!((whole - parts).norm() > 1e-3 * whole.norm());
    // members_load is the sum over the members.
    let ms = [brace(0.5), column(1.0, 8.0, 1.0, 1.0)];
    let sum = members_load(&ms, &Sum(&waves), 0.4, &pose, &nu, &env, false);
    let each = ms[0].load(&Sum(&waves), 0.4, &pose, &nu, &env)
        + ms[1].load(&Sum(&waves), 0.4, &pose, &nu, &env);
    assert_relative_eq!(sum, each, epsilon = 1e-12 * sum.norm());
}

/// The same physical member described in two body frames related by a rotation `R₀`
/// (`r' = R₀ r`, `e' = R₀ e`, `R' = R R₀ᵀ`, `ν' = [R₀ v; R₀ ω]`) gets the rotated load.
#[test]
fn rotation_invariance() {
    let env = Environment::default();
    let waves = [wave(1.0, 0.7, 0.4, 0.0), wave(0.6, 1.1, -1.2, 0.9)];
    let q_a = UnitQuaternion::from_euler_angles(0.1, -0.08, 0.9);
    let q0 = UnitQuaternion::from_euler_angles(0.5, 0.3, -1.4);
    let q_b = q_a * q0.inverse();
    let r0 = q0.to_rotation_matrix().into_inner();
    let p = Vector3::new(5.0, -3.0, 0.4);
    let (r, e) = (Vector3::new(2.0, 1.0, 4.0), Vector3::new(0.3, 0.2, 1.0));
    let nu = Vector6::new(0.8, -0.3, 0.1, 0.05, -0.02, 0.04);
    let mk = |r: Vector3<f64>, e: Vector3<f64>| {
        WaveMember::new(
            MorisonMember::new(r, e, 0.8, 12.0, DragCoefficient::CircularCylinder).unwrap(),
            1.0,
        )
        .unwrap()
    };
    let pose_a = Pose {
        position: p,
        attitude: Attitude::Quaternion(q_a),
    };
    let pose_b = Pose {
        position: p,
        attitude: Attitude::Quaternion(q_b),
    };
    let v = r0 * nu.fixed_rows::<3>(0);
    let w = r0 * nu.fixed_rows::<3>(3);
    let nu_b = Vector6::new(v.x, v.y, v.z, w.x, w.y, w.z);
    let ta = mk(r, e).load(&Sum(&waves), 2.3, &pose_a, &nu, &env);
    let tb = mk(r0 * r, r0 * e).load(&Sum(&waves), 2.3, &pose_b, &nu_b, &env);
    let fa = r0 * ta.fixed_rows::<3>(0);
    let ma = r0 * ta.fixed_rows::<3>(3);
    assert_relative_eq!(
        tb,
        Vector6::new(fa.x, fa.y, fa.z, ma.x, ma.y, ma.z),
        epsilon = 1e-9 * ta.norm()
    );
    assert!(ta.norm() > 1.0);
}

/// Partially wet members: only the part below z = 0 is loaded; a dry member has no load.
#[test]
fn wetted_part_only() {
    let env = Environment::default();
    let wv = wave(1.0, 0.7, 0.0, 0.0);
    let t = PI / (2.0 * 0.7);
    // A column from 2 m above to 10 m below equals one from 0 to 10 m below.
    let piercing = column(1.0, 10.0, 1.0, 1.0);
    let wet = WaveMember::new(
        MorisonMember::new(
            Vector3::new(0.0, 0.0, 5.0),
            Vector3::z(),
            1.0,
            10.0,
            DragCoefficient::Constant(1.0),
        )
        .unwrap(),
        1.0,
    )
    .unwrap();
    let (a, b) = (
        piercing.load(&wv, t, &origin(), &Vector6::zeros(), &env),
        wet.load(&wv, t, &origin(), &Vector6::zeros(), &env),
    );
    assert_relative_eq!(a, b, max_relative = 1e-12);
    // Lift the body 20 m: dry.
    let up = Pose::from_euler(&Vector6::new(0.0, 0.0, -20.0, 0.0, 0.0, 0.0)).unwrap();
    assert_eq!(
        piercing.load(&wv, t, &up, &Vector6::zeros(), &env),
        Vector6::zeros()
    );
    assert_eq!(piercing.added_mass(&up, &env), nalgebra::Matrix6::zeros());
    assert_eq!(piercing.wetted_interval(&up.position, &up.rotation()), None);
}

/// The member's added mass against its closed form for a vertical member at `x₀`:
/// `m_a = ρ C_A π D²/4`, `M_A,11 = M_A,22 = m_a ℓ`, `M_A,15 = m_a ∫ z`, `M_A,55 = m_a ∫ z²`,
/// `M_A,26 = m_a ℓ x₀`, `M_A,66 = m_a ℓ x₀²`, nothing along the axis; symmetric, PSD.
#[test]
fn member_added_mass_closed_form() {
    let env = Environment::default();
    let (x0, d, ca) = (6.0, 1.2, 0.8);
    // From z = −1 (dry part) to z = 9: wetted 0 … 9.
    let m = WaveMember::new(
        MorisonMember::new(
            Vector3::new(x0, 0.0, 4.0),
            Vector3::z(),
            d,
            10.0,
            DragCoefficient::Constant(1.0),
        )
        .unwrap(),
        ca,
    )
    .unwrap();
    let ma = m.added_mass(&origin(), &env);
    let mpl = RHO * ca * PI * d * d / 4.0;
    let (z1, z2) = (0.0f64, 9.0f64);
    let l = z2 - z1;
    let e = 1e-9 * mpl * 1e3;
    assert_relative_eq!(ma[(0, 0)], mpl * l, epsilon = e);
    assert_relative_eq!(ma[(1, 1)], mpl * l, epsilon = e);
    assert_relative_eq!(ma[(2, 2)], 0.0, epsilon = e);
    assert_relative_eq!(ma[(0, 4)], mpl * (z2 * z2 - z1 * z1) / 2.0, epsilon = e);
    assert_relative_eq!(ma[(1, 3)], -mpl * (z2 * z2 - z1 * z1) / 2.0, epsilon = e);
    assert_relative_eq!(
        ma[(4, 4)],
        mpl * (z2.powi(3) - z1.powi(3)) / 3.0,
        epsilon = e
    );
    assert_relative_eq!(
        ma[(3, 3)],
        mpl * (z2.powi(3) - z1.powi(3)) / 3.0,
        epsilon = e
    );
    assert_relative_eq!(ma[(1, 5)], mpl * l * x0, epsilon = e);
    assert_relative_eq!(ma[(5, 5)], mpl * l * x0 * x0, epsilon = e);
    assert_relative_eq!(ma[(4, 5)], 0.0, epsilon = e);
    assert_eq!(ma, ma.transpose());
    // −M_A ν̇ is the generalised force of −m_a (v̇_o + ω̇ × r)_n along the member, for a tilted
    // member and any ν̇ (numerical integration by the trapezoidal rule, an independent route).
    let axis = Vector3::new(0.4, -0.3, 1.0).normalize();
    let centre = Vector3::new(-2.0, 1.0, 3.0);
    let tilted = WaveMember::new(
        MorisonMember::new(centre, axis, d, 5.0, DragCoefficient::Constant(1.0)).unwrap(),
        ca,
    )
    .unwrap();
    let ma = tilted.added_mass(&origin(), &env);
    let acc = Vector6::new(0.3, -0.2, 0.5, 0.1, 0.2, -0.15);
    let (s0, s1) = tilted
        .wetted_interval(&Vector3::zeros(), &nalgebra::Matrix3::identity())
        .unwrap();
    let n = 20_000;
    let mut tau = Vector6::zeros();
    for i in 0..=n {
        let s = s0 + (s1 - s0) * i as f64 / n as f64;
        let w = if i == 0 || i == n { 0.5 } else { 1.0 } * (s1 - s0) / n as f64;
        let r = centre + axis * s;
        let a = acc.fixed_rows::<3>(0) + acc.fixed_rows::<3>(3).cross(&r);
        let an = a - axis * axis.dot(&a);
        let f = -an * mpl * w;
        let mo = r.cross(&f);
        tau += Vector6::new(f.x, f.y, f.z, mo.x, mo.y, mo.z);
    }
    assert_relative_eq!(-(ma * acc), tau, epsilon = 1e-6 * tau.norm());
    let eig = ma.symmetric_eigen().eigenvalues;
    assert!(eig.iter().all(|&l| l > -1e-9 * ma.norm()));
}

/// `F_FK = ρ V u̇(c)` is exact for a sphere: against a fine surface integral of `−p_d n` over
/// the sphere in a short wave (`kR ≈ 1.2`).
#[test]
fn sphere_froude_krylov_is_exact() {
    let env = Environment::default();
    let rad: f64 = 3.0;
    let c = Vector3::new(1.0, 2.0, 5.0);
    let waves = [wave(1.0, 2.0, 0.3, 0.1), wave(0.5, 1.2, -1.0, 2.0)];
    let field = Sum(&waves);
    let t = 0.8;
    let body = SubmergedVolume::new(c, 4.0 / 3.0 * PI * rad.powi(3)).unwrap();
    let tau = body.load(&field, t, &origin(), &env);
    // Surface integral: u = cos φ by Gauss–Legendre (dS = R² du dλ), λ by the trapezoidal rule.
    let q = Quadrature::<f64>::new(8, 4).unwrap();
    let nl = 96;
    let mut f = Vector3::zeros();
    let mut m = Vector3::zeros();
    q.for_each(-1.0, 1.0, |u, wu| {
        let s = (1.0 - u * u).sqrt();
        for j in 0..nl {
            let lam = 2.0 * PI * j as f64 / nl as f64;
            let n = Vector3::new(s * lam.cos(), s * lam.sin(), u);
            let p = c + n * rad;
            let pd = RHO * field.kinematics(t, &p).dynamic_pressure;
            let df = -n * pd * rad * rad * wu * 2.0 * PI / nl as f64;
            f += df;
            m += p.cross(&df);
        }
    });
    assert_relative_eq!(
        tau.fixed_rows::<3>(0).into_owned(),
        f,
        epsilon = 1e-9 * f.norm()
    );
    assert_relative_eq!(
        tau.fixed_rows::<3>(3).into_owned(),
        m,
        epsilon = 1e-9 * m.norm()
    );
    // With C_A = ½ the long-wave total inertia force ρ (1 + C_A) V u̇.
    let b2 = body.with_added_mass_coefficient(0.5).unwrap();
    assert_relative_eq!(
        b2.load(&field, t, &origin(), &env),
        tau * 1.5,
        max_relative = 1e-12
    );
    assert!(SubmergedVolume::new(c, 0.0).is_err());
    assert!(body.with_added_mass_coefficient(-1.0).is_err());
}

/// Vertical cylinder (radius R, draft d) in a deep-water head wave: the exact Froude–Krylov
/// surge force `F_x = −2π R ρ g a J₁(kR) (1 − e^{−kd})/k sin ωt` (side) and heave force
/// `F_z = −2π R ρ g a J₁(kR) e^{−kd}/k cos ωt` (bottom; `→ −ρ g a π R² e^{−kd} cos ωt` for
/// `kR → 0`), Bessel's J₁ from `libm` (an independent implementation).
#[test]
fn vertical_cylinder_froude_krylov_closed_forms() {
    let env = Environment::default();
    let (rad, d, a, w) = (8.0, 12.0, 1.3, 1.2);
    let k = w * w / G;
    let hull = CylinderHull::new(Vector3::zeros(), rad, d)
        .unwrap()
        .with_quadrature(48, Quadrature::new(8, 1).unwrap())
        .unwrap();
    let wv = wave(a, w, 0.0, 0.0);
    let j1 = libm::j1(k * rad);
    let fx_amp = 2.0 * PI * rad * RHO * G * a * j1 * (1.0 - (-k * d).exp()) / k;
    let fz_amp = 2.0 * PI * rad * RHO * G * a * j1 * (-k * d).exp() / k;
    for i in 0..10 {
        let t = 0.41 * i as f64;
        let tau = hull.load(&wv, t, &origin(), &env);
        assert_relative_eq!(tau[0], -fx_amp * (w * t).sin(), epsilon = 1e-9 * fx_amp);
        assert_relative_eq!(tau[2], -fz_amp * (w * t).cos(), epsilon = 1e-9 * fx_amp);
        assert!(tau[1].abs() < 1e-9 * fx_amp && tau[3].abs() < 1e-9 * fx_amp * d);
    }
    // Long waves: the bottom pressure on the water-plane area.
    let long = wave(a, 0.2, 0.0, 0.0);
    let kl = 0.04 / G;
    let tau =
        CylinderHull::new(Vector3::zeros(), 2.0, d)
            .unwrap()
            .load(&long, 0.0, &origin(), &env);
    assert_relative_eq!(
        tau[2],
        -RHO * G * a * PI * 4.0 * (-kl * d).exp(),
        max_relative = 1e-4
    );
}

/// Box barge (L, B, d) in a deep-water head wave: `F_x = −2 ρ g a B (1 − e^{−kd})/k sin(kL/2) sin ωt`
/// (bow and stern), `F_z = −2 ρ g a B e^{−kd}/k sin(kL/2) cos ωt` (bottom), no sway, roll or yaw;
/// in beam seas the same with `L ↔ B` on `y`.
#[test]
fn box_froude_krylov_closed_forms() {
    let env = Environment::default();
    let (l, b, d, a, w) = (40.0, 10.0, 5.0, 1.0, 0.8);
    let k = w * w / G;
    let fine = BoxHull::new(Vector3::zeros(), l, b, d)
        .unwrap()
        .with_quadrature(Quadrature::new(8, 1).unwrap());
    let fx =
        |l: f64, b: f64| 2.0 * RHO * G * a * b * (1.0 - (-k * d).exp()) / k * (k * l / 2.0).sin();
    let fz = |l: f64, b: f64| 2.0 * RHO * G * a * b * (-k * d).exp() / k * (k * l / 2.0).sin();
    for i in 0..8 {
        let t = 0.53 * i as f64;
        let (s, c) = (w * t).sin_cos();
        let tau = fine.load(&wave(a, w, 0.0, 0.0), t, &origin(), &env);
        let scale = fz(l, b);
        assert_relative_eq!(tau[0], -fx(l, b) * s, epsilon = 1e-9 * scale);
        assert_relative_eq!(tau[2], -fz(l, b) * c, epsilon = 1e-9 * scale);
        for j in [1, 3, 5] {
            assert!(tau[j].abs() < 1e-9 * scale * l, "{j}: {}", tau[j]);
        }
        let tau = fine.load(&wave(a, w, PI / 2.0, 0.0), t, &origin(), &env);
        assert_relative_eq!(tau[1], -fx(b, l) * s, epsilon = 1e-9 * scale);
        assert_relative_eq!(tau[2], -fz(b, l) * c, epsilon = 1e-9 * scale);
    }
    // The default 4-point rule is within 1e-4 here.
    let coarse = BoxHull::new(Vector3::zeros(), l, b, d).unwrap();
    let tau = coarse.load(&wave(a, w, 0.0, 0.0), 0.0, &origin(), &env);
    assert_relative_eq!(tau[2], -fz(l, b), max_relative = 1e-4);
    assert_eq!(coarse.points(), 80);
}

/// A yawed box in a wave from `β` is the unyawed box in a wave from `β − ψ`, loads rotated.
#[test]
fn yawed_box_equals_rotated_wave() {
    let env = Environment::default();
    let hull = BoxHull::new(Vector3::new(2.0, 0.5, 0.0), 30.0, 8.0, 4.0).unwrap();
    let (psi, beta) = (0.7, 1.9);
    let yawed = Pose::from_euler(&Vector6::new(0.0, 0.0, 0.0, 0.0, 0.0, psi)).unwrap();
    let a = hull.load(&wave(1.0, 0.9, beta, 0.4), 1.3, &yawed, &env);
    let b = hull.load(&wave(1.0, 0.9, beta - psi, 0.4), 1.3, &origin(), &env);
    assert_relative_eq!(a, b, epsilon = 1e-9 * b.norm());
}

#[test]
fn bad_input_is_named() {
    let m = MorisonMember::new(
        Vector3::zeros(),
        Vector3::z(),
        1.0,
        1.0,
        DragCoefficient::Constant(1.0),
    )
    .unwrap();
    assert!(matches!(
        WaveMember::new(m, -0.1),
        Err(crate::Error::OutOfRange {
            name: "added_mass_coefficient",
            ..
        })
    ));
    assert!(matches!(
        WaveMember::new(m, f64::NAN),
        Err(crate::Error::NonFinite {
            name: "added_mass_coefficient"
        })
    ));
    assert!(matches!(
        BoxHull::new(Vector3::zeros(), 1.0, -1.0, 1.0),
        Err(crate::Error::OutOfRange { name: "beam", .. })
    ));
    assert!(matches!(
        CylinderHull::new(Vector3::new(f64::NAN, 0.0, 0.0), 1.0, 1.0),
        Err(crate::Error::NonFinite {
            name: "waterline_centre"
        })
    ));
    let c = CylinderHull::new(Vector3::zeros(), 1.0, 1.0).unwrap();
    assert!(
        c.with_quadrature(2, Quadrature::new(4, 1).unwrap())
            .is_err()
    );
    assert!(
        c.with_quadrature(257, Quadrature::new(4, 1).unwrap())
            .is_err()
    );
}

#[test]
fn works_in_f32() {
    let env = Environment::<f32>::default();
    let wv = RegularWave::<f32>::new(1.0, 0.7, 0.2, 0.0, f32::INFINITY, 9.81).unwrap();
    let m = WaveMember::new(
        MorisonMember::<f32>::new(
            Vector3::new(0.0, 0.0, 5.0),
            Vector3::z(),
            1.0,
            12.0,
            DragCoefficient::CircularCylinder,
        )
        .unwrap(),
        1.0,
    )
    .unwrap();
    let pose = Pose::<f32>::from_euler(&Vector6::new(0.0, 0.0, 0.0, 0.01, 0.0, 0.3)).unwrap();
    let nu = Vector6::<f32>::new(0.5, 0.0, 0.0, 0.0, 0.0, 0.01);
    let tau = m.load(&wv, 1.0, &pose, &nu, &env);
    let ma = m.added_mass(&pose, &env);
    let b = BoxHull::<f32>::new(Vector3::zeros(), 20.0, 6.0, 3.0)
        .unwrap()
        .load(&wv, 1.0, &pose, &env);
    let c = CylinderHull::<f32>::new(Vector3::zeros(), 2.0, 6.0)
        .unwrap()
        .load(&wv, 1.0, &pose, &env);
    let s = SubmergedVolume::<f32>::new(Vector3::new(0.0, 0.0, 8.0), 3.0)
        .unwrap()
        .load(&wv, 1.0, &pose, &env);
    // Against the f64 computation.
    let wv64 = RegularWave::new(1.0, 0.7, 0.2, 0.0, DEEP, G).unwrap();
    let m64 = WaveMember::new(
        MorisonMember::new(
            Vector3::new(0.0, 0.0, 5.0),
            Vector3::z(),
            1.0,
            12.0,
            DragCoefficient::CircularCylinder,
        )
        .unwrap(),
        1.0,
    )
    .unwrap();
    let pose64 = Pose::from_euler(&Vector6::new(0.0, 0.0, 0.0, 0.01, 0.0, 0.3)).unwrap();
    let tau64 = m64.load(
        &wv64,
        1.0,
        &pose64,
        &Vector6::new(0.5, 0.0, 0.0, 0.0, 0.0, 0.01),
        &Environment::default(),
    );
    for i in 0..6 {
        assert!((f64::from(tau[i]) - tau64[i]).abs() < 1e-4 * tau64.norm());
    }
    assert!(
        ma.iter()
            .chain(b.iter())
            .chain(c.iter())
            .chain(s.iter())
            .all(|v| v.is_finite())
    );
}

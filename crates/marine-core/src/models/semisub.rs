//! Linear 6-DOF low-frequency model of a semi-submersible rig with two pontoons, four columns
//! ("legs") and bracings, built from its main dimensions by strip theory (MSS
//! `CRAFT/SHIP/models/semisubModels/rig.m` and `data_rig.m`, T. I. Fossen 2000, MSS commit
//! 736a3d1; 2-D added-mass coefficients of box sections from Triantafyllou & Amzallag, MIT Sea
//! Grant report MITSG 85-30TN, pp. 56–57, Figs. 2.2–2.3, as tabulated in rig.m):
//!
//! ```text
//! η̇ = J(η) ν,    M ν̇_r + D ν_r + G η = τ,    ν_r = ν − ν_c
//! ```
//!
//! with `M = M_RB + M_A`, `D` and `G` constant 6×6 matrices about the coordinate origin CO
//! (`data_rig.m`: at the keel, z down, so the CG is at `z = −19.5 m` and the waterline at
//! `z = −T`). The construction, done once in [`Semisub::new`]:
//!
//! * **Pontoons** (two, volume centres `[x_p, ±y_p, −H_p/2]`): surge added mass `α_p ρ ∇_pontoon`
//!   (`α_p = 0.1`), sway `C_m(B_p/H_p) ρπ(H_p/2)² L_p`, heave `0.7 C_m(H_p/B_p) ρπ(B_p/2)² L_p`
//!   (0.7: the columns on top), roll `¼ C_r(H_p/B_p) πρ L_p (B_p/2)²`, pitch/yaw the heave/sway
//!   sections times `(2/3)(L_p/2)³`, moved to the CO by `H(r)ᵀ A H(r)`.
//! * **Columns** (box or cylinder, submerged height `H_l = T − H_p`): surge and sway added mass from
//!   the 2-D box (or `C_m = 2` cylinder) sections, roll and pitch `A₂₂,₁₁^2D (2/3)(H_l/2)³`.
//! * **Bracings**: `A₁₁ = A₂₂ = ρ∇_b`, `A₃₃ = 0.1 ρ∇_b` at `r_b`.
//! * **Rigid body**: `M_RB = H(r_g)ᵀ diag(m, m, m, m r_x², m r_y², m r_z²) H(r_g)`.
//! * **Restoring**: `G = H(r_wp)ᵀ diag(0, 0, ρgA_wp, ρg∇GM_T, ρg∇GM_L, 0) H(r_wp)` with the
//!   waterplane of the columns, `GM = I/∇ − BG`.
//! * **Damping**: diagonal at the CG, `D₁₁ = M₁₁/T_x`, `D₂₂ = M₂₂/T_y`, `D₆₆ = M₆₆/T_n`,
//!   `D_ii = 2ζ √(M_ii G_ii)` in heave, roll and pitch with `ζ = √(1 − β²)`, `β = 0.995`
//!   (damped frequency = 0.995 × undamped), moved to the CO.
//!
//! The model is a [`Vessel`] (see its implementation for the terms) with an Euler-angle and a
//! quaternion form; the linear restoring `G η` takes the Euler angles of the state's attitude in
//! both (`Θ(q)` with a quaternion), so only the kinematics of the quaternion form differ: they
//! have no singularity at `θ = ±90°`.
//!
//! [`Semisub::natural_periods`] gives MSS's periods `T_i = 2π/√((G_ii/M_ii)(1 − ζ²))` from the
//! diagonal at the CO; [`Semisub::coupled_natural_periods`] the undamped periods of the coupled
//! system `det(G − ω² M) = 0`.
//!
//! ## Differences from MSS (deliberate)
//! * **Waterplane second moments.** MSS computes `I_L = Σ A_o (x² + (1/12) L_l B_l³)` (and `I_T`
//!   alike), which adds a moment of area (m⁴) to a squared distance (m²) and multiplies it by an
//!   area again: dimensionally wrong, it makes `GM_T = 53.7 m` and `GM_L = 98.5 m` and the roll and
//!   pitch periods 11.6 s and 9.6 s. Here `I_L = Σ A_o (x² + L_l²/12)`, `I_T = Σ A_o (y² + B_l²/12)`
//!   (the parallel-axis theorem for a rectangle of area `A_o`; the cylinder branch of MSS already has
//!   this form): `GM_T = 0.68 m`, `GM_L = 3.6 m` (data_rig.m states 0.5 m and 5.4 m for the loaded
//!   rig), roll and pitch periods 103 s and 50 s.
//! * **Pontoon surge added mass.** MSS applies `α_p m_p` to *each* pontoon with `m_p` the mass of
//!   both, i.e. 20 % instead of the stated 10 %; here each pontoon gets `α_p` times its own mass.
//! * **Column roll/pitch added inertia.** MSS takes the roll term from the surge section and the
//!   pitch term from the sway section; roll moves a column sideways, so here roll uses the sway
//!   section and pitch the surge section (identical for square or circular columns).
//! * **Table look-ups** are clamped to the table ends for every ratio (MSS clamps the pontoon
//!   ratios and returns NaN for a column ratio above 5).
//! * The water density and gravity come from the [`Environment`] (data_rig.m: 1026 kg/m³, 9.81);
//!   the current is the environment's, constant in `{n}` (`ν_c = [R(Θ)ᵀ v_cⁿ; 0]`, `ν̇_c = [−ω × v_cᵇ; 0]`),
//!   where MSS's `SIMsemisub.m` holds a constant body-frame `ν_c`.
//!
//! [`Semisub::mss_rig`] reproduces MSS's `rig.m` exactly, defects included, for comparisons with
//! MSS simulations (`SIMsemisub.m` uses those matrices).
//!
//! Not changed (as MSS): the pontoon roll added inertia `¼ C_r πρ L_p (B_p/2)²` has the units of a
//! mass, not of a moment of inertia (it is below 10⁻⁴ of `M₄₄` at the CO, which is dominated by the
//! `H(r)` transfer terms).

use nalgebra::{Matrix6, Vector3, Vector6};

use crate::Environment;
use crate::error::{Error, Result, check_finite};
use crate::math::h_matrix;
use crate::model::{
    Body, FORCE_INPUTS, Forces, Inertia, Vessel, VesselSignature, vessel_accessors, vessel_cast,
    vessel_forms,
};
use crate::real::{Real, cst, to_f64};

/// Names of the 12 states `[η; ν]`, in order.
pub const STATE_NAMES: [&str; 12] = [
    "x", "y", "z", "phi", "theta", "psi", "u", "v", "w", "p", "q", "r",
];
/// Names of the 13 quaternion states `[p; q; ν]` (scalar-first quaternion at index 3).
pub const STATE_NAMES_QUATERNION: [&str; 13] =
    crate::model::quaternion_state_names::<12, 13>(&STATE_NAMES);
/// Names of the six inputs `τ = [X, Y, Z, K, M, N]` (N, N·m).
pub const INPUT_NAMES: [&str; 6] = ["X", "Y", "Z", "K", "M", "N"];

/// The shape of the columns.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LegShape {
    /// Box columns of width `B_l` (y) and length `L_l` (x) with block coefficient `C_B,l`.
    Box,
    /// Circular columns of diameter `B_l`.
    Cylinder,
}

/// Main dimensions of the rig (MSS `data_rig.m`; all coordinates relative to the CO at the keel,
/// z down, SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigData<T: Real = f64> {
    /// Draft `T` (m).
    pub draft: T,
    /// Mass `m` (kg).
    pub mass: T,
    /// Radii of gyration about the CG `r_x, r_y, r_z` (m).
    pub radii_of_gyration: Vector3<T>,
    /// CG `r_g` (m).
    pub r_g: Vector3<T>,
    /// Time constants in surge, sway and yaw `T_x, T_y, T_n` (s) of the damping.
    pub time_constants: Vector3<T>,
    /// Pontoon height `H_p`, width `B_p`, length `L_p` (m).
    pub pontoon_height: T,
    /// See `pontoon_height`.
    pub pontoon_width: T,
    /// See `pontoon_height`.
    pub pontoon_length: T,
    /// Pontoon block coefficient `C_B,p` (–, rounded corners).
    pub pontoon_block_coefficient: T,
    /// Pontoon volume centres `[x, y]` (m); their `z = −H_p/2`.
    pub pontoon_xy: [[T; 2]; 2],
    /// Column shape, block coefficient `C_B,l` (box), widths `B_l` (y or diameter) and lengths
    /// `L_l` (x) (m), and centres `[x, y]` (m).
    pub leg_shape: LegShape,
    /// See `leg_shape`.
    pub leg_block_coefficient: T,
    /// See `leg_shape`.
    pub leg_width: [T; 4],
    /// See `leg_shape`.
    pub leg_length: [T; 4],
    /// See `leg_shape`.
    pub leg_xy: [[T; 2]; 4],
    /// Mean bracing diameter `D_b` (m), total length `L_b` (m), volume centre `r_b` (m).
    pub bracing_diameter: T,
    /// See `bracing_diameter`.
    pub bracing_length: T,
    /// See `bracing_diameter`.
    pub r_b: Vector3<T>,
}

impl<T: Real> RigData<T> {
    /// The rig of MSS `data_rig.m`: draft 23.6 m, m = 27 162 500 kg, `r_g = [−0.5, 0, −19.5]` m,
    /// radii of gyration 30, 32, 37 m, time constants 100, 200, 80 s; pontoons 13 × 12 × 84.6 m
    /// (`C_B = 0.75`) at `y = ±21 m`; four 16 × 12 m box columns (`C_B = 0.8`) at `(±24, ±21)` m;
    /// bracings 1.7 m × 60 m at `[0, 0, −12]` m.
    pub fn mss_default() -> Self {
        let c = |x: f64| cst::<T>(x);
        Self {
            draft: c(23.6),
            mass: c(27_162_500.0),
            radii_of_gyration: Vector3::new(c(30.0), c(32.0), c(37.0)),
            r_g: Vector3::new(c(-0.5), c(0.0), c(-19.5)),
            time_constants: Vector3::new(c(100.0), c(200.0), c(80.0)),
            pontoon_height: c(13.0),
            pontoon_width: c(12.0),
            pontoon_length: c(84.6),
            pontoon_block_coefficient: c(0.75),
            pontoon_xy: [[c(0.0), c(21.0)], [c(0.0), c(-21.0)]],
            leg_shape: LegShape::Box,
            leg_block_coefficient: c(0.8),
            leg_width: [c(16.0); 4],
            leg_length: [c(12.0); 4],
            leg_xy: [
                [c(24.0), c(21.0)],
                [c(24.0), c(-21.0)],
                [c(-24.0), c(-21.0)],
                [c(-24.0), c(21.0)],
            ],
            bracing_diameter: c(1.7),
            bracing_length: c(60.0),
            r_b: Vector3::new(c(0.0), c(0.0), c(-12.0)),
        }
    }
}

/// Which waterplane and added-mass formulas to use (see the module documentation).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Formulas {
    Correct,
    Mss,
}

/// The semi-submersible model, a [`Vessel`] with the forms `Model<T, 12, 6>` (`x = [η; ν]`
/// with Euler angles) and `Model<T, 13, 6>` (a unit quaternion at index 3), and
/// `u = τ = [X, Y, Z, K, M, N]` (N, N·m). The linear restoring `G η` takes the Euler angles of
/// the state's attitude (`Θ(q)` in the quaternion form), so both forms give the same motion.
///
/// # Example
/// ```
/// use marine_core::models::semisub::{RigData, Semisub};
/// use marine_core::Environment;
///
/// let env = Environment::<f64> { water_density: 1026.0, ..Default::default() };
/// let rig = Semisub::new(&RigData::mss_default(), env).unwrap();
/// let [t_heave, t_roll, t_pitch] = rig.natural_periods();
/// assert!((t_heave - 17.6).abs() < 0.1 && t_roll > 60.0 && t_pitch > 40.0);
/// let mss = Semisub::mss_rig(env).unwrap(); // MSS rig.m as it is
/// assert!((mss.natural_periods()[1] - 11.6).abs() < 0.1);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Semisub<T: Real = f64> {
    env: crate::model::ModelEnvironment<T>,
    inertia: Inertia<T>,
    d: Matrix6<T>,
    g: Matrix6<T>,
    m_inv_d: Matrix6<T>,
    m_inv_g: Matrix6<T>,
    r_g: Vector3<T>,
    r_b: Vector3<T>,
    gm: [T; 2],
    volume: T,
    zeta: Vector3<T>,
}

/// Linear interpolation in a table, clamped to its ends.
fn interp<T: Real>(xs: &[f64], ys: &[f64], x: T) -> T {
    let c = |v: f64| cst::<T>(v);
    let n = xs.len();
    if x <= c(xs[0]) {
        return c(ys[0]);
    }
    for i in 1..n {
        if x <= c(xs[i]) {
            let f = (x - c(xs[i - 1])) / (c(xs[i]) - c(xs[i - 1]));
            return c(ys[i - 1]) + (c(ys[i]) - c(ys[i - 1])) * f;
        }
    }
    c(ys[n - 1])
}

/// Triantafyllou & Amzallag (1985) Fig. 2.2: `C_m` of a box section against its aspect ratio.
const RATIO1: [f64; 7] = [0.0, 0.5, 1.0, 2.0, 3.0, 4.0, 5.0];
const CM_TAB: [f64; 7] = [1.0, 1.32, 1.51, 1.69, 1.82, 1.91, 2.00];
/// Fig. 2.3: the roll coefficient `C_r` against `H/B`.
const RATIO2: [f64; 9] = [0.0, 0.125, 0.25, 0.375, 0.50, 0.625, 0.75, 0.875, 1.00];
const CR_TAB: [f64; 9] = [1.0, 1.20, 1.20, 1.20, 1.20, 1.20, 1.26, 1.47, 1.86];

fn positive<T: Real>(name: &'static str, v: T) -> Result<T> {
    if v.is_finite() && v > T::zero() {
        Ok(v)
    } else {
        Err(Error::OutOfRange {
            name,
            value: to_f64(v),
            expected: "finite and > 0",
        })
    }
}

fn transfer<T: Real>(a: &Matrix6<T>, r: &Vector3<T>) -> Matrix6<T> {
    let h = h_matrix(r);
    h.transpose() * a * h
}

impl<T: Real> Semisub<T> {
    /// Builds the model from the rig's dimensions with the corrected formulas (see the module
    /// documentation), in the environment `env` (density, gravity, current).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] for a non-positive or non-finite dimension, mass, radius of
    /// gyration, time constant or block coefficient above 1, or a draft not above the pontoon
    /// height; [`Error::NonFinite`] for non-finite coordinates; [`Error::NotPositiveDefinite`] if
    /// `M` is singular; [`Error::MetacentricallyUnstable`] if `GM_T` or `GM_L ≤ 0`; as
    /// [`Environment::validate`].
    pub fn new(rig: &RigData<T>, env: Environment<T>) -> Result<Self> {
        Self::build(rig, env, Formulas::Correct)
    }

    /// MSS `rig.m` with `data_rig.m` exactly, including the defects listed in the module
    /// documentation (use [`Semisub::new`] otherwise). Pass `water_density = 1026` and
    /// `gravity = 9.81` to reproduce MSS's numbers.
    ///
    /// # Errors
    /// As [`Semisub::new`].
    pub fn mss_rig(env: Environment<T>) -> Result<Self> {
        Self::build(&RigData::mss_default(), env, Formulas::Mss)
    }

    fn build(rig: &RigData<T>, env: Environment<T>, f: Formulas) -> Result<Self> {
        env.validate()?;
        let c = |x: f64| cst::<T>(x);
        let rho = env.water_density;
        let grav = env.gravity;
        let pi = T::pi();
        let draft = positive("draft", rig.draft)?;
        let m = positive("mass", rig.mass)?;
        for v in rig.radii_of_gyration.iter() {
            positive("radii_of_gyration", *v)?;
        }
        for v in rig.time_constants.iter() {
            positive("time_constants", *v)?;
        }
        let hp = positive("pontoon_height", rig.pontoon_height)?;
        let bp = positive("pontoon_width", rig.pontoon_width)?;
        let lp = positive("pontoon_length", rig.pontoon_length)?;
        let cbp = positive("pontoon_block_coefficient", rig.pontoon_block_coefficient)?;
        let cbl = positive("leg_block_coefficient", rig.leg_block_coefficient)?;
        for (name, cb) in [
            ("pontoon_block_coefficient", cbp),
            ("leg_block_coefficient", cbl),
        ] {
            if cb > T::one() {
                return Err(Error::OutOfRange {
                    name,
                    value: to_f64(cb),
                    expected: "in (0, 1]",
                });
            }
        }
        for i in 0..4 {
            positive("leg_width", rig.leg_width[i])?;
            positive("leg_length", rig.leg_length[i])?;
        }
        let db = positive("bracing_diameter", rig.bracing_diameter)?;
        let lb = positive("bracing_length", rig.bracing_length)?;
        let coords = rig
            .pontoon_xy
            .iter()
            .flatten()
            .chain(rig.leg_xy.iter().flatten())
            .chain(rig.r_g.iter())
            .chain(rig.r_b.iter());
        crate::error::check_finite("coordinates", coords)?;
        let hl = draft - hp;
        if hl <= T::zero() {
            return Err(Error::OutOfRange {
                name: "draft",
                value: to_f64(draft),
                expected: "above the pontoon height (the columns must pierce the waterline)",
            });
        }

        // Pontoons.
        let nabla_p = c(2.0) * cbp * lp * bp * hp;
        let m_p = rho * nabla_p;
        let alpha_p = c(0.1);
        let cm22 = interp(&RATIO1, &CM_TAB, bp / hp);
        let a22_2d = cm22 * rho * pi * (hp / c(2.0)) * (hp / c(2.0));
        let cm33 = interp(&RATIO1, &CM_TAB, hp / bp);
        let a33_2d = cm33 * rho * pi * (bp / c(2.0)) * (bp / c(2.0));
        let cr = interp(&RATIO2, &CR_TAB, hp / bp);
        let k33 = c(0.7);
        let half_l3 = (lp / c(2.0)) * (lp / c(2.0)) * (lp / c(2.0));
        let a11 = match f {
            Formulas::Correct => alpha_p * m_p / c(2.0),
            Formulas::Mss => alpha_p * m_p,
        };
        let a_p = Matrix6::from_diagonal(&Vector6::new(
            a11,
            a22_2d * lp,
            k33 * a33_2d * lp,
            c(0.25) * cr * pi * rho * lp * (bp / c(2.0)) * (bp / c(2.0)),
            a33_2d * c(2.0 / 3.0) * half_l3,
            a22_2d * c(2.0 / 3.0) * half_l3,
        ));
        let mut m_a = Matrix6::zeros();
        let mut sum_p = Vector3::zeros();
        for xy in &rig.pontoon_xy {
            let r = Vector3::new(xy[0], xy[1], -hp / c(2.0));
            m_a += transfer(&a_p, &r);
            sum_p += r;
        }

        // Columns.
        let half_h3 = (hl / c(2.0)) * (hl / c(2.0)) * (hl / c(2.0));
        let mut nabla_l = T::zero();
        let mut awp = T::zero();
        let (mut i_l, mut i_t) = (T::zero(), T::zero());
        let mut sum_l = Vector3::zeros();
        let mut sum_wp = Vector3::zeros();
        for i in 0..4 {
            let (b, l) = (rig.leg_width[i], rig.leg_length[i]);
            let r = Vector3::new(rig.leg_xy[i][0], rig.leg_xy[i][1], -(hp + hl / c(2.0)));
            let (a, ao) = match rig.leg_shape {
                LegShape::Box => {
                    let a22 =
                        interp(&RATIO1, &CM_TAB, b / l) * rho * pi * (l / c(2.0)) * (l / c(2.0));
                    let a11 =
                        interp(&RATIO1, &CM_TAB, l / b) * rho * pi * (b / c(2.0)) * (b / c(2.0));
                    let (a44, a55) = match f {
                        Formulas::Correct => (a22, a11),
                        Formulas::Mss => (a11, a22),
                    };
                    (
                        Vector6::new(
                            a11 * hl,
                            a22 * hl,
                            T::zero(),
                            a44 * c(2.0 / 3.0) * half_h3,
                            a55 * c(2.0 / 3.0) * half_h3,
                            T::zero(),
                        ),
                        cbl * b * l,
                    )
                }
                LegShape::Cylinder => {
                    let a11 = c(2.0) * rho * (b / c(2.0)) * (b / c(2.0));
                    let a44 = a11 / hl * c(2.0 / 3.0) * half_h3;
                    (
                        Vector6::new(a11, a11, T::zero(), a44, a44, T::zero()),
                        pi * (b / c(2.0)) * (b / c(2.0)),
                    )
                }
            };
            m_a += transfer(&Matrix6::from_diagonal(&a), &r);
            nabla_l += ao * hl;
            awp += ao;
            let (own_l, own_t) = match (rig.leg_shape, f) {
                (LegShape::Cylinder, _) => (ao / (c(4.0) * pi), ao / (c(4.0) * pi)),
                (LegShape::Box, Formulas::Correct) => (l * l / c(12.0), b * b / c(12.0)),
                (LegShape::Box, Formulas::Mss) => {
                    (l * b * b * b / c(12.0), b * l * l * l / c(12.0))
                }
            };
            i_l += ao * (r.x * r.x + own_l);
            i_t += ao * (r.y * r.y + own_t);
            sum_l += r * (ao * hl);
            sum_wp += Vector3::new(r.x, r.y, -draft) * ao;
        }

        // Bracings.
        let nabla_b = lb * pi * (db / c(2.0)) * (db / c(2.0));
        let m_b = rho * nabla_b;
        let a_b = Matrix6::from_diagonal(&Vector6::new(
            m_b,
            m_b,
            c(0.1) * m_b,
            T::zero(),
            T::zero(),
            T::zero(),
        ));
        m_a += transfer(&a_b, &rig.r_b);

        // Hydrostatics.
        let nabla = nabla_p + nabla_l + nabla_b;
        let r_cb = (sum_p * (nabla_p / c(2.0)) + sum_l + rig.r_b * nabla_b) / nabla;
        let r_wp = sum_wp / awp;
        let r_g = rig.r_g;
        let bg = r_cb.z - r_g.z;
        let gm_l = i_l / nabla - bg;
        let gm_t = i_t / nabla - bg;
        for (name, gm) in [("GM_T", gm_t), ("GM_L", gm_l)] {
            if !gm.is_finite() || gm <= T::zero() {
                return Err(Error::MetacentricallyUnstable {
                    name,
                    gm: to_f64(gm),
                    gm_min: 0.0,
                });
            }
        }
        let g_wp = Matrix6::from_diagonal(&Vector6::new(
            T::zero(),
            T::zero(),
            rho * grav * awp,
            rho * grav * nabla * gm_t,
            rho * grav * nabla * gm_l,
            T::zero(),
        ));
        let g = transfer(&g_wp, &r_wp);
        let g_cg = transfer(&g, &(-r_g));

        // Rigid body and total inertia.
        let k = rig.radii_of_gyration;
        let m_rb_cg = Matrix6::from_diagonal(&Vector6::new(
            m,
            m,
            m,
            m * k.x * k.x,
            m * k.y * k.y,
            m * k.z * k.z,
        ));
        let m_rb = transfer(&m_rb_cg, &r_g);
        let m_cg = transfer(&m_a, &(-r_g)) + m_rb_cg;
        let inertia = Inertia::new(m_rb, m_a)?;

        // Damping at the CG.
        let beta = c(0.995);
        let v = c(2.0) * (T::one() - beta * beta).sqrt();
        let tc = rig.time_constants;
        let d_cg = Matrix6::from_diagonal(&Vector6::new(
            m_cg[(0, 0)] / tc.x,
            m_cg[(1, 1)] / tc.y,
            v * (m_cg[(2, 2)] * g_cg[(2, 2)]).sqrt(),
            v * (m_cg[(3, 3)] * g_cg[(3, 3)]).sqrt(),
            v * (m_cg[(4, 4)] * g_cg[(4, 4)]).sqrt(),
            m_cg[(5, 5)] / tc.z,
        ));
        let d = transfer(&d_cg, &r_g);
        let zeta = Vector3::new(v / c(2.0), v / c(2.0), v / c(2.0));
        Ok(Self {
            env: env.into(),
            inertia,
            d,
            g,
            m_inv_d: inertia.m_inv * d,
            m_inv_g: inertia.m_inv * g,
            r_g,
            r_b: r_cb,
            gm: [gm_t, gm_l],
            volume: nabla,
            zeta,
        })
    }

    vessel_accessors!(inherent:
        environment,
        mass_matrix,
        rigid_body_mass_matrix,
        added_mass_matrix,
        damping_matrix,
        restoring_matrix,
    );

    /// The CG and the CB relative to the CO (m), MSS `rCG`, `rCB`.
    pub fn centers(&self) -> (Vector3<T>, Vector3<T>) {
        (self.r_g, self.r_b)
    }

    /// The metacentric heights `[GM_T, GM_L]` (m).
    pub fn metacentric_heights(&self) -> [T; 2] {
        self.gm
    }

    /// The displaced volume `∇` (m³) of pontoons, columns and bracings.
    pub fn displaced_volume(&self) -> T {
        self.volume
    }

    /// MSS's damped natural periods `[T_z, T_φ, T_θ]` (s):
    /// `T_i = 2π / √((G_ii/M_ii)(1 − ζ²))` from the diagonal at the CO, `ζ = √(1 − 0.995²)`.
    pub fn natural_periods(&self) -> [T; 3] {
        let mut out = [T::zero(); 3];
        for (k, i) in [2usize, 3, 4].into_iter().enumerate() {
            let z = self.zeta[k];
            out[k] = T::two_pi()
                / ((self.g[(i, i)] / self.inertia.m[(i, i)]) * (T::one() - z * z)).sqrt();
        }
        out
    }

    /// The undamped natural periods of the coupled system, `det(G − ω² M) = 0`, sorted as
    /// `[heave, roll, pitch]` (s) by the DOF that holds most of each mode's potential energy.
    ///
    /// # Errors
    /// [`Error::NotPositiveDefinite`] if `M` has no Cholesky factor; [`Error::Infeasible`] if the
    /// modes cannot be told apart.
    pub fn coupled_natural_periods(&self) -> Result<[T; 3]> {
        let ms = (self.inertia.m + self.inertia.m.transpose()) * cst::<T>(0.5);
        let gs = (self.g + self.g.transpose()) * cst::<T>(0.5);
        let chol = ms
            .cholesky()
            .ok_or(Error::NotPositiveDefinite { name: "M" })?;
        let l_inv = chol
            .l()
            .try_inverse()
            .ok_or(Error::NotPositiveDefinite { name: "M" })?;
        let a = l_inv * gs * l_inv.transpose();
        let a = (a + a.transpose()) * cst::<T>(0.5);
        let eig = a.symmetric_eigen();
        let mut out = [T::zero(); 3];
        let mut found = [false; 3];
        let w2_max = eig.eigenvalues.iter().fold(T::zero(), |m, v| m.max(*v));
        for j in 0..6 {
            let w2 = eig.eigenvalues[j];
            // Surge, sway and yaw have no stiffness: their eigenvalues are rounding noise.
            if !w2.is_finite() || w2 <= w2_max * cst::<T>(1e-9) {
                continue;
            }
            let phi = l_inv.transpose() * eig.eigenvectors.column(j);
            // Potential energy share of heave, roll, pitch.
            let mut best = 0;
            let mut best_e = T::zero();
            for (k, i) in [2usize, 3, 4].into_iter().enumerate() {
                let e = gs[(i, i)] * phi[i] * phi[i];
                if e > best_e {
                    best_e = e;
                    best = k;
                }
            }
            if found[best] {
                return Err(Error::Infeasible {
                    name: "G",
                    reason: "two modes share a dominant DOF",
                });
            }
            found[best] = true;
            out[best] = T::two_pi() / w2.sqrt();
        }
        if found.iter().all(|f| *f) {
            Ok(out)
        } else {
            Err(Error::Infeasible {
                name: "G",
                reason: "fewer than three restored modes",
            })
        }
    }

    /// `ν̇ = ν̇_c + M⁻¹ (τ + w) − M⁻¹D ν_r − M⁻¹G η` (m/s², rad/s²) with the constant products
    /// `M⁻¹D`, `M⁻¹G` of the constructor; `η` with the Euler angles of the pose.
    #[inline]
    fn linear_acceleration(&self, body: &Body<'_, T>, tau: &Vector6<T>) -> Vector6<T> {
        body.nu_c_dot + self.inertia.m_inv * tau
            - self.m_inv_d * body.nu_r()
            - self.m_inv_g * body.eta_euler()
    }
}

/// Name and inputs of the semi-submersible: the generalised force `τ = [X, Y, Z, K, M, N]`
/// (N, N·m, [`Role::Force`](crate::model::Role::Force)), unlimited; no actuator states.
pub const SIGNATURE: VesselSignature = VesselSignature {
    name: "semisub",
    inputs: &FORCE_INPUTS,
    actuator_states: &[],
};

/// The terms of the linear low-frequency model (MSS `rig.m`), which writes
/// `M ν̇_r + D ν_r + G η = τ`: in [`Forces`], `coriolis = 0` (the model has none),
/// `damping = D ν_r`, `restoring = G η` (linear, at the Euler angles of the pose: `Θ(q)` in the
/// quaternion form, as the OSV), `actuator = τ = u`, and `current_inertia = M ν̇_c` (the model
/// writes `M ν̇_r`).
impl<T: Real> Vessel<T> for Semisub<T> {
    vessel_accessors!(SIGNATURE);

    fn forces(&self, body: &Body<'_, T>, u: &[T]) -> Result<Forces<T>> {
        let f = Forces {
            coriolis: Vector6::zeros(),
            damping: self.d * body.nu_r(),
            restoring: self.g * body.eta_euler(),
            actuator: Vector6::from_column_slice(u),
            current_inertia: self.inertia.m * body.nu_c_dot,
        };
        check_finite("forces", f.damping.iter().chain(f.restoring.iter()))?;
        Ok(f)
    }

    /// `ν̇ = ν̇_c + M⁻¹ (τ + w) − M⁻¹D ν_r − M⁻¹G η`, equal to the default from
    /// [`Vessel::forces`] to rounding, with the products `M⁻¹D` and `M⁻¹G` formed once.
    #[inline(always)]
    fn acceleration(&self, body: &Body<'_, T>, u: &[T], w: &Vector6<T>) -> Result<Vector6<T>> {
        let nu_dot = self.linear_acceleration(body, &(Vector6::from_column_slice(u) + w));
        check_finite("nu_dot", nu_dot.iter())?;
        Ok(nu_dot)
    }

    /// `C = 0`: the low-frequency model has no Coriolis–centripetal terms.
    fn coriolis_matrix(&self, _nu: &Vector6<T>) -> Option<Matrix6<T>> {
        Some(Matrix6::zeros())
    }

    /// The constant linear damping `D` about the CO.
    fn damping_matrix(&self, _nu_r: &Vector6<T>) -> Option<Matrix6<T>> {
        Some(self.d)
    }
}

vessel_forms!(Semisub, SIGNATURE, inputs = 6, euler = 12, quaternion = 13);

vessel_cast!(
    /// The semi-submersible on another scalar: the matrices built from the rig data (kg, N/m, …), the centres (m), `GM` (m), `∇` (m³) and the damping ratios, each converted by [`recast`](crate::model::recast) (the rig data are not kept, so the built model is converted).
    Semisub,
    |self| {
        use crate::model::recast;
        let m = |a: &Matrix6<T>| a.map(recast::<T, S>);
        Ok(Semisub {
            env: self.env.cast()?.into(),
            inertia: self.inertia.cast(),
            d: m(&self.d),
            g: m(&self.g),
            m_inv_d: m(&self.m_inv_d),
            m_inv_g: m(&self.m_inv_g),
            r_g: self.r_g.map(recast),
            r_b: self.r_b.map(recast),
            gm: self.gm.map(recast),
            volume: recast(self.volume),
            zeta: self.zeta.map(recast),
        })
    }
);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Model;
    use crate::model::testing::{VesselCase, check_same_trajectory, check_vessel_case};
    use approx::assert_relative_eq;
    use nalgebra::SVector;

    fn env() -> Environment<f64> {
        Environment {
            water_density: 1026.0,
            gravity: 9.81,
            ..Default::default()
        }
    }

    #[test]
    fn shared_vessel_checks_with_a_current() {
        let mut s = Semisub::new(&RigData::mss_default(), env()).unwrap();
        let (f, m) = (2e6, 2e8);
        let x = SVector::<f64, 12>::from_column_slice(&[
            1.0, -2.0, 0.5, 0.02, -0.01, 0.3, 0.2, 0.1, 0.05, 0.001, 0.002, 0.003,
        ]);
        let tau = SVector::<f64, 6>::from_column_slice(&[1e5, 2e5, 0.0, 1e6, 1e6, 3e6]);
        let inputs = [(-f, f), (-f, f), (-f, f), (-m, m), (-m, m), (-m, m)];
        let case = VesselCase::new(0.5, x, tau, inputs).on_the_surface().names(
            &STATE_NAMES,
            &STATE_NAMES_QUATERNION,
            &INPUT_NAMES,
        );
        check_vessel_case::<_, 12, 13, 6>(&mut s, &case);
        // The matrices are the model's.
        let nu = Vector6::new(0.3, 0.1, 0.0, 0.0, 0.0, 0.01);
        assert_eq!(Vessel::damping_matrix(&s, &nu), Some(*s.damping_matrix()));
        assert_eq!(Vessel::coriolis_matrix(&s, &nu), Some(Matrix6::zeros()));
        let sig = s.quaternion().signature();
        assert_eq!(
            (sig.n_x(), sig.n_u(), sig.quaternion_index()),
            (13, 6, Some(3))
        );
        assert_eq!(sig.input_index(crate::model::Role::Force(5)), Some(5));
    }

    #[test]
    fn euler_and_quaternion_forms_give_the_same_trajectory() {
        let mut e = env();
        e.current = crate::Current {
            speed: 0.4,
            direction: 0.8,
            vertical: 0.0,
        };
        let s = Semisub::new(&RigData::mss_default(), e).unwrap();
        let x0 = SVector::<f64, 12>::from_column_slice(&[
            0.0, 0.0, 0.5, 0.03, -0.02, 0.3, 0.5, 0.1, 0.0, 0.001, 0.0, 0.002,
        ]);
        let tau = SVector::<f64, 6>::from_column_slice(&[5e5, 2e5, 0.0, 1e6, -1e6, 3e6]);
        let a = check_same_trajectory::<_, 12, 13, 6>(&s, &x0, &tau, 0.25, 400, 1e-6);
        assert!(a[0] > 10.0, "the surge force moves the rig ahead: {}", a[0]);
    }

    #[test]
    fn matrices_are_symmetric_and_stable() {
        for s in [
            Semisub::new(&RigData::mss_default(), env()).unwrap(),
            Semisub::mss_rig(env()).unwrap(),
        ] {
            let m = s.mass_matrix();
            assert_relative_eq!(*m, m.transpose(), max_relative = 1e-12, epsilon = 1e-3);
            assert!(m.cholesky().is_some());
            let d = s.damping_matrix();
            assert!(((d + d.transpose()) * 0.5).cholesky().is_some());
            let g = s.restoring_matrix();
            assert_relative_eq!(*g, g.transpose(), epsilon = 1e-3);
        }
    }

    #[test]
    fn corrected_metacentric_heights() {
        let s = Semisub::new(&RigData::mss_default(), env()).unwrap();
        let [gm_t, gm_l] = s.metacentric_heights();
        // Parallel axes by hand: four 0.8·16·12 m² columns at x = ±24, y = ±21.
        let ao = 0.8 * 16.0 * 12.0;
        let i_t = 4.0 * ao * (21.0f64.powi(2) + 16.0f64.powi(2) / 12.0);
        let i_l = 4.0 * ao * (24.0f64.powi(2) + 12.0f64.powi(2) / 12.0);
        let (_, r_b) = s.centers();
        let bg = r_b.z + 19.5;
        assert_relative_eq!(gm_t, i_t / s.displaced_volume() - bg, max_relative = 1e-12);
        assert_relative_eq!(gm_l, i_l / s.displaced_volume() - bg, max_relative = 1e-12);
        assert!(
            gm_t > 0.5 && gm_t < 1.0 && gm_l > 3.0 && gm_l < 4.0,
            "{gm_t} {gm_l}"
        );
        let p = s.coupled_natural_periods().unwrap();
        assert!(p.iter().all(|t| t.is_finite() && *t > 10.0), "{p:?}");
    }

    #[test]
    fn free_decay_in_heave_has_the_natural_period() {
        let s = Semisub::new(&RigData::mss_default(), env()).unwrap();
        let mut x = SVector::<f64, 12>::zeros();
        x[2] = 1.0;
        let dt = 0.05;
        let mut prev = x;
        let mut crossings = [0.0; 3];
        let mut n = 0;
        for k in 0..4000 {
            let f = |x: &SVector<f64, 12>| s.derivative(0.0, x, &SVector::zeros()).unwrap();
            let k1 = f(&x);
            let k2 = f(&(x + k1 * (dt / 2.0)));
            let k3 = f(&(x + k2 * (dt / 2.0)));
            let k4 = f(&(x + k3 * dt));
            x += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt / 6.0);
            if prev[2] > 0.0 && x[2] <= 0.0 && n < 3 {
                crossings[n] = (k as f64 + prev[2] / (prev[2] - x[2])) * dt;
                n += 1;
            }
            prev = x;
        }
        assert_eq!(n, 3);
        let period = crossings[1] - crossings[0];
        assert_relative_eq!(period, s.natural_periods()[0], max_relative = 0.01);
    }

    #[test]
    fn bad_dimensions_are_errors() {
        let mut r = RigData::<f64>::mss_default();
        r.draft = 10.0;
        assert!(matches!(
            Semisub::new(&r, env()),
            Err(Error::OutOfRange { name: "draft", .. })
        ));
        let mut r = RigData::<f64>::mss_default();
        r.leg_block_coefficient = 1.5;
        assert!(Semisub::new(&r, env()).is_err());
        let mut r = RigData::<f64>::mss_default();
        r.r_g.z = -40.0; // CG far above the metacentre
        assert!(matches!(
            Semisub::new(&r, env()),
            Err(Error::MetacentricallyUnstable { .. })
        ));
        let mut r = RigData::<f64>::mss_default();
        r.leg_xy[0][0] = f64::NAN;
        assert!(Semisub::new(&r, env()).is_err());
        let mut c = RigData::<f64>::mss_default();
        c.leg_shape = LegShape::Cylinder;
        c.leg_width = [14.0; 4];
        assert!(Semisub::new(&c, env()).is_ok());
        assert!(Semisub::<f32>::new(&RigData::mss_default(), Environment::default()).is_ok());
    }
}

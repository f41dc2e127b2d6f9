//! Every library model by name (feature `alloc`): `by_name("remus100", &Params::default())`
//! builds the model with its documented parameters and returns it erased
//! ([`DynModel`]), so a harness, a CLI or a configuration file picks a model at run time.
//!
//! Each entry of [`MODELS`] lists its parameters with units and defaults; the environment
//! (density, gravity, viscosity, depth, current) is [`Params::environment`] and the attitude
//! form of a 6-DOF model [`Params::attitude`]. Unknown names and parameters are errors.

use alloc::boxed::Box;

use nalgebra::Vector3;

use crate::Environment;
use crate::error::{Error, Result};
use crate::model::{AttitudeForm, DynModel, Quaternion};

/// Erases a library model: exactly linearisable with feature `linearize` (see
/// [`crate::model::erase_exact`]), else as [`crate::model::erase`].
#[cfg(feature = "linearize")]
fn erase<M, const NX: usize, const NU: usize>(model: M) -> Erased
where
    M: crate::linearization::Linearize<NX, NU> + Send + Sync + 'static,
{
    crate::model::erase_exact(model)
}

#[cfg(not(feature = "linearize"))]
use crate::model::erase;

/// A model-specific parameter of a registry entry.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParamSpec {
    /// Its name.
    pub name: &'static str,
    /// Its SI unit.
    pub unit: &'static str,
    /// The default (`None`: the parameter is required).
    pub default: Option<f64>,
    /// What it is.
    pub doc: &'static str,
}

/// What [`by_name`] builds a model with (`Default`: the default environment, Euler angles, no
/// parameters).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Params<'a> {
    /// The environment (water, gravity, current); models without one ignore it.
    pub environment: Environment<f64>,
    /// The attitude form of a 6-DOF model (`None`: Euler angles); a lower-DOF model refuses
    /// `Some(Quaternion)`.
    pub attitude: Option<AttitudeForm>,
    /// Model-specific parameters by name (see each entry's [`Entry::params`]).
    pub values: &'a [(&'a str, f64)],
}

/// One library model: its name, what it is, its parameters and its builder.
#[derive(Clone, Copy)]
pub struct Entry {
    /// The name (as the CLI and Python know it).
    pub name: &'static str,
    /// One line on the model and its source.
    pub summary: &'static str,
    /// Whether it has Euler and quaternion forms (a 6-DOF vessel).
    pub six_dof: bool,
    /// Its model-specific parameters.
    pub params: &'static [ParamSpec],
    build: Builder,
}

impl core::fmt::Debug for Entry {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Entry")
            .field("name", &self.name)
            .field("six_dof", &self.six_dof)
            .field("params", &self.params)
            .finish()
    }
}

type Erased = Box<dyn DynModel + Send + Sync>;

/// Reads a parameter by name (the given value or the entry's default).
type Getter<'a> = dyn Fn(&'static str) -> Result<f64> + 'a;

/// Builds an entry's model from the parameters.
type Builder = fn(&Params<'_>, &Getter<'_>) -> Result<Erased>;

/// The Euler or quaternion form of a 6-DOF vessel, erased.
macro_rules! vessel {
    ($p:expr, $m:expr, $ne:literal, $nq:literal, $nu:literal) => {{
        let m = $m;
        Ok(match $p.attitude {
            None | Some(AttitudeForm::Euler) => erase::<_, $ne, $nu>(m),
            Some(AttitudeForm::Quaternion) => erase(Quaternion::<_, $nq, $nu>::new(m)?),
        })
    }};
}

fn plain(p: &Params<'_>) -> Result<()> {
    match p.attitude {
        Some(AttitudeForm::Quaternion) => Err(Error::Unsupported {
            what: "a quaternion form of a model without six degrees of freedom",
        }),
        _ => Ok(()),
    }
}

const fn param(
    name: &'static str,
    unit: &'static str,
    default: Option<f64>,
    doc: &'static str,
) -> ParamSpec {
    ParamSpec {
        name,
        unit,
        default,
        doc,
    }
}

/// Every library model. Adding a model to the crate adds one entry here.
pub const MODELS: &[Entry] = &[
    Entry {
        name: "remus100",
        summary: "REMUS 100 AUV (MSS remus100; Fossen 2021 ch. 8; Allen et al. 2000)",
        six_dof: true,
        params: &[],
        build: |p, _| vessel!(p, super::remus100::Remus100::new(p.environment)?, 12, 13, 3),
    },
    Entry {
        name: "remus100_prestero",
        summary: "REMUS 100 AUV after Prestero's MIT/WHOI 2001 thesis (Appendix B coefficients)",
        six_dof: true,
        params: &[],
        build: |p, _| {
            vessel!(
                p,
                super::remus100_prestero::Remus100Prestero::new(p.environment)?,
                12,
                13,
                3
            )
        },
    },
    Entry {
        name: "npsauv",
        summary: "NPS AUV II (Healey and Lienard 1993; MSS npsauv) with five actuator lags",
        six_dof: true,
        params: &[],
        build: |p, _| vessel!(p, super::npsauv::NpsAuv::new(p.environment)?, 17, 18, 5),
    },
    Entry {
        name: "torpedo",
        summary: "torpedo-shaped AUV with four fins and a screw (MSS torpedo, PythonVehicleSimulator)",
        six_dof: true,
        params: &[],
        build: |p, _| vessel!(p, super::torpedo::Torpedo::new(p.environment)?, 17, 18, 5),
    },
    Entry {
        name: "otter",
        summary: "Maritime Robotics Otter USV (MSS otter, Fossen 2021 §6.7)",
        six_dof: true,
        params: &[
            param("payload_mass", "kg", Some(25.0), "payload mass"),
            param(
                "payload_x",
                "m",
                Some(0.05),
                "payload position x from the CO",
            ),
            param(
                "payload_y",
                "m",
                Some(0.0),
                "payload position y from the CO",
            ),
            param(
                "payload_z",
                "m",
                Some(-0.35),
                "payload position z from the CO",
            ),
            param("propeller_time_constant", "s", Some(0.1), "shaft-speed lag"),
        ],
        build: |p, get| {
            let r = Vector3::new(get("payload_x")?, get("payload_y")?, get("payload_z")?);
            let m = super::otter::Otter::new(get("payload_mass")?, r, p.environment)?
                .with_propeller_time_constant(get("propeller_time_constant")?)?;
            vessel!(p, m, 14, 15, 2)
        },
    },
    Entry {
        name: "osv",
        summary: "offshore supply vessel with two tunnel and two azimuth thrusters (MSS osv)",
        six_dof: true,
        params: &[],
        build: |p, _| {
            let m = super::osv::Osv::new(Default::default(), p.environment)?;
            vessel!(p, m, 12, 13, 6)
        },
    },
    Entry {
        name: "semisub",
        summary: "linear 6-DOF semi-submersible (MSS semisub rig data)",
        six_dof: true,
        params: &[],
        build: |p, _| {
            let rig = super::semisub::RigData::mss_default();
            vessel!(
                p,
                super::semisub::Semisub::new(&rig, p.environment)?,
                12,
                13,
                6
            )
        },
    },
    Entry {
        name: "bluerov2_heavy",
        summary: "BlueROV2 Heavy ROV driven by tau (von Benzon et al. 2022; Wu 2018)",
        six_dof: true,
        params: &[],
        build: |p, _| {
            vessel!(
                p,
                super::bluerov2::bluerov2_heavy(p.environment)?,
                12,
                13,
                6
            )
        },
    },
    Entry {
        name: "dsrv",
        summary: "deep submergence rescue vehicle, pitch plane (MSS DSRV)",
        six_dof: false,
        params: &[param(
            "cruise_speed",
            "m/s",
            Some(4.11),
            "nominal surge speed U0",
        )],
        build: |p, get| {
            plain(p)?;
            Ok(erase::<_, 5, 1>(super::dsrv::Dsrv::new(get(
                "cruise_speed",
            )?)?))
        },
    },
    Entry {
        name: "supply",
        summary: "3-DOF DP model of a supply vessel (MSS supply)",
        six_dof: false,
        params: &[],
        build: |p, _| {
            plain(p)?;
            Ok(erase::<_, 6, 3>(super::supply::Supply::new(p.environment)?))
        },
    },
    Entry {
        name: "supply_propelled",
        summary: "the supply vessel with its six propellers (PythonVehicleSimulator supply)",
        six_dof: false,
        params: &[],
        build: |p, _| {
            plain(p)?;
            Ok(erase::<_, 12, 6>(super::supply::SupplyPropelled::new(
                p.environment,
            )?))
        },
    },
    Entry {
        name: "clarke83",
        summary: "3-DOF ship from Clarke et al. 1983 regressions (MSS SIMclarke83 ship)",
        six_dof: false,
        params: &[],
        build: |p, _| {
            plain(p)?;
            let params = super::clarke83::Clarke83Params::mss_example();
            Ok(erase::<_, 6, 2>(super::clarke83::Clarke83::new(
                params,
                p.environment,
            )?))
        },
    },
    Entry {
        name: "mariner",
        summary: "Mariner class cargo ship (Chislett and Strom-Tejsen 1965; MSS mariner)",
        six_dof: false,
        params: &[param("u0", "m/s", Some(7.7175), "nominal speed (15 knots)")],
        build: |p, get| {
            plain(p)?;
            Ok(erase::<_, 7, 1>(super::mariner::Mariner::new(get("u0")?)?))
        },
    },
    Entry {
        name: "container",
        summary: "container ship, 4 DOF with rudder and shaft (Son and Nomoto 1982; MSS container)",
        six_dof: false,
        params: &[],
        build: |p, _| {
            plain(p)?;
            Ok(erase::<_, 10, 2>(super::container::Container::new(
                p.environment,
            )?))
        },
    },
    Entry {
        name: "linear_container",
        summary: "linearised container ship (MSS Lcontainer)",
        six_dof: false,
        params: &[param("u0", "m/s", Some(7.0), "nominal speed")],
        build: |p, get| {
            plain(p)?;
            Ok(erase::<_, 9, 1>(super::container::LinearContainer::new(
                get("u0")?,
            )?))
        },
    },
    Entry {
        name: "tanker",
        summary: "Esso Osaka tanker (Van Berlekom and Goddard 1972; MSS tanker)",
        six_dof: false,
        params: &[],
        build: |p, _| {
            plain(p)?;
            Ok(erase::<_, 8, 2>(super::tanker::Tanker::new(p.environment)?))
        },
    },
    Entry {
        name: "navalvessel",
        summary: "multipurpose naval vessel, 4 DOF (Blanke and Christensen 1993; MSS navalvessel)",
        six_dof: false,
        params: &[],
        build: |p, _| {
            plain(p)?;
            Ok(erase::<_, 8, 4>(super::navalvessel::NavalVessel::new(
                p.environment,
            )?))
        },
    },
    Entry {
        name: "frigate",
        summary: "Norrbin heading model of a frigate with rudder servo (MSS frigate)",
        six_dof: false,
        params: &[param("speed", "m/s", None, "forward speed U")],
        build: |p, get| {
            plain(p)?;
            Ok(erase::<_, 5, 1>(super::norrbin::Norrbin::frigate(get(
                "speed",
            )?)?))
        },
    },
    Entry {
        name: "zeefakkel",
        summary: "Norrbin heading model of the Zeefakkel (MSS Zeefakkel)",
        six_dof: false,
        params: &[param("speed", "m/s", None, "forward speed U")],
        build: |p, get| {
            plain(p)?;
            Ok(erase::<_, 5, 1>(super::norrbin::Norrbin::zeefakkel(get(
                "speed",
            )?)?))
        },
    },
];

/// The registry entry named `name`.
///
/// # Errors
/// [`Error::UnknownName`] for a name that is not in [`MODELS`].
pub fn entry(name: &str) -> Result<&'static Entry> {
    MODELS
        .iter()
        .find(|e| e.name == name)
        .ok_or(Error::UnknownName {
            name: "model",
            expected: "a name of marine_core::models::registry::MODELS (remus100, \
                       remus100_prestero, npsauv, torpedo, otter, osv, semisub, dsrv, supply, \
                       supply_propelled, clarke83, mariner, container, linear_container, tanker, \
                       navalvessel, frigate, zeefakkel, bluerov2_heavy)",
        })
}

/// Builds the library model `name` with `params`, erased.
///
/// # Errors
/// [`Error::UnknownName`] for an unknown model or parameter name; [`Error::OutOfRange`] for a
/// missing required parameter; [`Error::NonFinite`] for a non-finite parameter;
/// [`Error::Unsupported`] for a quaternion form of a lower-DOF model; what the model's
/// constructor reports.
///
/// # Example
/// ```
/// use marine_core::models::registry::{Params, by_name};
///
/// let mariner = by_name("mariner", &Params { values: &[("u0", 8.0)], ..Default::default() }).unwrap();
/// assert_eq!((mariner.n_x(), mariner.n_u()), (7, 1));
/// let otter = by_name("otter", &Params::default()).unwrap();
/// assert_eq!(otter.signature().name, "otter");
/// assert!(by_name("titanic", &Params::default()).is_err());
/// ```
pub fn by_name(name: &str, params: &Params<'_>) -> Result<Erased> {
    let e = entry(name)?;
    for (key, value) in params.values {
        if !e.params.iter().any(|s| s.name == *key) {
            return Err(Error::UnknownName {
                name: "params",
                expected: "the parameters listed in the model's registry entry (Entry::params)",
            });
        }
        if !value.is_finite() {
            return Err(Error::NonFinite { name: "params" });
        }
    }
    params.environment.validate()?;
    let get = |key: &'static str| -> Result<f64> {
        if let Some((_, v)) = params.values.iter().find(|(k, _)| *k == key) {
            return Ok(*v);
        }
        e.params
            .iter()
            .find(|s| s.name == key)
            .and_then(|s| s.default)
            .ok_or(Error::OutOfRange {
                name: "params",
                value: f64::NAN,
                expected: "to contain the model's required parameters (Entry::params)",
            })
    };
    (e.build)(params, &get)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Current;

    #[test]
    fn every_entry_builds_and_runs_in_every_form() {
        let env = Environment {
            current: Current {
                speed: 0.2,
                direction: 0.5,
                vertical: 0.0,
            },
            ..Default::default()
        };
        for e in MODELS {
            let values: &[(&str, f64)] = if e.name == "frigate" || e.name == "zeefakkel" {
                &[("speed", 6.0)]
            } else {
                &[]
            };
            let forms: &[Option<AttitudeForm>] = if e.six_dof {
                &[None, Some(AttitudeForm::Quaternion)]
            } else {
                &[None]
            };
            for form in forms {
                let p = Params {
                    environment: env,
                    attitude: *form,
                    values,
                };
                let m = by_name(e.name, &p).unwrap_or_else(|err| panic!("{}: {err}", e.name));
                let sig = m.signature();
                assert!(!sig.name.is_empty());
                let mut x = alloc::vec![0.5; m.n_x()];
                if let Some(q) = m.quaternion_index() {
                    x[q..q + 4].copy_from_slice(&[1.0, 0.0, 0.0, 0.0]);
                }
                let u = alloc::vec![0.0; m.n_u()];
                let mut xdot = alloc::vec![0.0; m.n_x()];
                m.derivative_into(0.0, &x, &u, None, &mut xdot)
                    .unwrap_or_else(|err| panic!("{}: {err}", e.name));
                assert!(xdot.iter().all(|v| v.is_finite()), "{}", e.name);
                if e.six_dof {
                    assert_eq!(sig.n_x(), m.n_x(), "{}", e.name);
                    assert_eq!(sig.n_u(), m.n_u(), "{}", e.name);
                }
            }
            if !e.six_dof {
                let p = Params {
                    attitude: Some(AttitudeForm::Quaternion),
                    values,
                    ..Default::default()
                };
                assert!(matches!(
                    by_name(e.name, &p),
                    Err(Error::Unsupported { .. })
                ));
            }
        }
    }

    #[test]
    fn bad_names_and_parameters_are_refused() {
        assert!(matches!(
            by_name("titanic", &Params::default()),
            Err(Error::UnknownName { name: "model", .. })
        ));
        let p = Params {
            values: &[("u_zero", 1.0)],
            ..Default::default()
        };
        assert!(matches!(
            by_name("mariner", &p),
            Err(Error::UnknownName { name: "params", .. })
        ));
        let p = Params {
            values: &[("u0", f64::NAN)],
            ..Default::default()
        };
        assert_eq!(
            by_name("mariner", &p).err(),
            Some(Error::NonFinite { name: "params" })
        );
        assert!(matches!(
            by_name("frigate", &Params::default()),
            Err(Error::OutOfRange { .. })
        ));
        let p = Params {
            values: &[("payload_mass", -5.0)],
            ..Default::default()
        };
        assert!(by_name("otter", &p).is_err());
        // The parameters reach the model.
        let a = by_name("mariner", &Params::default()).unwrap();
        let p = Params {
            values: &[("u0", 5.0)],
            ..Default::default()
        };
        let b = by_name("mariner", &p).unwrap();
        let (x, u) = ([0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0], [0.1]);
        let (mut da, mut db) = ([0.0; 7], [0.0; 7]);
        a.derivative_into(0.0, &x, &u, None, &mut da).unwrap();
        b.derivative_into(0.0, &x, &u, None, &mut db).unwrap();
        assert_ne!(da, db);
    }
}

#[cfg(test)]
mod signature_tests {
    use super::*;
    use crate::model::Role;

    /// Every model describes itself, and the documented sign of each rudder and plane input is
    /// the sign of the rate it produces at forward speed (rudder and plane states, where a model
    /// has them, set to the same deflection).
    #[test]
    fn signatures_are_complete_and_signs_are_right() {
        for e in MODELS {
            let values: &[(&str, f64)] = if e.name == "frigate" || e.name == "zeefakkel" {
                &[("speed", 6.0)]
            } else {
                &[]
            };
            let m = by_name(
                e.name,
                &Params {
                    values,
                    ..Default::default()
                },
            )
            .unwrap();
            let sig = m.signature();
            let family = if matches!(e.name, "frigate" | "zeefakkel") {
                "norrbin"
            } else {
                e.name
            };
            assert_eq!(sig.name, family, "registry name and signature name");
            assert_eq!((sig.n_x(), sig.n_u()), (m.n_x(), m.n_u()), "{}", e.name);
            assert!(sig.states().all(|q| !q.unit.is_empty()), "{}", e.name);
            let yaw_rate = sig.state_index(Role::YawRate);
            assert!(yaw_rate.is_some() || e.name == "dsrv", "{}", e.name);
            let surge = sig.state_index(Role::Surge);
            let cruise = match e.name {
                "remus100" | "remus100_prestero" | "npsauv" | "torpedo" | "otter" => 1.5,
                _ => 5.0,
            };
            let mut x = alloc::vec![0.0; m.n_x()];
            if let Some(i) = surge {
                x[i] = cruise;
            }
            if let Some(q) = sig.quaternion_index() {
                x[q] = 1.0;
            }
            let mut u = alloc::vec![0.0; m.n_u()];
            for (i, spec) in sig.inputs.iter().enumerate() {
                if spec.quantity.role == Role::Shaft {
                    u[i] = 0.5 * spec.max;
                }
            }
            for (i, q) in sig.states().enumerate() {
                if q.role == Role::Shaft {
                    x[i] = 0.5
                        * sig
                            .inputs
                            .iter()
                            .find(|s| s.quantity.role == Role::Shaft)
                            .unwrap()
                            .max;
                }
            }
            for (i, spec) in sig.inputs.iter().enumerate() {
                let (rate, role) = match spec.quantity.role {
                    Role::Rudder => (yaw_rate, Role::Rudder),
                    Role::SternPlane | Role::BowPlane => {
                        (sig.state_index(Role::PitchRate), spec.quantity.role)
                    }
                    _ => continue,
                };
                let rate = rate.unwrap();
                let d = 0.05;
                let mut rdot = [0.0; 2];
                for (k, s) in [1.0, -1.0].into_iter().enumerate() {
                    let (mut xs, mut us) = (x.clone(), u.clone());
                    us[i] = s * d;
                    // The actuator states of this input's kind take the same deflection.
                    for (j, q) in sig.states().enumerate() {
                        if q.role == role {
                            xs[j] = s * d * f64::from(sig.inputs[i].sign.signum()).abs();
                        }
                    }
                    // Several fins of one kind: deflect only the one probed (its state follows
                    // the input order among the states of that role).
                    let same: alloc::vec::Vec<usize> = sig
                        .inputs
                        .iter()
                        .enumerate()
                        .filter(|(_, s)| s.quantity.role == role)
                        .map(|(j, _)| j)
                        .collect();
                    let states: alloc::vec::Vec<usize> = sig
                        .states()
                        .enumerate()
                        .filter(|(_, q)| q.role == role)
                        .map(|(j, _)| j)
                        .collect();
                    if states.len() == same.len() && same.len() > 1 {
                        for (n, j) in states.iter().enumerate() {
                            xs[*j] = if same[n] == i { s * d } else { 0.0 };
                        }
                    }
                    let mut xdot = alloc::vec![0.0; m.n_x()];
                    m.derivative_into(0.0, &xs, &us, None, &mut xdot).unwrap();
                    rdot[k] = xdot[rate];
                }
                let got = (rdot[0] - rdot[1]).signum() as i8;
                assert_eq!(
                    got, spec.sign,
                    "{}: input {} ({:?}) documents sign {}, the model gives {}",
                    e.name, spec.quantity.name, role, spec.sign, got
                );
            }
        }
    }
}

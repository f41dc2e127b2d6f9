//! The native part of the `marine-dynamics` Python package (`marine_dynamics._native`).
//!
//! A thin layer: each function extracts and checks its arguments, calls `marine-core`, and
//! converts back to numpy. No physics lives here. The public Python API is the pure-Python
//! package `marine_dynamics`, which re-exports these functions under the book's names.
#![allow(missing_docs)]

use pyo3::prelude::*;

mod ballast;
mod convert;
mod craft;
mod current;
mod environmental; // issue 15 item 6: loads on a simulated model
mod geodetic; // issue 14a: geodetic, QUEST, general quaternion product, small helpers
mod hydro_functions;
mod hydrodynamics;
mod hydrostatics;
mod identification;
mod integrators;
mod kinematics;
mod linearization;
mod maneuvering;
mod model;
mod models;
mod rigid_body;
mod sea; // issue 15 item 2: sea-state realisations, linear wave-response model, η_WF
mod simulation;
mod thrusters;
mod trim;
mod unit_checks;
mod wave_loads; // issue 15 item 3: Morison and Froude–Krylov wave loads
mod waves; // issue 15 item 1: wave spectra, spreading, encounter
mod wind; // issue 15 item 4: wind

/// The native module.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("MarineError", m.py().get_type::<convert::MarineError>())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    kinematics::register(m)?;
    integrators::register(m)?;
    simulation::register(m)?;
    rigid_body::register(m)?;
    hydrodynamics::register(m)?;
    hydro_functions::register(m)?;
    hydrostatics::register(m)?;
    thrusters::register(m)?;
    current::register(m)?;
    models::register(m)?;
    maneuvering::register(m)?;
    linearization::register(m)?;
    ballast::register(m)?;
    identification::register(m)?;
    trim::register(m)?;
    geodetic::register(m)?; // issue 14a
    waves::register(m)?; // issue 15 item 1
    environmental::register(m)?; // issue 15 item 6
    sea::register(m)?; // issue 15 item 2
    wave_loads::register(m)?; // issue 15 item 3
    wind::register(m)?; // issue 15 item 4
    Ok(())
}

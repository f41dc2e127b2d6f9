//! Helpers for the cross-crate tests: loading the reference vectors under `tests/reference/`.

use std::path::PathBuf;

/// The folder that holds the reference data (`tests/reference/`).
pub fn reference_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("reference")
}

/// Reads and parses one JSON reference file from `tests/reference/`.
///
/// # Panics
/// When the file is missing or is not valid JSON (a test set-up error).
pub fn load_reference(name: &str) -> serde_json::Value {
    let path = reference_dir().join(name);
    let text = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{} is not JSON: {e}", path.display()))
}

/// The cases of the function `name` in a reference file, checked to number `expected` (so a
/// regenerated file with fewer cases fails instead of testing less).
///
/// # Panics
/// When the entry is missing or has another number of cases.
pub fn cases(r: &serde_json::Value, name: &str, expected: usize) -> Vec<serde_json::Value> {
    let c = r["cases"][name].as_array().expect("cases").clone();
    assert_eq!(c.len(), expected, "{name}: number of cases");
    c
}

/// A JSON number.
///
/// # Panics
/// When `v` is not a number.
pub fn num(v: &serde_json::Value) -> f64 {
    v.as_f64().expect("number")
}

/// A JSON number or flat list of numbers as a vector.
///
/// # Panics
/// When an entry is not a number.
pub fn list(v: &serde_json::Value) -> Vec<f64> {
    match v {
        serde_json::Value::Array(a) => a.iter().map(num).collect(),
        other => vec![num(other)],
    }
}

/// The workspace README's Rust examples, compiled and run as doctests (the crate README of
/// `marine-core` is tested inside that crate).
#[cfg(doctest)]
#[doc = include_str!("../../README.md")]
pub struct WorkspaceReadmeDoctests;

//! Small pieces of linear algebra that the book names: the skew-symmetric matrix `S(a)` and its
//! inverse `vex`, the system transformation matrix `H(r)`, and the smallest signed angle.

mod angle;
mod product;
mod skew;
mod transformation;

pub use angle::{ssa, ssa_deg};
pub(crate) use product::{mul6, tr_mul6};
pub use skew::{skew, vex, vex_unchecked};
pub use transformation::{h_matrix, h_matrix_inverse};

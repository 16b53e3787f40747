//! What illume's tests and tools share, and its published crates do not ship.
//!
//! This crate is `publish = false`: library crates take it only as a
//! dev-dependency, xtask as a dependency. It depends on no other illume crate,
//! so every crate's tests can use it.
//!
//! - [`Rng`]: SplitMix64, the one deterministic generator of the random tests,
//!   the conformance case generators and the held-out seeds (a seed names the
//!   same case on every machine and in every version).
//! - [`compare`]: two RGBA8 images judged the way the conformance tests judge them
//!   (per-pixel difference, share within a tolerance, mean), and a difference image.
//! - [`xvfb`]: an Xvfb server of a test's own ([`xvfb::Display`]), for the tests that
//!   run C programs, GLUT windows and the viewer.

pub mod compare;
mod rng;
pub mod xvfb;

pub use rng::Rng;

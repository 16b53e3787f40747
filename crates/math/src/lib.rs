//! Vector math of the lighting model, on glam.
//!
//! (Being written: reflect, half_vector, robust normalisation, clamped dot; f32 here, f64 in [`f64`].)

pub use glam::{DMat3, DMat4, DVec3, DVec4, Mat3, Mat4, Vec2, Vec3, Vec4};

//! illume: the classic OpenGL lighting model on the CPU.
//!
//! This facade re-exports every illume crate for users who want one dependency.

pub use illume_light as light;
pub use illume_material as material;
pub use illume_math as math;
pub use illume_mesh as mesh;
pub use illume_raster as raster;
pub use illume_render as render;
pub use illume_scene as scene;
pub use illume_shade as shade;
pub use illume_shadow as shadow;

//! OpenGL lights (`glLight*`): the state of one light and what it contributes at a surface point.

use illume_math::{Vec3, Vec4};

/// The state of one OpenGL light, as `glLightfv(GL_LIGHT0 + i, ...)` sets it.
///
/// `position` and `spot_direction` are as specified, in the coordinates of the
/// modelview current when they are set; see the eye-space placement.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    /// `GL_AMBIENT`, RGBA.
    pub ambient: Vec4,
    /// `GL_DIFFUSE`, RGBA.
    pub diffuse: Vec4,
    /// `GL_SPECULAR`, RGBA.
    pub specular: Vec4,
    /// `GL_POSITION`, homogeneous: w = 0 directional, otherwise positional.
    pub position: Vec4,
    /// `GL_SPOT_DIRECTION`.
    pub spot_direction: Vec3,
    /// `GL_SPOT_EXPONENT`, 0..=128.
    pub spot_exponent: f32,
    /// `GL_SPOT_CUTOFF` in degrees, 0..=90 or 180 (no spotlight).
    pub spot_cutoff: f32,
    /// `GL_CONSTANT_ATTENUATION`, >= 0.
    pub constant_attenuation: f32,
    /// `GL_LINEAR_ATTENUATION`, >= 0.
    pub linear_attenuation: f32,
    /// `GL_QUADRATIC_ATTENUATION`, >= 0.
    pub quadratic_attenuation: f32,
}

// CONTRACT (the lighting helper fills in; signatures are fixed):
impl Light {
    /// GL's defaults for `GL_LIGHT0 + index` (LIGHT0: white diffuse and specular; others black).
    pub fn gl_default(index: u8) -> Light {
        let white = if index == 0 { Vec4::ONE } else { Vec4::new(0.0, 0.0, 0.0, 1.0) };
        Light {
            ambient: Vec4::new(0.0, 0.0, 0.0, 1.0),
            diffuse: white,
            specular: white,
            position: Vec4::new(0.0, 0.0, 1.0, 0.0),
            spot_direction: Vec3::new(0.0, 0.0, -1.0),
            spot_exponent: 0.0,
            spot_cutoff: 180.0,
            constant_attenuation: 1.0,
            linear_attenuation: 0.0,
            quadratic_attenuation: 0.0,
        }
    }
    /// Checks GL's ranges (the cases where glLight raises GL_INVALID_VALUE).
    pub fn validate(&self) -> Result<(), LightError> {
        todo!("lighting helper")
    }
}
/// A value outside GL's range; the variant carries the bad value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LightError {
    /// spot exponent outside 0..=128.
    SpotExponent(f32),
    /// spot cutoff outside 0..=90 and not 180.
    SpotCutoff(f32),
    /// constant attenuation < 0.
    ConstantAttenuation(f32),
    /// linear attenuation < 0.
    LinearAttenuation(f32),
    /// quadratic attenuation < 0.
    QuadraticAttenuation(f32),
}

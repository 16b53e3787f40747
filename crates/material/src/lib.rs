//! OpenGL materials, the light model and the fixed-function lighting equation.

use illume_math::Vec4;

/// The material of one face, as `glMaterialfv` sets it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    /// `GL_AMBIENT`, RGBA; default (0.2, 0.2, 0.2, 1).
    pub ambient: Vec4,
    /// `GL_DIFFUSE`, RGBA; default (0.8, 0.8, 0.8, 1). Its alpha is the lit alpha.
    pub diffuse: Vec4,
    /// `GL_SPECULAR`, RGBA; default (0, 0, 0, 1).
    pub specular: Vec4,
    /// `GL_EMISSION`, RGBA; default (0, 0, 0, 1).
    pub emission: Vec4,
    /// `GL_SHININESS`, 0..=128; default 0.
    pub shininess: f32,
}

/// The light model, as `glLightModel*` sets it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightModel {
    /// `GL_LIGHT_MODEL_AMBIENT`; default (0.2, 0.2, 0.2, 1).
    pub ambient: Vec4,
    /// `GL_LIGHT_MODEL_LOCAL_VIEWER`; default false.
    pub local_viewer: bool,
    /// `GL_LIGHT_MODEL_TWO_SIDE`; default false.
    pub two_side: bool,
    /// `GL_LIGHT_MODEL_COLOR_CONTROL = GL_SEPARATE_SPECULAR_COLOR`; default false.
    pub separate_specular: bool,
}

/// Which material colours follow the current colour under `GL_COLOR_MATERIAL`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum ColorMaterial {
    /// `GL_AMBIENT`.
    Ambient,
    /// `GL_DIFFUSE`.
    Diffuse,
    /// `GL_SPECULAR`.
    Specular,
    /// `GL_EMISSION`.
    Emission,
    /// `GL_AMBIENT_AND_DIFFUSE` (GL's default mode).
    #[default]
    AmbientAndDiffuse,
}

impl Default for Material {
    /// GL's default material.
    fn default() -> Self {
        Material {
            ambient: Vec4::new(0.2, 0.2, 0.2, 1.0),
            diffuse: Vec4::new(0.8, 0.8, 0.8, 1.0),
            specular: Vec4::new(0.0, 0.0, 0.0, 1.0),
            emission: Vec4::new(0.0, 0.0, 0.0, 1.0),
            shininess: 0.0,
        }
    }
}

impl Default for LightModel {
    /// GL's default light model.
    fn default() -> Self {
        LightModel {
            ambient: Vec4::new(0.2, 0.2, 0.2, 1.0),
            local_viewer: false,
            two_side: false,
            separate_specular: false,
        }
    }
}

// CONTRACT (the lighting helper fills in; Default impls must give GL's defaults):
impl Material {
    /// Checks GL's range for shininess (0..=128).
    pub fn validate(&self) -> Result<(), MaterialError> {
        todo!("lighting helper")
    }
}
/// A material value outside GL's range.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum MaterialError {
    /// shininess outside 0..=128.
    Shininess(f32),
}

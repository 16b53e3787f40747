//! The state queries: `glGetFloatv`, `glGetIntegerv`, `glGetBooleanv` (one [`Value`]
//! per `pname`, converted as GL converts), `glGetLightfv` and `glGetMaterialfv`.

use super::*;

/// Up to 16 values (a query's answer) without allocating.
#[derive(Clone, Copy, Debug)]
pub(super) struct Vals<T> {
    pub(super) buf: [T; 16],
    len: usize,
}

impl<T: Copy + Default> Vals<T> {
    /// The first 16 of `v`.
    pub(super) fn of(v: &[T]) -> Self {
        v.iter().copied().collect()
    }

    pub(super) fn len(&self) -> usize {
        self.len
    }

    /// The values, as a slice.
    pub(super) fn as_slice(&self) -> &[T] {
        &self.buf[..self.len]
    }
}

impl<T: Copy + Default> FromIterator<T> for Vals<T> {
    fn from_iter<I: IntoIterator<Item = T>>(iter: I) -> Self {
        let mut out = Vals {
            buf: [T::default(); 16],
            len: 0,
        };
        for (slot, v) in out.buf.iter_mut().zip(iter) {
            *slot = v;
            out.len += 1;
        }
        out
    }
}

impl<T> IntoIterator for Vals<T> {
    type Item = T;
    type IntoIter = std::iter::Take<std::array::IntoIter<T, 16>>;
    fn into_iter(self) -> Self::IntoIter {
        self.buf.into_iter().take(self.len)
    }
}

/// A query's value and how GL converts it between `glGetFloatv`, `glGetIntegerv` and
/// `glGetBooleanv`.
pub(super) enum Value {
    /// Integers and enums.
    Int(Vals<i64>),
    /// Floats (matrices, normals, depths).
    Float(Vals<f64>),
    /// Colours: to integers as Mesa converts them, `trunc((2^31 - 1) c)` (GL 4's
    /// `c (2^31 - 1)` truncated; GL 2.1's `((2^32 - 1) c - 1) / 2` differs at 0, where it
    /// is -1/2, and by rounding).
    Color(Vals<f64>),
    /// Booleans.
    Bool(Vals<bool>),
}

impl Context {
    pub(super) fn state_value(&mut self, pname: u32) -> Option<Value> {
        let m = |m: Mat4| Value::Float(m.to_cols_array().iter().map(|&v| f64::from(v)).collect());
        let i = |v: &[i64]| Value::Int(Vals::of(v));
        let s = self.stencil;
        Some(match pname {
            MODELVIEW_MATRIX => m(self.modelview_top()),
            PROJECTION_MATRIX => m(self.projection_top()),
            MATRIX_MODE => i(&[match self.matrix_mode {
                MatrixMode::Modelview => i64::from(MODELVIEW),
                MatrixMode::Projection => i64::from(PROJECTION),
            }]),
            MODELVIEW_STACK_DEPTH => i(&[self.modelview.len() as i64]),
            PROJECTION_STACK_DEPTH => i(&[self.projection.len() as i64]),
            MAX_MODELVIEW_STACK_DEPTH | MAX_PROJECTION_STACK_DEPTH => i(&[MAX_STACK_DEPTH as i64]),
            VIEWPORT => Value::Int(self.viewport.iter().map(|&v| i64::from(v)).collect()),
            SCISSOR_BOX => Value::Int(self.scissor_box.iter().map(|&v| i64::from(v)).collect()),
            MAX_LIGHTS => i(&[LIGHT_COUNT as i64]),
            MAX_VIEWPORT_DIMS => i(&[i64::from(MAX_VIEWPORT), i64::from(MAX_VIEWPORT)]),
            RED_BITS | GREEN_BITS | BLUE_BITS | ALPHA_BITS | STENCIL_BITS => i(&[8]),
            DEPTH_BITS => i(&[24]),
            CURRENT_COLOR => {
                Value::Color(self.color.to_array().map(f64::from).into_iter().collect())
            }
            CURRENT_NORMAL => {
                Value::Float(self.normal.to_array().map(f64::from).into_iter().collect())
            }
            SHADE_MODEL => i(&[i64::from(match self.shading {
                Shading::Flat => FLAT,
                Shading::Smooth => SMOOTH,
                Shading::Phong => ILLUME_PHONG,
            })]),
            COLOR_MATERIAL_FACE => i(&[i64::from(self.color_material_face)]),
            COLOR_MATERIAL_PARAMETER => i(&[i64::from(self.color_material_mode)]),
            CULL_FACE_MODE => i(&[i64::from(self.cull_mode)]),
            FRONT_FACE => i(&[i64::from(if self.front_ccw { CCW } else { CW })]),
            DEPTH_FUNC => i(&[i64::from(self.depth_func)]),
            DEPTH_WRITEMASK => Value::Bool(Vals::of(&[self.depth_mask])),
            COLOR_WRITEMASK => Value::Bool(self.color_mask.into_iter().collect()),
            COLOR_CLEAR_VALUE => Value::Color(
                self.clear_color
                    .to_array()
                    .map(f64::from)
                    .into_iter()
                    .collect(),
            ),
            DEPTH_CLEAR_VALUE => Value::Float(Vals::of(&[self.clear_depth])),
            STENCIL_CLEAR_VALUE => i(&[i64::from(self.clear_stencil)]),
            STENCIL_FUNC => i(&[i64::from(s.func)]),
            STENCIL_REF => i(&[i64::from(s.reference)]),
            STENCIL_VALUE_MASK => i(&[i64::from(s.value_mask as i32)]),
            STENCIL_WRITEMASK => i(&[i64::from(s.write_mask as i32)]),
            STENCIL_FAIL => i(&[i64::from(s.fail)]),
            STENCIL_PASS_DEPTH_FAIL => i(&[i64::from(s.depth_fail)]),
            STENCIL_PASS_DEPTH_PASS => i(&[i64::from(s.depth_pass)]),
            BLEND_SRC => i(&[i64::from(self.blend_src)]),
            BLEND_DST => i(&[i64::from(self.blend_dst)]),
            LIGHT_MODEL_AMBIENT => Value::Color(
                self.model
                    .ambient
                    .to_array()
                    .map(f64::from)
                    .into_iter()
                    .collect(),
            ),
            LIGHT_MODEL_LOCAL_VIEWER => Value::Bool(Vals::of(&[self.model.local_viewer])),
            LIGHT_MODEL_TWO_SIDE => Value::Bool(Vals::of(&[self.model.two_side])),
            LIGHT_MODEL_COLOR_CONTROL => i(&[i64::from(if self.model.separate_specular {
                SEPARATE_SPECULAR_COLOR
            } else {
                SINGLE_COLOR
            })]),
            PACK_ALIGNMENT => i(&[i64::from(self.pack_alignment)]),
            UNPACK_ALIGNMENT => i(&[i64::from(self.unpack_alignment)]),
            cap => Value::Bool(Vals::of(&[self.cap(cap)?])),
        })
    }

    /// A query's value, or `None` after recording the error (inside begin/end, unknown
    /// `pname`, or `len` too short).
    pub(super) fn query(&mut self, pname: u32, len: usize) -> Option<Value> {
        if !self.outside() {
            return None;
        }
        let Some(v) = self.state_value(pname) else {
            self.error(INVALID_ENUM);
            return None;
        };
        let n = match &v {
            Value::Int(v) => v.len(),
            Value::Float(v) | Value::Color(v) => v.len(),
            Value::Bool(v) => v.len(),
        };
        if len < n {
            self.error(INVALID_VALUE);
            return None;
        }
        Some(v)
    }

    /// `glGetFloatv(pname)`.
    pub(super) fn get_floats(&mut self, pname: u32, params: &mut [f32]) {
        match self.query(pname, params.len()) {
            Some(Value::Int(v)) => params.iter_mut().zip(v).for_each(|(p, v)| *p = v as f32),
            Some(Value::Float(v) | Value::Color(v)) => {
                params.iter_mut().zip(v).for_each(|(p, v)| *p = v as f32)
            }
            Some(Value::Bool(v)) => params
                .iter_mut()
                .zip(v)
                .for_each(|(p, v)| *p = if v { 1.0 } else { 0.0 }),
            None => {}
        }
    }

    /// `glGetIntegerv(pname)`: colours as Mesa converts them, floats rounded.
    pub(super) fn get_integers(&mut self, pname: u32, params: &mut [i32]) {
        match self.query(pname, params.len()) {
            Some(Value::Int(v)) => params.iter_mut().zip(v).for_each(|(p, v)| *p = v as i32),
            Some(Value::Float(v)) => params
                .iter_mut()
                .zip(v)
                .for_each(|(p, v)| *p = v.round() as i32),
            Some(Value::Color(v)) => params.iter_mut().zip(v).for_each(|(p, v)| {
                *p = (2_147_483_647.0 * v).trunc() as i32;
            }),
            Some(Value::Bool(v)) => params
                .iter_mut()
                .zip(v)
                .for_each(|(p, v)| *p = i32::from(v)),
            None => {}
        }
    }

    /// `glGetBooleanv(pname)`.
    pub(super) fn get_booleans(&mut self, pname: u32, params: &mut [bool]) {
        match self.query(pname, params.len()) {
            Some(Value::Int(v)) => params.iter_mut().zip(v).for_each(|(p, v)| *p = v != 0),
            Some(Value::Float(v) | Value::Color(v)) => {
                params.iter_mut().zip(v).for_each(|(p, v)| *p = v != 0.0)
            }
            Some(Value::Bool(v)) => params.iter_mut().zip(v).for_each(|(p, v)| *p = v),
            None => {}
        }
    }

    /// `glGetLightfv(light, pname)`: positions and directions in eye space.
    pub(super) fn get_light(&mut self, light: u32, pname: u32, params: &mut [f32]) {
        if !self.outside() {
            return;
        }
        let Some(i) = self.light_index(light) else {
            return;
        };
        let l = self.lights[i];
        let v: Vals<f32> = match pname {
            AMBIENT => Vals::of(&l.ambient.to_array()),
            DIFFUSE => Vals::of(&l.diffuse.to_array()),
            SPECULAR => Vals::of(&l.specular.to_array()),
            POSITION => Vals::of(&l.position.to_array()),
            SPOT_DIRECTION => Vals::of(&l.spot_direction.to_array()),
            SPOT_EXPONENT => Vals::of(&[l.spot_exponent]),
            SPOT_CUTOFF => Vals::of(&[l.spot_cutoff]),
            CONSTANT_ATTENUATION => Vals::of(&[l.constant_attenuation]),
            LINEAR_ATTENUATION => Vals::of(&[l.linear_attenuation]),
            QUADRATIC_ATTENUATION => Vals::of(&[l.quadratic_attenuation]),
            _ => return self.error(INVALID_ENUM),
        };
        if params.len() < v.len() {
            return self.error(INVALID_VALUE);
        }
        params[..v.len()].copy_from_slice(&v.buf[..v.len()]);
    }

    /// `glGetMaterialfv(face, pname)`.
    pub(super) fn get_material(&mut self, face: u32, pname: u32, params: &mut [f32]) {
        if !self.outside() {
            return;
        }
        let m = match face {
            FRONT => self.material[0],
            BACK => self.material[1],
            _ => return self.error(INVALID_ENUM),
        };
        let v: Vals<f32> = match pname {
            AMBIENT => Vals::of(&m.ambient.to_array()),
            DIFFUSE => Vals::of(&m.diffuse.to_array()),
            SPECULAR => Vals::of(&m.specular.to_array()),
            EMISSION => Vals::of(&m.emission.to_array()),
            SHININESS => Vals::of(&[m.shininess]),
            _ => return self.error(INVALID_ENUM),
        };
        if params.len() < v.len() {
            return self.error(INVALID_VALUE);
        }
        params[..v.len()].copy_from_slice(&v.buf[..v.len()]);
    }
}

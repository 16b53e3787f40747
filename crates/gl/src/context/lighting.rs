//! Lights, the light model and materials: `glLight`, `glLightModel`, `glMaterial` and
//! `glColorMaterial` as state, and the [`illume_material::Lighting`] a draw lights with.

use super::*;

impl Context {
    pub(super) fn light_index(&mut self, light: u32) -> Option<usize> {
        match light.checked_sub(LIGHT0) {
            Some(i) if (i as usize) < LIGHT_COUNT => Some(i as usize),
            _ => {
                self.error(INVALID_ENUM);
                None
            }
        }
    }

    pub(super) fn faces(&mut self, face: u32) -> Option<&'static [usize]> {
        match face {
            FRONT => Some(&[0]),
            BACK => Some(&[1]),
            FRONT_AND_BACK => Some(&[0, 1]),
            _ => {
                self.error(INVALID_ENUM);
                None
            }
        }
    }

    pub(super) fn color_material_kind(mode: u32) -> Option<ColorMaterial> {
        Some(match mode {
            AMBIENT => ColorMaterial::Ambient,
            DIFFUSE => ColorMaterial::Diffuse,
            SPECULAR => ColorMaterial::Specular,
            EMISSION => ColorMaterial::Emission,
            AMBIENT_AND_DIFFUSE => ColorMaterial::AmbientAndDiffuse,
            _ => return None,
        })
    }

    /// What `glColorMaterial` tracks: its mode and faces.
    pub(super) fn tracking(&self) -> illume_material::Tracking {
        let face = self.color_material_face;
        illume_material::Tracking {
            mode: Self::color_material_kind(self.color_material_mode)
                .unwrap_or(ColorMaterial::AmbientAndDiffuse),
            front: face == FRONT || face == FRONT_AND_BACK,
            back: face == BACK || face == FRONT_AND_BACK,
        }
    }

    /// `materials` with the colour tracked under COLOR_MATERIAL applied (when enabled):
    /// [`illume_material::Tracking::apply`] to each face.
    pub(super) fn tracked(&self, m: [Material; 2], color: Vec4) -> [Material; 2] {
        if !self.caps.color_material {
            return m;
        }
        let t = self.tracking();
        [
            t.apply(m[0], Face::Front, color),
            t.apply(m[1], Face::Back, color),
        ]
    }

    /// Applies the current colour to the material under COLOR_MATERIAL, as GL does on
    /// `glColor`, `glEnable(GL_COLOR_MATERIAL)` and `glColorMaterial`.
    pub(super) fn update_color_material(&mut self) {
        let m = self.tracked(self.material, self.color);
        self.set_material(m);
    }

    /// Sets the material; between begin and end, the vertices that follow use it.
    pub(super) fn set_material(&mut self, m: [Material; 2]) {
        self.material = m;
        if self.begin.is_some() && self.materials.last() != Some(&m) {
            self.materials.push(m);
        }
    }

    /// Sets one light parameter from floats (`params` already long enough for `pname`).
    pub(super) fn set_light(&mut self, i: usize, pname: u32, p: &[f32]) {
        let need = match pname {
            AMBIENT | DIFFUSE | SPECULAR | POSITION => 4,
            SPOT_DIRECTION => 3,
            SPOT_EXPONENT
            | SPOT_CUTOFF
            | CONSTANT_ATTENUATION
            | LINEAR_ATTENUATION
            | QUADRATIC_ATTENUATION => 1,
            _ => {
                self.error(INVALID_ENUM);
                return;
            }
        };
        if p.len() < need {
            self.error(INVALID_VALUE);
            return;
        }
        let v4 = || Vec4::new(p[0], p[1], p[2], p[3]);
        let mv = self.modelview_top();
        let l = &mut self.lights[i];
        let bad = match pname {
            AMBIENT => {
                l.ambient = v4();
                false
            }
            DIFFUSE => {
                l.diffuse = v4();
                false
            }
            SPECULAR => {
                l.specular = v4();
                false
            }
            // GL: transformed by the modelview current now, as a point.
            POSITION => {
                l.position = mv * v4();
                false
            }
            // By the modelview's upper 3x3 (Mesa's TRANSFORM_DIRECTION).
            SPOT_DIRECTION => {
                l.spot_direction = Mat3::from_mat4(mv) * Vec3::new(p[0], p[1], p[2]);
                false
            }
            SPOT_EXPONENT => {
                !(0.0..=128.0).contains(&p[0]) || {
                    l.spot_exponent = p[0];
                    false
                }
            }
            SPOT_CUTOFF => {
                !((0.0..=90.0).contains(&p[0]) || p[0] == 180.0) || {
                    l.spot_cutoff = p[0];
                    false
                }
            }
            CONSTANT_ATTENUATION => {
                p[0].is_nan() || p[0] < 0.0 || {
                    l.constant_attenuation = p[0];
                    false
                }
            }
            LINEAR_ATTENUATION => {
                p[0].is_nan() || p[0] < 0.0 || {
                    l.linear_attenuation = p[0];
                    false
                }
            }
            QUADRATIC_ATTENUATION => {
                p[0].is_nan() || p[0] < 0.0 || {
                    l.quadratic_attenuation = p[0];
                    false
                }
            }
            _ => unreachable!("checked above"),
        };
        if bad {
            self.error(INVALID_VALUE);
        }
    }

    pub(super) fn set_light_model(&mut self, pname: u32, p: &[f32]) {
        if p.is_empty() {
            self.error(INVALID_VALUE);
            return;
        }
        match pname {
            LIGHT_MODEL_AMBIENT => match p {
                [r, g, b, a, ..] => self.model.ambient = Vec4::new(*r, *g, *b, *a),
                _ => self.error(INVALID_VALUE),
            },
            LIGHT_MODEL_LOCAL_VIEWER => self.model.local_viewer = p[0] != 0.0,
            LIGHT_MODEL_TWO_SIDE => self.model.two_side = p[0] != 0.0,
            LIGHT_MODEL_COLOR_CONTROL => match p[0] as u32 {
                SINGLE_COLOR if p[0] == SINGLE_COLOR as f32 => self.model.separate_specular = false,
                SEPARATE_SPECULAR_COLOR if p[0] == SEPARATE_SPECULAR_COLOR as f32 => {
                    self.model.separate_specular = true
                }
                _ => self.error(INVALID_ENUM),
            },
            _ => self.error(INVALID_ENUM),
        }
    }

    pub(super) fn set_material_param(&mut self, face: u32, pname: u32, p: &[f32]) {
        let Some(faces) = self.faces(face) else {
            return;
        };
        let need = match pname {
            AMBIENT | DIFFUSE | SPECULAR | EMISSION | AMBIENT_AND_DIFFUSE => 4,
            SHININESS => 1,
            _ => {
                self.error(INVALID_ENUM);
                return;
            }
        };
        if p.len() < need {
            self.error(INVALID_VALUE);
            return;
        }
        if pname == SHININESS && !(0.0..=128.0).contains(&p[0]) {
            self.error(INVALID_VALUE);
            return;
        }
        let mut m = self.material;
        // The material attributes this call sets, for Mesa's cuts (`wraps`).
        let mut set = [[false; 5]; 2];
        for &f in faces {
            let c = || Vec4::new(p[0], p[1], p[2], p[3]);
            // Under GL_COLOR_MATERIAL the tracked colours follow the current colour
            // continuously: glMaterial leaves them alone (as Mesa does).
            let tracked = |which: u32| {
                self.caps.color_material
                    && (self.color_material_face == FRONT_AND_BACK
                        || self.color_material_face == [FRONT, BACK][f])
                    && (self.color_material_mode == which
                        || (self.color_material_mode == AMBIENT_AND_DIFFUSE
                            && matches!(which, AMBIENT | DIFFUSE)))
            };
            if !tracked(AMBIENT) && matches!(pname, AMBIENT | AMBIENT_AND_DIFFUSE) {
                m[f].ambient = c();
                set[f][0] = true;
            }
            if !tracked(DIFFUSE) && matches!(pname, DIFFUSE | AMBIENT_AND_DIFFUSE) {
                m[f].diffuse = c();
                set[f][1] = true;
            }
            match pname {
                SPECULAR if !tracked(SPECULAR) => (m[f].specular, set[f][2]) = (c(), true),
                EMISSION if !tracked(EMISSION) => (m[f].emission, set[f][3]) = (c(), true),
                SHININESS => (m[f].shininess, set[f][4]) = (p[0], true),
                _ => {}
            }
        }
        for (face, properties) in set.iter().enumerate() {
            for (property, _) in properties.iter().enumerate().filter(|(_, s)| **s) {
                self.material_attribute(face, property);
            }
        }
        self.set_material(m);
    }

    /// The current lighting (light model, materials, enabled lights) into `self.lit`, in
    /// its own memory.
    pub(super) fn update_lighting(&mut self) {
        let mut lit = std::mem::replace(
            &mut self.lit,
            Lighting::new(
                LightModel::default(),
                Material::default(),
                Material::default(),
            ),
        );
        self.fill_lighting(&mut lit);
        self.lit = lit;
    }

    /// Sets `lighting` to the current light model, materials, specular model and enabled
    /// lights (eye space, in index order).
    pub(super) fn fill_lighting(&self, lighting: &mut Lighting) {
        lighting.model = self.model;
        lighting.front = self.material[0];
        lighting.back = self.material[1];
        lighting.specular_model = self.specular_model;
        lighting.clear_lights();
        for (l, _) in self
            .lights
            .iter()
            .zip(self.caps.light)
            .filter(|(_, on)| *on)
        {
            lighting.add_light(l, Mat4::IDENTITY);
        }
    }
}

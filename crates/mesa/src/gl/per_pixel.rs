//! [`illume_gl::ILLUME_PHONG`] on Mesa: the GLSL program of [`crate::phong`] made for the
//! enabled lights and light model, bound around each lit draw.

use super::*;

impl MesaGl {
    /// The phong program for the current state, made current for the next draw when the
    /// shade model is [`ILLUME_PHONG`] and lighting is on.
    pub(super) fn phong_begin(&mut self) {
        if !self.phong || self.in_begin {
            return;
        }
        let f = self.f();
        if f.glIsEnabled(LIGHTING) == 0 {
            return;
        }
        let mut lights = Vec::new();
        for id in 0..8u8 {
            let light = LIGHT0 + u32::from(id);
            if f.glIsEnabled(light) == 0 {
                continue;
            }
            let mut p = [0.0f32; 4];
            let mut cutoff = [0.0f32; 4];
            // SAFETY: POSITION writes 4 floats, SPOT_CUTOFF 1.
            unsafe {
                (f.glGetLightfv)(light, POSITION, p.as_mut_ptr());
                (f.glGetLightfv)(light, SPOT_CUTOFF, cutoff.as_mut_ptr());
            }
            lights.push(PhongLight {
                id,
                positional: p[3] != 0.0,
                spot: cutoff[0] != 180.0,
            });
        }
        let geti = |pname| {
            let mut v = [0i32; 16];
            // SAFETY: these pnames write one integer.
            unsafe { (f.glGetIntegerv)(pname, v.as_mut_ptr()) };
            v[0]
        };
        let color_material = (f.glIsEnabled(COLOR_MATERIAL) != 0).then(|| {
            (
                geti(COLOR_MATERIAL_FACE) as u32,
                geti(COLOR_MATERIAL_PARAMETER) as u32,
            )
        });
        let setup = PhongSetup {
            lights,
            local_viewer: geti(LIGHT_MODEL_LOCAL_VIEWER) != 0,
            two_side: geti(LIGHT_MODEL_TWO_SIDE) != 0,
            separate_specular: geti(LIGHT_MODEL_COLOR_CONTROL) as u32 == SEPARATE_SPECULAR_COLOR,
            normalize: f.glIsEnabled(NORMALIZE) != 0,
            color_material,
        };
        let program = match self.programs.get(&setup) {
            Some(&p) => p,
            None => {
                let (vs, fs) = sources(&setup);
                // The sources are generated for GLSL 1.20, which llvmpipe compiles; a
                // failure here is a bug in the generator, drawn as fixed function.
                let Ok(p) = self.ctx.program(&vs, &fs) else {
                    return;
                };
                self.programs.insert(setup, p);
                p
            }
        };
        f.glUseProgram(program);
        self.phong_active = true;
    }

    /// Back to fixed function after a phong draw.
    pub(super) fn phong_end(&mut self) {
        if self.phong_active && !self.in_begin {
            self.f().glUseProgram(0);
            self.phong_active = false;
        }
    }
}

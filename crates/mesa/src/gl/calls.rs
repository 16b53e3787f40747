//! `impl Gl for MesaGl`: each call to Mesa's entry point of the same name, with what
//! [`MesaGl`] adds (slices checked, arrays owned, errors merged).

use super::*;

impl Gl for MesaGl {
    fn enable(&mut self, cap: u32) {
        if FOREIGN_ARRAYS.contains(&cap) {
            if !self.refuse_in_begin() {
                self.record_error(INVALID_ENUM);
            }
            return;
        }
        self.f().glEnable(cap);
        if !self.in_begin {
            self.track_client_state(cap, true);
        }
    }
    fn disable(&mut self, cap: u32) {
        self.f().glDisable(cap);
        if !self.in_begin {
            self.track_client_state(cap, false);
        }
    }
    fn is_enabled(&mut self, cap: u32) -> bool {
        self.f().glIsEnabled(cap) != 0
    }

    fn lightf(&mut self, light: u32, pname: u32, param: f32) {
        self.f().glLightf(light, pname, param);
    }
    fn lightfv(&mut self, light: u32, pname: u32, params: &[f32]) {
        let n = arrays::light_param_count(pname);
        if !self.in_begin && is_light(light) && params.len() < n {
            return self.record_error(INVALID_VALUE);
        }
        let p: [f32; 4] = padded(params);
        let f = self.f();
        // SAFETY: `p` holds 4 floats, the most any glLightfv pname reads.
        unsafe { (f.glLightfv)(light, pname, p.as_ptr()) };
    }
    fn lighti(&mut self, light: u32, pname: u32, param: i32) {
        self.f().glLighti(light, pname, param);
    }
    fn lightiv(&mut self, light: u32, pname: u32, params: &[i32]) {
        let n = arrays::light_param_count(pname);
        if !self.in_begin && is_light(light) && params.len() < n {
            return self.record_error(INVALID_VALUE);
        }
        let p: [i32; 4] = padded(params);
        let f = self.f();
        // SAFETY: `p` holds 4 integers, the most any glLightiv pname reads.
        unsafe { (f.glLightiv)(light, pname, p.as_ptr()) };
    }

    fn light_modelf(&mut self, pname: u32, param: f32) {
        self.f().glLightModelf(pname, param);
    }
    fn light_modelfv(&mut self, pname: u32, params: &[f32]) {
        if !self.in_begin && params.len() < arrays::light_model_param_count(pname) {
            return self.record_error(INVALID_VALUE);
        }
        let p: [f32; 4] = padded(params);
        let f = self.f();
        // SAFETY: 4 floats, the most any glLightModelfv pname reads.
        unsafe { (f.glLightModelfv)(pname, p.as_ptr()) };
    }
    fn light_modeli(&mut self, pname: u32, param: i32) {
        self.f().glLightModeli(pname, param);
    }
    fn light_modeliv(&mut self, pname: u32, params: &[i32]) {
        if !self.in_begin && params.len() < arrays::light_model_param_count(pname) {
            return self.record_error(INVALID_VALUE);
        }
        let p: [i32; 4] = padded(params);
        let f = self.f();
        // SAFETY: 4 integers, the most any glLightModeliv pname reads.
        unsafe { (f.glLightModeliv)(pname, p.as_ptr()) };
    }

    fn materialf(&mut self, face: u32, pname: u32, param: f32) {
        self.f().glMaterialf(face, pname, param);
    }
    fn materialfv(&mut self, face: u32, pname: u32, params: &[f32]) {
        // Allowed between begin and end: a short slice is INVALID_VALUE there too.
        if is_face(face) && params.len() < arrays::material_param_count(pname) {
            return self.record_error(INVALID_VALUE);
        }
        let p: [f32; 4] = padded(params);
        let f = self.f();
        // SAFETY: 4 floats, the most any glMaterialfv pname reads.
        unsafe { (f.glMaterialfv)(face, pname, p.as_ptr()) };
    }
    fn materiali(&mut self, face: u32, pname: u32, param: i32) {
        self.f().glMateriali(face, pname, param);
    }
    fn materialiv(&mut self, face: u32, pname: u32, params: &[i32]) {
        if is_face(face) && params.len() < arrays::material_param_count(pname) {
            return self.record_error(INVALID_VALUE);
        }
        let p: [i32; 4] = padded(params);
        let f = self.f();
        // SAFETY: 4 integers, the most any glMaterialiv pname reads.
        unsafe { (f.glMaterialiv)(face, pname, p.as_ptr()) };
    }
    fn color_material(&mut self, face: u32, mode: u32) {
        self.f().glColorMaterial(face, mode);
    }
    fn shade_model(&mut self, mode: u32) {
        let f = self.f();
        if mode == ILLUME_PHONG && !self.in_begin {
            // Mesa interpolates the varyings of the phong program smoothly.
            f.glShadeModel(SMOOTH);
            self.phong = true;
            return;
        }
        f.glShadeModel(mode);
        if !self.in_begin && matches!(mode, FLAT | SMOOTH) {
            self.phong = false;
        }
    }
    fn front_face(&mut self, mode: u32) {
        self.f().glFrontFace(mode);
    }
    fn cull_face(&mut self, mode: u32) {
        self.f().glCullFace(mode);
    }
    fn depth_func(&mut self, func: u32) {
        self.f().glDepthFunc(func);
    }
    fn depth_mask(&mut self, flag: bool) {
        self.f().glDepthMask(u8::from(flag));
    }
    fn color_mask(&mut self, red: bool, green: bool, blue: bool, alpha: bool) {
        self.f().glColorMask(
            u8::from(red),
            u8::from(green),
            u8::from(blue),
            u8::from(alpha),
        );
    }
    fn stencil_func(&mut self, func: u32, reference: i32, mask: u32) {
        self.f().glStencilFunc(func, reference, mask);
    }
    fn stencil_op(&mut self, sfail: u32, dpfail: u32, dppass: u32) {
        self.f().glStencilOp(sfail, dpfail, dppass);
    }
    fn stencil_mask(&mut self, mask: u32) {
        self.f().glStencilMask(mask);
    }
    fn blend_func(&mut self, sfactor: u32, dfactor: u32) {
        self.f().glBlendFunc(sfactor, dfactor);
    }
    fn scissor(&mut self, x: i32, y: i32, width: i32, height: i32) {
        self.f().glScissor(x, y, width, height);
    }
    fn clear_color(&mut self, red: f32, green: f32, blue: f32, alpha: f32) {
        self.f().glClearColor(red, green, blue, alpha);
    }
    fn clear_depth(&mut self, depth: f64) {
        self.f().glClearDepth(depth);
    }
    fn clear_stencil(&mut self, s: i32) {
        self.f().glClearStencil(s);
    }
    fn clear(&mut self, mask: u32) {
        self.f().glClear(mask);
    }
    fn viewport(&mut self, x: i32, y: i32, width: i32, height: i32) {
        self.f().glViewport(x, y, width, height);
    }
    fn pixel_storei(&mut self, pname: u32, param: i32) {
        if PACK_LAYOUT.contains(&pname) {
            if !self.refuse_in_begin() {
                self.record_error(INVALID_ENUM);
            }
            return;
        }
        self.f().glPixelStorei(pname, param);
        if !self.in_begin && pname == PACK_ALIGNMENT && matches!(param, 1 | 2 | 4 | 8) {
            self.pack_alignment = param as usize;
        }
    }
    fn read_pixels(
        &mut self,
        x: i32,
        y: i32,
        width: i32,
        height: i32,
        format: u32,
        type_: u32,
        pixels: &mut [u8],
    ) {
        if self.refuse_in_begin() {
            return;
        }
        if width < 0 || height < 0 {
            return self.record_error(INVALID_VALUE);
        }
        let components = match (format, type_) {
            (RGBA, UNSIGNED_BYTE) => 4,
            (RGB, UNSIGNED_BYTE) => 3,
            (DEPTH_COMPONENT, UNSIGNED_INT) => 4,
            // Mesa knows other formats and types; the slice holds these three.
            _ => return self.record_error(INVALID_ENUM),
        };
        let (w, h) = (width as usize, height as usize);
        let row = w * components;
        let stride = row.div_ceil(self.pack_alignment) * self.pack_alignment;
        let needed = if w == 0 || h == 0 {
            0
        } else {
            (h - 1) * stride + row
        };
        if pixels.len() < needed {
            return self.record_error(INVALID_VALUE);
        }
        let f = self.f();
        // SAFETY: GL writes `needed` bytes at most: `height` rows of `row` bytes, each
        // starting `stride` bytes after the previous (PACK_ALIGNMENT, tracked; the other
        // pack parameters stay at their defaults, see `pixel_storei`).
        unsafe {
            (f.glReadPixels)(
                x,
                y,
                width,
                height,
                format,
                type_,
                pixels.as_mut_ptr().cast(),
            )
        };
    }
    fn finish(&mut self) {
        self.f().glFinish();
    }
    fn flush(&mut self) {
        self.f().glFlush();
    }
    fn get_error(&mut self) -> u32 {
        let f = self.f();
        if self.in_begin {
            // Itself an error there: Mesa records INVALID_OPERATION and returns 0.
            return f.glGetError();
        }
        let mesa = f.glGetError();
        if self.pending != NO_ERROR {
            std::mem::replace(&mut self.pending, NO_ERROR)
        } else {
            mesa
        }
    }

    fn get_floatv(&mut self, pname: u32, params: &mut [f32]) {
        let phong = self.phong && pname == SHADE_MODEL && !self.in_begin;
        self.get_through(params, get_count(pname), |f, p| {
            // SAFETY: `p` points to at least 1024 floats (see `get_through`).
            unsafe { (f.glGetFloatv)(pname, p) }
        });
        if phong && !params.is_empty() {
            params[0] = ILLUME_PHONG as f32;
        }
    }
    fn get_integerv(&mut self, pname: u32, params: &mut [i32]) {
        let phong = self.phong && pname == SHADE_MODEL && !self.in_begin;
        self.get_through(params, get_count(pname), |f, p| {
            // SAFETY: `p` points to at least 1024 integers (see `get_through`).
            unsafe { (f.glGetIntegerv)(pname, p) }
        });
        if phong && !params.is_empty() {
            params[0] = ILLUME_PHONG as i32;
        }
    }
    fn get_booleanv(&mut self, pname: u32, params: &mut [bool]) {
        let mut bytes: Vec<u8> = params.iter().map(|&b| u8::from(b)).collect();
        self.get_through(&mut bytes, get_count(pname), |f, p| {
            // SAFETY: `p` points to at least 1024 GLbooleans (see `get_through`).
            unsafe { (f.glGetBooleanv)(pname, p) }
        });
        for (b, &v) in params.iter_mut().zip(&bytes) {
            *b = v != 0;
        }
    }
    fn get_lightfv(&mut self, light: u32, pname: u32, params: &mut [f32]) {
        let n = (is_light(light) && arrays::light_param_count(pname) > 0)
            .then(|| arrays::light_param_count(pname));
        self.get_through(params, n, |f, p| {
            // SAFETY: `p` points to at least 1024 floats; glGetLightfv writes at most 4.
            unsafe { (f.glGetLightfv)(light, pname, p) }
        });
    }
    fn get_materialfv(&mut self, face: u32, pname: u32, params: &mut [f32]) {
        let n = (matches!(face, FRONT | BACK) && arrays::material_param_count(pname) > 0)
            .then(|| arrays::material_param_count(pname));
        self.get_through(params, n, |f, p| {
            // SAFETY: `p` points to at least 1024 floats; glGetMaterialfv writes at most 4.
            unsafe { (f.glGetMaterialfv)(face, pname, p) }
        });
    }

    fn matrix_mode(&mut self, mode: u32) {
        self.f().glMatrixMode(mode);
    }
    fn load_identity(&mut self) {
        self.f().glLoadIdentity();
    }
    fn load_matrixf(&mut self, m: &[f32]) {
        if !self.in_begin && m.len() < 16 {
            return self.record_error(INVALID_VALUE);
        }
        let p: [f32; 16] = padded(m);
        let f = self.f();
        // SAFETY: 16 floats.
        unsafe { (f.glLoadMatrixf)(p.as_ptr()) };
    }
    fn load_matrixd(&mut self, m: &[f64]) {
        if !self.in_begin && m.len() < 16 {
            return self.record_error(INVALID_VALUE);
        }
        let p: [f64; 16] = padded(m);
        let f = self.f();
        // SAFETY: 16 doubles.
        unsafe { (f.glLoadMatrixd)(p.as_ptr()) };
    }
    fn mult_matrixf(&mut self, m: &[f32]) {
        if !self.in_begin && m.len() < 16 {
            return self.record_error(INVALID_VALUE);
        }
        let p: [f32; 16] = padded(m);
        let f = self.f();
        // SAFETY: 16 floats.
        unsafe { (f.glMultMatrixf)(p.as_ptr()) };
    }
    fn mult_matrixd(&mut self, m: &[f64]) {
        if !self.in_begin && m.len() < 16 {
            return self.record_error(INVALID_VALUE);
        }
        let p: [f64; 16] = padded(m);
        let f = self.f();
        // SAFETY: 16 doubles.
        unsafe { (f.glMultMatrixd)(p.as_ptr()) };
    }
    fn push_matrix(&mut self) {
        self.f().glPushMatrix();
    }
    fn pop_matrix(&mut self) {
        self.f().glPopMatrix();
    }
    fn translatef(&mut self, x: f32, y: f32, z: f32) {
        self.f().glTranslatef(x, y, z);
    }
    fn translated(&mut self, x: f64, y: f64, z: f64) {
        self.f().glTranslated(x, y, z);
    }
    fn rotatef(&mut self, angle: f32, x: f32, y: f32, z: f32) {
        self.f().glRotatef(angle, x, y, z);
    }
    fn rotated(&mut self, angle: f64, x: f64, y: f64, z: f64) {
        self.f().glRotated(angle, x, y, z);
    }
    fn scalef(&mut self, x: f32, y: f32, z: f32) {
        self.f().glScalef(x, y, z);
    }
    fn scaled(&mut self, x: f64, y: f64, z: f64) {
        self.f().glScaled(x, y, z);
    }
    fn frustum(&mut self, left: f64, right: f64, bottom: f64, top: f64, near: f64, far: f64) {
        self.f().glFrustum(left, right, bottom, top, near, far);
    }
    fn ortho(&mut self, left: f64, right: f64, bottom: f64, top: f64, near: f64, far: f64) {
        self.f().glOrtho(left, right, bottom, top, near, far);
    }

    fn begin(&mut self, mode: u32) {
        let valid = !self.in_begin && mode <= POLYGON;
        if valid {
            self.phong_begin();
        }
        self.f().glBegin(mode);
        if valid {
            self.in_begin = true;
        }
    }
    fn end(&mut self) {
        self.f().glEnd();
        self.in_begin = false;
        self.phong_end();
    }
    fn vertex2f(&mut self, x: f32, y: f32) {
        self.f().glVertex2f(x, y);
    }
    fn vertex3f(&mut self, x: f32, y: f32, z: f32) {
        self.f().glVertex3f(x, y, z);
    }
    fn vertex4f(&mut self, x: f32, y: f32, z: f32, w: f32) {
        self.f().glVertex4f(x, y, z, w);
    }
    fn normal3f(&mut self, x: f32, y: f32, z: f32) {
        self.f().glNormal3f(x, y, z);
    }
    fn color3f(&mut self, red: f32, green: f32, blue: f32) {
        self.f().glColor3f(red, green, blue);
    }
    fn color4f(&mut self, red: f32, green: f32, blue: f32, alpha: f32) {
        self.f().glColor4f(red, green, blue, alpha);
    }
    fn color3ub(&mut self, red: u8, green: u8, blue: u8) {
        self.f().glColor3ub(red, green, blue);
    }
    fn color4ub(&mut self, red: u8, green: u8, blue: u8, alpha: u8) {
        self.f().glColor4ub(red, green, blue, alpha);
    }

    fn enable_client_state(&mut self, array: u32) {
        if !matches!(array, VERTEX_ARRAY | NORMAL_ARRAY | COLOR_ARRAY) {
            // Mesa knows more arrays, but would read memory this backend does not own.
            if !self.refuse_in_begin() {
                self.record_error(INVALID_ENUM);
            }
            return;
        }
        self.f().glEnableClientState(array);
        if !self.in_begin {
            self.track_client_state(array, true);
        }
    }
    fn disable_client_state(&mut self, array: u32) {
        self.f().glDisableClientState(array);
        if !self.in_begin {
            self.track_client_state(array, false);
        }
    }
    fn vertex_pointer(&mut self, size: i32, type_: u32, stride: i32, pointer: &[f32]) {
        self.set_pointer(VERTEX, size, type_, stride, pointer);
    }
    fn normal_pointer(&mut self, type_: u32, stride: i32, pointer: &[f32]) {
        self.set_pointer(NORMAL, 3, type_, stride, pointer);
    }
    fn color_pointer(&mut self, size: i32, type_: u32, stride: i32, pointer: &[f32]) {
        self.set_pointer(COLOR, size, type_, stride, pointer);
    }
    fn draw_arrays(&mut self, mode: u32, first: i32, count: i32) {
        if self.refuse_in_begin() {
            return;
        }
        if first < 0 || count < 0 {
            return self.record_error(INVALID_VALUE);
        }
        if mode > POLYGON {
            return self.record_error(INVALID_ENUM);
        }
        let end = first as usize + count as usize;
        if end <= self.readable() {
            if count > 0 {
                self.phong_begin();
                self.f().glDrawArrays(mode, first, count);
                self.phong_end();
            }
            return;
        }
        let indices: Vec<u32> = (first as u32..end as u32).collect();
        let n = self.readable();
        self.draw_filtered(mode, &indices, n);
    }
    fn draw_elements(&mut self, mode: u32, count: i32, type_: u32, indices: &[u32]) {
        if self.refuse_in_begin() {
            return;
        }
        if count < 0 {
            return self.record_error(INVALID_VALUE);
        }
        if mode > POLYGON || type_ != UNSIGNED_INT {
            // Mesa takes UNSIGNED_BYTE and UNSIGNED_SHORT too, but the slice is `u32`.
            return self.record_error(INVALID_ENUM);
        }
        let Some(indices) = indices.get(..count as usize) else {
            return self.record_error(INVALID_VALUE);
        };
        let n = self.readable();
        self.draw_filtered(mode, indices, n);
    }

    fn record_error(&mut self, error: u32) {
        if error == NO_ERROR {
            return;
        }
        if self.in_begin {
            // glGetError is not allowed here: let Mesa's flag keep the order.
            if !self.provoke(error) && self.pending == NO_ERROR {
                self.pending = error;
            }
            return;
        }
        self.sync();
        if self.pending == NO_ERROR {
            self.pending = error;
        }
    }

    fn glu_look_at(
        &mut self,
        eye_x: f64,
        eye_y: f64,
        eye_z: f64,
        center_x: f64,
        center_y: f64,
        center_z: f64,
        up_x: f64,
        up_y: f64,
        up_z: f64,
    ) {
        // The real GLU when it reaches this context, else its source's formula.
        self.ctx.look_at(
            [eye_x, eye_y, eye_z],
            [center_x, center_y, center_z],
            [up_x, up_y, up_z],
        );
    }
    fn glu_perspective(&mut self, fovy: f64, aspect: f64, near: f64, far: f64) {
        // The real GLU when it reaches this context, else illume_gl::glu's formula.
        self.ctx.perspective(fovy, aspect, near, far);
    }
}

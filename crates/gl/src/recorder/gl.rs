//! `impl Gl for Recorder`: each call as its C statement.

// tidy: long file: one trait impl, a method per GL call of a line or two each; a trait
// impl cannot be split across files by idea.

use super::*;

impl Gl for Recorder {
    fn enable(&mut self, cap: u32) {
        self.line(&format!("glEnable({});", enum_name(cap, Kind::Any)));
        self.track_client_state(cap, true);
    }
    fn disable(&mut self, cap: u32) {
        self.line(&format!("glDisable({});", enum_name(cap, Kind::Any)));
        self.track_client_state(cap, false);
    }
    fn is_enabled(&mut self, cap: u32) -> bool {
        let name = enum_name(cap, Kind::Any);
        self.line(&format!(
            "fprintf(stderr, \"glIsEnabled({name}) = %d\\n\", glIsEnabled({name}));"
        ));
        false
    }

    fn lightf(&mut self, light: u32, pname: u32, param: f32) {
        let s = format!(
            "glLightf({}, {}, {});",
            enum_name(light, Kind::Any),
            enum_name(pname, Kind::Any),
            Self::float_literal(param)
        );
        self.line(&s);
    }
    fn lightfv(&mut self, light: u32, pname: u32, params: &[f32]) {
        let n = crate::arrays::light_param_count(pname);
        if params.len() < n {
            return self.refuse("glLightfv", "too few values", INVALID_VALUE);
        }
        let s = format!(
            "glLightfv({}, {}, {});",
            enum_name(light, Kind::Any),
            enum_name(pname, Kind::Any),
            Self::floats(&Self::used(params, n))
        );
        self.line(&s);
    }
    fn lighti(&mut self, light: u32, pname: u32, param: i32) {
        let s = format!(
            "glLighti({}, {}, {});",
            enum_name(light, Kind::Any),
            enum_name(pname, Kind::Any),
            int(param)
        );
        self.line(&s);
    }
    fn lightiv(&mut self, light: u32, pname: u32, params: &[i32]) {
        let n = crate::arrays::light_param_count(pname);
        if params.len() < n {
            return self.refuse("glLightiv", "too few values", INVALID_VALUE);
        }
        let s = format!(
            "glLightiv({}, {}, {});",
            enum_name(light, Kind::Any),
            enum_name(pname, Kind::Any),
            Self::ints(&Self::used(params, n), false)
        );
        self.line(&s);
    }

    fn light_modelf(&mut self, pname: u32, param: f32) {
        if pname == ILLUME_SPECULAR_MODEL {
            return self.specular_model(param as i64);
        }
        let s = format!(
            "glLightModelf({}, {});",
            enum_name(pname, Kind::Any),
            Self::float_literal(param)
        );
        self.line(&s);
    }
    fn light_modelfv(&mut self, pname: u32, params: &[f32]) {
        if pname == ILLUME_SPECULAR_MODEL {
            return self.specular_model(params.first().map_or(-1, |&v| v as i64));
        }
        let n = crate::arrays::light_model_param_count(pname);
        if params.len() < n {
            return self.refuse("glLightModelfv", "too few values", INVALID_VALUE);
        }
        let s = format!(
            "glLightModelfv({}, {});",
            enum_name(pname, Kind::Any),
            Self::floats(&Self::used(params, n))
        );
        self.line(&s);
    }
    fn light_modeli(&mut self, pname: u32, param: i32) {
        if pname == ILLUME_SPECULAR_MODEL {
            return self.specular_model(i64::from(param as u32));
        }
        let value = if pname == LIGHT_MODEL_COLOR_CONTROL {
            enum_name(param as u32, Kind::Any)
        } else {
            int(param)
        };
        let s = format!("glLightModeli({}, {value});", enum_name(pname, Kind::Any));
        self.line(&s);
    }
    fn light_modeliv(&mut self, pname: u32, params: &[i32]) {
        if pname == ILLUME_SPECULAR_MODEL {
            return self.specular_model(params.first().map_or(-1, |&v| i64::from(v as u32)));
        }
        let n = crate::arrays::light_model_param_count(pname);
        if params.len() < n {
            return self.refuse("glLightModeliv", "too few values", INVALID_VALUE);
        }
        let s = format!(
            "glLightModeliv({}, {});",
            enum_name(pname, Kind::Any),
            Self::ints(&Self::used(params, n), pname == LIGHT_MODEL_COLOR_CONTROL)
        );
        self.line(&s);
    }

    fn materialf(&mut self, face: u32, pname: u32, param: f32) {
        let s = format!(
            "glMaterialf({}, {}, {});",
            enum_name(face, Kind::Any),
            enum_name(pname, Kind::Any),
            Self::float_literal(param)
        );
        self.line(&s);
    }
    fn materialfv(&mut self, face: u32, pname: u32, params: &[f32]) {
        let n = crate::arrays::material_param_count(pname);
        if params.len() < n {
            return self.refuse("glMaterialfv", "too few values", INVALID_VALUE);
        }
        let s = format!(
            "glMaterialfv({}, {}, {});",
            enum_name(face, Kind::Any),
            enum_name(pname, Kind::Any),
            Self::floats(&Self::used(params, n))
        );
        self.line(&s);
    }
    fn materiali(&mut self, face: u32, pname: u32, param: i32) {
        let s = format!(
            "glMateriali({}, {}, {});",
            enum_name(face, Kind::Any),
            enum_name(pname, Kind::Any),
            int(param)
        );
        self.line(&s);
    }
    fn materialiv(&mut self, face: u32, pname: u32, params: &[i32]) {
        let n = crate::arrays::material_param_count(pname);
        if params.len() < n {
            return self.refuse("glMaterialiv", "too few values", INVALID_VALUE);
        }
        let s = format!(
            "glMaterialiv({}, {}, {});",
            enum_name(face, Kind::Any),
            enum_name(pname, Kind::Any),
            Self::ints(&Self::used(params, n), false)
        );
        self.line(&s);
    }
    fn color_material(&mut self, face: u32, mode: u32) {
        let s = format!(
            "glColorMaterial({}, {});",
            enum_name(face, Kind::Any),
            enum_name(mode, Kind::Any)
        );
        self.line(&s);
    }
    fn shade_model(&mut self, mode: u32) {
        if mode == ILLUME_PHONG {
            self.line(
                "glShadeModel(GL_SMOOTH); /* illume: ILLUME_PHONG (per-pixel lighting) has no GL 1.x equivalent: Gouraud instead */",
            );
        } else {
            self.line(&format!("glShadeModel({});", enum_name(mode, Kind::Any)));
        }
    }
    fn front_face(&mut self, mode: u32) {
        self.line(&format!("glFrontFace({});", enum_name(mode, Kind::Any)));
    }
    fn cull_face(&mut self, mode: u32) {
        self.line(&format!("glCullFace({});", enum_name(mode, Kind::Any)));
    }
    fn depth_func(&mut self, func: u32) {
        self.line(&format!("glDepthFunc({});", enum_name(func, Kind::Any)));
    }
    fn depth_mask(&mut self, flag: bool) {
        self.line(&format!("glDepthMask({});", boolean(flag)));
    }
    fn color_mask(&mut self, red: bool, green: bool, blue: bool, alpha: bool) {
        let s = format!(
            "glColorMask({}, {}, {}, {});",
            boolean(red),
            boolean(green),
            boolean(blue),
            boolean(alpha)
        );
        self.line(&s);
    }
    fn stencil_func(&mut self, func: u32, reference: i32, mask: u32) {
        let s = format!(
            "glStencilFunc({}, {}, {});",
            enum_name(func, Kind::Any),
            int(reference),
            uint(mask)
        );
        self.line(&s);
    }
    fn stencil_op(&mut self, sfail: u32, dpfail: u32, dppass: u32) {
        let s = format!(
            "glStencilOp({}, {}, {});",
            enum_name(sfail, Kind::Factor),
            enum_name(dpfail, Kind::Factor),
            enum_name(dppass, Kind::Factor)
        );
        self.line(&s);
    }
    fn stencil_mask(&mut self, mask: u32) {
        self.line(&format!("glStencilMask({});", uint(mask)));
    }
    fn blend_func(&mut self, sfactor: u32, dfactor: u32) {
        let s = format!(
            "glBlendFunc({}, {});",
            enum_name(sfactor, Kind::Factor),
            enum_name(dfactor, Kind::Factor)
        );
        self.line(&s);
    }
    fn scissor(&mut self, x: i32, y: i32, width: i32, height: i32) {
        let s = format!(
            "glScissor({}, {}, {}, {});",
            int(x),
            int(y),
            int(width),
            int(height)
        );
        self.line(&s);
    }
    fn clear_color(&mut self, red: f32, green: f32, blue: f32, alpha: f32) {
        let s = format!(
            "glClearColor({}, {}, {}, {});",
            Self::float_literal(red),
            Self::float_literal(green),
            Self::float_literal(blue),
            Self::float_literal(alpha)
        );
        self.line(&s);
    }
    fn clear_depth(&mut self, depth: f64) {
        self.line(&format!("glClearDepth({});", Self::double_literal(depth)));
    }
    fn clear_stencil(&mut self, s: i32) {
        self.line(&format!("glClearStencil({});", int(s)));
    }
    fn clear(&mut self, mask: u32) {
        self.line(&format!("glClear({});", clear_bits(mask)));
    }
    fn viewport(&mut self, x: i32, y: i32, width: i32, height: i32) {
        let s = format!(
            "glViewport({}, {}, {}, {});",
            int(x),
            int(y),
            int(width),
            int(height)
        );
        self.line(&s);
    }
    fn pixel_storei(&mut self, pname: u32, param: i32) {
        if !matches!(pname, PACK_ALIGNMENT | UNPACK_ALIGNMENT) {
            // The other pack parameters move where glReadPixels writes.
            return self.refuse(
                "glPixelStorei",
                "only the alignments are recorded",
                INVALID_ENUM,
            );
        }
        self.line(&format!(
            "glPixelStorei({}, {});",
            enum_name(pname, Kind::Any),
            int(param)
        ));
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
        self.record_read_pixels(x, y, width, height, format, type_, pixels);
    }
    fn finish(&mut self) {
        self.line("glFinish();");
    }
    fn flush(&mut self) {
        self.line("glFlush();");
    }
    fn get_error(&mut self) -> u32 {
        self.checks += 1;
        self.line(&format!("check_error(\"glGetError #{}\");", self.checks));
        std::mem::replace(&mut self.pending, NO_ERROR)
    }

    fn get_floatv(&mut self, pname: u32, params: &mut [f32]) {
        self.record_get_floatv(pname, params);
    }
    fn get_integerv(&mut self, pname: u32, params: &mut [i32]) {
        let count = get_count(pname);
        if count.is_some_and(|n| params.len() < n) {
            return self.refuse("glGetIntegerv", "too small an array", INVALID_VALUE);
        }
        let n = count.unwrap_or(params.len()).min(16);
        let args = format!("{}, v", enum_name(pname, Kind::Any));
        self.query("GLint", "glGetIntegerv", &args, n);
    }
    fn get_booleanv(&mut self, pname: u32, params: &mut [bool]) {
        let count = get_count(pname);
        if count.is_some_and(|n| params.len() < n) {
            return self.refuse("glGetBooleanv", "too small an array", INVALID_VALUE);
        }
        let n = count.unwrap_or(params.len()).min(16);
        let args = format!("{}, v", enum_name(pname, Kind::Any));
        self.query("GLboolean", "glGetBooleanv", &args, n);
    }
    fn get_lightfv(&mut self, light: u32, pname: u32, params: &mut [f32]) {
        let n = crate::arrays::light_param_count(pname);
        if params.len() < n {
            return self.refuse("glGetLightfv", "too small an array", INVALID_VALUE);
        }
        let args = format!(
            "{}, {}, v",
            enum_name(light, Kind::Any),
            enum_name(pname, Kind::Any)
        );
        self.query("GLfloat", "glGetLightfv", &args, n.max(1));
    }
    fn get_materialfv(&mut self, face: u32, pname: u32, params: &mut [f32]) {
        let n = crate::arrays::material_param_count(pname);
        if params.len() < n {
            return self.refuse("glGetMaterialfv", "too small an array", INVALID_VALUE);
        }
        let args = format!(
            "{}, {}, v",
            enum_name(face, Kind::Any),
            enum_name(pname, Kind::Any)
        );
        self.query("GLfloat", "glGetMaterialfv", &args, n.max(1));
    }

    fn matrix_mode(&mut self, mode: u32) {
        self.line(&format!("glMatrixMode({});", enum_name(mode, Kind::Any)));
        if !self.in_begin {
            match mode {
                MODELVIEW => self.mode = Some(0),
                PROJECTION => self.mode = Some(1),
                TEXTURE => self.mode = None,
                _ => {}
            }
        }
    }
    fn load_identity(&mut self) {
        self.line("glLoadIdentity();");
        if let Some(t) = self.top() {
            *t = Mat4::IDENTITY;
        }
    }
    fn load_matrixf(&mut self, m: &[f32]) {
        let Ok(a) = <&[f32; 16]>::try_from(m.get(..16).unwrap_or_default()) else {
            return self.refuse("glLoadMatrixf", "fewer than 16 values", INVALID_VALUE);
        };
        self.line(&format!("glLoadMatrixf({});", self.matrix_f(a)));
        if let Some(t) = self.top() {
            *t = Mat4::from_cols_array(a);
        }
    }
    fn load_matrixd(&mut self, m: &[f64]) {
        if m.len() < 16 {
            return self.refuse("glLoadMatrixd", "fewer than 16 values", INVALID_VALUE);
        }
        self.line(&format!("glLoadMatrixd({});", Self::doubles(&m[..16])));
        let a: [f32; 16] = std::array::from_fn(|i| m[i] as f32);
        if let Some(t) = self.top() {
            *t = Mat4::from_cols_array(&a);
        }
    }
    fn mult_matrixf(&mut self, m: &[f32]) {
        let Ok(a) = <&[f32; 16]>::try_from(m.get(..16).unwrap_or_default()) else {
            return self.refuse("glMultMatrixf", "fewer than 16 values", INVALID_VALUE);
        };
        self.line(&format!("glMultMatrixf({});", self.matrix_f(a)));
        self.mult(Mat4::from_cols_array(a));
    }
    fn mult_matrixd(&mut self, m: &[f64]) {
        if m.len() < 16 {
            return self.refuse("glMultMatrixd", "fewer than 16 values", INVALID_VALUE);
        }
        self.line(&format!("glMultMatrixd({});", Self::doubles(&m[..16])));
        let a: [f32; 16] = std::array::from_fn(|i| m[i] as f32);
        self.mult(Mat4::from_cols_array(&a));
    }
    fn push_matrix(&mut self) {
        self.line("glPushMatrix();");
        if let (false, Some(mode)) = (self.in_begin, self.mode) {
            let s = &mut self.stacks[mode];
            if s.len() < MAX_STACK_DEPTH {
                s.push(*s.last().expect("never empty"));
            }
        }
    }
    fn pop_matrix(&mut self) {
        self.line("glPopMatrix();");
        if let (false, Some(mode)) = (self.in_begin, self.mode) {
            let s = &mut self.stacks[mode];
            if s.len() > 1 {
                s.pop();
            }
        }
    }
    fn translatef(&mut self, x: f32, y: f32, z: f32) {
        let f = Self::float_literal;
        self.line(&format!("glTranslatef({}, {}, {});", f(x), f(y), f(z)));
        self.mult(Mat4::from_translation(Vec3::new(x, y, z)));
    }
    fn translated(&mut self, x: f64, y: f64, z: f64) {
        let d = Self::double_literal;
        self.line(&format!("glTranslated({}, {}, {});", d(x), d(y), d(z)));
        self.mult(Mat4::from_translation(Vec3::new(
            x as f32, y as f32, z as f32,
        )));
    }
    fn rotatef(&mut self, angle: f32, x: f32, y: f32, z: f32) {
        let f = Self::float_literal;
        self.line(&format!(
            "glRotatef({}, {}, {}, {});",
            f(angle),
            f(x),
            f(y),
            f(z)
        ));
        self.mult(matrix::rotate(angle, Vec3::new(x, y, z)));
    }
    fn rotated(&mut self, angle: f64, x: f64, y: f64, z: f64) {
        let d = Self::double_literal;
        self.line(&format!(
            "glRotated({}, {}, {}, {});",
            d(angle),
            d(x),
            d(y),
            d(z)
        ));
        let v = Vec3::new(x as f32, y as f32, z as f32);
        self.mult(matrix::rotate(angle as f32, v));
    }
    fn scalef(&mut self, x: f32, y: f32, z: f32) {
        let f = Self::float_literal;
        self.line(&format!("glScalef({}, {}, {});", f(x), f(y), f(z)));
        self.mult(Mat4::from_scale(Vec3::new(x, y, z)));
    }
    fn scaled(&mut self, x: f64, y: f64, z: f64) {
        let d = Self::double_literal;
        self.line(&format!("glScaled({}, {}, {});", d(x), d(y), d(z)));
        self.mult(Mat4::from_scale(Vec3::new(x as f32, y as f32, z as f32)));
    }
    fn frustum(&mut self, left: f64, right: f64, bottom: f64, top: f64, near: f64, far: f64) {
        let [l, r, b, t, n, f] = [left, right, bottom, top, near, far].map(|v| v as f32);
        if !(n <= 0.0 || f <= 0.0 || n == f || l == r || b == t) {
            self.mult(matrix::frustum(l, r, b, t, n, f));
        }
        let d = Self::double_literal;
        let v = [left, right, bottom, top, near, far].map(d);
        self.line(&format!("glFrustum({});", v.join(", ")));
    }
    fn ortho(&mut self, left: f64, right: f64, bottom: f64, top: f64, near: f64, far: f64) {
        let [l, r, b, t, n, f] = [left, right, bottom, top, near, far].map(|v| v as f32);
        if !(n == f || l == r || b == t) {
            self.mult(matrix::ortho(l, r, b, t, n, f));
        }
        let d = Self::double_literal;
        let v = [left, right, bottom, top, near, far].map(d);
        self.line(&format!("glOrtho({});", v.join(", ")));
    }
    fn begin(&mut self, mode: u32) {
        self.line(&format!("glBegin({});", enum_name(mode, Kind::Primitive)));
        if mode <= POLYGON {
            self.in_begin = true;
        }
    }
    fn end(&mut self) {
        self.in_begin = false;
        self.line("glEnd();");
    }
    fn vertex2f(&mut self, x: f32, y: f32) {
        let f = Self::float_literal;
        self.line(&format!("glVertex2f({}, {});", f(x), f(y)));
    }
    fn vertex3f(&mut self, x: f32, y: f32, z: f32) {
        let f = Self::float_literal;
        self.line(&format!("glVertex3f({}, {}, {});", f(x), f(y), f(z)));
    }
    fn vertex4f(&mut self, x: f32, y: f32, z: f32, w: f32) {
        let f = Self::float_literal;
        self.line(&format!(
            "glVertex4f({}, {}, {}, {});",
            f(x),
            f(y),
            f(z),
            f(w)
        ));
    }
    fn vertex3fv(&mut self, v: &[f32]) {
        if v.len() < 3 {
            return self.refuse("glVertex3fv", "fewer than 3 values", INVALID_VALUE);
        }
        self.line(&format!("glVertex3fv({});", Self::floats(&v[..3])));
    }
    fn normal3f(&mut self, x: f32, y: f32, z: f32) {
        let f = Self::float_literal;
        self.line(&format!("glNormal3f({}, {}, {});", f(x), f(y), f(z)));
    }
    fn normal3fv(&mut self, v: &[f32]) {
        if v.len() < 3 {
            return self.refuse("glNormal3fv", "fewer than 3 values", INVALID_VALUE);
        }
        self.line(&format!("glNormal3fv({});", Self::floats(&v[..3])));
    }
    fn color3f(&mut self, red: f32, green: f32, blue: f32) {
        let f = Self::float_literal;
        self.line(&format!(
            "glColor3f({}, {}, {});",
            f(red),
            f(green),
            f(blue)
        ));
    }
    fn color4f(&mut self, red: f32, green: f32, blue: f32, alpha: f32) {
        let f = Self::float_literal;
        let s = format!(
            "glColor4f({}, {}, {}, {});",
            f(red),
            f(green),
            f(blue),
            f(alpha)
        );
        self.line(&s);
    }
    fn color3ub(&mut self, red: u8, green: u8, blue: u8) {
        self.line(&format!("glColor3ub({red}, {green}, {blue});"));
    }
    fn color4ub(&mut self, red: u8, green: u8, blue: u8, alpha: u8) {
        self.line(&format!("glColor4ub({red}, {green}, {blue}, {alpha});"));
    }
    fn color4fv(&mut self, v: &[f32]) {
        if v.len() < 4 {
            return self.refuse("glColor4fv", "fewer than 4 values", INVALID_VALUE);
        }
        self.line(&format!("glColor4fv({});", Self::floats(&v[..4])));
    }

    fn enable_client_state(&mut self, array: u32) {
        if !matches!(array, VERTEX_ARRAY | NORMAL_ARRAY | COLOR_ARRAY) {
            // GL knows more arrays, but they would read memory the recorder never wrote.
            return self.refuse(
                "glEnableClientState",
                "only vertex, normal and colour arrays are recorded",
                INVALID_ENUM,
            );
        }
        self.line(&format!(
            "glEnableClientState({});",
            enum_name(array, Kind::Any)
        ));
        self.track_client_state(array, true);
    }
    fn disable_client_state(&mut self, array: u32) {
        self.line(&format!(
            "glDisableClientState({});",
            enum_name(array, Kind::Any)
        ));
        self.track_client_state(array, false);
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
        self.record_draw_arrays(mode, first, count);
    }
    fn draw_elements(&mut self, mode: u32, count: i32, type_: u32, indices: &[u32]) {
        self.record_draw_elements(mode, count, type_, indices);
    }

    fn record_error(&mut self, error: u32) {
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
        self.record_look_at(
            eye_x, eye_y, eye_z, center_x, center_y, center_z, up_x, up_y, up_z,
        );
    }
    fn glu_perspective(&mut self, fovy: f64, aspect: f64, near: f64, far: f64) {
        let v = [fovy, aspect, near, far].map(Self::double_literal);
        self.line(&format!("gluPerspective({});", v.join(", ")));
        if let Some(m) = glu::perspective_matrix(fovy, aspect, near, far) {
            let a: [f32; 16] = std::array::from_fn(|i| m[i] as f32);
            self.mult(Mat4::from_cols_array(&a));
        }
    }
    fn glu_ortho_2d(&mut self, left: f64, right: f64, bottom: f64, top: f64) {
        let v = [left, right, bottom, top].map(Self::double_literal);
        self.line(&format!("gluOrtho2D({});", v.join(", ")));
        let [l, r, b, t] = [left, right, bottom, top].map(|v| v as f32);
        if !(l == r || b == t) {
            self.mult(matrix::ortho(l, r, b, t, -1.0, 1.0));
        }
    }
    // The GLUT shapes, as the one call each (`Recorder::glut_shape`).
    fn glut_solid_teapot(&mut self, size: f64) {
        self.glut_shape("glutSolidTeapot", &[size], &[]);
    }
    fn glut_solid_sphere(&mut self, radius: f64, slices: i32, stacks: i32) {
        self.glut_shape("glutSolidSphere", &[radius], &[slices, stacks]);
    }
    fn glut_solid_torus(&mut self, inner_radius: f64, outer_radius: f64, sides: i32, rings: i32) {
        let radii = [inner_radius, outer_radius];
        self.glut_shape("glutSolidTorus", &radii, &[sides, rings]);
    }
    fn glut_solid_cube(&mut self, size: f64) {
        self.glut_shape("glutSolidCube", &[size], &[]);
    }
    fn glut_solid_cone(&mut self, base: f64, height: f64, slices: i32, stacks: i32) {
        self.glut_shape("glutSolidCone", &[base, height], &[slices, stacks]);
    }
    fn glut_solid_cylinder(&mut self, radius: f64, height: f64, slices: i32, stacks: i32) {
        self.glut_shape("glutSolidCylinder", &[radius, height], &[slices, stacks]);
    }
    fn glut_solid_tetrahedron(&mut self) {
        self.glut_shape("glutSolidTetrahedron", &[], &[]);
    }
    fn glut_solid_octahedron(&mut self) {
        self.glut_shape("glutSolidOctahedron", &[], &[]);
    }
    fn glut_solid_dodecahedron(&mut self) {
        self.glut_shape("glutSolidDodecahedron", &[], &[]);
    }
    fn glut_solid_icosahedron(&mut self) {
        self.glut_shape("glutSolidIcosahedron", &[], &[]);
    }
    fn glut_solid_rhombic_dodecahedron(&mut self) {
        self.glut_shape("glutSolidRhombicDodecahedron", &[], &[]);
    }
    fn glut_solid_sierpinski_sponge(&mut self, num_levels: i32, offset: [f64; 3], scale: f64) {
        self.glut_sponge("glutSolidSierpinskiSponge", num_levels, offset, scale);
    }
    fn glut_wire_teapot(&mut self, size: f64) {
        self.glut_shape("glutWireTeapot", &[size], &[]);
    }
    fn glut_wire_sphere(&mut self, radius: f64, slices: i32, stacks: i32) {
        self.glut_shape("glutWireSphere", &[radius], &[slices, stacks]);
    }
    fn glut_wire_torus(&mut self, inner_radius: f64, outer_radius: f64, sides: i32, rings: i32) {
        let radii = [inner_radius, outer_radius];
        self.glut_shape("glutWireTorus", &radii, &[sides, rings]);
    }
    fn glut_wire_cube(&mut self, size: f64) {
        self.glut_shape("glutWireCube", &[size], &[]);
    }
    fn glut_wire_cone(&mut self, base: f64, height: f64, slices: i32, stacks: i32) {
        self.glut_shape("glutWireCone", &[base, height], &[slices, stacks]);
    }
    fn glut_wire_cylinder(&mut self, radius: f64, height: f64, slices: i32, stacks: i32) {
        self.glut_shape("glutWireCylinder", &[radius, height], &[slices, stacks]);
    }
    fn glut_wire_tetrahedron(&mut self) {
        self.glut_shape("glutWireTetrahedron", &[], &[]);
    }
    fn glut_wire_octahedron(&mut self) {
        self.glut_shape("glutWireOctahedron", &[], &[]);
    }
    fn glut_wire_dodecahedron(&mut self) {
        self.glut_shape("glutWireDodecahedron", &[], &[]);
    }
    fn glut_wire_icosahedron(&mut self) {
        self.glut_shape("glutWireIcosahedron", &[], &[]);
    }
    fn glut_wire_rhombic_dodecahedron(&mut self) {
        self.glut_shape("glutWireRhombicDodecahedron", &[], &[]);
    }
    fn glut_wire_sierpinski_sponge(&mut self, num_levels: i32, offset: [f64; 3], scale: f64) {
        self.glut_sponge("glutWireSierpinskiSponge", num_levels, offset, scale);
    }
}

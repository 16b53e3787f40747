//! `impl Gl for Context`: every GL call's entry point. The short ones are here; the
//! others call the module of their idea (`lighting`, `matrices`, `capabilities`,
//! `vertices`, `framebuffer`, `query`, `shapes`).

use super::*;

impl Gl for Context {
    fn enable(&mut self, cap: u32) {
        self.set_cap(cap, true);
    }

    fn disable(&mut self, cap: u32) {
        self.set_cap(cap, false);
    }

    fn is_enabled(&mut self, cap: u32) -> bool {
        if !self.outside() {
            return false;
        }
        match self.cap(cap) {
            Some(on) => on,
            None => {
                self.error(INVALID_ENUM);
                false
            }
        }
    }

    fn lightf(&mut self, light: u32, pname: u32, param: f32) {
        self.lightfv(light, pname, &[param]);
        // Single-valued glLightf takes only the scalar parameters.
        if matches!(
            pname,
            AMBIENT | DIFFUSE | SPECULAR | POSITION | SPOT_DIRECTION
        ) {
            // lightfv recorded INVALID_VALUE for the short slice; GL says INVALID_ENUM.
            if self.error == INVALID_VALUE {
                self.error = INVALID_ENUM;
            }
        }
    }

    fn lightfv(&mut self, light: u32, pname: u32, params: &[f32]) {
        if !self.outside() {
            return;
        }
        if let Some(i) = self.light_index(light) {
            self.set_light(i, pname, params);
        }
    }

    fn lighti(&mut self, light: u32, pname: u32, param: i32) {
        self.lightf(light, pname, param as f32);
    }

    fn lightiv(&mut self, light: u32, pname: u32, params: &[i32]) {
        let f: Vals<f32> = match pname {
            AMBIENT | DIFFUSE | SPECULAR => params.iter().map(|&c| int_color(c)).collect(),
            _ => params.iter().map(|&c| c as f32).collect(),
        };
        self.lightfv(light, pname, f.as_slice());
    }

    fn light_modelf(&mut self, pname: u32, param: f32) {
        if pname == LIGHT_MODEL_AMBIENT {
            if self.outside() {
                self.error(INVALID_ENUM);
            }
            return;
        }
        self.light_modelfv(pname, &[param]);
    }

    fn light_modelfv(&mut self, pname: u32, params: &[f32]) {
        if !self.outside() {
            return;
        }
        if pname == ILLUME_SPECULAR_MODEL {
            match params.first().map(|&p| p as u32) {
                Some(ILLUME_HALF_VECTOR) => self.specular_model = SpecularModel::HalfVector,
                Some(ILLUME_REFLECTION) => self.specular_model = SpecularModel::Reflection,
                Some(_) => self.error(INVALID_ENUM),
                None => self.error(INVALID_VALUE),
            }
            return;
        }
        self.set_light_model(pname, params);
    }

    fn light_modeli(&mut self, pname: u32, param: i32) {
        if pname == LIGHT_MODEL_AMBIENT {
            if self.outside() {
                self.error(INVALID_ENUM);
            }
            return;
        }
        if matches!(pname, LIGHT_MODEL_COLOR_CONTROL | ILLUME_SPECULAR_MODEL) {
            // Enum values do not survive a round trip through f32 in general.
            if !self.outside() {
                return;
            }
            let v = param as u32;
            match (pname, v) {
                (LIGHT_MODEL_COLOR_CONTROL, SINGLE_COLOR) => self.model.separate_specular = false,
                (LIGHT_MODEL_COLOR_CONTROL, SEPARATE_SPECULAR_COLOR) => {
                    self.model.separate_specular = true
                }
                (ILLUME_SPECULAR_MODEL, ILLUME_HALF_VECTOR) => {
                    self.specular_model = SpecularModel::HalfVector
                }
                (ILLUME_SPECULAR_MODEL, ILLUME_REFLECTION) => {
                    self.specular_model = SpecularModel::Reflection
                }
                _ => self.error(INVALID_ENUM),
            }
            return;
        }
        self.light_modelfv(pname, &[param as f32]);
    }

    fn light_modeliv(&mut self, pname: u32, params: &[i32]) {
        match (pname, params) {
            (LIGHT_MODEL_AMBIENT, p) => {
                let f: Vals<f32> = p.iter().map(|&c| int_color(c)).collect();
                self.light_modelfv(pname, f.as_slice());
            }
            (_, [p, ..]) => self.light_modeli(pname, *p),
            (_, []) => {
                if self.outside() {
                    self.error(INVALID_VALUE);
                }
            }
        }
    }

    fn materialf(&mut self, face: u32, pname: u32, param: f32) {
        if pname != SHININESS {
            if self.faces(face).is_some() {
                self.error(INVALID_ENUM);
            }
            return;
        }
        self.materialfv(face, pname, &[param]);
    }

    fn materialfv(&mut self, face: u32, pname: u32, params: &[f32]) {
        self.set_material_param(face, pname, params);
    }

    fn materiali(&mut self, face: u32, pname: u32, param: i32) {
        self.materialf(face, pname, param as f32);
    }

    fn materialiv(&mut self, face: u32, pname: u32, params: &[i32]) {
        let f: Vals<f32> = match pname {
            SHININESS => params.iter().map(|&c| c as f32).collect(),
            _ => params.iter().map(|&c| int_color(c)).collect(),
        };
        self.materialfv(face, pname, f.as_slice());
    }

    fn color_material(&mut self, face: u32, mode: u32) {
        if !self.outside() {
            return;
        }
        if !matches!(face, FRONT | BACK | FRONT_AND_BACK)
            || Self::color_material_kind(mode).is_none()
        {
            self.error(INVALID_ENUM);
            return;
        }
        self.color_material_face = face;
        self.color_material_mode = mode;
        if self.caps.color_material {
            self.update_color_material();
        }
    }

    fn shade_model(&mut self, mode: u32) {
        if !self.outside() {
            return;
        }
        self.shading = match mode {
            FLAT => Shading::Flat,
            SMOOTH => Shading::Smooth,
            ILLUME_PHONG => Shading::Phong,
            _ => return self.error(INVALID_ENUM),
        };
    }

    fn front_face(&mut self, mode: u32) {
        if !self.outside() {
            return;
        }
        match mode {
            CCW => self.front_ccw = true,
            CW => self.front_ccw = false,
            _ => self.error(INVALID_ENUM),
        }
    }

    fn cull_face(&mut self, mode: u32) {
        if !self.outside() {
            return;
        }
        match mode {
            FRONT | BACK | FRONT_AND_BACK => self.cull_mode = mode,
            _ => self.error(INVALID_ENUM),
        }
    }

    fn depth_func(&mut self, func: u32) {
        if !self.outside() {
            return;
        }
        match depth_func(func) {
            Some(_) => self.depth_func = func,
            None => self.error(INVALID_ENUM),
        }
    }

    fn depth_mask(&mut self, flag: bool) {
        if self.outside() {
            self.depth_mask = flag;
        }
    }

    fn color_mask(&mut self, red: bool, green: bool, blue: bool, alpha: bool) {
        if self.outside() {
            self.color_mask = [red, green, blue, alpha];
        }
    }

    fn stencil_func(&mut self, func: u32, reference: i32, mask: u32) {
        if !self.outside() {
            return;
        }
        if stencil_func(func).is_none() {
            self.error(INVALID_ENUM);
            return;
        }
        self.stencil.func = func;
        self.stencil.reference = reference.clamp(0, 255);
        self.stencil.value_mask = mask;
    }

    fn stencil_op(&mut self, sfail: u32, dpfail: u32, dppass: u32) {
        if !self.outside() {
            return;
        }
        if [sfail, dpfail, dppass]
            .iter()
            .any(|&o| stencil_op(o).is_none())
        {
            self.error(INVALID_ENUM);
            return;
        }
        self.stencil.fail = sfail;
        self.stencil.depth_fail = dpfail;
        self.stencil.depth_pass = dppass;
    }

    fn stencil_mask(&mut self, mask: u32) {
        if self.outside() {
            self.stencil.write_mask = mask;
        }
    }

    fn blend_func(&mut self, sfactor: u32, dfactor: u32) {
        if !self.outside() {
            return;
        }
        // GL 1.4+: every factor is valid on both sides.
        if blend_factor(sfactor).is_none() || blend_factor(dfactor).is_none() {
            self.error(INVALID_ENUM);
            return;
        }
        self.blend_src = sfactor;
        self.blend_dst = dfactor;
    }

    fn scissor(&mut self, x: i32, y: i32, width: i32, height: i32) {
        if !self.outside() {
            return;
        }
        if width < 0 || height < 0 {
            self.error(INVALID_VALUE);
            return;
        }
        self.scissor_box = [x, y, width, height];
    }

    fn clear_color(&mut self, red: f32, green: f32, blue: f32, alpha: f32) {
        if self.outside() {
            self.clear_color = clamp4(Vec4::new(red, green, blue, alpha));
        }
    }

    fn clear_depth(&mut self, depth: f64) {
        if self.outside() {
            self.clear_depth = if depth > 0.0 { depth.min(1.0) } else { 0.0 };
        }
    }

    fn clear_stencil(&mut self, s: i32) {
        if self.outside() {
            self.clear_stencil = s;
        }
    }

    fn clear(&mut self, mask: u32) {
        self.clear_buffers(mask);
    }

    fn viewport(&mut self, x: i32, y: i32, width: i32, height: i32) {
        if !self.outside() {
            return;
        }
        if width < 0 || height < 0 {
            self.error(INVALID_VALUE);
            return;
        }
        self.viewport = [x, y, width.min(MAX_VIEWPORT), height.min(MAX_VIEWPORT)];
    }

    fn pixel_storei(&mut self, pname: u32, param: i32) {
        self.set_pixel_store(pname, param);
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
        self.read_pixels_into(x, y, width, height, format, type_, pixels);
    }

    fn finish(&mut self) {
        if self.outside() {
            self.resolve_clear();
        }
    }

    fn flush(&mut self) {
        if self.outside() {
            self.resolve_clear();
        }
    }

    fn get_error(&mut self) -> u32 {
        if !self.outside() {
            return NO_ERROR;
        }
        std::mem::replace(&mut self.error, NO_ERROR)
    }

    fn get_floatv(&mut self, pname: u32, params: &mut [f32]) {
        self.get_floats(pname, params);
    }

    fn get_integerv(&mut self, pname: u32, params: &mut [i32]) {
        self.get_integers(pname, params);
    }

    fn get_booleanv(&mut self, pname: u32, params: &mut [bool]) {
        self.get_booleans(pname, params);
    }

    fn get_lightfv(&mut self, light: u32, pname: u32, params: &mut [f32]) {
        self.get_light(light, pname, params);
    }

    fn get_materialfv(&mut self, face: u32, pname: u32, params: &mut [f32]) {
        self.get_material(face, pname, params);
    }

    fn matrix_mode(&mut self, mode: u32) {
        if !self.outside() {
            return;
        }
        self.matrix_mode = match mode {
            MODELVIEW => MatrixMode::Modelview,
            PROJECTION => MatrixMode::Projection,
            _ => return self.error(INVALID_ENUM),
        };
    }

    fn load_identity(&mut self) {
        if self.outside() {
            *self.top() = Mat4::IDENTITY;
        }
    }

    fn load_matrixf(&mut self, m: &[f32]) {
        if !self.outside() {
            return;
        }
        match <&[f32; 16]>::try_from(m.get(..16).unwrap_or_default()) {
            Ok(a) => *self.top() = Mat4::from_cols_array(a),
            Err(_) => self.error(INVALID_VALUE),
        }
    }

    fn load_matrixd(&mut self, m: &[f64]) {
        let (f, n) = matrix_f32(m);
        self.load_matrixf(&f[..n]);
    }

    fn mult_matrixf(&mut self, m: &[f32]) {
        match <&[f32; 16]>::try_from(m.get(..16).unwrap_or_default()) {
            Ok(a) => self.mult(Mat4::from_cols_array(a)),
            Err(_) => {
                if self.outside() {
                    self.error(INVALID_VALUE);
                }
            }
        }
    }

    fn mult_matrixd(&mut self, m: &[f64]) {
        let (f, n) = matrix_f32(m);
        self.mult_matrixf(&f[..n]);
    }

    fn push_matrix(&mut self) {
        if !self.outside() {
            return;
        }
        let s = self.stack();
        if s.len() >= MAX_STACK_DEPTH {
            self.error(STACK_OVERFLOW);
            return;
        }
        let top = *s.last().expect("never empty");
        s.push(top);
    }

    fn pop_matrix(&mut self) {
        if !self.outside() {
            return;
        }
        let s = self.stack();
        if s.len() <= 1 {
            self.error(STACK_UNDERFLOW);
            return;
        }
        s.pop();
    }

    fn translatef(&mut self, x: f32, y: f32, z: f32) {
        self.mult(Mat4::from_translation(Vec3::new(x, y, z)));
    }

    fn rotatef(&mut self, angle: f32, x: f32, y: f32, z: f32) {
        self.mult(matrix::rotate(angle, Vec3::new(x, y, z)));
    }

    fn scalef(&mut self, x: f32, y: f32, z: f32) {
        self.mult(Mat4::from_scale(Vec3::new(x, y, z)));
    }

    fn frustum(&mut self, left: f64, right: f64, bottom: f64, top: f64, near: f64, far: f64) {
        if !self.outside() {
            return;
        }
        let [l, r, b, t, n, f] = [left, right, bottom, top, near, far].map(|v| v as f32);
        if n <= 0.0 || f <= 0.0 || n == f || l == r || b == t {
            self.error(INVALID_VALUE);
            return;
        }
        self.mult(matrix::frustum(l, r, b, t, n, f));
    }

    fn ortho(&mut self, left: f64, right: f64, bottom: f64, top: f64, near: f64, far: f64) {
        if !self.outside() {
            return;
        }
        let [l, r, b, t, n, f] = [left, right, bottom, top, near, far].map(|v| v as f32);
        if n == f || l == r || b == t {
            self.error(INVALID_VALUE);
            return;
        }
        self.mult(matrix::ortho(l, r, b, t, n, f));
    }

    fn begin(&mut self, mode: u32) {
        self.begin_primitive(mode);
    }

    fn end(&mut self) {
        self.end_primitive();
    }

    fn vertex4f(&mut self, x: f32, y: f32, z: f32, w: f32) {
        self.add_vertex(x, y, z, w);
    }

    fn normal3f(&mut self, x: f32, y: f32, z: f32) {
        self.normal = Vec3::new(x, y, z);
    }

    fn color4f(&mut self, red: f32, green: f32, blue: f32, alpha: f32) {
        self.color = Vec4::new(red, green, blue, alpha);
        if self.begin.is_some() {
            self.colour_per_vertex = true;
        }
        if self.caps.color_material {
            self.update_color_material();
        }
    }

    fn enable_client_state(&mut self, array: u32) {
        self.client_state(array, true);
    }

    fn disable_client_state(&mut self, array: u32) {
        self.client_state(array, false);
    }

    fn vertex_pointer(&mut self, size: i32, type_: u32, stride: i32, pointer: &[f32]) {
        self.set_array(VERTEX_ARRAY, size, type_, stride, pointer, &[2, 3, 4]);
    }

    fn normal_pointer(&mut self, type_: u32, stride: i32, pointer: &[f32]) {
        self.set_array(NORMAL_ARRAY, 3, type_, stride, pointer, &[3]);
    }

    fn color_pointer(&mut self, size: i32, type_: u32, stride: i32, pointer: &[f32]) {
        self.set_array(COLOR_ARRAY, size, type_, stride, pointer, &[3, 4]);
    }

    fn draw_arrays(&mut self, mode: u32, first: i32, count: i32) {
        self.draw_range(mode, first, count);
    }

    fn draw_elements(&mut self, mode: u32, count: i32, type_: u32, indices: &[u32]) {
        self.draw_indexed(mode, count, type_, indices);
    }

    fn record_error(&mut self, error: u32) {
        self.error(error);
    }

    fn illume_draw_mesh(&mut self, mesh: &Mesh, normals: bool, color: Option<[f32; 4]>) {
        self.draw_borrowed_mesh(mesh, normals, false, color);
    }

    fn illume_draw_mesh_face_normals(&mut self, mesh: &Mesh, color: Option<[f32; 4]>) {
        self.draw_borrowed_mesh(mesh, true, true, color);
    }

    // The GLUT shapes: the provided methods' meshes and wires, kept between draws
    // (freeglut draws nothing for negative counts: `Shape`'s constructors give `None`).

    fn glut_solid_teapot(&mut self, size: f64) {
        self.glut_solid(Shape::teapot(size));
    }
    fn glut_solid_sphere(&mut self, radius: f64, slices: i32, stacks: i32) {
        if let Some(shape) = Shape::sphere(radius, slices, stacks) {
            self.glut_solid(shape);
        }
    }
    fn glut_solid_torus(&mut self, inner_radius: f64, outer_radius: f64, sides: i32, rings: i32) {
        if let Some(shape) = Shape::torus(inner_radius, outer_radius, sides, rings) {
            self.glut_solid(shape);
        }
    }
    fn glut_solid_cube(&mut self, size: f64) {
        self.glut_solid(Shape::cube(size));
    }
    fn glut_solid_cone(&mut self, base: f64, height: f64, slices: i32, stacks: i32) {
        if let Some(shape) = Shape::cone(base, height, slices, stacks) {
            self.glut_solid(shape);
        }
    }
    fn glut_solid_cylinder(&mut self, radius: f64, height: f64, slices: i32, stacks: i32) {
        if let Some(shape) = Shape::cylinder(radius, height, slices, stacks) {
            self.glut_solid(shape);
        }
    }
    fn glut_solid_tetrahedron(&mut self) {
        self.glut_solid(Shape::Tetrahedron);
    }
    fn glut_solid_octahedron(&mut self) {
        self.glut_solid(Shape::Octahedron);
    }
    fn glut_solid_dodecahedron(&mut self) {
        self.glut_solid(Shape::Dodecahedron);
    }
    fn glut_solid_icosahedron(&mut self) {
        self.glut_solid(Shape::Icosahedron);
    }
    fn glut_solid_rhombic_dodecahedron(&mut self) {
        self.glut_solid(Shape::RhombicDodecahedron);
    }
    fn glut_solid_sierpinski_sponge(&mut self, num_levels: i32, offset: [f64; 3], scale: f64) {
        self.glut_solid(Shape::sierpinski_sponge(num_levels, offset, scale));
    }

    fn glut_wire_teapot(&mut self, size: f64) {
        self.glut_wire(Shape::teapot(size));
    }
    fn glut_wire_sphere(&mut self, radius: f64, slices: i32, stacks: i32) {
        if let Some(shape) = Shape::sphere(radius, slices, stacks) {
            self.glut_wire(shape);
        }
    }
    fn glut_wire_torus(&mut self, inner_radius: f64, outer_radius: f64, sides: i32, rings: i32) {
        if let Some(shape) = Shape::torus(inner_radius, outer_radius, sides, rings) {
            self.glut_wire(shape);
        }
    }
    fn glut_wire_cube(&mut self, size: f64) {
        self.glut_wire(Shape::cube(size));
    }
    fn glut_wire_cone(&mut self, base: f64, height: f64, slices: i32, stacks: i32) {
        if let Some(shape) = Shape::cone(base, height, slices, stacks) {
            self.glut_wire(shape);
        }
    }
    fn glut_wire_cylinder(&mut self, radius: f64, height: f64, slices: i32, stacks: i32) {
        if let Some(shape) = Shape::cylinder(radius, height, slices, stacks) {
            self.glut_wire(shape);
        }
    }
    fn glut_wire_tetrahedron(&mut self) {
        self.glut_wire(Shape::Tetrahedron);
    }
    fn glut_wire_octahedron(&mut self) {
        self.glut_wire(Shape::Octahedron);
    }
    fn glut_wire_dodecahedron(&mut self) {
        self.glut_wire(Shape::Dodecahedron);
    }
    fn glut_wire_icosahedron(&mut self) {
        self.glut_wire(Shape::Icosahedron);
    }
    fn glut_wire_rhombic_dodecahedron(&mut self) {
        self.glut_wire(Shape::RhombicDodecahedron);
    }
    fn glut_wire_sierpinski_sponge(&mut self, num_levels: i32, offset: [f64; 3], scale: f64) {
        self.glut_wire(Shape::sierpinski_sponge(num_levels, offset, scale));
    }
}

//! Queries as C that prints GL's answers: `glGet*`, `glReadPixels`.

use super::*;

impl Recorder {
    /// A query's answer printed on stderr: `helper(label, v, n)` after `call` into `v`.
    pub(super) fn query(&mut self, c_type: &str, call: &str, args: &str, n: usize) {
        let helper = if c_type == "GLfloat" {
            self.uses_floats = true;
            "show_floats"
        } else {
            self.uses_ints = true;
            "show_ints"
        };
        let label = format!("{call}({})", args.replace(", v", ""));
        self.line("{");
        self.line(&format!("    {c_type} v[16] = {{0}};"));
        self.line(&format!("    {call}({args});"));
        if c_type == "GLboolean" {
            self.line("    GLint iv[16];");
            self.line("    for (int i = 0; i < 16; i++) iv[i] = v[i];");
            self.line(&format!("    {helper}(\"{label}\", iv, {n});"));
        } else {
            self.line(&format!("    {helper}(\"{label}\", v, {n});"));
        }
        self.line("}");
    }

    /// `glGetFloatv`: the tracked matrices answered here, every query printed by the C program.
    pub(super) fn record_get_floatv(&mut self, pname: u32, params: &mut [f32]) {
        let count = get_count(pname);
        if count.is_some_and(|n| params.len() < n) {
            return self.refuse("glGetFloatv", "too small an array", INVALID_VALUE);
        }
        let which = match pname {
            MODELVIEW_MATRIX => Some((0, "modelview")),
            PROJECTION_MATRIX => Some((1, "projection")),
            _ => None,
        };
        if let (Some((stack, prefix)), false) = (which, self.in_begin) {
            // The tracked matrix for the Rust side; GL's own answer in a C variable.
            let m = self.stacks[stack]
                .last()
                .expect("never empty")
                .to_cols_array();
            params[..16].copy_from_slice(&m);
            let name = format!("{prefix}_{}", self.read_back.len() + 1);
            let pname = enum_name(pname, Kind::Any);
            self.uses_floats = true;
            self.line(&format!("GLfloat {name}[16];"));
            self.line(&format!("glGetFloatv({pname}, {name});"));
            self.line(&format!(
                "show_floats(\"glGetFloatv({pname})\", {name}, 16);"
            ));
            self.read_back.push((m.map(f32::to_bits), name));
            return;
        }
        let n = count.unwrap_or(params.len()).min(16);
        let args = format!("{}, v", enum_name(pname, Kind::Any));
        self.query("GLfloat", "glGetFloatv", &args, n);
    }

    /// `glReadPixels` into a buffer of the C program (the slice is left as it is).
    #[allow(clippy::too_many_arguments)] // GL's arguments, as the call takes them
    pub(super) fn record_read_pixels(
        &mut self,
        x: i32,
        y: i32,
        width: i32,
        height: i32,
        format: u32,
        type_: u32,
        pixels: &mut [u8],
    ) {
        if width < 0 || height < 0 {
            return self.refuse("glReadPixels", "a negative size", INVALID_VALUE);
        }
        let components = match (format, type_) {
            (RGBA, UNSIGNED_BYTE) => 4,
            (RGB, UNSIGNED_BYTE) => 3,
            _ => return self.refuse("glReadPixels", "RGB or RGBA bytes only", INVALID_ENUM),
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
            return self.refuse("glReadPixels", "the buffer is too small", INVALID_VALUE);
        }
        self.line("{");
        self.line(&format!("    static GLubyte pixels[{}];", needed.max(1)));
        self.line(&format!(
            "    glReadPixels({}, {}, {width}, {height}, {}, GL_UNSIGNED_BYTE, pixels);",
            int(x),
            int(y),
            enum_name(format, Kind::Any)
        ));
        self.line("}");
    }
}

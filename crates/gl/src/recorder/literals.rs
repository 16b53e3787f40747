//! Values as C literals that read back to the same bits, client data as `static const`
//! arrays, and the GLUT shape calls.

use super::*;

impl Recorder {
    /// `v` as a C `GLfloat` literal that reads back to the same bits (`0.1f`, `1e-7f`,
    /// `-0.0f`); NaN and infinities as math.h's `NAN`, `-NAN`, `INFINITY`, `-INFINITY`
    /// (a NaN's payload is not kept).
    #[must_use]
    pub fn float_literal(v: f32) -> String {
        if v.is_nan() {
            if v.is_sign_negative() { "-NAN" } else { "NAN" }.to_string()
        } else if v.is_infinite() {
            if v < 0.0 { "-INFINITY" } else { "INFINITY" }.to_string()
        } else {
            format!("{v:?}f")
        }
    }

    /// `v` as a C `GLdouble` literal that reads back to the same bits (`0.1`, `1e300`),
    /// NaN and infinities as in [`Recorder::float_literal`].
    #[must_use]
    pub fn double_literal(v: f64) -> String {
        if v.is_nan() {
            if v.is_sign_negative() { "-NAN" } else { "NAN" }.to_string()
        } else if v.is_infinite() {
            if v < 0.0 { "-INFINITY" } else { "INFINITY" }.to_string()
        } else {
            format!("{v:?}")
        }
    }

    /// `(const GLfloat[]){...}` of `v`.
    pub(super) fn floats(v: &[f32]) -> String {
        let items: Vec<String> = v.iter().map(|&x| Self::float_literal(x)).collect();
        format!("(const GLfloat[]){{{}}}", items.join(", "))
    }

    /// `(const GLdouble[]){...}` of `v`.
    pub(super) fn doubles(v: &[f64]) -> String {
        let items: Vec<String> = v.iter().map(|&x| Self::double_literal(x)).collect();
        format!("(const GLdouble[]){{{}}}", items.join(", "))
    }

    /// `(const GLint[]){...}` of `v`, an enum-valued parameter by name when `as_enum`.
    pub(super) fn ints(v: &[i32], as_enum: bool) -> String {
        let items: Vec<String> = v
            .iter()
            .map(|&x| {
                if as_enum {
                    enum_name(x as u32, Kind::Any)
                } else {
                    int(x)
                }
            })
            .collect();
        format!("(const GLint[]){{{}}}", items.join(", "))
    }

    /// The first `n` values of `v`, or all of them when `n` is 0 (an unknown pname: GL
    /// answers `GL_INVALID_ENUM` and reads nothing), at least one (C has no empty array).
    pub(super) fn used<T: Copy + Default>(v: &[T], n: usize) -> Vec<T> {
        let mut out: Vec<T> = if n == 0 { v.to_vec() } else { v[..n].to_vec() };
        if out.is_empty() {
            out.push(T::default());
        }
        out
    }

    /// The name of a static array holding `items` (written once per distinct content).
    pub(super) fn static_array(
        &mut self,
        c_type: &'static str,
        bits: Vec<u32>,
        items: Vec<String>,
    ) -> String {
        if let Some(name) = self.written.get(&(c_type, bits.clone())) {
            return name.clone();
        }
        let prefix = if c_type == "GLuint" {
            "indices"
        } else {
            "array"
        };
        let name = format!("{prefix}_{}", self.written.len());
        let _ = writeln!(
            self.statics,
            "static const {c_type} {name}[{}] = {{",
            items.len().max(1)
        );
        let per_line = if c_type == "GLuint" { 12 } else { 6 };
        if items.is_empty() {
            self.statics.push_str("    0,\n");
        }
        for chunk in items.chunks(per_line) {
            let _ = writeln!(self.statics, "    {},", chunk.join(", "));
        }
        self.statics.push_str("};\n");
        self.written.insert((c_type, bits), name.clone());
        name
    }
}

impl Recorder {
    /// The line of a GLUT shape call `name(doubles..., counts...)`; a negative count
    /// (freeglut draws nothing) becomes a comment saying so.
    pub(super) fn glut_shape(&mut self, name: &str, doubles: &[f64], counts: &[i32]) {
        if counts.iter().any(|&n| n < 0) {
            return self.line(&format!(
                "/* {name} with a negative count: nothing to draw */"
            ));
        }
        let args: Vec<String> = doubles
            .iter()
            .map(|&v| Self::double_literal(v))
            .chain(counts.iter().map(i32::to_string))
            .collect();
        self.line(&format!("{name}({});", args.join(", ")));
    }

    /// The line of `glut{Solid,Wire}SierpinskiSponge(num_levels, offset, scale)`, the
    /// offset as a compound literal.
    pub(super) fn glut_sponge(
        &mut self,
        name: &str,
        num_levels: i32,
        offset: [f64; 3],
        scale: f64,
    ) {
        let [x, y, z] = offset.map(Self::double_literal);
        let s = format!(
            "{name}({num_levels}, (GLdouble[3]){{{x}, {y}, {z}}}, {});",
            Self::double_literal(scale)
        );
        self.line(&s);
    }
}

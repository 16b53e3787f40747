//! Client arrays: the pointers written as `static const` arrays, which elements are
//! readable, and the draws of `glDrawArrays`/`glDrawElements` with the primitives that
//! reach past an array dropped.

use super::*;

impl Recorder {
    /// `gl*Pointer` for array `which` after the checks that keep GL inside the data.
    pub(super) fn set_pointer(
        &mut self,
        which: usize,
        size: i32,
        type_: u32,
        stride: i32,
        pointer: &[f32],
    ) {
        let call = match which {
            VERTEX => "glVertexPointer",
            NORMAL => "glNormalPointer",
            _ => "glColorPointer",
        };
        let sizes: &[i32] = match which {
            VERTEX => &[2, 3, 4],
            NORMAL => &[3],
            _ => &[3, 4],
        };
        if self.in_begin {
            return self.refuse(call, "between glBegin and glEnd", INVALID_OPERATION);
        }
        if stride < 0 {
            return self.refuse(call, "a negative stride", INVALID_VALUE);
        }
        if type_ != FLOAT {
            return self.refuse(call, "the data is GLfloat", INVALID_ENUM);
        }
        if !sizes.contains(&size) || stride % 4 != 0 {
            return self.refuse(call, "size or stride", INVALID_VALUE);
        }
        let step = if stride == 0 {
            size as usize
        } else {
            stride as usize / 4
        };
        self.client[which].1 = crate::arrays::element_count(pointer.len(), size as usize, step);
        let items = pointer.iter().map(|&x| Self::float_literal(x)).collect();
        let bits = pointer.iter().map(|x| x.to_bits()).collect();
        let name = self.static_array("GLfloat", bits, items);
        let s = if which == NORMAL {
            format!("{call}(GL_FLOAT, {stride}, {name});")
        } else {
            format!("{call}({size}, GL_FLOAT, {stride}, {name});")
        };
        self.line(&s);
    }

    /// Tracks `glEnableClientState`/`glDisableClientState` (also through `glEnable`).
    pub(super) fn track_client_state(&mut self, array: u32, on: bool) {
        let which = match array {
            VERTEX_ARRAY => VERTEX,
            NORMAL_ARRAY => NORMAL,
            COLOR_ARRAY => COLOR,
            _ => return,
        };
        if !self.in_begin {
            self.client[which].0 = on;
        }
    }

    /// Elements every enabled array holds (`usize::MAX` when none is enabled).
    pub(super) fn readable(&self) -> usize {
        self.client
            .iter()
            .filter(|(on, _)| *on)
            .map(|(_, n)| *n)
            .min()
            .unwrap_or(usize::MAX)
    }

    /// `glDrawElements` of `indices` (all readable) from a static index array.
    pub(super) fn draw_indices(&mut self, mode: u32, indices: &[u32]) {
        if indices.is_empty() {
            return;
        }
        let items = indices.iter().map(|i| format!("{i}u")).collect();
        let name = self.static_array("GLuint", indices.to_vec(), items);
        let s = format!(
            "glDrawElements({}, {}, GL_UNSIGNED_INT, {name});",
            enum_name(mode, Kind::Primitive),
            indices.len()
        );
        self.line(&s);
    }

    /// `glDrawArrays`: as itself, or as `glDrawElements` of the primitives that stay inside the arrays.
    pub(super) fn record_draw_arrays(&mut self, mode: u32, first: i32, count: i32) {
        if self.in_begin {
            return self.refuse(
                "glDrawArrays",
                "between glBegin and glEnd",
                INVALID_OPERATION,
            );
        }
        if first < 0 || count < 0 {
            return self.refuse("glDrawArrays", "a negative first or count", INVALID_VALUE);
        }
        if mode > POLYGON {
            return self.refuse("glDrawArrays", "not a primitive", INVALID_ENUM);
        }
        let end = first as usize + count as usize;
        if end <= self.readable() {
            let s = format!(
                "glDrawArrays({}, {first}, {count});",
                enum_name(mode, Kind::Primitive)
            );
            return self.line(&s);
        }
        let indices: Vec<u32> = (first as u32..end as u32).collect();
        for (mode, indices) in crate::arrays::primitives_within(mode, &indices, self.readable()) {
            self.draw_indices(mode, &indices);
        }
    }

    /// `glDrawElements`: its indices as a `static const` array, primitives past an array's end dropped.
    pub(super) fn record_draw_elements(
        &mut self,
        mode: u32,
        count: i32,
        type_: u32,
        indices: &[u32],
    ) {
        if self.in_begin {
            return self.refuse(
                "glDrawElements",
                "between glBegin and glEnd",
                INVALID_OPERATION,
            );
        }
        if count < 0 {
            return self.refuse("glDrawElements", "a negative count", INVALID_VALUE);
        }
        if mode > POLYGON || type_ != UNSIGNED_INT {
            return self.refuse(
                "glDrawElements",
                "not a primitive, or not GL_UNSIGNED_INT",
                INVALID_ENUM,
            );
        }
        let Some(indices) = indices.get(..count as usize) else {
            return self.refuse("glDrawElements", "fewer indices than count", INVALID_VALUE);
        };
        for (mode, indices) in crate::arrays::primitives_within(mode, indices, self.readable()) {
            self.draw_indices(mode, &indices);
        }
    }
}

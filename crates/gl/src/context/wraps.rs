//! Where Mesa's vbo module cuts an immediate-mode primitive: a `glMaterial` between
//! `glBegin` and `glEnd` that adds an attribute to the vertex format ends the draw there
//! and continues the primitive from copied vertices (`vbo_exec_fixup_vertex`,
//! `vbo_exec_wrap_upgrade_vertex`, `vbo_exec_wrap_buffers` in src/mesa/vbo/vbo_exec_api.c,
//! `vbo_copy_vertices` in vbo_exec.c). Every mode but `GL_LINE_LOOP` continues exactly
//! (a strip of odd length keeps its last vertex for the next part, so orientations and
//! triangles stay GL's, and the copied vertices keep their own materials); a line loop
//! does not, and [`line_loop_segments`] gives the segments Mesa draws.

use super::*;

/// The bit of a material attribute in Mesa's vertex format (`VBO_ATTRIB_MAT_*`'s order:
/// ambient, diffuse, specular, emission, shininess; front then back).
fn attribute_bit(property: usize, face: usize) -> u16 {
    1 << (2 * property + face)
}

impl Context {
    /// Records the cuts a `glMaterial` between begin and end makes in Mesa's draw: one for
    /// each material attribute (`face` 0 front, 1 back; `property` in
    /// [`attribute_bit`]'s order) not yet in this primitive's vertex format. Mesa's
    /// format also keeps what earlier primitives added until the next flush; illume
    /// assumes each `glBegin` starts with none (the programs' primitives are separated by
    /// calls that flush, as matrix and state calls do).
    pub(super) fn material_attribute(&mut self, face: usize, property: usize) {
        if self.begin.is_none() {
            return;
        }
        let bit = attribute_bit(property, face);
        if self.format_materials & bit == 0 {
            self.format_materials |= bit;
            self.wraps.push(self.batch_elements.len() as u32);
        }
    }
}

/// The part of a cut line loop Mesa has in its buffer: `kept_len` vertices of `kept`
/// carried over from the part before, then the vertices `from..`.
struct Part {
    kept: [u32; 2],
    kept_len: usize,
    from: u32,
    /// Mesa's `begin` marker: the loop's first part (it closes itself at `glEnd`).
    first: bool,
}

impl Part {
    fn vertex(&self, i: usize) -> u32 {
        if i < self.kept_len {
            self.kept[i]
        } else {
            self.from + (i - self.kept_len) as u32
        }
    }

    /// The part's segments as a strip of its vertices `1..len` (`0..len` if first),
    /// into `out`.
    fn strip(&self, len: usize, out: &mut Vec<u32>) {
        for i in usize::from(!self.first)..len.saturating_sub(1) {
            out.extend([self.vertex(i), self.vertex(i + 1)]);
        }
    }
}

/// The segments, as pairs into `out` (cleared first), that Mesa (22.3) draws for a
/// `GL_LINE_LOOP` of `n` vertices cut before each vertex index of `wraps` (ascending; an
/// index repeats for each attribute one call adds). Mesa's rule (`vbo_exec_wrap_buffers`,
/// `vbo_copy_vertices`, `vbo_exec_End`), confirmed on random loops (illume-mesa's
/// tests/mesa_quirks.rs): at a cut, the part in the buffer (`len` vertices) is drawn as
/// a line strip, from its vertex 0 if it is the loop's first part, else from its vertex 1
/// (vertex 0 there is the loop's, kept for the end); then it keeps, for the next part,
/// its vertex 0 and its last vertex if first (`len >= 2`), else its vertex 0 and the
/// vertex *before* its last (`len >= 3`; vertex 0 alone for `len == 2`, nothing for
/// `len == 1`), as Mesa copies from one vertex before the shortened part; the next part
/// is first only if this one was and kept all its vertices. GL continues from the last
/// vertex, so after a later part the loop's segment into the next part starts a vertex
/// early and one segment is lost (or drawn twice). At `glEnd` a first part closes as a
/// loop, a later one as a strip from its vertex 1 back to its vertex 0.
pub(super) fn line_loop_segments(n: u32, wraps: &[u32], out: &mut Vec<u32>) {
    out.clear();
    let mut part = Part {
        kept: [0; 2],
        kept_len: 0,
        from: 0,
        first: true,
    };
    for &at in wraps {
        let to = at.clamp(part.from, n);
        let len = part.kept_len + (to - part.from) as usize;
        if len == 0 {
            continue;
        }
        part.strip(len, out);
        let v = |i| part.vertex(i);
        let (kept, kept_len) = match (part.first, len) {
            (true, 1) | (false, 2) => ([v(0), 0], 1),
            (true, _) => ([v(0), v(len - 1)], 2),
            (false, 1) => ([0, 0], 0),
            (false, _) => ([v(0), v(len - 2)], 2),
        };
        part = Part {
            kept,
            kept_len,
            from: to,
            first: part.first && kept_len == len,
        };
    }
    let len = part.kept_len + (n - part.from) as usize;
    if len >= 2 {
        part.strip(len, out);
        out.extend([part.vertex(len - 1), part.vertex(0)]);
    }
}

//! Immediate mode and client arrays: `glBegin`/`glVertex`/`glEnd`, the client arrays
//! (`glVertexPointer`, `glEnableClientState`), `glDrawArrays` and `glDrawElements`,
//! and how Mesa assembles their primitives into triangles ([`QuadSplit`]).

use super::*;

/// One client array as `glXxxPointer` set it: a copy of the data, the components per
/// element and the stride in floats.
#[derive(Clone, Debug, Default)]
pub(super) struct Array {
    pub(super) enabled: bool,
    pub(super) data: Vec<f32>,
    pub(super) size: usize,
    pub(super) stride: usize,
}

impl Array {
    /// Element `i`'s first `size` floats, or `None` past the end of the data.
    pub(super) fn get(&self, i: usize) -> Option<&[f32]> {
        let start = i.checked_mul(self.stride)?;
        self.data.get(start..start.checked_add(self.size)?)
    }
}

/// A vertex as the vertex stage receives it: object-space position, the current normal
/// and colour, and the index of its material pair in the draw's material table.
#[derive(Clone, Copy, Debug)]
pub(super) struct Vtx {
    pub(super) position: Vec4,
    pub(super) normal: Vec3,
    pub(super) color: Vec4,
    pub(super) material: u32,
}

impl Vtx {
    /// Whether `self` and `other` have the same bits in every field (so `-0.0` and `0.0`
    /// differ, and a NaN equals itself).
    #[inline(always)]
    fn same_bits(&self, other: &Vtx) -> bool {
        let b4 = |v: Vec4| v.to_array().map(f32::to_bits);
        let b3 = |v: Vec3| v.to_array().map(f32::to_bits);
        b4(self.position) == b4(other.position)
            && b3(self.normal) == b3(other.normal)
            && b4(self.color) == b4(other.color)
            && self.material == other.material
    }
}

/// The slots of [`Recent`]: 16 KB of indices, a power of two.
const RECENT: usize = 4096;

/// The vertices of the `glBegin` in progress (or of a `glDrawArrays`) each stored once: a
/// table of the distinct vertices seen most recently, by a hash of their position and
/// their normal's `x`.
///
/// A mesh drawn in immediate mode (or as a triangle soup in client arrays) names each of
/// its vertices once per triangle that uses it (six times in a sphere's grid), and the
/// vertex stage and the set-up would light, transform and read each copy. Equal vertices
/// (the same bits: position, normal, colour and material) give the same lit and
/// transformed vertex, so the primitive is drawn the same from one copy and an index per
/// `glVertex` call or array element. The table only says
/// where to look: a vertex is shared when the one its slot names has the same bits,
/// else it is stored anew (a slot overwritten by another vertex, or left from an
/// earlier primitive, costs a copy, never a wrong vertex).
///
/// The table is allocated at its first use, so that a default one (the work memory a
/// draw takes out of its context and puts back) costs nothing.
#[derive(Default)]
pub(super) struct Recent {
    /// [`RECENT`] slots once used, each `u32::MAX` or an index some vertex was stored at.
    slots: Vec<u32>,
    /// Tests turn sharing off, to draw each `glVertex` call's own copy.
    #[cfg(test)]
    pub(super) off: bool,
}

impl Recent {
    /// The index in `verts` of a vertex with `v`'s bits: the one `v`'s slot names if it
    /// has them, else `v` pushed onto `verts` (and named by the slot).
    #[inline(always)]
    pub(super) fn index(&mut self, verts: &mut Vec<Vtx>, v: Vtx) -> u32 {
        #[cfg(test)]
        if self.off {
            verts.push(v);
            return verts.len() as u32 - 1;
        }
        // A multiplicative hash of the bits of `x, y, z` and the normal's `x` (the top
        // bits of each product depend on all the bits of its word), its top bits the slot.
        let (p, n) = (v.position, v.normal);
        let h = |x: f32, k: u64| u64::from(x.to_bits()).wrapping_mul(k);
        let h = h(p.x, 0x9e37_79b9_7f4a_7c15)
            ^ h(p.y, 0xc2b2_ae3d_27d4_eb4f)
            ^ h(p.z, 0x1656_67b1_9e37_79f9)
            ^ h(n.x, 0xd6e8_feb8_6659_fd93);
        let slot = (h >> (64 - RECENT.trailing_zeros())) as usize;
        if self.slots.is_empty() {
            self.slots = vec![u32::MAX; RECENT];
        }
        let i = self.slots[slot];
        if verts.get(i as usize).is_some_and(|w| w.same_bits(&v)) {
            return i;
        }
        let i = verts.len() as u32;
        self.slots[slot] = i;
        verts.push(v);
        i
    }
}

/// The memory the draw calls work in, kept by the context between draws so that drawing
/// the same frame again allocates nothing (every buffer is cleared and refilled, never
/// dropped).
#[derive(Default)]
pub(super) struct Work {
    /// The element indices of `glDrawArrays` (`first..first + count`), and the segments of
    /// a line loop Mesa cut ([`wraps::line_loop_segments`]).
    pub(super) elements: Vec<u32>,
    /// The indices of a mesh drawn through the client arrays.
    pub(super) mesh_indices: Vec<u32>,
    /// The face-normal copy of a mesh drawn through the client arrays.
    pub(super) face_mesh: illume_mesh::Mesh,
    /// What [`Context::gather`] picks from the client arrays.
    pub(super) gathered: Gathered,
    /// The triangles, segments and vertex-stage outputs of one draw.
    pub(super) draw: DrawWork,
}

/// The vertices, indices and material pairs of a client-array draw ([`Context::gather`]).
#[derive(Default)]
pub(super) struct Gathered {
    pub(super) verts: Vec<Vtx>,
    pub(super) indices: Vec<u32>,
    pub(super) materials: Vec<[Material; 2]>,
    /// The materials are the current one with each vertex's colour tracked under
    /// COLOR_MATERIAL (a colour array, lit): they differ by the tracked colour only.
    pub(super) tracked_colors: bool,
    /// Where a shared gather ([`Context::gather`]'s `share`) looks for an equal vertex.
    pub(super) recent: Recent,
    /// The index in `verts` of each element of a shared gather.
    pub(super) remap: Vec<u32>,
}

impl Context {
    /// The vertices `indices` pick from the enabled client arrays, with their materials.
    ///
    /// Elements up to the largest index are gathered once each (vertices are shared
    /// between the primitives that index them); an index past the vertex array's end
    /// points at one extra NaN vertex, so the raster drops the primitives using it.
    ///
    /// With `share`, elements with the same bits are also stored once, as immediate
    /// mode's vertices are ([`Recent`]): for `glDrawArrays`, whose arrays name a
    /// vertex once per primitive using it (a triangle soup), not for `glDrawElements`,
    /// whose indices already share them.
    pub(super) fn gather(&self, indices: &[u32], share: bool, out: &mut Gathered) {
        let a = &self.vertex_array;
        let elements = if a.data.len() < a.size {
            0
        } else {
            (a.data.len() - a.size) / a.stride.max(1) + 1
        };
        let n = indices
            .iter()
            .map(|&i| i as usize + 1)
            .max()
            .unwrap_or(0)
            .min(elements);
        let per_vertex_material =
            self.caps.color_material && self.caps.lighting && self.color_array.enabled;
        let Gathered {
            verts,
            indices: gathered,
            materials,
            tracked_colors,
            recent,
            remap,
        } = out;
        remap.clear();
        // `self.material` is already the current colour's tracked material, and every
        // material pushed below is `tracked(self.material, color)`.
        *tracked_colors = per_vertex_material;
        verts.clear();
        materials.clear();
        materials.push(self.material);
        let mut last_color = None;
        for i in 0..n {
            let position = match self.vertex_array.get(i) {
                Some(p) => match *p {
                    [x, y] => Vec4::new(x, y, 0.0, 1.0),
                    [x, y, z] => Vec4::new(x, y, z, 1.0),
                    [x, y, z, w, ..] => Vec4::new(x, y, z, w),
                    _ => Vec4::NAN,
                },
                // Past the end of the array: NaN, so that the raster drops every
                // primitive using it.
                None => Vec4::NAN,
            };
            // An element past the end of an enabled array makes the vertex NaN, so that
            // the raster drops every primitive using it.
            let mut missing = false;
            let normal = if self.normal_array.enabled {
                match self.normal_array.get(i) {
                    Some(n) => Vec3::new(n[0], n[1], n[2]),
                    None => {
                        missing = true;
                        self.normal
                    }
                }
            } else {
                self.normal
            };
            let color = if self.color_array.enabled {
                match self.color_array.get(i) {
                    Some(&[r, g, b]) => Vec4::new(r, g, b, 1.0),
                    Some(&[r, g, b, a, ..]) => Vec4::new(r, g, b, a),
                    _ => {
                        missing = true;
                        self.color
                    }
                }
            } else {
                self.color
            };
            // One material per run of equal colours, so a uniform colour array keeps
            // the draw on the one-material path.
            let material = if per_vertex_material {
                if last_color != Some(color) {
                    materials.push(self.tracked(self.material, color));
                    last_color = Some(color);
                }
                (materials.len() - 1) as u32
            } else {
                0
            };
            let position = if missing { Vec4::NAN } else { position };
            let v = Vtx {
                position,
                normal,
                color,
                material,
            };
            if share {
                remap.push(recent.index(verts, v));
            } else {
                verts.push(v);
            }
        }
        let past_end = n as u32;
        // The NaN vertex's index.
        let nan = verts.len() as u32;
        if indices.iter().any(|&i| i >= past_end) {
            verts.push(Vtx {
                position: Vec4::NAN,
                normal: self.normal,
                color: self.color,
                material: 0,
            });
        }
        gathered.clear();
        if share {
            let at = |i: u32| remap.get(i as usize).copied().unwrap_or(nan);
            gathered.extend(indices.iter().map(|&i| at(i)));
        } else {
            gathered.extend(indices.iter().map(|&i| i.min(past_end)));
        }
    }

    /// Validates a client array pointer: FLOAT, a stride that is a non-negative multiple
    /// of 4 bytes, a size in `sizes`.
    pub(super) fn set_array(
        &mut self,
        which: u32,
        size: i32,
        type_: u32,
        stride: i32,
        data: &[f32],
        sizes: &[i32],
    ) {
        if !self.outside() {
            return;
        }
        if type_ != FLOAT {
            self.error(INVALID_ENUM);
            return;
        }
        if !sizes.contains(&size) || stride < 0 || stride % 4 != 0 {
            self.error(INVALID_VALUE);
            return;
        }
        let size = size as usize;
        let stride = if stride == 0 {
            size
        } else {
            stride as usize / 4
        };
        let a = match which {
            VERTEX_ARRAY => &mut self.vertex_array,
            NORMAL_ARRAY => &mut self.normal_array,
            _ => &mut self.color_array,
        };
        a.data.clear();
        a.data.extend_from_slice(data);
        a.size = size;
        a.stride = stride;
    }

    /// `glBegin(mode)`.
    pub(super) fn begin_primitive(&mut self, mode: u32) {
        if !self.outside() {
            return;
        }
        if !is_primitive(mode) {
            self.error(INVALID_ENUM);
            return;
        }
        self.begin = Some(mode);
        self.colour_per_vertex = false;
        self.batch.clear();
        self.batch_elements.clear();
        self.materials.clear();
        self.materials.push(self.material);
        self.format_materials = 0;
        self.wraps.clear();
    }

    /// `glEnd()`: the vertices since `glBegin` drawn as `mode`.
    pub(super) fn end_primitive(&mut self) {
        let Some(mode) = self.begin.take() else {
            self.error(INVALID_OPERATION);
            return;
        };
        let verts = std::mem::take(&mut self.batch);
        let elements = std::mem::take(&mut self.batch_elements);
        let materials = std::mem::take(&mut self.materials);
        let mut work = std::mem::take(&mut self.work);
        // A line loop Mesa cut at a `glMaterial` is drawn as the segments Mesa draws.
        let (mode, indices) = if mode == LINE_LOOP && !self.wraps.is_empty() {
            let segments = &mut work.elements;
            wraps::line_loop_segments(elements.len() as u32, &self.wraps, segments);
            // The segments' ends count `glVertex` calls: each call's vertex.
            for e in segments.iter_mut() {
                *e = elements[*e as usize];
            }
            (LINES, &work.elements)
        } else {
            (mode, &elements)
        };
        self.draw(mode, &verts, indices, &materials, false, &mut work.draw);
        self.work = work;
        self.batch = verts;
        self.batch_elements = elements;
        self.materials = materials;
    }

    /// `glVertex4f`: a vertex with the current normal, colour and material (ignored outside begin/end, as Mesa).
    #[inline]
    pub(super) fn add_vertex(&mut self, x: f32, y: f32, z: f32, w: f32) {
        if self.begin.is_none() {
            // Outside begin/end a vertex is undefined in GL; Mesa ignores it.
            return;
        }
        let material = (self.materials.len() - 1) as u32;
        let v = Vtx {
            position: Vec4::new(x, y, z, w),
            normal: self.normal,
            color: self.color,
            material,
        };
        let i = self.recent.index(&mut self.batch, v);
        self.batch_elements.push(i);
    }

    /// `glDrawArrays(mode, first, count)`.
    pub(super) fn draw_range(&mut self, mode: u32, first: i32, count: i32) {
        if !self.outside() {
            return;
        }
        if !is_primitive(mode) {
            return self.error(INVALID_ENUM);
        }
        if first < 0 || count < 0 {
            return self.error(INVALID_VALUE);
        }
        if !self.vertex_array.enabled || count == 0 {
            return;
        }
        let mut work = std::mem::take(&mut self.work);
        let mut elements = std::mem::take(&mut work.elements);
        elements.clear();
        elements.extend(first as u32..first as u32 + count as u32);
        self.draw_elements_of(mode, &elements, false, &mut work);
        work.elements = elements;
        self.work = work;
    }

    /// `glDrawElements(mode, count, GL_UNSIGNED_INT, indices)`.
    pub(super) fn draw_indexed(&mut self, mode: u32, count: i32, type_: u32, indices: &[u32]) {
        if !self.outside() {
            return;
        }
        if !is_primitive(mode) {
            return self.error(INVALID_ENUM);
        }
        if type_ != UNSIGNED_INT {
            return self.error(INVALID_ENUM);
        }
        if count < 0 || count as usize > indices.len() {
            return self.error(INVALID_VALUE);
        }
        if !self.vertex_array.enabled || count == 0 {
            return;
        }
        let mut work = std::mem::take(&mut self.work);
        self.draw_elements_of(mode, &indices[..count as usize], true, &mut work);
        self.work = work;
    }

    /// The elements every enabled client array holds (so that a draw may read them).
    fn readable(&self) -> usize {
        [&self.vertex_array, &self.normal_array, &self.color_array]
            .into_iter()
            .filter(|a| a.enabled)
            .map(|a| crate::arrays::element_count(a.data.len(), a.size, a.stride))
            .min()
            .unwrap_or(usize::MAX)
    }

    /// Draws the elements `indices` of the enabled arrays as `mode` (`indexed` for
    /// `glDrawElements`). When an index reaches past an enabled array's end, the
    /// primitives using it are skipped whole, as [`crate::Gl::draw_elements`] documents
    /// and the Mesa backend draws ([`crate::arrays::primitives_within`]: a quad or a
    /// polygon whole, a strip's or fan's own triangles, a loop's segments); the others are
    /// drawn as `glDrawElements` of them, as there.
    fn draw_elements_of(&mut self, mode: u32, indices: &[u32], indexed: bool, work: &mut Work) {
        self.colour_per_vertex = self.color_array.enabled;
        let n = self.readable();
        if indices.iter().any(|&i| i as usize >= n) {
            for (mode, kept) in crate::arrays::primitives_within(mode, indices, n) {
                if kept.is_empty() {
                    continue;
                }
                self.gather(&kept, false, &mut work.gathered);
                let g = &work.gathered;
                work.draw.tracked_colors = g.tracked_colors;
                self.draw(
                    mode,
                    &g.verts,
                    &g.indices,
                    &g.materials,
                    true,
                    &mut work.draw,
                );
            }
            return;
        }
        self.gather(indices, !indexed, &mut work.gathered);
        let g = &work.gathered;
        work.draw.tracked_colors = g.tracked_colors;
        self.draw(
            mode,
            &g.verts,
            &g.indices,
            &g.materials,
            indexed,
            &mut work.draw,
        );
    }

    /// `glEnableClientState`/`glDisableClientState`.
    pub(super) fn client_state(&mut self, array: u32, on: bool) {
        if !self.outside() {
            return;
        }
        match array {
            VERTEX_ARRAY => self.vertex_array.enabled = on,
            NORMAL_ARRAY => self.normal_array.enabled = on,
            COLOR_ARRAY => self.color_array.enabled = on,
            _ => self.error(INVALID_ENUM),
        }
    }
}

/// How quads and quad strips become triangles: Mesa's three paths differ (in the
/// diagonal, or in the order of the two triangles, which shows where they overlap).
/// Measured on llvmpipe with quads of four colours (the two diagonals differ in 732 of
/// 1024 pixels), twisted quad strips (the two orders differ in 21 of 1024), and the
/// depth buffers of folded primitives by every path (illume-mesa's `depth_vs_mesa`:
/// which triangle is drawn last, and each triangle's vertex order, show in the depths).
#[derive(Clone, Copy, PartialEq, Eq)]
pub(super) enum QuadSplit {
    /// `glDrawElements` of quads: `(0, 1, 3), (1, 2, 3)`; of quad strips (the draw needing no
    /// clipping, as [`QuadSplit::Setup`]): `(i, i+1, i+3), (i+2, i, i+3)`.
    Indexed,
    /// Mesa's draw pipeline, taken by every draw with a vertex outside the view volume
    /// (and by flat-shaded quads whose colour varies from vertex to vertex): quads
    /// `(0, 1, 3), (1, 2, 3)`, quad strips `(i+2, i, i+3), (i, i+1, i+3)`.
    Pipeline,
    /// llvmpipe's own setup, for draws needing no clipping: immediate-mode and
    /// `glDrawArrays` quads `(0, 1, 2), (0, 2, 3)` when smooth, or flat with one colour
    /// for all vertices (unlit, no `glColor` between begin and end nor colour array);
    /// quad strips of any draw, flat or smooth, `(i, i+1, i+3), (i+2, i, i+3)`.
    Setup,
}

/// The triangles of a primitive over `idx`, each with its provoking vertex last, as
/// Mesa's draw module decomposes them (for last-vertex provoking):
/// strips alternate `(i, i+1, i+2)` and `(i+1, i, i+2)`; fans `(0, i+1, i+2)`; quads and
/// quad strips as `split` says;
/// polygons `(i+1, i+2, 0)` (GL's provoking vertex of a polygon is its first).
/// Incomplete primitives at the end are ignored; points and lines give none. Into
/// `out`, cleared first.
pub(super) fn triangles(mode: u32, idx: &[u32], split: QuadSplit, out: &mut Vec<[u32; 3]>) {
    let n = idx.len();
    let t = |a: usize, b: usize, c: usize| [idx[a], idx[b], idx[c]];
    out.clear();
    match mode {
        TRIANGLES => out.extend((0..n / 3).map(|i| t(3 * i, 3 * i + 1, 3 * i + 2))),
        TRIANGLE_STRIP => out.extend((0..n.saturating_sub(2)).map(|i| {
            if i % 2 == 0 {
                t(i, i + 1, i + 2)
            } else {
                t(i + 1, i, i + 2)
            }
        })),
        TRIANGLE_FAN => out.extend((0..n.saturating_sub(2)).map(|i| t(0, i + 1, i + 2))),
        QUADS => {
            for q in 0..n / 4 {
                let b = 4 * q;
                if split != QuadSplit::Setup {
                    out.push(t(b, b + 1, b + 3));
                    out.push(t(b + 1, b + 2, b + 3));
                } else {
                    out.push(t(b, b + 1, b + 2));
                    out.push(t(b, b + 2, b + 3));
                }
            }
        }
        QUAD_STRIP => {
            let mut i = 0;
            while i + 3 < n {
                if split != QuadSplit::Pipeline {
                    out.push(t(i, i + 1, i + 3));
                    out.push(t(i + 2, i, i + 3));
                } else {
                    out.push(t(i + 2, i, i + 3));
                    out.push(t(i, i + 1, i + 3));
                }
                i += 2;
            }
        }
        POLYGON => out.extend((0..n.saturating_sub(2)).map(|i| t(i + 1, i + 2, 0))),
        _ => {}
    }
}

pub(super) fn is_primitive(mode: u32) -> bool {
    mode <= POLYGON
}

#[cfg(test)]
mod tests;

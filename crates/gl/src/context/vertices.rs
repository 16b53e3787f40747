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

/// The memory the draw calls work in, kept by the context between draws so that drawing
/// the same frame again allocates nothing (every buffer is cleared and refilled, never
/// dropped).
#[derive(Default)]
pub(super) struct Work {
    /// The element indices of `glEnd` (`0..n`) and `glDrawArrays` (`first..first + count`).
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
}

impl Context {
    /// The vertices `indices` pick from the enabled client arrays, with their materials.
    ///
    /// Elements up to the largest index are gathered once each (vertices are shared
    /// between the primitives that index them); an index past the vertex array's end
    /// points at one extra NaN vertex, so the raster drops the primitives using it.
    pub(super) fn gather(&self, indices: &[u32], out: &mut Gathered) {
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
        } = out;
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
            verts.push(Vtx {
                position,
                normal,
                color,
                material,
            });
        }
        let past_end = n as u32;
        if indices.iter().any(|&i| i >= past_end) {
            verts.push(Vtx {
                position: Vec4::NAN,
                normal: self.normal,
                color: self.color,
                material: 0,
            });
        }
        gathered.clear();
        gathered.extend(indices.iter().map(|&i| i.min(past_end)));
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
        let materials = std::mem::take(&mut self.materials);
        let mut work = std::mem::take(&mut self.work);
        work.elements.clear();
        // A line loop Mesa cut at a `glMaterial` is drawn as the segments Mesa draws.
        let mode = if mode == LINE_LOOP && !self.wraps.is_empty() {
            wraps::line_loop_segments(verts.len() as u32, &self.wraps, &mut work.elements);
            LINES
        } else {
            work.elements.extend(0..verts.len() as u32);
            mode
        };
        self.draw(
            mode,
            &verts,
            &work.elements,
            &materials,
            false,
            &mut work.draw,
        );
        self.work = work;
        self.batch = verts;
        self.materials = materials;
    }

    /// `glVertex4f`: a vertex with the current normal, colour and material (ignored outside begin/end, as Mesa).
    pub(super) fn add_vertex(&mut self, x: f32, y: f32, z: f32, w: f32) {
        if self.begin.is_none() {
            // Outside begin/end a vertex is undefined in GL; Mesa ignores it.
            return;
        }
        let material = (self.materials.len() - 1) as u32;
        self.batch.push(Vtx {
            position: Vec4::new(x, y, z, w),
            normal: self.normal,
            color: self.color,
            material,
        });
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
                self.gather(&kept, &mut work.gathered);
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
        self.gather(indices, &mut work.gathered);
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

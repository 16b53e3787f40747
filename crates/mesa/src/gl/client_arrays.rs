//! Client arrays: the caller's slices copied (Mesa keeps pointers into them), which
//! elements Mesa can read, and draws with the primitives past an array's end skipped.

use super::*;

/// A client array as `gl*Pointer` set it, copied.
#[derive(Default)]
pub(super) struct ClientArray {
    /// The caller's values, copied; Mesa holds a pointer into this until the next
    /// `gl*Pointer` of the same array (the `Vec` is only replaced then).
    pub(super) data: Vec<f32>,
    /// How many whole elements Mesa can read from `data`.
    pub(super) elements: usize,
    /// Whether the array is enabled (`glEnableClientState`).
    pub(super) enabled: bool,
}

/// The client arrays other than vertex, normal and colour, which Mesa would read from
/// memory this backend does not own (index, texture coordinate, edge flag, fog
/// coordinate, secondary colour).
pub(super) const FOREIGN_ARRAYS: [u32; 5] = [0x8077, 0x8078, 0x8079, 0x8457, 0x845E];

impl MesaGl {
    /// Sets client array `which` from `pointer` after GL's checks (in Mesa's order).
    pub(super) fn set_pointer(
        &mut self,
        which: usize,
        size: i32,
        type_: u32,
        stride: i32,
        pointer: &[f32],
    ) {
        if self.refuse_in_begin() {
            return;
        }
        let sizes: &[i32] = match which {
            VERTEX => &[2, 3, 4],
            NORMAL => &[3],
            _ => &[3, 4],
        };
        if stride < 0 {
            return self.record_error(INVALID_VALUE);
        }
        if type_ != FLOAT {
            // Mesa accepts other types, but the data is `f32`.
            return self.record_error(INVALID_ENUM);
        }
        if !sizes.contains(&size) || stride % 4 != 0 {
            return self.record_error(INVALID_VALUE);
        }
        let size = size as usize;
        let step = if stride == 0 {
            size
        } else {
            stride as usize / 4
        };
        let array = &mut self.arrays[which];
        array.data = pointer.to_vec();
        array.elements = arrays::element_count(pointer.len(), size, step);
        let ptr = array.data.as_ptr().cast::<c_void>();
        let f = self.f();
        // SAFETY: `ptr` points into `self.arrays[which].data`, which stays alive and
        // unchanged until the next call of this function for the same array (which
        // passes Mesa the new pointer) or until `self` drops (after the context). Draws
        // read only elements below `elements` (checked by `draw`).
        unsafe {
            match which {
                VERTEX => (f.glVertexPointer)(size as i32, FLOAT, stride, ptr),
                NORMAL => (f.glNormalPointer)(FLOAT, stride, ptr),
                _ => (f.glColorPointer)(size as i32, FLOAT, stride, ptr),
            }
        }
    }

    /// How many elements every enabled array holds (`usize::MAX` when none is enabled).
    pub(super) fn readable(&self) -> usize {
        self.arrays
            .iter()
            .filter(|a| a.enabled)
            .map(|a| a.elements)
            .min()
            .unwrap_or(usize::MAX)
    }

    /// Tracks `glEnableClientState`/`glDisableClientState` of `array`.
    pub(super) fn track_client_state(&mut self, array: u32, on: bool) {
        let which = match array {
            VERTEX_ARRAY => VERTEX,
            NORMAL_ARRAY => NORMAL,
            COLOR_ARRAY => COLOR,
            _ => return,
        };
        self.arrays[which].enabled = on;
    }

    /// Draws `indices` (all below [`Self::readable`]) as `mode`, through the phong
    /// program when it applies.
    pub(super) fn draw_indices(&mut self, mode: u32, indices: &[u32]) {
        if indices.is_empty() {
            return;
        }
        let Ok(count) = i32::try_from(indices.len()) else {
            return;
        };
        self.phong_begin();
        let f = self.f();
        // SAFETY: `indices` holds `count` u32s, each below every enabled array's
        // element count, so Mesa reads only the arrays' copies.
        unsafe { (f.glDrawElements)(mode, count, UNSIGNED_INT, indices.as_ptr().cast()) };
        self.phong_end();
    }

    /// Draws the primitives of `mode` over `indices` whose elements are all below
    /// `n`, skipping the others (GL's vertex order within each kept primitive).
    pub(super) fn draw_filtered(&mut self, mode: u32, indices: &[u32], n: usize) {
        for (mode, indices) in arrays::primitives_within(mode, indices, n) {
            self.draw_indices(mode, &indices);
        }
    }
}

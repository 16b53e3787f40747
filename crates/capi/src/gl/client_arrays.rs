//! Client arrays through the C ABI: the program's pointers kept, their elements read
//! (every GL number type) and handed to the context as packed floats just before a draw,
//! and the indices of `glDrawElements`.

use super::*;

/// Bytes per component of GL's type, or `None` for a type that is not a number type.
pub(super) fn type_size(type_: u32) -> Option<usize> {
    Some(match type_ {
        BYTE | UNSIGNED_BYTE => 1,
        SHORT | UNSIGNED_SHORT => 2,
        INT | UNSIGNED_INT | FLOAT => 4,
        DOUBLE => 8,
        _ => return None,
    })
}

/// Component `k` of element `i` of `a` as a float; integer types normalised when
/// `normalized` (normals and colours), converted directly otherwise (vertices).
pub(super) fn component(a: &ClientArray, i: usize, k: usize, normalized: bool) -> f32 {
    let size = type_size(a.type_).unwrap_or(4);
    let step = if a.stride == 0 {
        a.size as usize * size
    } else {
        a.stride as usize
    };
    // SAFETY: GL's contract for client arrays: the pointer set by gl*Pointer points to
    // every element the draw call reads (`i` is one of the draw's elements, `k < size`);
    // reads are unaligned-safe.
    unsafe {
        let p = a.pointer.add(i * step + k * size);
        match a.type_ {
            BYTE => {
                let c = p.cast::<i8>().read_unaligned();
                if normalized {
                    byte_to_float(c)
                } else {
                    f32::from(c)
                }
            }
            UNSIGNED_BYTE => {
                let c = p.read_unaligned();
                if normalized {
                    ubyte_to_float(c)
                } else {
                    f32::from(c)
                }
            }
            SHORT => {
                let c = p.cast::<i16>().read_unaligned();
                if normalized {
                    short_to_float(c)
                } else {
                    f32::from(c)
                }
            }
            UNSIGNED_SHORT => {
                let c = p.cast::<u16>().read_unaligned();
                if normalized {
                    ushort_to_float(c)
                } else {
                    f32::from(c)
                }
            }
            INT => {
                let c = p.cast::<i32>().read_unaligned();
                if normalized {
                    int_to_float(c)
                } else {
                    c as f32
                }
            }
            UNSIGNED_INT => {
                let c = p.cast::<u32>().read_unaligned();
                if normalized {
                    uint_to_float(c)
                } else {
                    c as f32
                }
            }
            DOUBLE => p.cast::<f64>().read_unaligned() as f32,
            _ => p.cast::<f32>().read_unaligned(),
        }
    }
}

/// Hands the context the first `n` elements of each enabled client array, as packed
/// floats, just before a draw that reads elements `0..n`.
pub(super) fn sync_arrays(c: &mut Current, n: usize) {
    for slot in 0..3 {
        sync_slot(c, slot, n);
    }
}

/// Hands the context the first `n` elements of the colour array when it is enabled
/// (before a GLUT shape, which sets its own vertex and normal arrays).
pub(crate) fn sync_colors(c: &mut Current, n: usize) {
    sync_slot(c, 2, n);
}

/// The first `n` elements of client array `slot` (vertex, normal, colour), when set and
/// enabled, handed to the context as packed floats.
fn sync_slot(c: &mut Current, slot: usize, n: usize) {
    let Some(a) = c.arrays[slot] else { return };
    if a.pointer.is_null() || !c.enabled[slot] {
        return;
    }
    let size = a.size as usize;
    let normalized = slot != 0;
    let data: Vec<f32> = (0..n)
        .flat_map(|i| (0..size).map(move |k| (i, k)))
        .map(|(i, k)| component(&a, i, k, normalized))
        .collect();
    match slot {
        0 => c.gl.vertex_pointer(a.size, FLOAT, 0, &data),
        1 => c.gl.normal_pointer(FLOAT, 0, &data),
        _ => c.gl.color_pointer(a.size, FLOAT, 0, &data),
    }
}

/// `gl*Pointer`: checks the type against `types` (else `GL_INVALID_ENUM`), the stride
/// (negative: `GL_INVALID_VALUE`) and, through the context, the size; keeps the pointer.
pub(super) fn set_pointer(
    slot: usize,
    size: i32,
    type_: u32,
    stride: i32,
    pointer: *const c_void,
    types: &[u32],
) {
    with_current(|c| {
        if !types.contains(&type_) {
            return c.gl.record_error(INVALID_ENUM);
        }
        if stride < 0 {
            return c.gl.record_error(INVALID_VALUE);
        }
        let before = c.gl.get_error();
        match slot {
            0 => c.gl.vertex_pointer(size, FLOAT, 0, &[]),
            1 => c.gl.normal_pointer(FLOAT, 0, &[]),
            _ => c.gl.color_pointer(size, FLOAT, 0, &[]),
        }
        let after = c.gl.get_error();
        // Put back the error pending before the call (get_error cleared it).
        let first = if before != NO_ERROR { before } else { after };
        if first != NO_ERROR {
            c.gl.record_error(first);
        }
        if after == NO_ERROR {
            c.arrays[slot] = Some(ClientArray {
                size,
                type_,
                stride,
                pointer: pointer.cast(),
            });
        }
    });
}

/// The `count` indices at `indices` of `type_` as `u32`, or the error to record.
pub(super) fn read_indices(
    count: i32,
    type_: u32,
    indices: *const c_void,
) -> Result<Vec<u32>, u32> {
    let size = match type_ {
        UNSIGNED_BYTE => 1,
        UNSIGNED_SHORT => 2,
        UNSIGNED_INT => 4,
        _ => return Err(INVALID_ENUM),
    };
    if count < 0 {
        return Err(INVALID_VALUE);
    }
    if count == 0 {
        return Ok(Vec::new());
    }
    if indices.is_null() {
        return Err(INVALID_VALUE);
    }
    let p = indices.cast::<u8>();
    Ok((0..count as usize)
        .map(|i| {
            // SAFETY: GL's contract: `indices` points to `count` indices of `type_`.
            unsafe {
                match size {
                    1 => u32::from(p.add(i).read()),
                    2 => u32::from(p.add(2 * i).cast::<u16>().read_unaligned()),
                    _ => p.add(4 * i).cast::<u32>().read_unaligned(),
                }
            }
        })
        .collect())
}

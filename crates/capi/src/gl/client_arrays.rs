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
/// enabled, handed to the context as packed floats (converted into `c.scratch`, kept
/// from draw to draw).
fn sync_slot(c: &mut Current, slot: usize, n: usize) {
    let Some(a) = c.arrays[slot] else { return };
    if a.pointer.is_null() || !c.enabled[slot] {
        return;
    }
    // Integer normals and colours are normalised, integer vertices converted directly.
    to_floats(&a, n, slot != 0, &mut c.scratch.floats[slot]);
    let data = &c.scratch.floats[slot];
    match slot {
        0 => c.gl.vertex_pointer(a.size, FLOAT, 0, data),
        1 => c.gl.normal_pointer(FLOAT, 0, data),
        _ => c.gl.color_pointer(a.size, FLOAT, 0, data),
    }
}

/// The first `n` elements of `a` as packed floats into `out` (cleared first): [`component`]
/// of each, one loop per type.
fn to_floats(a: &ClientArray, n: usize, normalized: bool, out: &mut Vec<f32>) {
    match (a.type_, normalized) {
        (BYTE, true) => convert(a, n, out, byte_to_float),
        (BYTE, false) => convert(a, n, out, |v: i8| f32::from(v)),
        (UNSIGNED_BYTE, true) => convert(a, n, out, ubyte_to_float),
        (UNSIGNED_BYTE, false) => convert(a, n, out, |v: u8| f32::from(v)),
        (SHORT, true) => convert(a, n, out, short_to_float),
        (SHORT, false) => convert(a, n, out, |v: i16| f32::from(v)),
        (UNSIGNED_SHORT, true) => convert(a, n, out, ushort_to_float),
        (UNSIGNED_SHORT, false) => convert(a, n, out, |v: u16| f32::from(v)),
        (INT, true) => convert(a, n, out, int_to_float),
        (INT, false) => convert(a, n, out, |v: i32| v as f32),
        (UNSIGNED_INT, true) => convert(a, n, out, uint_to_float),
        (UNSIGNED_INT, false) => convert(a, n, out, |v: u32| v as f32),
        (DOUBLE, _) => convert(a, n, out, |v: f64| v as f32),
        _ => convert(a, n, out, |v: f32| v),
    }
}

/// The first `n` elements of `a`, whose components are `T`s, as packed floats `f(value)`
/// into `out` (cleared first): what [`component`] gives for each, in one loop per type.
fn convert<T: Copy>(a: &ClientArray, n: usize, out: &mut Vec<f32>, f: impl Fn(T) -> f32) {
    let (size, bytes) = (a.size as usize, core::mem::size_of::<T>());
    let step = if a.stride == 0 {
        size * bytes
    } else {
        a.stride as usize
    };
    out.clear();
    out.reserve(n * size);
    for i in 0..n {
        // SAFETY: GL's contract for client arrays, as in `component`: the pointer set by
        // gl*Pointer points to every element the draw reads (`i < n`, the draw's
        // elements), each `size` components of type `T`; reads are unaligned-safe.
        let element = unsafe { a.pointer.add(i * step) };
        for k in 0..size {
            // SAFETY: component `k < size` of that element (see above).
            let v = unsafe { element.add(k * bytes).cast::<T>().read_unaligned() };
            out.push(f(v));
        }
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

/// The `count` indices at `indices` of `type_` as `u32`, into `out` (cleared first), or
/// the error to record.
pub(super) fn read_indices(
    count: i32,
    type_: u32,
    indices: *const c_void,
    out: &mut Vec<u32>,
) -> Result<(), u32> {
    let size = match type_ {
        UNSIGNED_BYTE => 1,
        UNSIGNED_SHORT => 2,
        UNSIGNED_INT => 4,
        _ => return Err(INVALID_ENUM),
    };
    if count < 0 {
        return Err(INVALID_VALUE);
    }
    out.clear();
    if count == 0 {
        return Ok(());
    }
    if indices.is_null() {
        return Err(INVALID_VALUE);
    }
    let (p, n) = (indices.cast::<u8>(), count as usize);
    // SAFETY: GL's contract: `indices` points to `count` indices of `type_`; index
    // `i < count` is read, unaligned-safe.
    let read = |i: usize| unsafe {
        match size {
            1 => u32::from(p.add(i).read()),
            2 => u32::from(p.add(2 * i).cast::<u16>().read_unaligned()),
            _ => p.add(4 * i).cast::<u32>().read_unaligned(),
        }
    };
    out.extend((0..n).map(read));
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// [`to_floats`] gives [`component`]'s float for every component of every element:
    /// each type, normalised or not, packed or with a stride that pads each element.
    #[test]
    fn to_floats_is_component_by_component() {
        // Bytes of every value a type can start with at any offset: 0, 1, ..., 255, twice.
        let bytes: Vec<u8> = (0..512u32).map(|i| (i * 37 % 256) as u8).collect();
        let types = [
            BYTE,
            UNSIGNED_BYTE,
            SHORT,
            UNSIGNED_SHORT,
            INT,
            UNSIGNED_INT,
            FLOAT,
            DOUBLE,
        ];
        for type_ in types {
            let Some(bytes_per) = type_size(type_) else {
                unreachable!("a number type")
            };
            for size in [2, 3, 4] {
                for pad in [0, 1, 5] {
                    let stride = if pad == 0 {
                        0
                    } else {
                        (size * bytes_per + pad) as i32
                    };
                    let a = ClientArray {
                        size: size as i32,
                        type_,
                        stride,
                        pointer: bytes.as_ptr(),
                    };
                    let step = if pad == 0 {
                        size * bytes_per
                    } else {
                        stride as usize
                    };
                    let n = (bytes.len() - size * bytes_per) / step + 1;
                    for normalized in [false, true] {
                        let mut out = vec![7.0; 3];
                        to_floats(&a, n, normalized, &mut out);
                        let expected: Vec<f32> = (0..n)
                            .flat_map(|i| (0..size).map(move |k| (i, k)))
                            .map(|(i, k)| component(&a, i, k, normalized))
                            .collect();
                        let same = out.len() == expected.len()
                            && out
                                .iter()
                                .zip(&expected)
                                .all(|(x, y)| x.to_bits() == y.to_bits());
                        assert!(
                            same,
                            "type {type_:#x}, size {size}, pad {pad}, normalized {normalized}"
                        );
                    }
                }
            }
        }
    }

    /// [`read_indices`] reads each index type, and refuses bad types, counts and pointers.
    #[test]
    fn read_indices_reads_every_index_type() {
        let mut out = vec![9];
        let b: [u8; 3] = [0, 200, 7];
        assert_eq!(
            read_indices(3, UNSIGNED_BYTE, b.as_ptr().cast(), &mut out),
            Ok(())
        );
        assert_eq!(out, [0, 200, 7]);
        let s: [u16; 2] = [65535, 3];
        assert_eq!(
            read_indices(2, UNSIGNED_SHORT, s.as_ptr().cast(), &mut out),
            Ok(())
        );
        assert_eq!(out, [65535, 3]);
        let i: [u32; 2] = [u32::MAX, 1 << 20];
        assert_eq!(
            read_indices(2, UNSIGNED_INT, i.as_ptr().cast(), &mut out),
            Ok(())
        );
        assert_eq!(out, [u32::MAX, 1 << 20]);
        assert_eq!(
            read_indices(0, UNSIGNED_INT, core::ptr::null(), &mut out),
            Ok(())
        );
        assert!(out.is_empty());
        assert_eq!(
            read_indices(1, FLOAT, i.as_ptr().cast(), &mut out),
            Err(INVALID_ENUM)
        );
        assert_eq!(
            read_indices(-1, UNSIGNED_INT, i.as_ptr().cast(), &mut out),
            Err(INVALID_VALUE)
        );
        assert_eq!(
            read_indices(1, UNSIGNED_INT, core::ptr::null(), &mut out),
            Err(INVALID_VALUE)
        );
    }
}

//! What GL's array and parameter calls read, shared by every [`crate::Gl`] that must
//! check a slice before passing it on (the Mesa backend, the recorder): how many values
//! each pname takes, how many elements a client array holds, and the primitives of a
//! draw that stay inside the arrays.

use crate::consts::*;

/// Values `glLight*v(pname)` reads or `glGetLightfv` writes (0: not a light pname).
///
/// ```
/// use illume_gl::{POSITION, SPOT_DIRECTION, SPOT_CUTOFF, arrays::light_param_count};
/// assert_eq!([POSITION, SPOT_DIRECTION, SPOT_CUTOFF].map(light_param_count), [4, 3, 1]);
/// ```
pub fn light_param_count(pname: u32) -> usize {
    match pname {
        AMBIENT | DIFFUSE | SPECULAR | POSITION => 4,
        SPOT_DIRECTION => 3,
        SPOT_EXPONENT
        | SPOT_CUTOFF
        | CONSTANT_ATTENUATION
        | LINEAR_ATTENUATION
        | QUADRATIC_ATTENUATION => 1,
        _ => 0,
    }
}

/// Values `glMaterial*v(pname)` reads or `glGetMaterialfv` writes (0: not a material pname).
pub fn material_param_count(pname: u32) -> usize {
    match pname {
        AMBIENT | DIFFUSE | SPECULAR | EMISSION | AMBIENT_AND_DIFFUSE => 4,
        0x1603 /* COLOR_INDEXES */ => 3,
        SHININESS => 1,
        _ => 0,
    }
}

/// Values `glLightModel*v(pname)` reads (0: not a light-model pname).
pub fn light_model_param_count(pname: u32) -> usize {
    match pname {
        LIGHT_MODEL_AMBIENT => 4,
        LIGHT_MODEL_LOCAL_VIEWER | LIGHT_MODEL_TWO_SIDE | LIGHT_MODEL_COLOR_CONTROL => 1,
        _ => 0,
    }
}

/// Elements readable from `len` values of `size` components every `step` values:
/// `(len - size) / step + 1`, or 0 when `len < size` (`step` 0 is taken as 1).
///
/// ```
/// assert_eq!(illume_gl::arrays::element_count(9, 3, 3), 3);
/// assert_eq!(illume_gl::arrays::element_count(8, 3, 4), 2);
/// assert_eq!(illume_gl::arrays::element_count(2, 3, 3), 0);
/// ```
pub fn element_count(len: usize, size: usize, step: usize) -> usize {
    if len < size {
        0
    } else {
        (len - size) / step.max(1) + 1
    }
}

/// The primitives of `mode` over `indices` whose elements are all below `n`, as
/// `(mode, indices)` draws in GL's vertex order: separate primitives keep their mode,
/// strips and fans become their triangles or segments (odd strip triangles as
/// `(i + 1, i, i + 2)`, loops closed), quad strips split into runs of whole quads, and a
/// polygon is dropped whole. All in range: the draw itself.
///
/// ```
/// use illume_gl::{TRIANGLES, TRIANGLE_STRIP, arrays::primitives_within};
/// assert_eq!(primitives_within(TRIANGLES, &[0, 1, 2, 3, 9, 4], 5), [(TRIANGLES, vec![0, 1, 2])]);
/// assert_eq!(primitives_within(TRIANGLE_STRIP, &[0, 1, 2, 3, 9], 5), [(TRIANGLES, vec![0, 1, 2, 2, 1, 3])]);
/// ```
pub fn primitives_within(mode: u32, indices: &[u32], n: usize) -> Vec<(u32, Vec<u32>)> {
    let ok = |i: &u32| (*i as usize) < n;
    if indices.iter().all(ok) {
        return vec![(mode, indices.to_vec())];
    }
    let groups = |k: usize| -> Vec<u32> {
        indices
            .chunks_exact(k)
            .filter(|c| c.iter().all(ok))
            .flatten()
            .copied()
            .collect()
    };
    let mut out = Vec::new();
    match mode {
        POINTS => return vec![(POINTS, groups(1))],
        LINES => return vec![(LINES, groups(2))],
        TRIANGLES => return vec![(TRIANGLES, groups(3))],
        QUADS => return vec![(QUADS, groups(4))],
        LINE_STRIP | LINE_LOOP => {
            let mut segments: Vec<[u32; 2]> = indices.windows(2).map(|w| [w[0], w[1]]).collect();
            if mode == LINE_LOOP && indices.len() >= 2 {
                segments.push([indices[indices.len() - 1], indices[0]]);
            }
            for s in segments.iter().filter(|s| s.iter().all(ok)) {
                out.extend_from_slice(s);
            }
            return vec![(LINES, out)];
        }
        TRIANGLE_STRIP => {
            for (i, w) in indices.windows(3).enumerate() {
                if w.iter().all(ok) {
                    // GL's order for odd triangles: i + 1, i, i + 2.
                    if i % 2 == 0 {
                        out.extend_from_slice(&[w[0], w[1], w[2]]);
                    } else {
                        out.extend_from_slice(&[w[1], w[0], w[2]]);
                    }
                }
            }
            return vec![(TRIANGLES, out)];
        }
        TRIANGLE_FAN => {
            if let Some(&first) = indices.first().filter(|i| ok(i)) {
                for w in indices[1..].windows(2) {
                    if w.iter().all(ok) {
                        out.extend_from_slice(&[first, w[0], w[1]]);
                    }
                }
            }
            return vec![(TRIANGLES, out)];
        }
        QUAD_STRIP => {
            // Quad j is 2j, 2j+1, 2j+3, 2j+2: runs of whole quads stay a strip.
            let quads = indices.len().saturating_sub(2) / 2;
            let good = |j: usize| indices[2 * j..2 * j + 4].iter().all(ok);
            let mut draws = Vec::new();
            let mut j = 0;
            while j < quads {
                if !good(j) {
                    j += 1;
                    continue;
                }
                let start = j;
                while j < quads && good(j) {
                    j += 1;
                }
                draws.push((QUAD_STRIP, indices[2 * start..2 * j + 2].to_vec()));
            }
            return draws;
        }
        // POLYGON is one primitive: dropped whole.
        _ => {}
    }
    Vec::new()
}

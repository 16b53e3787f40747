//! The Utah teapot exactly as freeglut 3.x's `glutSolidTeapot` tessellates it.
//!
//! The arithmetic follows freeglut's `fg_teapot.c` step by step, in `f32`:
//! the Bernstein tables (`bernstein3`/`pregenBernstein`), the two-level sum of
//! `evalBezierWithNorm` (inner sum over a control-point row with the `v`
//! polynomials, outer sum with the `u` polynomials, both starting from `0.0`),
//! the cross product `dP/dv x dP/du` divided by its `sqrt` length, the normal
//! fix of the degenerate first rows, and the exact copies of `rotOrReflect`.

use crate::Mesh;
use illume_math::Vec3;

/// The teapot's control data (`data/teapot.txt`, with its provenance note):
/// `patches N`, N lines of 16 control-point indices, `points M`, M lines `x y z`.
pub const TEAPOT_DATA: &str = include_str!("../data/teapot.txt");

/// Largest `subdivisions` [`teapot`] honours; larger values are treated as this
/// (32 grids of `n * n` vertices must fit `u32` indices: `32 * 8192^2 = 2^31`).
const MAX_SUBDIVISIONS: u32 = 8192;

type Patch = [[[f32; 3]; 4]; 4];

/// Parsed `TEAPOT_DATA`: the patches as control-point index lists and the points.
struct TeapotData {
    patches: Vec<[usize; 16]>,
    points: Vec<[f32; 3]>,
}

/// Parses the `patches`/`points` text; `None` if it is malformed (never for the compiled-in data).
fn parse_data(text: &str) -> Option<TeapotData> {
    let mut lines = text
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'));
    let count = |line: Option<&str>, key: &str| -> Option<usize> {
        line?.strip_prefix(key)?.trim().parse().ok()
    };
    let n_patches = count(lines.next(), "patches")?;
    let mut patches = Vec::with_capacity(n_patches.min(64));
    for _ in 0..n_patches {
        let mut idx = [0usize; 16];
        let mut it = lines.next()?.split_ascii_whitespace();
        for slot in &mut idx {
            *slot = it.next()?.parse().ok()?;
        }
        if it.next().is_some() {
            return None;
        }
        patches.push(idx);
    }
    let n_points = count(lines.next(), "points")?;
    let mut points = Vec::with_capacity(n_points.min(1024));
    for _ in 0..n_points {
        let mut p = [0f32; 3];
        let mut it = lines.next()?.split_ascii_whitespace();
        for slot in &mut p {
            *slot = it.next()?.parse().ok()?;
        }
        points.push(p);
    }
    if patches.iter().flatten().any(|&i| i >= points.len()) {
        return None;
    }
    Some(TeapotData { patches, points })
}

/// freeglut's `bernstein3(i, x)`: the cubic Bernstein polynomial `B_i(x)` and its derivative.
fn bernstein3(i: usize, x: f32) -> (f32, f32) {
    let invx = 1.0 - x;
    match i {
        0 => {
            let temp = invx * invx;
            (invx * temp, -3.0 * temp)
        }
        1 => {
            let temp = invx * invx;
            (3.0 * x * temp, 3.0 * temp - 6.0 * x * invx)
        }
        2 => {
            let temp = x * x;
            (3.0 * temp * invx, 6.0 * x * invx - 3.0 * temp)
        }
        3 => {
            let temp = x * x;
            (x * temp, 3.0 * temp)
        }
        _ => (0.0, 0.0),
    }
}

/// freeglut's `pregenBernstein`: `x = s / (n - 1)` for `s` in `0..n`, in `f32`.
fn bernstein_tables(n: usize) -> (Vec<[f32; 4]>, Vec<[f32; 4]>) {
    let denom = n as f32 - 1.0;
    let mut b0 = vec![[0f32; 4]; n];
    let mut b1 = vec![[0f32; 4]; n];
    for s in 0..n {
        let x = s as f32 / denom;
        for i in 0..4 {
            let (r0, r1) = bernstein3(i, x);
            b0[s][i] = r0;
            b1[s][i] = r1;
        }
    }
    (b0, b1)
}

/// freeglut's `evalBezierWithNorm` for one patch: `n * n` points and unit normals, row-major (`u` rows).
fn eval_patch(
    cp: &Patch,
    b0: &[[f32; 4]],
    b1: &[[f32; 4]],
    out_p: &mut Vec<[f32; 3]>,
    out_n: &mut Vec<[f32; 3]>,
) {
    let n = b0.len();
    for u in 0..n {
        for v in 0..n {
            let mut vert = [0f32; 3];
            let mut tan1 = [0f32; 3];
            let mut tan2 = [0f32; 3];
            for i in 0..4 {
                let mut v0 = [0f32; 3];
                let mut v1 = [0f32; 3];
                for j in 0..4 {
                    for l in 0..3 {
                        v0[l] += b0[v][j] * cp[i][j][l];
                        v1[l] += b1[v][j] * cp[i][j][l];
                    }
                }
                for l in 0..3 {
                    vert[l] += b0[u][i] * v0[l];
                    tan1[l] += b0[u][i] * v1[l];
                    tan2[l] += b1[u][i] * v0[l];
                }
            }
            let nx = tan1[1] * tan2[2] - tan1[2] * tan2[1];
            let ny = tan1[2] * tan2[0] - tan1[0] * tan2[2];
            let nz = tan1[0] * tan2[1] - tan1[1] * tan2[0];
            let len = (nx * nx + ny * ny + nz * nz).sqrt();
            out_p.push(vert);
            out_n.push([nx / len, ny / len, nz / len]);
        }
    }
}

/// `glutSolidTeapot(size)` sampled on `subdivisions x subdivisions` grids per patch (GLUT: 8).
///
/// The mesh of freeglut 3.x, as `data/teapot.txt` describes it ([`TEAPOT_DATA`]):
///
/// - control point `(x, y, z)` of the data becomes
///   `(x*size/2, (z - 1.575)*size/2, -y*size/2)`: the teapot stands along +Y,
///   centred in Y (height `1.575 * size`, spout towards +X);
/// - each of the 10 input patches is sampled at `u = r/(n-1)`, `v = c/(n-1)`,
///   vertex `r*n + c`, `P(u,v) = sum_i B_i(u) sum_j B_j(v) cp[i][j]`,
///   normal `normalize(dP/dv x dP/du)`; the first row of input patches 3 (lid
///   top) and 5 (bottom) is a single point and gets the normal `(0, 1, 0)` and
///   `(0, -1, 0)`;
/// - grids in freeglut's order: each of patches 0..=5 as is, then
///   `(x, y, z) -> (z, y, -x)`, `(-x, y, -z)`, `(-z, y, x)`; each of patches
///   6..=9 as is, then `(x, y, -z)` with its rows reversed; 32 grids of
///   `n * n` vertices, grid `g` owning vertices `g*n*n ..`;
/// - per grid, quad `(r, c)` (row-major) gives the triangles `(a, b, b+1)`
///   and `(a, b+1, a+1)` with `a = r*n + c`, `b = a + n`. The triangles at
///   the lid's and bottom's centre are degenerate (two equal positions) and
///   kept, as GL draws them.
///
/// For `n = 8`: 2048 vertices and 3136 triangles. `subdivisions < 2` gives an
/// empty mesh; values above 8192 are treated as 8192. Normals are unit and
/// point outward.
///
/// **Winding:** like GLUT's, these triangles are **clockwise** seen from
/// outside: with `glFrontFace(GL_CCW)` (GL's default and the scene format's
/// rule) the outside of the teapot is back-facing, which matters for culling
/// and two-sided lighting. This is the one mesh of the crate that breaks the
/// counter-clockwise rule; [`teapot_ccw`] gives the outward-wound version.
///
/// ```
/// let pot = illume_mesh::teapot(1.0, 8);
/// assert_eq!(pot.positions.len(), 32 * 64);
/// assert_eq!(pot.triangles.len(), 3136);
/// ```
#[doc(alias = "glutSolidTeapot")]
pub fn teapot(size: f32, subdivisions: u32) -> Mesh {
    let n = subdivisions.min(MAX_SUBDIVISIONS) as usize;
    if n < 2 {
        return Mesh::default();
    }
    let Some(data) = parse_data(TEAPOT_DATA) else {
        return Mesh::default();
    };
    let (b0, b1) = bernstein_tables(n);
    let per = n * n;
    let mut pos: Vec<[f32; 3]> = Vec::with_capacity(per * 32);
    let mut nrm: Vec<[f32; 3]> = Vec::with_capacity(per * 32);
    for (p, idx) in data.patches.iter().enumerate() {
        let mut cp: Patch = [[[0.0; 3]; 4]; 4];
        for (k, &pi) in idx.iter().enumerate() {
            let d = data.points[pi];
            cp[k / 4][k % 4] = [
                d[0] * size / 2.0,
                (d[2] - 1.575) * size / 2.0,
                -d[1] * size / 2.0,
            ];
        }
        let start = pos.len();
        eval_patch(&cp, &b0, &b1, &mut pos, &mut nrm);
        let fix = match p {
            3 => Some(1.0),
            5 => Some(-1.0),
            _ => None,
        };
        if let Some(y) = fix {
            for normal in &mut nrm[start..start + n] {
                *normal = [0.0, y, 0.0];
            }
        }
        if p < 6 {
            for vals in [&mut pos, &mut nrm] {
                let grid: Vec<[f32; 3]> = vals[start..start + per].to_vec();
                vals.extend(grid.iter().map(|&[x, y, z]| [z, y, -x]));
                vals.extend(grid.iter().map(|&[x, y, z]| [-x, y, -z]));
                vals.extend(grid.iter().map(|&[x, y, z]| [-z, y, x]));
            }
        } else {
            for vals in [&mut pos, &mut nrm] {
                let grid: Vec<[f32; 3]> = vals[start..start + per].to_vec();
                for row in grid.chunks_exact(n).rev() {
                    vals.extend(row.iter().map(|&[x, y, z]| [x, y, -z]));
                }
            }
        }
    }
    let grids = pos.len() / per;
    let mut triangles = Vec::with_capacity(grids * (n - 1) * (n - 1) * 2);
    for g in 0..grids {
        let base = g * per;
        for r in 0..n - 1 {
            for c in 0..n - 1 {
                let a = (base + r * n + c) as u32;
                let b = a + n as u32;
                triangles.push([a, b, b + 1]);
                triangles.push([a, b + 1, a + 1]);
            }
        }
    }
    Mesh {
        positions: pos.into_iter().map(Vec3::from_array).collect(),
        normals: nrm.into_iter().map(Vec3::from_array).collect(),
        triangles,
    }
}

/// [`teapot`] wound counter-clockwise seen from outside (front faces outward).
///
/// The same positions, normals and triangles as `teapot(size, subdivisions)`,
/// with each triangle `[i, j, k]` written `[j, i, k]`: the winding flips and
/// the provoking vertex `k` stays last, so flat shading picks the same vertex.
///
/// ```
/// let cw = illume_mesh::teapot(1.0, 8);
/// let ccw = illume_mesh::teapot_ccw(1.0, 8);
/// assert_eq!(ccw.triangles[0], [cw.triangles[0][1], cw.triangles[0][0], cw.triangles[0][2]]);
/// ```
pub fn teapot_ccw(size: f32, subdivisions: u32) -> Mesh {
    let mut m = teapot(size, subdivisions);
    for t in &mut m.triangles {
        t.swap(0, 1);
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn data_parses() {
        let d = parse_data(TEAPOT_DATA).expect("compiled-in data parses");
        assert_eq!(d.patches.len(), 10);
        assert_eq!(d.points.len(), 129);
    }

    #[test]
    fn malformed_data_is_none() {
        assert!(parse_data("").is_none());
        assert!(parse_data("patches 1\n0 1 2\npoints 0\n").is_none());
        assert!(
            parse_data("patches 1\n0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 9\npoints 1\n0 0 0\n").is_none()
        );
    }

    #[test]
    fn bernstein_partition_of_unity() {
        let (b0, b1) = bernstein_tables(8);
        for s in 0..8 {
            let sum: f32 = b0[s].iter().sum();
            let dsum: f32 = b1[s].iter().sum();
            assert!((sum - 1.0).abs() < 1e-6, "{sum}");
            assert!(dsum.abs() < 1e-5, "{dsum}");
        }
        assert_eq!(b0[0], [1.0, 0.0, 0.0, 0.0]);
        assert_eq!(b0[7], [0.0, 0.0, 0.0, 1.0]);
    }
}

//! The scene format's analytic shapes (sphere, plane, cube, torus) and freeglut's cone and cylinder.
//!
//! [`sphere`], [`cube`] and [`torus`] reproduce freeglut 3.x's
//! `fg_geometry.c` (`fghGenerateSphere`, `fghCube`, `fghGenerateTorus` and
//! their triangle strips), including its `fghCircleTable`: angles
//! `a = k * PI_f32 / n` (`2 * PI_f32` for full circles) in `f32`, `sin`/`cos`
//! evaluated in `f64` and rounded to `f32`, entry 0 exactly `(sin 0, cos 0) =
//! (0, 1)`. Strips are unrolled with GL's rule (see `push_strip`), so every
//! triangle keeps GL's vertex order and provoking vertex.

use crate::{Mesh, push_strip};
use illume_math::Vec3;

/// Most vertices a shape may have (indices are `u32`); larger requests give an empty mesh.
const MAX_VERTICES: u64 = 1 << 31;

/// freeglut's `fghCircleTable(n, half)`: `|n| + 1` samples of `(sin, cos)` of
/// `k * a`, `a = (half ? 1 : 2) * PI_f32 / n`; the last entry closes the loop
/// (`(0, -1)` for a half circle, entry 0 again for a full one). A negative `n`
/// runs clockwise.
fn circle_table(n: i64, half: bool) -> (Vec<f32>, Vec<f32>) {
    let size = n.unsigned_abs() as usize;
    let turns: f32 = if half { 1.0 } else { 2.0 };
    let angle = turns * std::f32::consts::PI / (if n == 0 { 1 } else { n }) as f32;
    let mut sin = vec![0f32; size + 1];
    let mut cos = vec![0f32; size + 1];
    cos[0] = 1.0;
    for i in 1..size {
        let a = f64::from(angle * i as f32);
        sin[i] = a.sin() as f32;
        cos[i] = a.cos() as f32;
    }
    if half {
        sin[size] = 0.0;
        cos[size] = -1.0;
    } else {
        sin[size] = sin[0];
        cos[size] = cos[0];
    }
    (sin, cos)
}

/// A UV sphere centred on the origin, exactly `glutSolidSphere(radius, slices, stacks)` of freeglut 3.x.
///
/// The **z axis is the pole** (as for `glutSolidSphere` and `gluSphere`; rotate
/// the object for a y-up pole). Layout:
///
/// - vertex 0 is the north pole `(0, 0, radius)`, normal `+z`; then for stack
///   `i = 1..stacks` and slice `j = 0..slices` the vertex
///   `1 + (i-1)*slices + j` at `radius * (cos t_j sin s_i, sin t_j sin s_i, cos s_i)`
///   with normal `(cos t_j sin s_i, sin t_j sin s_i, cos s_i)`, where
///   `s_i = i*PI/stacks` and `t_j = -j*2PI/slices` (slices run clockwise seen
///   from +z); the last vertex is the south pole `(0, 0, -radius)`, normal `-z`;
///   `slices*(stacks-1) + 2` vertices;
/// - triangles: the top fan `(ring_j, pole, ring_j+1)`, the bands as
///   freeglut's strips `(lower_j, upper_j, lower_j+1, upper_j+1, ...)`, the
///   bottom fan; `2*slices*(stacks-1)` triangles, counter-clockwise seen from
///   outside, normals unit and outward.
///
/// `slices == 0` or `stacks < 2` gives an empty mesh (as in freeglut); so does
/// a request for more than 2^31 vertices.
///
/// ```
/// let s = illume_mesh::sphere(2.0, 16, 8);
/// assert_eq!(s.positions.len(), 16 * 7 + 2);
/// assert_eq!(s.triangles.len(), 2 * 16 * 7);
/// ```
#[doc(alias = "glutSolidSphere")]
pub fn sphere(radius: f32, slices: u32, stacks: u32) -> Mesh {
    let n_vert = u64::from(slices) * u64::from(stacks.saturating_sub(1)) + 2;
    if slices == 0 || stacks < 2 || n_vert > MAX_VERTICES {
        return Mesh::default();
    }
    let (sl, st) = (slices as usize, stacks as usize);
    let (sint1, cost1) = circle_table(-i64::from(slices), false);
    let (sint2, cost2) = circle_table(i64::from(stacks), true);
    let mut positions = Vec::with_capacity(n_vert as usize);
    let mut normals = Vec::with_capacity(n_vert as usize);
    positions.push(Vec3::new(0.0, 0.0, radius));
    normals.push(Vec3::Z);
    for i in 1..st {
        for j in 0..sl {
            let x = cost1[j] * sint2[i];
            let y = sint1[j] * sint2[i];
            let z = cost2[i];
            positions.push(Vec3::new(x * radius, y * radius, z * radius));
            normals.push(Vec3::new(x, y, z));
        }
    }
    positions.push(Vec3::new(0.0, 0.0, -radius));
    normals.push(Vec3::NEG_Z);

    let last = (n_vert - 1) as u32;
    let mut triangles = Vec::with_capacity(2 * sl * (st - 1));
    let mut strip = Vec::with_capacity((sl + 1) * 2);
    // Top stack.
    for j in 0..slices {
        strip.extend_from_slice(&[j + 1, 0]);
    }
    strip.extend_from_slice(&[1, 0]);
    push_strip(&strip, &mut triangles);
    // Middle stacks.
    for i in 0..stacks.saturating_sub(2) {
        strip.clear();
        let offset = 1 + i * slices;
        for j in 0..slices {
            strip.extend_from_slice(&[offset + j + slices, offset + j]);
        }
        strip.extend_from_slice(&[offset + slices, offset]);
        push_strip(&strip, &mut triangles);
    }
    // Bottom stack.
    strip.clear();
    let offset = 1 + (stacks - 2) * slices;
    for j in 0..slices {
        strip.extend_from_slice(&[last, offset + j]);
    }
    strip.extend_from_slice(&[last, offset]);
    push_strip(&strip, &mut triangles);
    Mesh {
        positions,
        normals,
        triangles,
    }
}

/// The format's plane in y = 0.
///
/// A square from `-size/2` to `size/2` in x and z, normal `+y`, divided into
/// `divisions x divisions` quads with shared vertices:
///
/// - vertex `iz*(d+1) + ix` (`d = divisions`, `ix, iz` in `0..=d`) is
///   `(c_ix, 0, c_iz)` with `c_k = (size/2) * ((2k - d) / d)` (so the
///   edges are exactly `+-size/2` and the grid is symmetric about 0);
/// - quad `(ix, iz)`, taken row by row (`iz` outer, `ix` inner), is
///   `[x0, x1] x [z0, z1]` and gives the triangles `(x0,z0) (x0,z1) (x1,z1)`
///   and `(x0,z0) (x1,z1) (x1,z0)`, counter-clockwise seen from +y.
///
/// `(d+1)^2` vertices, `2 d^2` triangles; `divisions == 0` (or more than
/// 46340 divisions, whose vertices would not fit `u32` indices) gives an empty mesh.
///
/// ```
/// let p = illume_mesh::plane(12.0, 2);
/// assert_eq!(p.positions.len(), 9);
/// assert_eq!(p.triangles[0], [0, 3, 4]);
/// assert_eq!(p.positions[0], illume_math::Vec3::new(-6.0, 0.0, -6.0));
/// ```
pub fn plane(size: f32, divisions: u32) -> Mesh {
    if divisions == 0 || divisions > 46340 {
        return Mesh::default();
    }
    let d = divisions;
    let half = size * 0.5;
    let coord = |k: u32| half * ((2 * i64::from(k) - i64::from(d)) as f32 / d as f32);
    let row = d + 1;
    let count = (row as usize) * (row as usize);
    let mut positions = Vec::with_capacity(count);
    for iz in 0..=d {
        for ix in 0..=d {
            positions.push(Vec3::new(coord(ix), 0.0, coord(iz)));
        }
    }
    let normals = vec![Vec3::Y; count];
    let mut triangles = Vec::with_capacity(2 * (d as usize) * (d as usize));
    for iz in 0..d {
        for ix in 0..d {
            let x0z0 = iz * row + ix;
            let x1z0 = x0z0 + 1;
            let x0z1 = x0z0 + row;
            let x1z1 = x0z1 + 1;
            triangles.push([x0z0, x0z1, x1z1]);
            triangles.push([x0z0, x1z1, x1z0]);
        }
    }
    Mesh {
        positions,
        normals,
        triangles,
    }
}

/// A cube centred on the origin with face normals, exactly `glutSolidCube(size)` of freeglut 3.x.
///
/// Edge length `size` (corners at `+-size/2`, computed as `size * 0.5`).
/// Faces in freeglut's order `+z, +x, +y, -x, -y, -z`; face `f` owns
/// vertices `4f..4f+4` (a counter-clockwise quad seen from outside, all with
/// the face's normal) and the triangles `(4f, 4f+1, 4f+2)`, `(4f, 4f+2, 4f+3)`:
/// 24 vertices, 12 triangles.
///
/// ```
/// let c = illume_mesh::cube(2.0);
/// assert_eq!((c.positions.len(), c.triangles.len()), (24, 12));
/// assert_eq!(c.positions[0], illume_math::Vec3::ONE);
/// ```
#[doc(alias = "glutSolidCube")]
pub fn cube(size: f32) -> Mesh {
    const V: [[f32; 3]; 8] = [
        [0.5, 0.5, 0.5],
        [-0.5, 0.5, 0.5],
        [-0.5, -0.5, 0.5],
        [0.5, -0.5, 0.5],
        [0.5, -0.5, -0.5],
        [0.5, 0.5, -0.5],
        [-0.5, 0.5, -0.5],
        [-0.5, -0.5, -0.5],
    ];
    const N: [Vec3; 6] = [
        Vec3::Z,
        Vec3::X,
        Vec3::Y,
        Vec3::NEG_X,
        Vec3::NEG_Y,
        Vec3::NEG_Z,
    ];
    const FACES: [[usize; 4]; 6] = [
        [0, 1, 2, 3],
        [0, 3, 4, 5],
        [0, 5, 6, 1],
        [1, 6, 7, 2],
        [7, 4, 3, 2],
        [4, 7, 6, 5],
    ];
    let mut m = Mesh::default();
    for (f, (face, n)) in FACES.iter().zip(N).enumerate() {
        for &v in face {
            let [x, y, z] = V[v];
            m.positions.push(Vec3::new(size * x, size * y, size * z));
            m.normals.push(n);
        }
        let b = 4 * f as u32;
        m.triangles.push([b, b + 1, b + 2]);
        m.triangles.push([b, b + 2, b + 3]);
    }
    m
}

/// `glutSolidTorus(inner, outer, sides, rings)`.
///
/// Exactly freeglut 3.x's torus around the **z axis**: `inner` is the tube
/// radius, `outer` the distance from the origin to the tube's centre line.
/// Layout:
///
/// - vertex `j*sides + i` (ring `j` in `0..rings`, side `i` in `0..sides`) is
///   `(cos p_j (outer + cos f_i inner), sin p_j (outer + cos f_i inner), sin f_i inner)`
///   with normal `(cos p_j cos f_i, sin p_j cos f_i, sin f_i)`, where
///   `p_j = j*2PI/rings` (counter-clockwise around +z) and `f_i = -i*2PI/sides`;
/// - for each side `i`, freeglut's strip `(j*sides + i, j*sides + i')` over
///   `j = 0..rings` closed by ring 0 again, `i' = i + 1` (0 for the last
///   side): `2*sides*rings` triangles, counter-clockwise seen from outside.
///
/// `sides < 2` or `rings < 2` gives an empty mesh (as in freeglut); so does a
/// request for more than 2^31 vertices.
///
/// ```
/// let t = illume_mesh::torus(0.25, 1.0, 8, 16);
/// assert_eq!(t.positions.len(), 128);
/// assert_eq!(t.triangles.len(), 256);
/// ```
#[doc(alias = "glutSolidTorus")]
pub fn torus(inner: f32, outer: f32, sides: u32, rings: u32) -> Mesh {
    let n_vert = u64::from(sides) * u64::from(rings);
    if sides < 2 || rings < 2 || n_vert > MAX_VERTICES {
        return Mesh::default();
    }
    let (spsi, cpsi) = circle_table(i64::from(rings), false);
    let (sphi, cphi) = circle_table(-i64::from(sides), false);
    let mut positions = Vec::with_capacity(n_vert as usize);
    let mut normals = Vec::with_capacity(n_vert as usize);
    for j in 0..rings as usize {
        for i in 0..sides as usize {
            let r = outer + cphi[i] * inner;
            positions.push(Vec3::new(cpsi[j] * r, spsi[j] * r, sphi[i] * inner));
            normals.push(Vec3::new(cpsi[j] * cphi[i], spsi[j] * cphi[i], sphi[i]));
        }
    }
    let mut triangles = Vec::with_capacity(2 * n_vert as usize);
    let mut strip = Vec::with_capacity((rings as usize + 1) * 2);
    for i in 0..sides {
        strip.clear();
        let next = if i == sides - 1 { 0 } else { i + 1 };
        for j in 0..rings {
            let offset = j * sides;
            strip.extend_from_slice(&[offset + i, offset + next]);
        }
        strip.extend_from_slice(&[i, next]);
        push_strip(&strip, &mut triangles);
    }
    Mesh {
        positions,
        normals,
        triangles,
    }
}

/// The strips `glutSolidCone` and `glutSolidCylinder` share: the base cap, a strip from
/// vertex 0 to the base ring `1..=slices`, then `stacks` side strips between ring
/// `1 + (i + 1) slices` and the next, each closed by repeating its first pair; `strip` is
/// scratch.
fn base_and_side_strips(
    slices: u32,
    stacks: u32,
    strip: &mut Vec<u32>,
    triangles: &mut Vec<[u32; 3]>,
) {
    strip.clear();
    for j in 0..slices {
        strip.extend_from_slice(&[0, j + 1]);
    }
    strip.extend_from_slice(&[0, 1]);
    push_strip(strip, triangles);
    for i in 0..stacks {
        strip.clear();
        let offset = 1 + (i + 1) * slices;
        for j in 0..slices {
            strip.extend_from_slice(&[offset + j, offset + j + slices]);
        }
        strip.extend_from_slice(&[offset, offset + slices]);
        push_strip(strip, triangles);
    }
}

/// A cone with its base on the plane z = 0 and its apex at `(0, 0, height)`, exactly
/// `glutSolidCone(base, height, slices, stacks)` of freeglut 3.x (`fghGenerateCone` and
/// `fghCone`).
///
/// Layout: vertex 0 is the base's centre, normal `-z`; vertices `1..=slices` the base
/// ring, normal `-z`; then `stacks + 1` rings of `slices` vertices from the base up
/// (ring `i` at `z_i`, radius `r_i`, with `z += height / stacks` and
/// `r -= base / stacks` stepped in `f32`), the side normal
/// `(cos t_j cosn, sin t_j cosn, sinn)` with `cosn = height / sqrt(height^2 + base^2)`
/// and `sinn = base / sqrt(height^2 + base^2)`; `t_j = -j 2PI / slices`. Triangles: the
/// base as freeglut's strip `(0, 1, 0, 2, ..., 0, 1)`, then each stack as the strip
/// `(ring_i[j], ring_i+1[j], ...)` closed on its first pair; `slices (stacks + 2) + 1`
/// vertices.
///
/// `slices == 0` or `stacks == 0` gives an empty mesh (as in freeglut); so does a request
/// for more than 2^31 vertices.
///
/// ```
/// let c = illume_mesh::cone(1.0, 2.0, 8, 3);
/// assert_eq!(c.positions.len(), 8 * (3 + 2) + 1);
/// assert_eq!(c.positions[0], illume_math::Vec3::ZERO);
/// ```
#[doc(alias = "glutSolidCone")]
pub fn cone(base: f32, height: f32, slices: u32, stacks: u32) -> Mesh {
    let n_vert = u64::from(slices) * (u64::from(stacks) + 2) + 1;
    if slices == 0 || stacks == 0 || n_vert > MAX_VERTICES {
        return Mesh::default();
    }
    let z_step = height / stacks as f32;
    let r_step = base / stacks as f32;
    // C: `(GLfloat)(height / sqrt(height * height + base * base))`, the sum in float.
    let hyp = f64::from(height * height + base * base).sqrt();
    let cosn = (f64::from(height) / hyp) as f32;
    let sinn = (f64::from(base) / hyp) as f32;
    let (sint, cost) = circle_table(-i64::from(slices), false);
    let n = slices as usize;
    let mut positions = Vec::with_capacity(n_vert as usize);
    let mut normals = Vec::with_capacity(n_vert as usize);
    positions.push(Vec3::ZERO);
    normals.push(Vec3::NEG_Z);
    let (mut z, mut r) = (0.0f32, base);
    for j in 0..n {
        positions.push(Vec3::new(cost[j] * r, sint[j] * r, z));
        normals.push(Vec3::NEG_Z);
    }
    for _ in 0..=stacks {
        for j in 0..n {
            positions.push(Vec3::new(cost[j] * r, sint[j] * r, z));
            normals.push(Vec3::new(cost[j] * cosn, sint[j] * cosn, sinn));
        }
        z += z_step;
        r -= r_step;
    }
    let mut triangles = Vec::new();
    let mut strip: Vec<u32> = Vec::with_capacity((n + 1) * 2);
    base_and_side_strips(slices, stacks, &mut strip, &mut triangles);
    Mesh {
        positions,
        normals,
        triangles,
    }
}

/// A closed cylinder round the z axis from z = 0 to z = `height`, exactly
/// `glutSolidCylinder(radius, height, slices, stacks)` of freeglut 3.x
/// (`fghGenerateCylinder` and `fghCylinder`).
///
/// Layout: vertex 0 is the centre of the cap at z = 0, normal `-z`; vertices
/// `1..=slices` that cap's ring, normal `-z`; then `stacks + 1` rings of `slices`
/// vertices from z = 0 up (`z += height / stacks` stepped in `f32`), at
/// `(cos t_j r, sin t_j r, z)` with the side normal `(cos t_j, sin t_j, 0)`,
/// `t_j = -j 2PI / slices`; then the ring of the cap at the top, normal `+z`, at the
/// last ring's z less one step (`z - height / stacks` in `f32`, as freeglut), and last
/// the top centre `(0, 0, height)`, normal `+z`: `slices (stacks + 3) + 2` vertices.
/// Triangles: `stacks + 2` strips of `2 (slices + 1)` indices, the bottom cap
/// `(0, 1, 0, 2, ..., 0, 1)`, each stack `(ring_i[j], ring_i+1[j], ...)` closed on its
/// first pair, and the top cap `(cap[j], last, ...)`, unrolled with GL's strip rule;
/// the caps' strips alternate with their centre, so half their triangles repeat an
/// index and are dropped (they cover nothing in GL either).
///
/// `slices == 0` or `stacks == 0` gives an empty mesh (as in freeglut); so does a
/// request for more than 2^31 vertices.
///
/// ```
/// let c = illume_mesh::cylinder(1.0, 2.0, 8, 3);
/// assert_eq!(c.positions.len(), 8 * (3 + 3) + 2);
/// assert_eq!(c.positions[c.positions.len() - 1], illume_math::Vec3::new(0.0, 0.0, 2.0));
/// ```
#[doc(alias = "glutSolidCylinder")]
pub fn cylinder(radius: f32, height: f32, slices: u32, stacks: u32) -> Mesh {
    let n_vert = u64::from(slices) * (u64::from(stacks) + 3) + 2;
    if slices == 0 || stacks == 0 || n_vert > MAX_VERTICES {
        return Mesh::default();
    }
    let z_step = height / stacks as f32;
    let (sint, cost) = circle_table(-i64::from(slices), false);
    let n = slices as usize;
    let mut positions = Vec::with_capacity(n_vert as usize);
    let mut normals = Vec::with_capacity(n_vert as usize);
    let ring = |positions: &mut Vec<Vec3>, z: f32| {
        positions.extend((0..n).map(|j| Vec3::new(cost[j] * radius, sint[j] * radius, z)));
    };
    positions.push(Vec3::ZERO);
    normals.push(Vec3::NEG_Z);
    ring(&mut positions, 0.0);
    normals.extend(std::iter::repeat_n(Vec3::NEG_Z, n));
    let mut z = 0.0f32;
    for _ in 0..=stacks {
        ring(&mut positions, z);
        normals.extend((0..n).map(|j| Vec3::new(cost[j], sint[j], 0.0)));
        z += z_step;
    }
    z -= z_step;
    ring(&mut positions, z);
    normals.extend(std::iter::repeat_n(Vec3::Z, n));
    positions.push(Vec3::new(0.0, 0.0, height));
    normals.push(Vec3::Z);

    let last = (n_vert - 1) as u32;
    let mut triangles = Vec::new();
    let mut strip: Vec<u32> = Vec::with_capacity((n + 1) * 2);
    base_and_side_strips(slices, stacks, &mut strip, &mut triangles);
    strip.clear();
    let offset = 1 + (stacks + 2) * slices;
    for j in 0..slices {
        strip.extend_from_slice(&[offset + j, last]);
    }
    strip.extend_from_slice(&[offset, last]);
    push_strip(&strip, &mut triangles);
    Mesh {
        positions,
        normals,
        triangles,
    }
}

//! Planar projected shadows through the shadow matrix `S = (P.L) I - L P^T`.
//!
//! Conventions:
//!
//! 1. A plane is a `Vec4` `P = (a, b, c, d)`: the points `X = (x, y, z, 1)`
//!    with `P.X = ax + by + cz + d = 0`. Its normal `(a, b, c)` need not be
//!    unit: `k P` (any `k != 0`) is the same plane and gives `k S`, the same
//!    projective map.
//! 2. A light is a homogeneous `Vec4` `L`: `w = 1` a point light at
//!    `L.xyz`, `w = 0` a directional light shining from direction `L.xyz`
//!    (parallel projection). The crate knows nothing else about lights.
//! 3. `S X = (P.L) X - (P.X) L`: the image lies on the line through `X` and
//!    `L`, and on the plane (`P.(S X) = 0`); points of the plane map to
//!    themselves up to the scale `P.L`; `S L = 0`; `S S = (P.L) S`.
//! 4. Matrices are glam's column-major `Mat4` / `DMat4`: `to_cols_array()` is
//!    exactly the 16 floats `glMultMatrixf` takes (`m[col*4 + row]`).
//! 5. Orientation: keep `P.L > 0` ([`orient_plane`]). `-S` is the same
//!    projective map but flips the sign of every `w`, and GL's clipping then
//!    removes the whole shadow. `P.L = 0` means the light lies in the plane
//!    (or a directional light parallel to it): there is no shadow (`None`).
//! 6. With `P.L > 0` and a point light, `w' = P.L - P.X` for a vertex `X`
//!    (`w = 1`): `w' > 0` below the light's "height" over the plane (a finite
//!    image), `w' = 0` at the light's height (a point at infinity), `w' < 0`
//!    above it (the "anti-shadow" on the far side, which GL's clipping removes:
//!    [`ShadowPoint::Clipped`]). Directional lights give `w' = P.L > 0` for
//!    every vertex.
//!
//! Dot products are evaluated as `((a.x*b.x + a.y*b.y) + a.z*b.z) + a.w*b.w`
//! ([`dot4`]), in the precision of the function (`f32`, or `f64` for the
//! `_f64` variants).
//!
//! ```
//! use illume_math::{Vec3, Vec4};
//! use illume_shadow::{ShadowPoint, shadow_point};
//! let floor = Vec4::new(0.0, 1.0, 0.0, 0.0);
//! let lamp = Vec4::new(0.0, 4.0, 0.0, 1.0);
//! // A point at half the lamp's height casts its shadow twice as far out.
//! let img = shadow_point(floor, lamp, Vec3::new(1.0, 2.0, 0.0));
//! assert_eq!(img, Some(ShadowPoint::Finite(Vec3::new(2.0, 0.0, 0.0))));
//! ```

use illume_math::{DMat4, DVec4, Mat4, Vec3, Vec4};

/// The dot product `((a.x*b.x + a.y*b.y) + a.z*b.z) + a.w*b.w` in `f32`, in exactly this order.
pub fn dot4(a: Vec4, b: Vec4) -> f32 {
    a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w
}

/// The dot product `((a.x*b.x + a.y*b.y) + a.z*b.z) + a.w*b.w` in `f64`, in exactly this order.
pub fn dot4_f64(a: DVec4, b: DVec4) -> f64 {
    a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w
}

/// The shadow matrix `S = (P.L) I - L P^T` that flattens geometry onto `plane` away from `light`.
///
/// Entry (row `i`, column `j`) is `(P.L) - L_i P_i` on the diagonal and
/// `-(L_i P_j)` elsewhere, with `P.L` from [`dot4`]. Column-major, ready for
/// `glMultMatrixf(S.to_cols_array())`. No orientation is applied: call
/// [`orient_plane`] first (or use [`oriented_shadow_matrix`]) so that the
/// image has `w > 0`.
///
/// For the floor `P = (0, 1, 0, 0)` and a point light `L = (x_L, y_L, z_L, 1)`
/// this is the seed's `shadowMat`: `x' = (y_L x - x_L y) / (y_L - y)`,
/// `y' = 0`, `z' = (y_L z - z_L y) / (y_L - y)`.
///
/// ```
/// use illume_math::{Vec4, Mat4};
/// let s = illume_shadow::shadow_matrix(Vec4::Y, Vec4::new(1.0, 4.0, 2.0, 1.0));
/// assert_eq!(s.row(1), Vec4::ZERO);
/// assert_eq!(s.row(3), Vec4::new(0.0, -1.0, 0.0, 4.0));
/// ```
#[doc(alias = "shadowMat")]
pub fn shadow_matrix(plane: Vec4, light: Vec4) -> Mat4 {
    let d = dot4(plane, light);
    let col = |j: usize| {
        let pj = plane[j];
        let mut c = Vec4::new(
            -(light.x * pj),
            -(light.y * pj),
            -(light.z * pj),
            -(light.w * pj),
        );
        c[j] = d - light[j] * pj;
        c
    };
    Mat4::from_cols(col(0), col(1), col(2), col(3))
}

/// [`shadow_matrix`] in `f64`: `S = (P.L) I - L P^T` with the same entry formulas.
///
/// ```
/// use illume_math::{DVec4, DMat4};
/// let s = illume_shadow::shadow_matrix_f64(DVec4::Y, DVec4::new(1.0, 4.0, 2.0, 1.0));
/// assert_eq!(s * DVec4::new(1.0, 4.0, 2.0, 1.0), DVec4::ZERO);
/// ```
pub fn shadow_matrix_f64(plane: DVec4, light: DVec4) -> DMat4 {
    let d = dot4_f64(plane, light);
    let col = |j: usize| {
        let pj = plane[j];
        let mut c = DVec4::new(
            -(light.x * pj),
            -(light.y * pj),
            -(light.z * pj),
            -(light.w * pj),
        );
        c[j] = d - light[j] * pj;
        c
    };
    DMat4::from_cols(col(0), col(1), col(2), col(3))
}

/// The plane's sign chosen so that the light is on its positive side: `P` if `P.L > 0`, `-P` if `P.L < 0`.
///
/// `None` when `P.L = 0` (the light lies in the plane, or a directional
/// light is parallel to it: no shadow) or is NaN. Values of `P.L` that are
/// merely tiny are kept: the shadow is valid but stretched far away.
///
/// ```
/// use illume_math::Vec4;
/// let lamp = Vec4::new(0.0, 4.0, 0.0, 1.0);
/// assert_eq!(illume_shadow::orient_plane(-Vec4::Y, lamp), Some(Vec4::Y));
/// assert_eq!(illume_shadow::orient_plane(Vec4::Y, Vec4::new(1.0, 0.0, 0.0, 1.0)), None);
/// ```
pub fn orient_plane(plane: Vec4, light: Vec4) -> Option<Vec4> {
    let d = dot4(plane, light);
    if d > 0.0 {
        Some(plane)
    } else if d < 0.0 {
        Some(-plane)
    } else {
        None
    }
}

/// [`orient_plane`] in `f64`: `P` if `P.L > 0`, `-P` if `P.L < 0`, `None` if `P.L` is 0 or NaN.
pub fn orient_plane_f64(plane: DVec4, light: DVec4) -> Option<DVec4> {
    let d = dot4_f64(plane, light);
    if d > 0.0 {
        Some(plane)
    } else if d < 0.0 {
        Some(-plane)
    } else {
        None
    }
}

/// [`shadow_matrix`] of the [oriented](orient_plane) plane: `S` with `P.L > 0`, or `None` when `P.L = 0`.
///
/// ```
/// use illume_math::Vec4;
/// let lamp = Vec4::new(0.0, 4.0, 0.0, 1.0);
/// let s = illume_shadow::oriented_shadow_matrix(-Vec4::Y, lamp).unwrap();
/// assert_eq!(s, illume_shadow::shadow_matrix(Vec4::Y, lamp));
/// ```
pub fn oriented_shadow_matrix(plane: Vec4, light: Vec4) -> Option<Mat4> {
    orient_plane(plane, light).map(|p| shadow_matrix(p, light))
}

/// [`shadow_matrix_f64`] of the [oriented](orient_plane_f64) plane, or `None` when `P.L = 0`.
pub fn oriented_shadow_matrix_f64(plane: DVec4, light: DVec4) -> Option<DMat4> {
    orient_plane_f64(plane, light).map(|p| shadow_matrix_f64(p, light))
}

/// The homogeneous image `S X = (P.L) X - (P.X) L` of the homogeneous point `X`, without building `S`.
///
/// Component `i` is `(P.L) X_i - (P.X) L_i` with both dots from [`dot4`].
/// The same projective map as `shadow_matrix(plane, light) * point` (the two
/// may differ by rounding). No orientation is applied; see the crate docs
/// for the meaning of the sign of `w`.
///
/// ```
/// use illume_math::Vec4;
/// let img = illume_shadow::project(Vec4::Y, Vec4::new(0.0, 4.0, 0.0, 1.0), Vec4::new(1.0, 2.0, 0.0, 1.0));
/// assert_eq!(img, Vec4::new(4.0, 0.0, 0.0, 2.0));
/// ```
pub fn project(plane: Vec4, light: Vec4, point: Vec4) -> Vec4 {
    let d = dot4(plane, light);
    let px = dot4(plane, point);
    Vec4::new(
        d * point.x - px * light.x,
        d * point.y - px * light.y,
        d * point.z - px * light.z,
        d * point.w - px * light.w,
    )
}

/// [`project`] in `f64`: `S X = (P.L) X - (P.X) L`.
pub fn project_f64(plane: DVec4, light: DVec4, point: DVec4) -> DVec4 {
    let d = dot4_f64(plane, light);
    let px = dot4_f64(plane, point);
    DVec4::new(
        d * point.x - px * light.x,
        d * point.y - px * light.y,
        d * point.z - px * light.z,
        d * point.w - px * light.w,
    )
}

/// Where a vertex's shadow lands, from the sign of the image's `w'` (plane oriented so `P.L > 0`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ShadowPoint {
    /// `w' > 0`: the point `xyz' / w'` on the plane.
    Finite(Vec3),
    /// `w' = 0`: the vertex is at the light's height; the image is the point
    /// at infinity in direction `xyz'` (GL draws the shadow stretched towards
    /// it and cut by the frustum).
    AtInfinity(Vec3),
    /// `w' < 0` (or NaN): the vertex is above a point light, on the far side
    /// from the plane; `xyz' / w'` is the "anti-shadow" point, which GL's
    /// clipping removes (the clip-space `w` of such an image is negative
    /// wherever the anti-shadow would be in front of the camera).
    Clipped(Vec3),
}

/// Classifies the homogeneous image `image = S X` by the sign of its `w` (see [`ShadowPoint`]).
///
/// ```
/// use illume_math::{Vec3, Vec4};
/// use illume_shadow::{ShadowPoint, classify};
/// assert_eq!(classify(Vec4::new(2.0, 0.0, 4.0, 2.0)), ShadowPoint::Finite(Vec3::new(1.0, 0.0, 2.0)));
/// assert_eq!(classify(Vec4::new(1.0, 0.0, 0.0, 0.0)), ShadowPoint::AtInfinity(Vec3::X));
/// assert!(matches!(classify(Vec4::new(1.0, 0.0, 0.0, -1.0)), ShadowPoint::Clipped(_)));
/// ```
pub fn classify(image: Vec4) -> ShadowPoint {
    let w = image.w;
    let xyz = image.truncate();
    if w > 0.0 {
        ShadowPoint::Finite(xyz / w)
    } else if w == 0.0 {
        ShadowPoint::AtInfinity(xyz)
    } else {
        ShadowPoint::Clipped(xyz / w)
    }
}

/// The shadow of the vertex `point` (`w = 1`) on `plane` from `light`: orient, [`project`], [`classify`].
///
/// `None` when the light lies in the plane (`P.L = 0`, see [`orient_plane`]).
/// The plane's sign does not matter: `plane` and `-plane` give the same result.
///
/// ```
/// use illume_math::{Vec3, Vec4};
/// use illume_shadow::{ShadowPoint, shadow_point};
/// let lamp = Vec4::new(0.0, 4.0, 0.0, 1.0);
/// assert!(matches!(shadow_point(Vec4::Y, lamp, Vec3::new(1.0, 4.0, 0.0)), Some(ShadowPoint::AtInfinity(_))));
/// assert!(matches!(shadow_point(Vec4::Y, lamp, Vec3::new(1.0, 5.0, 0.0)), Some(ShadowPoint::Clipped(_))));
/// ```
pub fn shadow_point(plane: Vec4, light: Vec4, point: Vec3) -> Option<ShadowPoint> {
    let p = orient_plane(plane, light)?;
    Some(classify(project(p, light, point.extend(1.0))))
}

//! The camera view's controls: orbiting `gluLookAt`'s eye about its centre and zooming.

/// Whether `gluLookAt(eye, center, (0, 1, 0))` is valid: the eye away from the centre
/// and the view direction not parallel to up (the scene format's rule).
pub(crate) fn valid(eye: [f32; 3], center: [f32; 3]) -> bool {
    let d = [eye[0] - center[0], eye[1] - center[1], eye[2] - center[2]];
    let horizontal = d[0] * d[0] + d[2] * d[2];
    horizontal > 1e-6 && d.iter().all(|v| v.is_finite())
}

fn round2(v: f64) -> f32 {
    ((v * 100.0).round() / 100.0) as f32
}

/// The eye moved about `center` by `azimuth` degrees about the world's y axis and
/// `elevation` degrees up, at the same distance, kept within 85 degrees of the horizon;
/// rounded to 0.01 so that the panel's numbers are the state.
pub(crate) fn orbit(eye: [f32; 3], center: [f32; 3], azimuth: f64, elevation: f64) -> [f32; 3] {
    let d: Vec<f64> = (0..3).map(|i| f64::from(eye[i] - center[i])).collect();
    let r = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
    if r == 0.0 {
        return eye;
    }
    let az = d[0].atan2(d[2]) + azimuth.to_radians();
    let el =
        ((d[1] / r).asin() + elevation.to_radians()).clamp(-85f64.to_radians(), 85f64.to_radians());
    let new = [
        f64::from(center[0]) + r * el.cos() * az.sin(),
        f64::from(center[1]) + r * el.sin(),
        f64::from(center[2]) + r * el.cos() * az.cos(),
    ];
    let out = new.map(round2);
    if valid(out, center) { out } else { eye }
}

/// The eye moved towards (`factor` < 1) or away from the centre, its distance kept in
/// 1.5..=25.
pub(crate) fn zoom(eye: [f32; 3], center: [f32; 3], factor: f64) -> [f32; 3] {
    let d: Vec<f64> = (0..3).map(|i| f64::from(eye[i] - center[i])).collect();
    let r = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
    if r == 0.0 || !factor.is_finite() || factor <= 0.0 {
        return eye;
    }
    let scale = (r * factor).clamp(1.5, 25.0) / r;
    let out = [0, 1, 2].map(|i| round2(f64::from(center[i]) + d[i] * scale));
    if valid(out, center) { out } else { eye }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn orbit_keeps_the_distance_and_zoom_changes_it() {
        let eye = orbit([0.0, 0.0, 5.0], [0.0; 3], 90.0, 0.0);
        assert_eq!(eye, [5.0, 0.0, 0.0]);
        let up = orbit([0.0, 0.0, 5.0], [0.0; 3], 0.0, 200.0);
        assert!(up[1] > 4.9 && up[1] < 5.0, "clamped below the pole: {up:?}");
        assert_eq!(zoom([0.0, 0.0, 5.0], [0.0; 3], 0.5), [0.0, 0.0, 2.5]);
        assert_eq!(zoom([0.0, 0.0, 5.0], [0.0; 3], 0.01), [0.0, 0.0, 1.5]);
        assert!(
            !valid([0.0, 3.0, 0.0], [0.0; 3]),
            "looking straight down is parallel to up"
        );
    }
}

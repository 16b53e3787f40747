//! The speed-against-error plot: one point per variant and scene, each scene's Pareto front
//! drawn as a line through its filled points.
//!
//! Text is drawn with plotters' `ab_glyph` feature and the Inconsolata font embedded in
//! xtask (SIL Open Font License, `font/LICENSE-Inconsolata.txt`): no system fonts needed.
//! The PNG is written through image 0.25.

use std::path::Path;

use anyhow::Context as _;
use plotters::prelude::*;

/// One point of the plot.
#[derive(Clone, Debug)]
pub struct Point {
    /// Scene name (one colour per scene).
    pub scene: String,
    /// Variant label (shown next to Pareto points).
    pub label: String,
    /// Milliseconds per frame.
    pub ms: f64,
    /// Mean error in 8-bit levels.
    pub error: f64,
}

/// Errors below this are drawn at it (the plot's error axis is logarithmic).
pub const ERROR_FLOOR: f64 = 1e-4;

static FONT: &[u8] = include_bytes!("font/Inconsolata.otf");

/// Indices of the points no other point beats in both time and error (ties kept).
pub fn pareto(points: &[(f64, f64)]) -> Vec<usize> {
    (0..points.len())
        .filter(|&i| {
            let (t, e) = points[i];
            !points
                .iter()
                .any(|&(t2, e2)| (t2 <= t && e2 <= e) && (t2 < t || e2 < e))
        })
        .collect()
}

/// Draws `points` to `out` (PNG, `width x height`).
pub fn draw(points: &[Point], out: &Path, width: u32, height: u32) -> anyhow::Result<()> {
    // Registering twice (a second report in one process) replaces the same font.
    plotters::style::register_font("sans-serif", FontStyle::Normal, FONT)
        .map_err(|_| anyhow::anyhow!("the embedded font does not parse"))?;
    let mut buf = vec![0u8; (width * height * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut buf, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_error)?;
        let (t0, t1) = bounds(points.iter().map(|p| p.ms));
        let (e0, e1) = bounds(points.iter().map(|p| p.error.max(ERROR_FLOOR)));
        let mut chart = ChartBuilder::on(&root)
            .caption(
                "illume: time against error (512x512, one thread)",
                ("sans-serif", 22),
            )
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d((t0..t1).log_scale(), (e0..e1).log_scale())
            .map_err(plot_error)?;
        chart
            .configure_mesh()
            .x_desc("ms per frame (median)")
            .y_desc("mean error vs f64 phong (8-bit levels)")
            .label_style(("sans-serif", 14))
            .axis_desc_style(("sans-serif", 16))
            .draw()
            .map_err(plot_error)?;
        let mut scenes: Vec<&str> = Vec::new();
        for p in points {
            if !scenes.contains(&p.scene.as_str()) {
                scenes.push(&p.scene);
            }
        }
        for (k, scene) in scenes.iter().enumerate() {
            let color = Palette99::pick(k).to_rgba();
            let mine: Vec<&Point> = points.iter().filter(|p| p.scene == *scene).collect();
            let xy: Vec<(f64, f64)> = mine
                .iter()
                .map(|p| (p.ms, p.error.max(ERROR_FLOOR)))
                .collect();
            let mut front = pareto(&xy);
            front.sort_by(|&a, &b| xy[a].0.total_cmp(&xy[b].0));
            chart
                .draw_series(xy.iter().map(|&c| Circle::new(c, 4, color.stroke_width(1))))
                .map_err(plot_error)?;
            chart
                .draw_series(LineSeries::new(
                    front.iter().map(|&i| xy[i]),
                    color.stroke_width(2),
                ))
                .map_err(plot_error)?
                .label(*scene)
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                });
            chart
                .draw_series(front.iter().map(|&i| {
                    EmptyElement::at(xy[i])
                        + Circle::new((0, 0), 5, color.filled())
                        + Text::new(
                            mine[i].label.clone(),
                            (6, -12),
                            ("sans-serif", 12).into_font().color(&color),
                        )
                }))
                .map_err(plot_error)?;
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 14))
            .draw()
            .map_err(plot_error)?;
        root.present().map_err(plot_error)?;
    }
    let img = image::RgbImage::from_raw(width, height, buf).context("plot buffer size")?;
    img.save(out)
        .with_context(|| format!("writing {}", out.display()))?;
    Ok(())
}

/// A log-axis range around the values, padded by 20% each way.
fn bounds(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values.fold((f64::INFINITY, 0.0f64), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    });
    if lo.is_finite() && hi > 0.0 {
        (lo / 1.25, hi * 1.25)
    } else {
        (ERROR_FLOOR, 1.0)
    }
}

fn plot_error<E: std::fmt::Debug>(e: E) -> anyhow::Error {
    anyhow::anyhow!("drawing the plot: {e:?}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pareto_keeps_the_points_nothing_beats() {
        let pts = [(1.0, 5.0), (2.0, 1.0), (3.0, 3.0), (4.0, 0.5), (1.0, 6.0)];
        assert_eq!(pareto(&pts), vec![0, 1, 3]);
    }

    #[test]
    fn the_plot_draws_with_the_embedded_font() {
        let dir = std::env::temp_dir().join(format!("illume-plot-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let out = dir.join("plot.png");
        let points: Vec<Point> = (0..4)
            .map(|k| Point {
                scene: if k % 2 == 0 { "a" } else { "b" }.to_string(),
                label: format!("v{k}"),
                ms: 1.0 + k as f64,
                error: 10f64.powi(-k),
            })
            .collect();
        draw(&points, &out, 400, 300).unwrap();
        let img = image::open(&out).unwrap().to_rgb8();
        assert_eq!(img.dimensions(), (400, 300));
        // Text and markers make non-white pixels in the caption's band too.
        let dark = img
            .pixels()
            .filter(|p| p.0.iter().all(|&c| c < 100))
            .count();
        assert!(dark > 500, "{dark} dark pixels");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

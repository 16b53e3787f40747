//! The speed-against-error plot: one panel per scene (small multiples), one point per
//! variant, each scene's Pareto front drawn as a line through its filled, labelled points.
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

/// Draws `points` to `out` (PNG, `width x height`): one panel per scene (small multiples,
/// so that no scene's labels fall on another's), each with its points as rings, its
/// Pareto front as a line through filled dots, and a label for each front point placed
/// where it overlaps no other label (a front point with no free place is numbered
/// instead, and listed under the panel).
pub fn draw(points: &[Point], out: &Path, width: u32, height: u32) -> anyhow::Result<()> {
    // Registering twice (a second report in one process) replaces the same font.
    plotters::style::register_font("sans-serif", FontStyle::Normal, FONT)
        .map_err(|_| anyhow::anyhow!("the embedded font does not parse"))?;
    let mut buf = vec![0u8; (width * height * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut buf, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_error)?;
        let root = root
            .titled(
                "illume: time against error (512x512, one thread)",
                ("sans-serif", 22),
            )
            .map_err(plot_error)?;
        let mut scenes: Vec<&str> = Vec::new();
        for p in points {
            if !scenes.contains(&p.scene.as_str()) {
                scenes.push(&p.scene);
            }
        }
        let cols = scenes.len().clamp(1, 3);
        let rows = scenes.len().div_ceil(cols).max(1);
        let panels = root.split_evenly((rows, cols));
        // One axis range for all panels, so that they compare at a glance.
        let (t0, t1) = bounds(points.iter().map(|p| p.ms));
        let (e0, e1) = bounds(points.iter().map(|p| p.error.max(ERROR_FLOOR)));
        for ((k, scene), area) in scenes.iter().enumerate().zip(panels.iter()) {
            let color = Palette99::pick(k).to_rgba();
            let mut chart = ChartBuilder::on(area)
                .caption(*scene, ("sans-serif", 16))
                .margin(8)
                .margin_bottom(20)
                .x_label_area_size(34)
                .y_label_area_size(56)
                .build_cartesian_2d(
                    (t0..t1).log_scale().with_key_points(ticks(t0, t1)),
                    (e0..e1).log_scale(),
                )
                .map_err(plot_error)?;
            chart
                .configure_mesh()
                .x_desc("ms per frame (median)")
                .y_desc("mean error (levels)")
                .x_labels(12)
                .y_labels(8)
                .x_label_formatter(&|v| format_tick(*v))
                .y_label_formatter(&|v| format_tick(*v))
                .label_style(("sans-serif", 11))
                .axis_desc_style(("sans-serif", 12))
                .draw()
                .map_err(plot_error)?;
            let mine: Vec<&Point> = points.iter().filter(|p| p.scene == *scene).collect();
            let xy: Vec<(f64, f64)> = mine
                .iter()
                .map(|p| (p.ms, p.error.max(ERROR_FLOOR)))
                .collect();
            let mut front = pareto(&xy);
            front.sort_by(|&a, &b| xy[a].0.total_cmp(&xy[b].0));
            chart
                .draw_series(
                    xy.iter()
                        .map(|&c| Circle::new(c, 3, color.mix(0.5).stroke_width(1))),
                )
                .map_err(plot_error)?;
            chart
                .draw_series(LineSeries::new(
                    front.iter().map(|&i| xy[i]),
                    color.stroke_width(2),
                ))
                .map_err(plot_error)?;
            // Labels: the first free place of four around the dot, in pixels.
            let (px, py) = chart.plotting_area().get_pixel_range();
            let placed = place_labels(
                (px.start, py.start, px.end, py.end),
                &front
                    .iter()
                    .map(|&i| (chart.backend_coord(&xy[i]), mine[i].label.as_str()))
                    .collect::<Vec<_>>(),
            );
            let mut unplaced = Vec::new();
            for (n, (&i, place)) in front.iter().zip(&placed).enumerate() {
                let text = match place {
                    Some(_) => mine[i].label.clone(),
                    None => {
                        unplaced.push(format!("{}: {}", n + 1, mine[i].label));
                        format!("{}", n + 1)
                    }
                };
                let (dx, dy) = place.unwrap_or((6, -6));
                chart
                    .draw_series(std::iter::once(
                        EmptyElement::at(xy[i])
                            + Circle::new((0, 0), 4, color.filled())
                            + Text::new(
                                text,
                                (dx, dy),
                                ("sans-serif", 11).into_font().color(&BLACK),
                            ),
                    ))
                    .map_err(plot_error)?;
            }
            if !unplaced.is_empty() {
                area.draw(&Text::new(
                    unplaced.join("; "),
                    (60, area.dim_in_pixel().1 as i32 - 14),
                    ("sans-serif", 10).into_font().color(&BLACK),
                ))
                .map_err(plot_error)?;
            }
        }
        root.present().map_err(plot_error)?;
    }
    let img = image::RgbImage::from_raw(width, height, buf).context("plot buffer size")?;
    img.save(out)
        .with_context(|| format!("writing {}", out.display()))?;
    Ok(())
}

/// A tick value without trailing noise: `0.0001`, `0.5`, `3`, `20`.
/// A pixel box `(x0, y0, x1, y1)`.
type Box2 = (i32, i32, i32, i32);

fn format_tick(v: f64) -> String {
    if v >= 1.0 {
        format!("{v:.0}")
    } else {
        let s = format!("{v:.4}");
        s.trim_end_matches('0').to_string()
    }
}

/// The x axis's ticks: 1, 2 and 5 times each power of ten within `lo..hi`.
fn ticks(lo: f64, hi: f64) -> Vec<f64> {
    let mut t = Vec::new();
    let mut p = 10f64.powf(lo.log10().floor());
    while p <= hi {
        t.extend(
            [p, 2.0 * p, 5.0 * p]
                .into_iter()
                .filter(|v| (lo..=hi).contains(v)),
        );
        p *= 10.0;
    }
    t
}

/// Where to put each label (pixel offset from its dot), or `None` when all four places
/// around the dot leave the plotting area `bounds` (x0, y0, x1, y1) or overlap an earlier
/// label or another dot. Text is 11 px Inconsolata: about 6 px a character, 12 px high.
fn place_labels(bounds: Box2, dots: &[((i32, i32), &str)]) -> Vec<Option<(i32, i32)>> {
    let overlaps = |a: &Box2, b: &Box2| a.0 < b.2 && b.0 < a.2 && a.1 < b.3 && b.1 < a.3;
    let dot_boxes: Vec<Box2> = dots
        .iter()
        .map(|&((x, y), _)| (x - 5, y - 5, x + 5, y + 5))
        .collect();
    let mut taken: Vec<Box2> = Vec::new();
    dots.iter()
        .map(|&((x, y), label)| {
            let w = 6 * label.chars().count() as i32;
            let places = [(7, -15), (7, 3), (-w - 7, -15), (-w - 7, 3)];
            let free = places.into_iter().find(|&(dx, dy)| {
                let b = (x + dx, y + dy, x + dx + w, y + dy + 12);
                let inside =
                    b.0 >= bounds.0 && b.1 >= bounds.1 && b.2 <= bounds.2 && b.3 <= bounds.3;
                inside && !taken.iter().chain(&dot_boxes).any(|t| overlaps(&b, t))
            });
            if let Some((dx, dy)) = free {
                taken.push((x + dx, y + dy, x + dx + w, y + dy + 12));
            }
            free
        })
        .collect()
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

#[cfg(test)]
mod placement {
    use super::place_labels;

    /// Labels never overlap each other or a dot; crowded ones are left unplaced.
    #[test]
    fn labels_are_placed_without_overlap() {
        let dots: Vec<((i32, i32), &str)> = (0..12)
            .map(|k| ((100 + 4 * k, 100 - 3 * k), "gouraud 64x32"))
            .collect();
        let placed = place_labels((0, 0, 1000, 1000), &dots);
        let boxes: Vec<(i32, i32, i32, i32)> = dots
            .iter()
            .zip(&placed)
            .filter_map(|(&((x, y), l), p)| {
                p.map(|(dx, dy)| (x + dx, y + dy, x + dx + 6 * l.len() as i32, y + dy + 12))
            })
            .collect();
        assert!(!boxes.is_empty() && boxes.len() < dots.len(), "{placed:?}");
        for (i, a) in boxes.iter().enumerate() {
            for b in &boxes[i + 1..] {
                assert!(
                    !(a.0 < b.2 && b.0 < a.2 && a.1 < b.3 && b.1 < a.3),
                    "{a:?} {b:?}"
                );
            }
        }
    }
}

//! PNG line plots (plotters, with the DejaVu font embedded so that no system font is needed).

use std::path::Path;
use std::sync::Once;

use plotters::prelude::*;

use super::vtu::OutputError;

pub struct Series<'a> {
    pub label: &'a str,
    pub points: &'a [(f64, f64)],
}

fn register_font() {
    static FONT: Once = Once::new();
    // plotters keeps its font registry process-wide; registering the same bytes once is enough.
    FONT.call_once(|| {
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, dejavu::sans::regular());
    });
}

/// Writes a `width` x `height` PNG with one line per series.
pub fn line_plot(path: &Path, title: &str, x_label: &str, y_label: &str, series: &[Series<'_>], size: (u32, u32)) -> Result<(), OutputError> {
    register_font();
    let err = |e: String| OutputError::Format { path: path.into(), message: format!("plot: {e}") };
    let all = series.iter().flat_map(|s| s.points.iter());
    let (mut x0, mut x1, mut y0, mut y1) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
    for (x, y) in all {
        x0 = x0.min(*x);
        x1 = x1.max(*x);
        y0 = y0.min(*y);
        y1 = y1.max(*y);
    }
    if !(x0.is_finite() && y0.is_finite()) {
        return Err(err("no finite data".into()));
    }
    let pad = |a: f64, b: f64| if b > a { 0.05 * (b - a) } else { 0.5 * a.abs().max(1.0) };
    let (px, py) = (pad(x0, x1), pad(y0, y1));
    let root = BitMapBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(e.to_string()))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 22))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d((x0 - px)..(x1 + px), (y0 - py)..(y1 + py))
        .map_err(|e| err(e.to_string()))?;
    chart.configure_mesh().x_desc(x_label).y_desc(y_label).x_label_formatter(&|v| tick(*v)).y_label_formatter(&|v| tick(*v)).draw().map_err(|e| err(e.to_string()))?;
    for (i, s) in series.iter().enumerate() {
        let color = Palette99::pick(i).to_rgba();
        chart
            .draw_series(LineSeries::new(s.points.iter().copied(), color.stroke_width(2)))
            .map_err(|e| err(e.to_string()))?
            .label(s.label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2)));
    }
    chart.configure_series_labels().background_style(WHITE.mix(0.8)).border_style(BLACK).draw().map_err(|e| err(e.to_string()))?;
    root.present().map_err(|e| err(e.to_string()))?;
    Ok(())
}

/// An axis tick's text: plain with up to four decimals in [1e-3, 1e5), else in exponent form
/// (plotters' default prints a wear of 3e-5 mm as 0.0, or twice as 0.00003).
fn tick(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 || (1e-3..1e5).contains(&a) {
        let s = format!("{v:.4}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        format!("{v:.2e}")
    }
}

/// Colour of `t` in [0, 1] on the viridis scale.
fn viridis(t: f64) -> RGBColor {
    use plotters::style::colors::colormaps::{ColorMap, ViridisRGB};
    ViridisRGB.get_color(t.clamp(0.0, 1.0))
}

/// A deformed mesh: every quadrilateral filled by its value on a viridis scale (the range is in
/// the caption), thin outlines, and `tools` drawn as black polylines. `window` = (x0, x1, y0, y1)
/// in mm; the scale is the same in x and y (the window grows to the picture's aspect).
pub fn mesh_plot(path: &Path, title: &str, quads: &[[(f64, f64); 4]], values: &[f64], tools: &[Vec<(f64, f64)>], window: (f64, f64, f64, f64), size: (u32, u32)) -> Result<(), OutputError> {
    register_font();
    let err = |e: String| OutputError::Format { path: path.into(), message: format!("plot: {e}") };
    if quads.len() != values.len() || quads.is_empty() {
        return Err(err("one value per element needed".into()));
    }
    let (lo, hi) = values.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(*v), b.max(*v)));
    let span = if hi > lo { hi - lo } else { 1.0 };
    let (mut x0, mut x1, mut y0, mut y1) = window;
    // Equal scales: widen the short side of the window to the plot area's aspect.
    let (pw, ph) = (size.0 as f64 - 90.0, size.1 as f64 - 90.0);
    let (wx, wy) = (x1 - x0, y1 - y0);
    if wx / wy < pw / ph {
        let grow = (wy * pw / ph - wx) / 2.0;
        (x0, x1) = (x0 - grow, x1 + grow);
    } else {
        let grow = (wx * ph / pw - wy) / 2.0;
        (y0, y1) = (y0 - grow, y1 + grow);
    }
    let root = BitMapBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(e.to_string()))?;
    let caption = format!("{title} (from {lo:.3} to {hi:.3})");
    let mut chart = ChartBuilder::on(&root)
        .caption(caption, ("sans-serif", 20))
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(50)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|e| err(e.to_string()))?;
    chart.configure_mesh().disable_mesh().x_desc("x [mm]").y_desc("y [mm]").draw().map_err(|e| err(e.to_string()))?;
    chart
        .draw_series(quads.iter().zip(values).map(|(q, v)| Polygon::new(q.to_vec(), viridis((v - lo) / span).filled())))
        .map_err(|e| err(e.to_string()))?;
    chart
        .draw_series(quads.iter().map(|q| PathElement::new(vec![q[0], q[1], q[2], q[3], q[0]], BLACK.mix(0.3).stroke_width(1))))
        .map_err(|e| err(e.to_string()))?;
    for t in tools {
        chart.draw_series(std::iter::once(PathElement::new(t.clone(), BLACK.stroke_width(2)))).map_err(|e| err(e.to_string()))?;
    }
    root.present().map_err(|e| err(e.to_string()))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::tick;

    #[test]
    fn ticks_keep_small_wear_values_apart() {
        assert_eq!(tick(3e-5), "3.00e-5");
        assert_eq!(tick(2.5e-5), "2.50e-5");
        assert_eq!(tick(0.0), "0");
        assert_eq!(tick(2.5), "2.5");
        assert_eq!(tick(-100.0), "-100");
        assert_eq!(tick(2e5), "2.00e5");
    }
}

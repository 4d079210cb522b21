//! Report plots as SVG, drawn with `plotters`: line charts (one series per curve, optional log
//! axes) and grouped bar charts, with titled and labelled axes, a legend and a caption-ready
//! title. The demo page embeds them; nothing here computes the data.
//!
//! Text goes into the SVG as `<text>` (no font is rasterized here: the browser lays it out), so
//! the plots stay sharp at any zoom and need no embedded font.
use plotters::coord::Shift;
use plotters::prelude::*;

/// One curve: `(x, y)` points in drawing order; points with a non-finite coordinate, or a
/// non-positive one on a log axis, are left out (and break the line there).
#[derive(Clone, Debug)]
pub struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
}

/// A line chart.
#[derive(Clone, Debug)]
pub struct LineChart {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub log_x: bool,
    pub log_y: bool,
    pub series: Vec<Series>,
}

/// Grouped bars: one group per `groups` entry, one bar per series in each group
/// (`values[series][group]`).
#[derive(Clone, Debug)]
pub struct BarChart {
    pub title: String,
    pub y_label: String,
    pub groups: Vec<String>,
    pub series: Vec<String>,
    pub values: Vec<Vec<f64>>,
}

/// Plot size in CSS pixels.
pub const WIDTH: u32 = 640;
pub const HEIGHT: u32 = 400;

/// The series colours (colour-blind safe, Okabe–Ito).
const PALETTE: [RGBColor; 7] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(0, 0, 0),
];

fn colour(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

type PlotResult<T> = Result<T, String>;

fn err<E: std::fmt::Display>(e: E) -> String {
    format!("plot: {e}")
}

/// The range that holds every kept value, padded (by 5 % of the span, or a factor 1.25 on a log axis).
fn range(values: impl Iterator<Item = f64>, log: bool) -> Option<(f64, f64)> {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite() && (!log || *v > 0.0)) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if lo > hi {
        return None;
    }
    if log {
        return Some((lo / 1.25, hi * 1.25));
    }
    let pad = if hi > lo { 0.05 * (hi - lo) } else { lo.abs().max(1.0) * 0.5 };
    Some((lo - pad, hi + pad))
}

fn kept(p: &(f64, f64), log_x: bool, log_y: bool) -> bool {
    p.0.is_finite() && p.1.is_finite() && (!log_x || p.0 > 0.0) && (!log_y || p.1 > 0.0)
}

/// Runs of consecutive kept points (a dropped point breaks the line).
fn runs(points: &[(f64, f64)], log_x: bool, log_y: bool) -> Vec<Vec<(f64, f64)>> {
    let mut out: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
    for p in points {
        if kept(p, log_x, log_y) {
            out.last_mut().expect("non-empty").push(*p);
        } else if !out.last().expect("non-empty").is_empty() {
            out.push(Vec::new());
        }
    }
    out.retain(|r| !r.is_empty());
    out
}

/// Ticks of a log axis over `[lo, hi]` (lo > 0): 1, 2 and 5 times each power of ten, thinned to
/// powers of ten when the range spans more than three decades.
fn log_ticks(lo: f64, hi: f64) -> Vec<f64> {
    if !(lo > 0.0 && hi > lo) {
        return Vec::new();
    }
    let (k0, k1) = (lo.log10().floor() as i32, hi.log10().ceil() as i32);
    let steps: &[f64] = if k1 - k0 > 3 { &[1.0] } else { &[1.0, 2.0, 5.0] };
    (k0..=k1).flat_map(|k| steps.iter().map(move |m| m * 10f64.powi(k))).filter(|v| (lo..=hi).contains(v)).collect()
}

/// A tick label: integers as such, others to 3 significant digits without trailing zeros,
/// tiny or huge magnitudes in exponent form.
fn tick(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 {
        return "0".into();
    }
    if !(1e-3..1e6).contains(&a) {
        return format!("{v:.1e}");
    }
    if v == v.round() {
        return format!("{v:.0}");
    }
    let digits = (2 - a.log10().floor() as i32).max(0) as usize;
    let t = format!("{v:.digits$}");
    t.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// The chart as an SVG document.
pub fn line_chart_svg(c: &LineChart) -> PlotResult<String> {
    let all = || c.series.iter().flat_map(|s| s.points.iter()).filter(|p| kept(p, c.log_x, c.log_y));
    let (x0, x1) = range(all().map(|p| p.0), c.log_x).ok_or_else(|| format!("plot '{}': no finite points", c.title))?;
    let (y0, y1) = range(all().map(|p| p.1), c.log_y).ok_or_else(|| format!("plot '{}': no finite points", c.title))?;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (WIDTH, HEIGHT)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        // Four coordinate types (linear/log per axis): one generic body.
        // Four coordinate types (linear/log per axis): one generic body. Log axes get 1-2-5
        // ticks (plotters' own log axis labels powers of ten only).
        let (lx, ly) = (log_ticks(x0, x1), log_ticks(y0, y1));
        match (c.log_x, c.log_y) {
            (false, false) => draw_lines(&root, c, x0..x1, y0..y1)?,
            (true, false) => draw_lines(&root, c, (x0..x1).log_scale().with_key_points(lx), y0..y1)?,
            (false, true) => draw_lines(&root, c, x0..x1, (y0..y1).log_scale().with_key_points(ly))?,
            (true, true) => draw_lines(&root, c, (x0..x1).log_scale().with_key_points(lx), (y0..y1).log_scale().with_key_points(ly))?,
        }
        root.present().map_err(err)?;
    }
    Ok(svg)
}

fn draw_lines<X, Y>(root: &DrawingArea<SVGBackend<'_>, Shift>, c: &LineChart, x: X, y: Y) -> PlotResult<()>
where
    X: plotters::coord::ranged1d::AsRangedCoord<Value = f64>,
    Y: plotters::coord::ranged1d::AsRangedCoord<Value = f64>,
    X::CoordDescType: plotters::coord::ranged1d::ValueFormatter<f64>,
    Y::CoordDescType: plotters::coord::ranged1d::ValueFormatter<f64>,
{
    let mut chart = ChartBuilder::on(root)
        .caption(&c.title, ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(44)
        .y_label_area_size(64)
        .build_cartesian_2d(x, y)
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_labels(10)
        .y_labels(10)
        .x_label_formatter(&|v| tick(*v))
        .y_label_formatter(&|v| tick(*v))
        .x_desc(c.x_label.as_str())
        .y_desc(c.y_label.as_str())
        .label_style(("sans-serif", 13))
        .axis_desc_style(("sans-serif", 14))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(err)?;
    for (i, s) in c.series.iter().enumerate() {
        let col = colour(i);
        let mut first = true;
        for run in runs(&s.points, c.log_x, c.log_y) {
            let line = chart.draw_series(LineSeries::new(run.iter().copied(), col.stroke_width(2))).map_err(err)?;
            if first {
                line.label(s.label.as_str()).legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], col.stroke_width(2)));
                first = false;
            }
            chart.draw_series(run.iter().map(|&p| Circle::new(p, 3, col.filled()))).map_err(err)?;
        }
    }
    chart
        .configure_series_labels()
        .position(legend_corner(c))
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(180, 180, 180))
        .label_font(("sans-serif", 13))
        .draw()
        .map_err(err)?;
    Ok(())
}

/// The corner of the plot area the legend covers least data in: points counted in a box of 40 %
/// × 35 % of the axes at each corner (in axis units, log where the axis is).
fn legend_corner(c: &LineChart) -> SeriesLabelPosition {
    let tx = |v: f64| if c.log_x { v.log10() } else { v };
    let ty = |v: f64| if c.log_y { v.log10() } else { v };
    let pts: Vec<(f64, f64)> = c.series.iter().flat_map(|s| s.points.iter()).filter(|p| kept(p, c.log_x, c.log_y)).map(|p| (tx(p.0), ty(p.1))).collect();
    let span = |f: &dyn Fn(&(f64, f64)) -> f64| {
        let (lo, hi) = pts.iter().map(f).fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
        (lo, (hi - lo).max(1e-300))
    };
    let ((x0, dx), (y0, dy)) = (span(&|p| p.0), span(&|p| p.1));
    let count = |right: bool, top: bool| {
        pts.iter()
            .filter(|p| {
                let (u, v) = ((p.0 - x0) / dx, (p.1 - y0) / dy);
                (if right { u >= 0.6 } else { u <= 0.4 }) && (if top { v >= 0.65 } else { v <= 0.35 })
            })
            .count()
    };
    // Ties keep the conventional upper right first.
    [(true, true, SeriesLabelPosition::UpperRight), (false, true, SeriesLabelPosition::UpperLeft), (true, false, SeriesLabelPosition::LowerRight), (false, false, SeriesLabelPosition::LowerLeft)]
        .into_iter()
        .min_by_key(|(r, t, _)| count(*r, *t))
        .map(|(_, _, p)| p)
        .expect("four corners")
}

/// The bar chart as an SVG document (a linear y axis from 0).
pub fn bar_chart_svg(c: &BarChart) -> PlotResult<String> {
    let ns = c.series.len();
    if ns == 0 || c.groups.is_empty() || c.values.len() != ns || c.values.iter().any(|v| v.len() != c.groups.len()) {
        return Err(format!("plot '{}': values must be [series][group]", c.title));
    }
    let top = c.values.iter().flatten().copied().filter(|v| v.is_finite()).fold(0.0f64, f64::max);
    let top = if top > 0.0 { top * 1.12 } else { 1.0 };
    let groups = c.groups.clone();
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (WIDTH, HEIGHT)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        // x in group units: group g spans [g, g+1), its bars share the middle 80 %.
        let mut chart = ChartBuilder::on(&root)
            .caption(&c.title, ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(44)
            .y_label_area_size(64)
            .build_cartesian_2d(0.0..groups.len() as f64, 0.0..top)
            .map_err(err)?;
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_labels(groups.len() * 2 + 1)
            .x_label_formatter(&|x: &f64| {
                let g = x.floor();
                if (x - g - 0.5).abs() < 1e-6 && (g as usize) < groups.len() {
                    groups[g as usize].clone()
                } else {
                    String::new()
                }
            })
            .y_label_formatter(&|v| tick(*v))
            .y_desc(c.y_label.as_str())
            .label_style(("sans-serif", 13))
            .axis_desc_style(("sans-serif", 14))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()
            .map_err(err)?;
        let w = 0.8 / ns as f64;
        for (si, name) in c.series.iter().enumerate() {
            let col = colour(si);
            let bars = c.values[si].iter().enumerate().filter(|(_, v)| v.is_finite()).map(move |(g, &v)| {
                let x = g as f64 + 0.1 + si as f64 * w;
                Rectangle::new([(x, 0.0), (x + w * 0.92, v)], col.filled())
            });
            chart
                .draw_series(bars)
                .map_err(err)?
                .label(name.as_str())
                .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 14, y + 5)], col.filled()));
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(180, 180, 180))
            .label_font(("sans-serif", 13))
            .draw()
            .map_err(err)?;
        root.present().map_err(err)?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn chart(log_y: bool) -> LineChart {
        LineChart {
            title: "error against lmax".into(),
            x_label: "lmax".into(),
            y_label: "relative L2 error".into(),
            log_x: false,
            log_y,
            series: vec![
                Series { label: "no window".into(), points: vec![(1.0, 0.5), (2.0, 0.25), (4.0, f64::NAN), (8.0, 0.1)] },
                Series { label: "Hanning".into(), points: vec![(1.0, 0.6), (2.0, 0.4), (4.0, 0.2), (8.0, 0.15)] },
            ],
        }
    }

    /// The SVG is a document with the title, both axis labels, the legend entries and one
    /// polyline per unbroken run of points (the NaN splits "no window" in two).
    #[test]
    fn line_chart_has_axes_labels_legend_and_broken_runs() {
        for log_y in [false, true] {
            let svg = line_chart_svg(&chart(log_y)).unwrap();
            assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"), "{}", &svg[..80.min(svg.len())]);
            for t in ["error against lmax", "lmax", "relative L2 error", "no window", "Hanning"] {
                assert!(svg.contains(&format!("\n{t}\n")), "log_y {log_y}: missing text '{t}'");
            }
            // Series lines are drawn 2 px wide in their colour: "no window" in two runs plus its
            // legend sample, "Hanning" in one run plus its legend sample.
            let lines = |rgb: &str| svg.lines().filter(|l| l.starts_with("<polyline") && l.contains(&format!("stroke=\"{rgb}\"")) && l.contains("stroke-width=\"2\"")).count();
            assert_eq!((lines("#0072B2"), lines("#D55E00")), (3, 2), "log_y {log_y}");
        }
    }

    #[test]
    fn a_chart_without_finite_points_is_an_error_and_bars_need_matching_shapes() {
        let mut c = chart(true);
        for s in &mut c.series {
            s.points = vec![(1.0, 0.0), (2.0, -1.0)];
        }
        assert!(line_chart_svg(&c).unwrap_err().contains("no finite points"));
        let b = BarChart { title: "t".into(), y_label: "y".into(), groups: vec!["a".into(), "b".into()], series: vec!["s".into()], values: vec![vec![1.0]] };
        assert!(bar_chart_svg(&b).is_err());
        let b = BarChart { values: vec![vec![1.0, 2.0]], ..b };
        let svg = bar_chart_svg(&b).unwrap();
        // Group names label the x axis; one bar per value plus the legend swatch.
        assert!(svg.contains("\na\n") && svg.contains("\nb\n"), "{svg}");
        assert_eq!(svg.lines().filter(|l| l.starts_with("<rect") && l.contains("fill=\"#0072B2\"")).count(), 3, "{svg}");
    }

    #[test]
    fn log_ticks_are_one_two_five() {
        let t = log_ticks(0.03, 0.6);
        let want = [0.05, 0.1, 0.2, 0.5];
        assert_eq!(t.len(), want.len(), "{t:?}");
        assert!(t.iter().zip(want).all(|(a, b)| (a - b).abs() < 1e-12), "{t:?}");
        assert_eq!(log_ticks(0.5, 2e4), vec![1.0, 10.0, 100.0, 1000.0, 10000.0]);
    }

    /// Curves falling from the upper left leave the upper right empty: the legend goes there;
    /// rising curves fill the upper right and send it to the lower right.
    #[test]
    fn the_legend_goes_where_the_data_is_not() {
        let falling = chart(false);
        assert!(matches!(legend_corner(&falling), SeriesLabelPosition::UpperRight));
        let mut rising = chart(false);
        for s in &mut rising.series {
            s.points.iter_mut().for_each(|p| p.1 = 1.0 - p.1);
        }
        assert!(matches!(legend_corner(&rising), SeriesLabelPosition::LowerRight));
    }

    #[test]
    fn tick_labels_are_short() {
        assert_eq!([tick(2.0), tick(0.25), tick(0.1), tick(0.0123456), tick(12.5), tick(1.5e-5), tick(0.0)], ["2", "0.25", "0.1", "0.0123", "12.5", "1.5e-5", "0"]);
    }

    #[test]
    fn log_ranges_pad_by_a_factor() {
        assert_eq!(range([0.04, 0.2].into_iter(), true), Some((0.032, 0.25)));
        assert_eq!(range([5.0].into_iter(), true), Some((4.0, 6.25)));
        assert_eq!(range([f64::NAN, -1.0].into_iter(), true), None);
    }
}

//! The ramp plot, written as plain SVG: achieved pose rate (top) and p50/p99 latency (bottom)
//! against the session count, with the min-rate and budget thresholds drawn in.

use std::fmt::Write;

/// One ramp step as plotted.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlotPoint {
    pub sessions: usize,
    pub min_rate_hz: f64,
    pub mean_rate_hz: f64,
    pub p50_ms: f64,
    pub p99_ms: f64,
}

const WIDTH: f64 = 720.0;
const PANEL_HEIGHT: f64 = 220.0;
const LEFT: f64 = 70.0;
const RIGHT: f64 = 160.0;
const TOP: f64 = 40.0;
const GAP: f64 = 60.0;

/// A plotted line: its panel, colour, legend name and value of a point.
type Series<'a> = (&'a Panel, &'static str, &'static str, fn(&PlotPoint) -> f64);

/// One plot panel: a y range and where it sits on the page.
struct Panel {
    top: f64,
    y_min: f64,
    y_max: f64,
}

impl Panel {
    fn y(&self, value: f64) -> f64 {
        let span = (self.y_max - self.y_min).max(1e-9);
        self.top + PANEL_HEIGHT * (1.0 - (value - self.y_min) / span)
    }
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The SVG document of a ramp; one marker per series per point (4 series).
pub fn ramp_svg(points: &[PlotPoint], min_rate_hz: f64, budget_ms: f64, title: &str) -> String {
    let height = TOP + 2.0 * PANEL_HEIGHT + GAP + 50.0;
    let plot_width = WIDTH - LEFT - RIGHT;
    let max_sessions = points.iter().map(|p| p.sessions).max().unwrap_or(1).max(1) as f64;
    let x = |sessions: usize| LEFT + plot_width * sessions as f64 / max_sessions;
    let max_rate = points
        .iter()
        .map(|p| p.mean_rate_hz.max(p.min_rate_hz))
        .fold(min_rate_hz, f64::max);
    let rate = Panel {
        top: TOP,
        y_min: 0.0,
        y_max: (max_rate * 1.1).max(1.0),
    };
    let max_latency = points.iter().map(|p| p.p99_ms).fold(budget_ms, f64::max);
    let latency = Panel {
        top: TOP + PANEL_HEIGHT + GAP,
        y_min: 0.0,
        y_max: (max_latency * 1.1).max(1.0),
    };

    let mut svg = String::new();
    // Writing to a String cannot fail; the results are ignored for that reason.
    let _ = writeln!(
        svg,
        r#"<?xml version="1.0" encoding="UTF-8"?>
<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH}" height="{height}" viewBox="0 0 {WIDTH} {height}" font-family="sans-serif" font-size="12">
<rect width="100%" height="100%" fill="white"/>
<text x="{LEFT}" y="22" font-size="15">{}</text>"#,
        escape(title)
    );
    for (panel, label, unit) in [
        (&rate, "achieved pose rate", "Hz"),
        (&latency, "send->pose latency", "ms"),
    ] {
        axes(&mut svg, panel, max_sessions, label, unit);
    }
    threshold(
        &mut svg,
        &rate,
        min_rate_hz,
        &format!("min {min_rate_hz} Hz"),
    );
    threshold(
        &mut svg,
        &latency,
        budget_ms,
        &format!("budget {budget_ms} ms"),
    );

    let series: [Series; 4] = [
        (&rate, "#1f77b4", "min rate", |p| p.min_rate_hz),
        (&rate, "#9ecae1", "mean rate", |p| p.mean_rate_hz),
        (&latency, "#2ca02c", "p50", |p| p.p50_ms),
        (&latency, "#d62728", "p99", |p| p.p99_ms),
    ];
    for (i, (panel, colour, name, value)) in series.iter().enumerate() {
        let coords: Vec<(f64, f64)> = points
            .iter()
            .map(|p| (x(p.sessions), panel.y(value(p))))
            .collect();
        let path: Vec<String> = coords
            .iter()
            .map(|(x, y)| format!("{x:.1},{y:.1}"))
            .collect();
        let _ = writeln!(
            svg,
            r#"<polyline fill="none" stroke="{colour}" stroke-width="2" points="{}"/>"#,
            path.join(" ")
        );
        for (cx, cy) in &coords {
            let _ = writeln!(
                svg,
                r#"<circle cx="{cx:.1}" cy="{cy:.1}" r="3" fill="{colour}"/>"#
            );
        }
        let legend_y = panel.top + 16.0 * (i % 2) as f64 + 10.0;
        let legend_x = WIDTH - RIGHT + 20.0;
        let _ = writeln!(
            svg,
            r#"<line x1="{legend_x}" y1="{legend_y}" x2="{}" y2="{legend_y}" stroke="{colour}" stroke-width="2"/><text x="{}" y="{}">{name}</text>"#,
            legend_x + 20.0,
            legend_x + 26.0,
            legend_y + 4.0
        );
    }
    let _ = writeln!(
        svg,
        r#"<text x="{}" y="{}" text-anchor="middle">concurrent sessions</text>"#,
        LEFT + plot_width / 2.0,
        height - 12.0
    );
    svg.push_str("</svg>\n");
    svg
}

fn axes(svg: &mut String, panel: &Panel, max_sessions: f64, label: &str, unit: &str) {
    let (x0, x1) = (LEFT, WIDTH - RIGHT);
    let bottom = panel.top + PANEL_HEIGHT;
    let _ = writeln!(
        svg,
        r##"<path d="M{x0},{} V{bottom} H{x1}" fill="none" stroke="#333"/>"##,
        panel.top
    );
    let _ = writeln!(
        svg,
        r#"<text x="{x0}" y="{}">{} ({unit})</text>"#,
        panel.top - 6.0,
        escape(label)
    );
    for i in 0..=4 {
        let value = panel.y_min + (panel.y_max - panel.y_min) * i as f64 / 4.0;
        let y = panel.y(value);
        let _ = writeln!(
            svg,
            r##"<line x1="{}" y1="{y:.1}" x2="{x0}" y2="{y:.1}" stroke="#333"/><text x="{}" y="{:.1}" text-anchor="end">{value:.1}</text>"##,
            x0 - 4.0,
            x0 - 6.0,
            y + 4.0
        );
        let sessions = max_sessions * i as f64 / 4.0;
        let x = LEFT + (x1 - x0) * i as f64 / 4.0;
        let _ = writeln!(
            svg,
            r##"<line x1="{x:.1}" y1="{bottom}" x2="{x:.1}" y2="{}" stroke="#333"/><text x="{x:.1}" y="{}" text-anchor="middle">{sessions:.0}</text>"##,
            bottom + 4.0,
            bottom + 16.0
        );
    }
}

fn threshold(svg: &mut String, panel: &Panel, value: f64, label: &str) {
    let y = panel.y(value);
    let _ = writeln!(
        svg,
        r##"<line x1="{LEFT}" y1="{y:.1}" x2="{}" y2="{y:.1}" stroke="#999" stroke-dasharray="5,4"/><text x="{}" y="{:.1}" fill="#666">{}</text>"##,
        WIDTH - RIGHT,
        WIDTH - RIGHT + 20.0,
        y + 4.0,
        escape(label)
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    fn points(n: usize) -> Vec<PlotPoint> {
        (1..=n)
            .map(|i| PlotPoint {
                sessions: 8 * i,
                min_rate_hz: 60.0 - i as f64,
                mean_rate_hz: 60.0,
                p50_ms: 2.0 * i as f64,
                p99_ms: 5.0 * i as f64,
            })
            .collect()
    }

    /// Opening and closing tags pair up (self-closing ones count as both).
    fn balanced(svg: &str) -> bool {
        let mut open = Vec::new();
        let body = svg.split_once("?>").map_or(svg, |(_, b)| b);
        for tag in body.split('<').skip(1) {
            let tag = tag.split('>').next().unwrap_or_default();
            let name = tag
                .trim_start_matches('/')
                .split_whitespace()
                .next()
                .unwrap_or_default();
            if tag.starts_with('/') {
                if open.pop() != Some(name.to_owned()) {
                    return false;
                }
            } else if !tag.ends_with('/') {
                open.push(name.to_owned());
            }
        }
        open.is_empty()
    }

    #[test]
    fn document_has_one_marker_per_series_point() {
        let svg = ramp_svg(&points(5), 59.5, 33.0, "ramp <default> & more");
        assert!(svg.starts_with("<?xml"));
        assert!(svg.contains(r#"xmlns="http://www.w3.org/2000/svg""#));
        assert!(svg.trim_end().ends_with("</svg>"));
        assert!(balanced(&svg), "{svg}");
        assert_eq!(svg.matches("<circle").count(), 4 * 5);
        assert_eq!(svg.matches("<polyline").count(), 4);
        assert!(svg.contains("ramp &lt;default&gt; &amp; more"));
        assert!(!svg.contains("NaN"));
    }

    #[test]
    fn empty_ramp_is_still_a_document() {
        let svg = ramp_svg(&[], 59.5, 33.0, "nothing");
        assert!(balanced(&svg));
        assert_eq!(svg.matches("<circle").count(), 0);
    }

    #[test]
    fn values_map_inside_their_panel() {
        let panel = Panel {
            top: 100.0,
            y_min: 0.0,
            y_max: 50.0,
        };
        assert_eq!(panel.y(0.0), 100.0 + PANEL_HEIGHT);
        assert_eq!(panel.y(50.0), 100.0);
    }
}

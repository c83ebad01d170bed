//! Writes the FE track model's plots to docs/plots/ (plain SVG, no plotting dependency):
//! the wheel-rail force along the crossing for stiff and soft rail pads (Paper B reference case)
//! and the track receptance above a sleeper and at mid-span.
//!
//! Run: `cargo run --release -p frogbench-study --example track_fe_plots`.

use frogbench_models::track::fe::{receptance, simulate, Kelvin, TrackModel};
use frogbench_study::data::fe_case::load_case;
use frogbench_study::data::fe_report::FeReport;
use frogbench_study::fsutil::atomic_write;
use std::fmt::Write;
use std::path::Path;

/// A minimal line chart.
struct Chart {
    w: f64,
    h: f64,
    x: (f64, f64, bool),
    y: (f64, f64, bool),
    body: String,
    legend: Vec<(String, String, bool)>,
}

const L: f64 = 80.0;
const R: f64 = 20.0;
const T: f64 = 40.0;
const B: f64 = 60.0;

impl Chart {
    fn new(x: (f64, f64, bool), y: (f64, f64, bool)) -> Chart {
        Chart {
            w: 860.0,
            h: 480.0,
            x,
            y,
            body: String::new(),
            legend: Vec::new(),
        }
    }
    fn map(v: f64, (a, b, log): (f64, f64, bool), p0: f64, p1: f64) -> f64 {
        let t = if log {
            (v.ln() - a.ln()) / (b.ln() - a.ln())
        } else {
            (v - a) / (b - a)
        };
        p0 + t * (p1 - p0)
    }
    fn px(&self, v: f64) -> f64 {
        Self::map(v, self.x, L, self.w - R)
    }
    fn py(&self, v: f64) -> f64 {
        Self::map(v, self.y, self.h - B, T)
    }
    fn line(&mut self, xs: &[f64], ys: &[f64], colour: &str, dashed: bool, label: &str) {
        let mut pts = String::new();
        for (&x, &y) in xs.iter().zip(ys) {
            if x >= self.x.0 && x <= self.x.1 && y.is_finite() {
                let yy = y.clamp(self.y.0, self.y.1);
                let _ = write!(pts, "{:.1},{:.1} ", self.px(x), self.py(yy));
            }
        }
        let dash = if dashed {
            " stroke-dasharray=\"6 4\""
        } else {
            ""
        };
        let _ = writeln!(
            self.body,
            "<polyline fill=\"none\" stroke=\"{colour}\" stroke-width=\"1.6\"{dash} points=\"{pts}\"/>"
        );
        self.legend
            .push((label.to_string(), colour.to_string(), dashed));
    }
    /// A dotted vertical marker; `row` stacks its label below the top edge.
    fn vline(&mut self, x: f64, colour: &str, label: &str, row: usize) {
        let (px, y0, y1) = (self.px(x), self.py(self.y.0), self.py(self.y.1));
        let _ = writeln!(
            self.body,
            "<line x1=\"{px:.1}\" y1=\"{y0:.1}\" x2=\"{px:.1}\" y2=\"{y1:.1}\" stroke=\"{colour}\" stroke-width=\"1\" stroke-dasharray=\"2 3\"/><text x=\"{:.1}\" y=\"{:.1}\" font-size=\"11\" fill=\"{colour}\">{label}</text>",
            px + 3.0,
            y1 + 12.0 + 13.0 * row as f64
        );
    }
    fn ticks(a: f64, b: f64, log: bool) -> Vec<f64> {
        if log {
            let mut v = Vec::new();
            let mut d = 10f64.powf(a.log10().floor());
            while d <= b * 1.0001 {
                for m in [1.0, 2.0, 5.0] {
                    let t = d * m;
                    if t >= a * 0.9999 && t <= b * 1.0001 {
                        v.push(t);
                    }
                }
                d *= 10.0;
            }
            v
        } else {
            let raw = (b - a) / 8.0;
            let mag = 10f64.powf(raw.log10().floor());
            let step = [1.0, 2.0, 2.5, 5.0, 10.0]
                .iter()
                .map(|m| m * mag)
                .find(|s| *s >= raw)
                .unwrap_or(raw);
            let mut v = Vec::new();
            let mut t = (a / step).ceil() * step;
            while t <= b + 1e-9 * step {
                v.push(t);
                t += step;
            }
            v
        }
    }
    fn svg(&self, title: &str, xlabel: &str, ylabel: &str) -> String {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>",
            self.w, self.h
        );
        let (x0, x1, y0, y1) = (L, self.w - R, self.h - B, T);
        for t in Self::ticks(self.x.0, self.x.1, self.x.2) {
            let p = self.px(t);
            let _ = writeln!(s, "<line x1=\"{p:.1}\" y1=\"{y0}\" x2=\"{p:.1}\" y2=\"{y1}\" stroke=\"#e4e4e4\"/><text x=\"{p:.1}\" y=\"{:.1}\" font-size=\"12\" text-anchor=\"middle\">{}</text>", y0 + 16.0, fmt(t));
        }
        for t in Self::ticks(self.y.0, self.y.1, self.y.2) {
            let p = self.py(t);
            let _ = writeln!(s, "<line x1=\"{x0}\" y1=\"{p:.1}\" x2=\"{x1}\" y2=\"{p:.1}\" stroke=\"#e4e4e4\"/><text x=\"{:.1}\" y=\"{:.1}\" font-size=\"12\" text-anchor=\"end\">{}</text>", x0 - 6.0, p + 4.0, fmt(t));
        }
        let _ = writeln!(s, "<rect x=\"{x0}\" y=\"{y1}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"black\"/>", x1 - x0, y0 - y1);
        s.push_str(&self.body);
        for (i, (label, colour, dashed)) in self.legend.iter().enumerate() {
            let ly = y1 + 18.0 + 18.0 * i as f64;
            let dash = if *dashed {
                " stroke-dasharray=\"6 4\""
            } else {
                ""
            };
            let _ = writeln!(s, "<line x1=\"{:.1}\" y1=\"{ly:.1}\" x2=\"{:.1}\" y2=\"{ly:.1}\" stroke=\"{colour}\" stroke-width=\"2\"{dash}/><text x=\"{:.1}\" y=\"{:.1}\" font-size=\"12\">{label}</text>", x1 - 300.0, x1 - 270.0, x1 - 264.0, ly + 4.0);
        }
        let _ = writeln!(
            s,
            "<text x=\"{:.1}\" y=\"24\" font-size=\"15\" text-anchor=\"middle\">{title}</text>",
            0.5 * self.w
        );
        let _ = writeln!(
            s,
            "<text x=\"{:.1}\" y=\"{:.1}\" font-size=\"13\" text-anchor=\"middle\">{xlabel}</text>",
            0.5 * (x0 + x1),
            self.h - 18.0
        );
        let _ = writeln!(s, "<text transform=\"translate(20 {:.1}) rotate(-90)\" font-size=\"13\" text-anchor=\"middle\">{ylabel}</text>", 0.5 * (y0 + y1));
        s.push_str("</svg>\n");
        s
    }
}

fn fmt(v: f64) -> String {
    if v != 0.0 && (v.abs() < 1e-2 || v.abs() >= 1e5) {
        format!("{v:.0e}")
    } else if v.fract().abs() < 1e-9 {
        format!("{v:.0}")
    } else {
        format!("{v}")
    }
}

fn soft_pads(m: &TrackModel) -> TrackModel {
    let (a, b) = m.crossing_zone.unwrap_or((m.x_start, m.x_end));
    let mut s = m.clone();
    for sup in s.supports.iter_mut().filter(|s| s.x > a && s.x < b) {
        sup.pad = Kelvin {
            stiffness: 65e6,
            damping: 75e3,
        };
    }
    s
}

fn leading(r: &FeReport) -> (&[f64], &[f64], &[f64]) {
    (
        &r.series.wheel_x_m[0],
        &r.series.contact_force_kn[0],
        &r.series.contact_force_p2_kn[0],
    )
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let root = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."));
    let case = load_case(&root.join("profiles/tracks/fe_1in9_paper_b.toml"))?;
    let (v, tr, st) = (
        case.vehicle.ok_or("no vehicle")?,
        case.trajectory.ok_or("no trajectory")?,
        case.settings.ok_or("no run")?,
    );
    let stiff = FeReport::new(&simulate(&case.model, &v, &tr, &st)?, None);
    let soft = FeReport::new(&simulate(&soft_pads(&case.model), &v, &tr, &st)?, None);
    let mut c = Chart::new((-2.5, 4.5, false), (0.0, 400.0, false));
    let (x, f, p2) = leading(&stiff);
    c.line(
        x,
        f,
        "#c0392b",
        false,
        &format!("pads 3032 MN/m (reference): P1 {:.0} kN", stiff.p1_kn),
    );
    c.line(
        x,
        p2,
        "#c0392b",
        true,
        &format!("  low-pass 100 Hz: P2 {:.0} kN", stiff.p2_kn),
    );
    let (x, f, p2) = leading(&soft);
    c.line(
        x,
        f,
        "#2471a3",
        false,
        &format!("crossing pads 65 MN/m: P1 {:.0} kN", soft.p1_kn),
    );
    c.line(
        x,
        p2,
        "#2471a3",
        true,
        &format!("  low-pass 100 Hz: P2 {:.0} kN", soft.p2_kn),
    );
    for (i, s) in case.model.supports.iter().enumerate() {
        if s.x > -2.5 && s.x < 4.5 {
            let px = c.px(s.x);
            let py = c.py(0.0);
            let _ = writeln!(c.body, "<rect x=\"{:.1}\" y=\"{:.1}\" width=\"8\" height=\"6\" fill=\"#777\"><title>support {i}</title></rect>", px - 4.0, py - 6.0);
        }
    }
    c.vline(0.0, "#555", "TP", 0);
    let svg = c.svg(
        "Wheel-rail force of the leading wheel, 54E1 1:9 crossing, ICE-like locomotive, 140 km/h",
        "wheel position x from the nose point TP [m] (grey: sleepers)",
        "contact force [kN]",
    );
    atomic_write(
        &root.join("docs/plots/fe_p1_stiff_vs_soft.svg"),
        svg.as_bytes(),
    )?;

    // Receptance on the plain track of the case, reference pads and 200 MN/m pads.
    let freqs: Vec<f64> = (0..=300)
        .map(|i| 20.0 * (3000.0f64 / 20.0).powf(i as f64 / 300.0))
        .collect();
    let mut c = Chart::new((20.0, 3000.0, true), (1e-11, 1e-7, true));
    // The case's far mesh (one element per sleeper span beyond 1.8 m of the crossing zone, a
    // speed choice for passages, docs/track_fe.md) has no node at mid-span and is too stiff
    // for the pinned-pinned mode: the receptance takes the fine mesh along the whole rail.
    let mut reference = case.model.clone();
    reference.far_element_length = None;
    let mut std_pads = reference.clone();
    for s in std_pads.supports.iter_mut() {
        s.pad = Kelvin {
            stiffness: 200e6,
            damping: 28e3,
        };
    }
    let mut notes = Vec::new();
    for (m, name, col) in [
        (&reference, "3032 MN/m", "#c0392b"),
        (&std_pads, "200 MN/m", "#2471a3"),
    ] {
        let r = receptance(m, &freqs, &[-10.0])?;
        c.line(
            &freqs,
            &r.above_sleeper.magnitude_m_per_n,
            col,
            false,
            &format!("pads {name}, above sleeper"),
        );
        c.line(
            &freqs,
            &r.mid_span.magnitude_m_per_n,
            col,
            true,
            &format!("pads {name}, mid-span"),
        );
        notes.push((r.pinned_pinned_hz, r.track_resonance_hz, col));
    }
    for (k, (pp, tres, col)) in notes.into_iter().enumerate() {
        if let Some(f) = pp {
            c.vline(f, col, &format!("pinned-pinned {f:.0} Hz"), 8 + k);
        }
        if let Some(f) = tres {
            c.vline(f, col, &format!("track resonance {f:.0} Hz"), 8 + k);
        }
    }
    let svg = c.svg(
        "Track receptance, plain 54E1 on sleepers at 0.6 m (Timoshenko rail)",
        "frequency [Hz]",
        "receptance |u/F| [m/N]",
    );
    atomic_write(&root.join("docs/plots/fe_receptance.svg"), svg.as_bytes())?;
    Ok(())
}

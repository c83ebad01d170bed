//! Tests of the SVG writer: escaping, ticks, documents, frames and marks.

use super::axes::{nice_step, tick_label, ticks};
use super::document::escape;
use super::*;

#[test]
fn escape_handles_the_xml_specials() {
    assert_eq!(
        escape(r#"a < b & c > "d""#),
        "a &lt; b &amp; c &gt; &quot;d&quot;"
    );
    assert_eq!(escape("&amp;"), "&amp;amp;");
    assert_eq!(escape("plain"), "plain");
    let mut out = String::new();
    text(&mut out, 1.0, 2.0, "x<y", 11.0, "start");
    assert!(out.contains(">x&lt;y</text>"));
}

#[test]
fn tick_steps_are_one_two_five_times_a_power_of_ten() {
    for (span, step) in [
        (1.0, 0.2),
        (10.0, 2.0),
        (3.0, 1.0),
        (7.0, 2.0),
        (20.0, 5.0),
        (250.0, 50.0),
        (1400.0, 500.0),
        (0.012, 0.005),
        (0.0, 1.0),
    ] {
        assert!(
            (nice_step(span) - step).abs() < 1e-12 * step,
            "{span}: {} != {step}",
            nice_step(span)
        );
    }
    assert_eq!(ticks((-15.0, 125.0), 10.0).len(), 14);
    assert_eq!(ticks((-0.2, 1.0), 0.2).len(), 7);
    assert_eq!(ticks((0.05, 0.15), 0.1), vec![0.1]);
    let labels: Vec<String> = ticks((-0.2, 0.4), 0.2)
        .iter()
        .map(|&v| tick_label(v, 0.2))
        .collect();
    assert_eq!(labels, ["-0.2", "0.0", "0.2", "0.4"]);
    assert_eq!(tick_label(-0.0, 50.0), "0");
    assert_eq!(tick_label(2000.0, 2000.0), "2000");
    assert_eq!(tick_label(0.015, 0.005), "0.015");
}

#[test]
fn a_frame_maps_data_to_pixels() {
    let f = Frame::new(70.0, 40.0, (100.0, 50.0), (0.0, 10.0), (-1.0, 1.0));
    assert_eq!(f.px(0.0, 1.0), (70.0, 40.0));
    assert_eq!(f.px(10.0, -1.0), (170.0, 90.0));
    assert_eq!(f.px(5.0, 0.0), (120.0, 65.0));
    let c = Frame::chart(300.0, 200.0, (0.0, 1.0), (2.0, 2.0));
    assert_eq!((c.width, c.height, c.y), (210.0, 110.0, (1.5, 2.5)));
}

#[test]
fn a_document_is_well_formed() {
    let mut body = String::new();
    let at = (0.5, 0.0);
    let f = Frame::new(70.0, 40.0, (400.0, 200.0), (0.0, 10.0), (0.0, 5.0));
    let f = f.with_legend_at(at.0, at.1).clipped(3);
    let (x, y) = (Axis::step("x [mm]", 2.0), Axis::nice("y & z", f.y));
    f.axes(&mut body, x, y);
    let s = Stroke::new(colour(0), 1.5, Stroke::DASHED);
    f.line(&mut body, &[[0.0, 0.0], [5.0, 5.0], [10.0, 1.0]], &s);
    f.markers(&mut body, &[[5.0, 5.0]], &Marker::dot(colour(1)));
    f.bar(&mut body, 2.0, 1.0, 3.0, colour(2));
    f.legend(&mut body, 0, "a <series>", &s);
    f.below(&mut body, 5.0, "+", 0);
    let svg = document(560.0, 300.0, "title \"quoted\"", &body);
    well_formed(&svg).unwrap();
    assert!(svg.starts_with("<svg") && svg.ends_with("</svg>\n"));
    assert_eq!(svg.matches("<g>").count(), svg.matches("</g>").count());
    assert_eq!(svg.matches("<g>").count(), 1);
    assert!(svg.contains(r#"clip-path="url(#c3)""#) && svg.contains(r#"<clipPath id="c3">"#));
    assert!(svg.contains("y &amp; z") && svg.contains("a &lt;series&gt;"));
    assert!(svg.contains("title &quot;quoted&quot;"));
    assert_eq!(svg.matches(">x [mm]<").count(), 1);
    // Ticks 0, 2, .., 10 across and 0, 1, .., 5 up.
    assert_eq!(svg.matches(r##"stroke="#ddd""##).count(), 6 + 6);
    assert!(well_formed("<svg><g></svg>").is_err());
    assert!(well_formed("<svg><g/></svg>").is_ok());
    assert!(well_formed("<svg></svg><svg></svg>").is_err());
}

#[test]
fn true_scale_and_grid_documents() {
    let s = document_true_scale(800.0, 400.0, 8.0, "");
    assert!(s.contains(r#"width="100.000mm" height="50.000mm" viewBox="0 0 800 400""#));
    well_formed(&s).unwrap();
    let a = document(300.0, 200.0, "a", "");
    let b = document(400.0, 100.0, "b", "");
    let g = grid(&[a.clone(), b.clone(), a], 2);
    well_formed(&g).unwrap();
    assert!(g.starts_with(r#"<svg xmlns="http://www.w3.org/2000/svg" width="800" height="400""#));
    assert!(g.contains(r#"<svg x="0" y="200" xmlns"#));
    assert_eq!(g.matches("<svg").count(), 4);
    let mut m = String::new();
    marker(
        &mut m,
        10.0,
        20.0,
        &Marker {
            shape: Shape::Square,
            size: 4.5,
            fill: "white",
            stroke: colour(0),
        },
    );
    assert_eq!(
        m,
        r##"<rect x="5.5" y="15.5" width="9" height="9" fill="white" stroke="#0072B2"/>"##
    );
}

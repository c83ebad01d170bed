//! The colour table of successive series and the fixed greys of the drawings.

/// Colours of successive series (colour-blind safe: Okabe-Ito), as SVG colour strings.
pub const COLOURS: [&str; 6] = [
    "#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9",
];

/// The colour of series `i`, cycling through [`COLOURS`].
pub fn colour(i: usize) -> &'static str {
    COLOURS[i % COLOURS.len()]
}

/// Grid lines at the ticks.
pub const GRID: &str = "#ddd";
/// The frame around the plot area.
pub const FRAME: &str = "#333";
/// Reference lines (datum, gauge line, control sections, limits).
pub const DATUM: &str = "#888";

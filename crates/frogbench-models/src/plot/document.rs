//! Escaping, text and the `<svg>` document around a body, in px or at true scale, and a grid
//! that nests several documents in one.

use std::fmt::Write;

/// `s` with the XML special characters `& < > "` escaped, for text and attribute values.
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            _ => out.push(c),
        }
    }
    out
}

/// Appends the text `s` (escaped) at `(x, y)` px with font size `size` px and the
/// `text-anchor` `anchor` ("start", "middle", "end").
pub fn text(out: &mut String, x: f64, y: f64, s: &str, size: f64, anchor: &str) {
    let _ = write!(
        out,
        r#"<text x="{x:.1}" y="{y:.1}" font-size="{size}" text-anchor="{anchor}">{}</text>"#,
        escape(s)
    );
}

/// The opening tag (with the given `width` and `height` attributes and a `vb_w` x `vb_h` px
/// view box), a white background, the title (if not empty), `body` and the closing tag.
fn wrap(width: &str, height: &str, vb_w: f64, vb_h: f64, title: &str, body: &str) -> String {
    let mut out = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width}\" height=\"{height}\" \
         viewBox=\"0 0 {vb_w} {vb_h}\" font-family=\"sans-serif\">\n\
         <rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    );
    if !title.is_empty() {
        text(&mut out, 0.5 * vb_w, 22.0, title, 15.0, "middle");
        out.push('\n');
    }
    out.push_str(body);
    out.push_str("</svg>\n");
    out
}

/// A `width` x `height` px document with `title` centred on top (none if empty) around `body`.
pub fn document(width: f64, height: f64, title: &str, body: &str) -> String {
    wrap(
        &format!("{width}"),
        &format!("{height}"),
        width,
        height,
        title,
        body,
    )
}

/// A `width` x `height` px document around `body` that declares its size in mm, `px_per_mm` px
/// to the mm, so that printed at 100 % it is at true scale.
pub fn document_true_scale(width: f64, height: f64, px_per_mm: f64, body: &str) -> String {
    let (vb_w, vb_h) = (
        (width * 10.0).round() / 10.0,
        (height * 10.0).round() / 10.0,
    );
    wrap(
        &format!("{:.3}mm", width / px_per_mm),
        &format!("{:.3}mm", height / px_per_mm),
        vb_w,
        vb_h,
        "",
        body,
    )
}

/// The `width` and `height` (px) a document declares (400 each if missing or not plain numbers).
fn size_of(svg: &str) -> (f64, f64) {
    let attr = |name: &str| {
        svg.find(&format!("{name}=\""))
            .and_then(|i| {
                let rest = &svg[i + name.len() + 2..];
                rest.find('"').and_then(|j| rest[..j].parse::<f64>().ok())
            })
            .unwrap_or(400.0)
    };
    (attr("width"), attr("height"))
}

/// Several documents (as [`document`] writes them) nested in one, `cols` per row, each in a
/// cell as large as the largest.
pub fn grid(panels: &[String], cols: usize) -> String {
    let cols = cols.max(1);
    let sizes: Vec<(f64, f64)> = panels.iter().map(|p| size_of(p)).collect();
    let cell_w = sizes.iter().map(|s| s.0).fold(0.0, f64::max);
    let cell_h = sizes.iter().map(|s| s.1).fold(0.0, f64::max);
    let rows = panels.len().div_ceil(cols);
    let mut body = String::new();
    for (k, p) in panels.iter().enumerate() {
        let (x, y) = ((k % cols) as f64 * cell_w, (k / cols) as f64 * cell_h);
        let inner = p.trim_end();
        let inner = inner.strip_prefix("<svg ").unwrap_or(inner);
        let _ = writeln!(body, r#"<svg x="{x}" y="{y}" {inner}"#);
    }
    document(cell_w * cols as f64, cell_h * rows as f64, "", &body)
}

/// `Err` with the reason if `svg` is not one `<svg>` element with balanced tags (every opened
/// element closed in order; `<g>` in particular), `Ok` otherwise.
pub fn well_formed(svg: &str) -> Result<(), String> {
    let s = svg.trim_end();
    if !s.starts_with("<svg") || !s.ends_with("</svg>") {
        return Err("not an <svg> element".into());
    }
    let mut open: Vec<&str> = Vec::new();
    let mut rest = s;
    while let Some(i) = rest.find('<') {
        let j = rest[i..].find('>').ok_or("unterminated tag")? + i;
        let tag = &rest[i + 1..j];
        rest = &rest[j + 1..];
        if let Some(name) = tag.strip_prefix('/') {
            match open.pop() {
                Some(o) if o == name.trim() => {}
                o => return Err(format!("</{name}> closes {o:?}")),
            }
        } else if !tag.ends_with('/') {
            open.push(tag.split_whitespace().next().unwrap_or(""));
        }
        if open.is_empty() && !rest.trim().is_empty() {
            return Err("content after the document".into());
        }
    }
    if open.is_empty() {
        Ok(())
    } else {
        Err(format!("unclosed {open:?}"))
    }
}

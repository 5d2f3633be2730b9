//! The annotation layer of a figure: SVG elements written on top of what plotters drew,
//! at the pixel positions of plotters' own coordinate mapping, with classes and `data-*`
//! attributes naming what they show (`class="marker nominal" data-label="BPFO"`), dashed
//! strokes, and `<title>` tooltips that a browser shows on hover.

use std::fmt::Write;

/// Escapes `&`, `<`, `>` and `"` for SVG/HTML text and attribute values.
pub(crate) fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            c => out.push(c),
        }
    }
    out
}

/// A colour as `#rrggbb`.
pub(crate) fn hex((r, g, b): (u8, u8, u8)) -> String {
    format!("#{r:02x}{g:02x}{b:02x}")
}

/// The SVG elements of an overlay, in drawing order.
#[derive(Debug, Default)]
pub(crate) struct Overlay {
    body: String,
}

/// Stroke of a line or outline: colour, width in px, dash pattern (`"6 4"`), opacity.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Stroke<'a> {
    pub colour: (u8, u8, u8),
    pub width: f64,
    pub dash: Option<&'a str>,
    pub opacity: f64,
}

impl Stroke<'_> {
    fn attrs(&self) -> String {
        let mut s = format!(
            r#" stroke="{}" stroke-width="{}" stroke-opacity="{}""#,
            hex(self.colour),
            self.width,
            self.opacity
        );
        if let Some(d) = self.dash {
            let _ = write!(s, r#" stroke-dasharray="{d}""#);
        }
        s
    }
}

/// Where a text is anchored.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Anchor {
    Start,
    Middle,
}

fn attrs(list: &[(&str, String)]) -> String {
    list.iter()
        .map(|(k, v)| format!(r#" {k}="{}""#, escape(v)))
        .collect()
}

fn tooltip(title: Option<&str>) -> String {
    title.map_or(String::new(), |t| format!("<title>{}</title>", escape(t)))
}

impl Overlay {
    /// Opens `<g class=... attr=...>` (e.g. `data-family`, `shape-rendering`); close it
    /// with [`Overlay::close`].
    pub fn open(&mut self, class: &str, attributes: &[(&str, String)]) {
        let _ = writeln!(
            self.body,
            r#"<g class="{}"{}>"#,
            escape(class),
            attrs(attributes)
        );
    }

    /// Closes the last group.
    pub fn close(&mut self) {
        self.body.push_str("</g>\n");
    }

    /// A line from `a` to `b` (pixels).
    pub fn line(
        &mut self,
        a: (f64, f64),
        b: (f64, f64),
        stroke: Stroke<'_>,
        class: &str,
        data: &[(&str, String)],
        title: Option<&str>,
    ) {
        let _ = writeln!(
            self.body,
            r#"<line class="{}" x1="{}" y1="{}" x2="{}" y2="{}"{}{}>{}</line>"#,
            escape(class),
            a.0,
            a.1,
            b.0,
            b.1,
            stroke.attrs(),
            attrs(data),
            tooltip(title)
        );
    }

    /// A closed polygon through `points`, filled with `fill` (`None`: white) and outlined.
    pub fn polygon(
        &mut self,
        points: &[(f64, f64)],
        fill: Option<(u8, u8, u8)>,
        stroke: Stroke<'_>,
        class: &str,
        title: Option<&str>,
    ) {
        let pts: Vec<String> = points.iter().map(|(x, y)| format!("{x},{y}")).collect();
        let _ = writeln!(
            self.body,
            r#"<polygon class="{}" points="{}" fill="{}"{}>{}</polygon>"#,
            escape(class),
            pts.join(" "),
            fill.map_or("#ffffff".to_owned(), hex),
            stroke.attrs(),
            tooltip(title)
        );
    }

    /// A circle of radius `r` at `c`.
    pub fn circle(
        &mut self,
        c: (f64, f64),
        r: f64,
        fill: Option<(u8, u8, u8)>,
        stroke: Stroke<'_>,
        class: &str,
        title: Option<&str>,
    ) {
        let _ = writeln!(
            self.body,
            r#"<circle class="{}" cx="{}" cy="{}" r="{r}" fill="{}"{}>{}</circle>"#,
            escape(class),
            c.0,
            c.1,
            fill.map_or("#ffffff".to_owned(), hex),
            stroke.attrs(),
            tooltip(title)
        );
    }

    /// A rectangle with corners `a` and `b` filled with `fill`, no outline.
    pub fn rect(&mut self, a: (f64, f64), b: (f64, f64), fill: (u8, u8, u8)) {
        let _ = writeln!(
            self.body,
            r#"<rect x="{}" y="{}" width="{}" height="{}" fill="{}"/>"#,
            a.0.min(b.0),
            a.1.min(b.1),
            (b.0 - a.0).abs(),
            (b.1 - a.1).abs(),
            hex(fill)
        );
    }

    /// An unfilled rectangle with corners `a` and `b`.
    pub fn outline(&mut self, a: (f64, f64), b: (f64, f64), stroke: Stroke<'_>, class: &str) {
        let _ = writeln!(
            self.body,
            r#"<rect class="{}" x="{}" y="{}" width="{}" height="{}" fill="none"{}/>"#,
            escape(class),
            a.0.min(b.0),
            a.1.min(b.1),
            (b.0 - a.0).abs(),
            (b.1 - a.1).abs(),
            stroke.attrs()
        );
    }

    /// Text at `at` (pixels, baseline), `size` px, in `colour`.
    pub fn text(
        &mut self,
        at: (f64, f64),
        anchor: Anchor,
        size: f64,
        colour: (u8, u8, u8),
        text: &str,
        class: &str,
    ) {
        let anchor = match anchor {
            Anchor::Start => "start",
            Anchor::Middle => "middle",
        };
        let _ = writeln!(
            self.body,
            r#"<text class="{}" x="{}" y="{}" text-anchor="{anchor}" font-family="sans-serif" font-size="{size}" fill="{}">{}</text>"#,
            escape(class),
            at.0,
            at.1,
            hex(colour),
            escape(text)
        );
    }

    /// `svg` (a document from plotters) with `title` as its first child (read by screen
    /// readers and shown on hover) and the overlay drawn last, on top.
    pub fn apply(self, svg: String, title: &str) -> String {
        let head_end = svg.find('>').map_or(0, |i| i + 1);
        let body_end = svg.rfind("</svg>").unwrap_or(svg.len());
        let mut out = String::with_capacity(svg.len() + self.body.len() + 200);
        out.push_str(&svg[..head_end]);
        let _ = write!(out, "\n<title>{}</title>", escape(title));
        out.push_str(&svg[head_end..body_end]);
        out.push_str(&self.body);
        out.push_str(&svg[body_end..]);
        out
    }
}

/// Places labels centred at their x positions (pixels) in the first of `lanes` rows
/// where they do not overlap an earlier one, in the order given; returns each label's
/// lane (`None`: no room, the label is left out and its marker keeps its tooltip).
/// Widths are estimated from the character count for a sans-serif font of `size` px.
pub(crate) fn lanes(labels: &[(f64, &str)], lanes: usize, size: f64) -> Vec<Option<usize>> {
    let mut right_edge = vec![f64::NEG_INFINITY; lanes];
    labels
        .iter()
        .map(|(x, text)| {
            let half = 0.31 * size * text.chars().count() as f64 + 3.0;
            let lane = right_edge.iter().position(|&r| r < x - half)?;
            right_edge[lane] = x + half;
            Some(lane)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_is_escaped_and_overlay_goes_on_top() {
        assert_eq!(escape(r#"a<b & "c">"#), "a&lt;b &amp; &quot;c&quot;&gt;");
        let mut o = Overlay::default();
        o.text(
            (1.0, 2.0),
            Anchor::Middle,
            12.0,
            (0, 0, 0),
            "2×BPFO",
            "label",
        );
        let svg = o.apply("<svg a=\"1\">\n<rect/>\n</svg>\n".into(), "T & U");
        assert_eq!(
            svg,
            "<svg a=\"1\">\n<title>T &amp; U</title>\n<rect/>\n<text class=\"label\" x=\"1\" y=\"2\" \
             text-anchor=\"middle\" font-family=\"sans-serif\" font-size=\"12\" fill=\"#000000\">2×BPFO</text>\n</svg>\n"
        );
    }

    #[test]
    fn labels_go_to_the_first_free_lane() {
        // 12 px font: "BPFO" is about 2 × (0.31 × 12 × 4 + 3) = 35.8 px wide.
        let l = lanes(
            &[
                (100.0, "BPFO"),
                (110.0, "BPFO"),
                (120.0, "FTF"),
                (300.0, "BSF"),
            ],
            2,
            12.0,
        );
        assert_eq!(l, [Some(0), Some(1), None, Some(0)]);
    }
}

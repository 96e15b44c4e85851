//! A [`Picture`] as a standalone SVG document, in the paper's conventions:
//! objects are circles (green: only an input, purple: only an output, blue:
//! both), motions red squares with their success rate, time running top to
//! bottom.
//!
//! Every circle is sized to hold its whole label: the small lines (states,
//! ingredients, container) are wrapped to the width that gives the smallest
//! circle, so a long ingredient list makes a larger circle, never text
//! spilling over its edge. Nodes carry `class`, `data-role`, `data-object`
//! and `data-unit` attributes so that programs (and the tests) can read the
//! picture back.

use crate::emit::picture::layout::{self, Graph, Layout};
use crate::emit::picture::{Picture, Role};
use crate::emit::text_size::{width, wrap};
use std::fmt::Write;

/// Fill colours, by role. Documented in docs/pictures.md.
pub const INPUT_FILL: &str = "#8fd18f";
/// Fill of an object that is only an output (purple).
pub const OUTPUT_FILL: &str = "#c5a3e6";
/// Fill of an object that is both an input and an output (blue).
pub const BOTH_FILL: &str = "#8fbfef";
/// Fill of a motion's square (red).
pub const MOTION_FILL: &str = "#d62728";

/// The fill colour of an object of this role.
pub fn fill(role: Role) -> &'static str {
    match role {
        Role::Input => INPUT_FILL,
        Role::Output => OUTPUT_FILL,
        Role::Both => BOTH_FILL,
    }
}

const FONT: &str = "DejaVu Sans, Verdana, Arial, sans-serif";
const NAME_SIZE: f64 = 13.0;
const NAME_LINE: f64 = 16.0;
const DETAIL_SIZE: f64 = 10.0;
const DETAIL_LINE: f64 = 12.5;
const MOTION_SIZE: f64 = 12.0;
const PAD: f64 = 10.0;
const MARGIN: f64 = 20.0;
/// Widths tried for the small lines of an object label.
const WRAP_WIDTHS: [f64; 7] = [80.0, 100.0, 120.0, 140.0, 170.0, 210.0, 260.0];

/// The text of a node, laid out in lines, and the size of its shape.
struct NodeText {
    /// (text, font size, bold) per line.
    lines: Vec<(String, f64, bool)>,
    block_height: f64,
    size: (f64, f64),
}

fn line_height(size: f64) -> f64 {
    if size >= NAME_SIZE {
        NAME_LINE
    } else {
        DETAIL_LINE
    }
}

fn block(lines: &[(String, f64, bool)]) -> (f64, f64) {
    let w = lines
        .iter()
        .map(|(t, s, bold)| width(t, *s) * if *bold { 1.1 } else { 1.0 })
        .fold(0.0, f64::max);
    let h = lines.iter().map(|l| line_height(l.1)).sum();
    (w, h)
}

fn object_text(name: &str, details: &[String]) -> NodeText {
    let mut best: Option<NodeText> = None;
    for max in WRAP_WIDTHS {
        let mut lines = vec![(name.to_string(), NAME_SIZE, true)];
        for d in details {
            lines.extend(
                wrap(d, DETAIL_SIZE, max)
                    .into_iter()
                    .map(|l| (l, DETAIL_SIZE, false)),
            );
        }
        let (w, h) = block(&lines);
        let d = (w * w + h * h).sqrt() + PAD;
        let d = d.max(44.0);
        if best.as_ref().is_none_or(|b| d < b.size.0) {
            best = Some(NodeText {
                lines,
                block_height: h,
                size: (d, d),
            });
        }
    }
    best.expect("at least one width is tried")
}

fn motion_text(name: &str, success: f64) -> NodeText {
    let mut lines: Vec<(String, f64, bool)> = wrap(name, MOTION_SIZE, 110.0)
        .into_iter()
        .map(|l| (l, MOTION_SIZE, true))
        .collect();
    lines.push((
        format!("p = {}", crate::emit::readable::probability(success)),
        DETAIL_SIZE,
        false,
    ));
    let (w, h) = block(&lines);
    let side = (w.max(h) + 2.0 * PAD).max(40.0);
    NodeText {
        lines,
        block_height: h,
        size: (side, side),
    }
}

/// The length of [`esc`]`(s)`, found without making it: the sizes of
/// pictures and pages are estimated from it, since a label of `&` takes
/// five times its length once escaped.
pub(crate) fn escaped_len(s: &str) -> usize {
    s.len()
        + s.bytes()
            .map(|b| match b {
                b'&' => 4,
                b'<' | b'>' => 3,
                b'"' | b'\'' => 5,
                _ => 0,
            })
            .sum::<usize>()
}

/// Escapes text for XML (SVG, and the report's XHTML-compatible page).
pub(crate) fn esc(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            _ => out.push(c),
        }
    }
    out
}

fn write_lines(out: &mut String, t: &NodeText, cx: f64, cy: f64, colour: &str) {
    let mut top = cy - t.block_height / 2.0;
    for (text, size, bold) in &t.lines {
        let h = line_height(*size);
        // Baseline: the line's box centred on its share of the block.
        let baseline = top + h / 2.0 + size * 0.36;
        let _ = writeln!(
            out,
            r#"<text x="{cx:.1}" y="{baseline:.1}" font-size="{size}"{} fill="{colour}">{}</text>"#,
            if *bold { r#" font-weight="bold""# } else { "" },
            esc(text)
        );
        top += h;
    }
}

/// The path of an edge: straight through layer bands, a vertical-tangent
/// curve across each gap between layers.
fn edge_path(points: &[(f64, f64)]) -> String {
    let mut d = String::new();
    let (x0, y0) = points[0];
    let _ = write!(d, "M{x0:.1},{y0:.1}");
    let mut at = points[0];
    for (i, &(x, y)) in points.iter().enumerate().skip(1) {
        if i % 2 == 1 {
            // Zero-length straight pieces are left out: an arrowhead takes
            // its direction from the last piece drawn.
            if (y - at.1).abs() > 0.5 {
                let _ = write!(d, " L{x:.1},{y:.1}");
                at = (x, y);
            }
        } else {
            let (px, py) = at;
            let my = (py + y) / 2.0;
            let _ = write!(d, " C{px:.1},{my:.1} {x:.1},{my:.1} {x:.1},{y:.1}");
            at = (x, y);
        }
    }
    d
}

/// The SVG document of a picture.
pub fn picture(pic: &Picture) -> String {
    let objects: Vec<NodeText> = pic
        .objects
        .iter()
        .map(|o| object_text(&o.name, &o.details))
        .collect();
    let motions: Vec<NodeText> = pic
        .motions
        .iter()
        .map(|m| motion_text(&m.name, m.success))
        .collect();
    let n_obj = objects.len();
    let n_motion = motions.len();
    // An output that is already there gets a copy under its motion (an
    // "again" node), so that it does not send a line back up the picture.
    let again: Vec<usize> = (0..pic.edges.len())
        .filter(|&i| pic.made_again(&pic.edges[i]))
        .collect();
    let mut rank = pic.rank();
    let mut sizes: Vec<(f64, f64)> = objects.iter().chain(&motions).map(|t| t.size).collect();
    let mut target = vec![usize::MAX; pic.edges.len()];
    for (k, &i) in again.iter().enumerate() {
        let e = &pic.edges[i];
        rank.push(rank[n_obj + e.motion] + 1);
        sizes.push(objects[e.object].size);
        target[i] = n_obj + n_motion + k;
    }
    let graph = Graph {
        sizes,
        rank,
        edges: pic
            .edges
            .iter()
            .enumerate()
            .map(|(i, e)| {
                let m = n_obj + e.motion;
                match (e.input, target[i]) {
                    (true, _) => (e.object, m),
                    (false, usize::MAX) => (m, e.object),
                    (false, copy) => (m, copy),
                }
            })
            .collect(),
    };
    let lay: Layout = layout::layout(&graph);
    let has_back = lay.edges.iter().any(|e| e.back);

    // Heading and legend above the drawing.
    // A picture of no units (a goal that cannot be made) is its heading
    // alone: no legend, no drawing.
    let empty = pic.objects.is_empty() && pic.motions.is_empty();
    let mut legend_svg = String::new();
    let legend_w = if empty {
        0.0
    } else {
        let marked = pic.objects.iter().any(|o| o.marked);
        let marked = marked.then(|| pic.marked_means.as_deref().unwrap_or(SUBSTITUTED));
        legend(&mut legend_svg, 0.0, has_back, !again.is_empty(), marked)
    };
    let inner_width = lay
        .width
        .max(legend_w)
        .max(if empty { 640.0 } else { 360.0 });
    let mut heading: Vec<(String, f64, bool)> = Vec::new();
    for (i, line) in pic.title.iter().enumerate() {
        let size = if i == 0 { 15.0 } else { 11.0 };
        for l in wrap(line, size, inner_width) {
            heading.push((l, size, i == 0));
        }
    }
    let heading_h: f64 = heading
        .iter()
        .map(|(_, s, _)| if *s > 12.0 { 20.0 } else { 15.0 })
        .sum();
    let legend_y = MARGIN + heading_h + 14.0;
    let top = legend_y + 26.0;
    let total_w = inner_width + 2.0 * MARGIN;
    let total_h = if empty {
        MARGIN + heading_h + MARGIN
    } else {
        top + lay.height + MARGIN
    };

    let mut out = String::new();
    let _ = writeln!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{total_w:.0}" height="{total_h:.0}" viewBox="0 0 {total_w:.0} {total_h:.0}" font-family="{FONT}" text-anchor="middle">"#
    );
    out.push_str(concat!(
        r#"<defs><marker id="arrow" viewBox="0 0 10 10" refX="10" refY="5" markerWidth="7" markerHeight="7" orient="auto-start-reverse">"#,
        r##"<path d="M0,0 L10,5 L0,10 z" fill="#444"/></marker></defs>"##,
        "\n"
    ));
    let _ = writeln!(
        out,
        r#"<rect width="{total_w:.0}" height="{total_h:.0}" fill="white"/>"#
    );
    let mut y = MARGIN;
    for (text, size, bold) in &heading {
        let h = if *size > 12.0 { 20.0 } else { 15.0 };
        let _ = writeln!(
            out,
            r##"<text class="title" x="{MARGIN}" y="{:.1}" font-size="{size}"{} text-anchor="start" fill="#222">{}</text>"##,
            y + h * 0.75,
            if *bold { r#" font-weight="bold""# } else { "" },
            esc(text)
        );
        y += h;
    }
    let _ = writeln!(
        out,
        r#"<g transform="translate(0,{legend_y:.1})">{legend_svg}</g>"#
    );

    let _ = writeln!(
        out,
        r#"<g class="edges" transform="translate({MARGIN},{top:.1})" fill="none">"#
    );
    // Back edges last, on top, and a little to the side: one may share its
    // route with an output edge (a unit that needs its own output).
    let forward = pic.edges.iter().zip(&lay.edges).filter(|(_, l)| !l.back);
    let back = pic.edges.iter().zip(&lay.edges).filter(|(_, l)| l.back);
    for (e, path) in forward.chain(back) {
        let (style, points) = if path.back {
            let moved: Vec<(f64, f64)> = path.points.iter().map(|&(x, y)| (x + 6.0, y)).collect();
            (r##"stroke="#b05050" stroke-dasharray="5,3""##, moved)
        } else {
            (r##"stroke="#555""##, path.points.clone())
        };
        let _ = writeln!(
            out,
            r#"<path class="edge" data-input="{}" d="{}" {style} stroke-width="1.2" marker-end="url(#arrow)"/>"#,
            e.input,
            edge_path(&points)
        );
    }
    out.push_str("</g>\n");

    let _ = writeln!(
        out,
        r#"<g class="nodes" transform="translate({MARGIN},{top:.1})">"#
    );
    for (i, (o, t)) in pic.objects.iter().zip(&objects).enumerate() {
        let (cx, cy) = lay.centers[i];
        let goal = pic.goal == Some(i);
        let _ = writeln!(
            out,
            r#"<g class="object{}{}" data-role="{}" data-object="{}">"#,
            if goal { " goal" } else { "" },
            match (o.marked, &pic.marked_means) {
                (false, _) => "",
                (true, None) => " substituted",
                (true, Some(_)) => " blocking",
            },
            o.role.name(),
            o.id.0
        );
        let _ = writeln!(out, "<title>{}</title>", esc(&o.describe));
        let _ = writeln!(
            out,
            r##"<circle cx="{cx:.1}" cy="{cy:.1}" r="{:.1}" fill="{}" stroke="{}" stroke-width="{}"/>"##,
            t.size.0 / 2.0,
            fill(o.role),
            if goal { "#000" } else { "#444" },
            if goal { 3 } else { 1 }
        );
        if o.marked {
            let _ = writeln!(
                out,
                r##"<circle cx="{cx:.1}" cy="{cy:.1}" r="{:.1}" fill="none" stroke="{MARK}" stroke-width="3" stroke-dasharray="6,3"/>"##,
                t.size.0 / 2.0 + 4.0
            );
        }
        write_lines(&mut out, t, cx, cy, "#111");
        out.push_str("</g>\n");
    }
    for (k, &i) in again.iter().enumerate() {
        let o = &pic.objects[pic.edges[i].object];
        let t = &objects[pic.edges[i].object];
        let (cx, cy) = lay.centers[n_obj + n_motion + k];
        let _ = writeln!(
            out,
            r#"<g class="again" data-role="{}" data-object="{}"><title>again: {}</title>"#,
            o.role.name(),
            o.id.0,
            esc(&o.describe)
        );
        let _ = writeln!(
            out,
            r##"<circle cx="{cx:.1}" cy="{cy:.1}" r="{:.1}" fill="{}" fill-opacity="0.45" stroke="#444" stroke-dasharray="4,3"/>"##,
            t.size.0 / 2.0,
            fill(o.role),
        );
        write_lines(&mut out, t, cx, cy, "#333");
        out.push_str("</g>\n");
    }
    for (k, (m, t)) in pic.motions.iter().zip(&motions).enumerate() {
        let (cx, cy) = lay.centers[n_obj + k];
        let (w, h) = t.size;
        let _ = writeln!(
            out,
            r#"<g class="motion" data-unit="{}"><title>unit {} ({}): {}, success rate {}</title>"#,
            m.unit.0,
            m.unit.0,
            esc(&m.location),
            esc(&m.name),
            crate::emit::readable::probability(m.success)
        );
        let _ = writeln!(
            out,
            r##"<rect x="{:.1}" y="{:.1}" width="{w:.1}" height="{h:.1}" fill="{MOTION_FILL}" stroke="#7a1010"/>"##,
            cx - w / 2.0,
            cy - h / 2.0
        );
        write_lines(&mut out, t, cx, cy, "white");
        out.push_str("</g>\n");
    }
    out.push_str("</g>\n</svg>\n");
    out
}

/// Writes the legend on the line `y`; returns its width.
/// The ring around an object an approximate tree substituted or spliced in.
const MARK: &str = "#e07000";

/// What a marked object is unless the picture says otherwise.
const SUBSTITUTED: &str = "substituted or spliced in (approximate tree)";

fn legend(out: &mut String, y: f64, has_back: bool, has_again: bool, marked: Option<&str>) -> f64 {
    let mut x = MARGIN;
    let _ = writeln!(
        out,
        r#"<g class="legend" font-size="11" text-anchor="start">"#
    );
    for (role, text) in [
        (Role::Input, "only an input"),
        (Role::Output, "only an output"),
        (Role::Both, "input and output"),
    ] {
        let _ = writeln!(
            out,
            r##"<circle cx="{:.1}" cy="{y:.1}" r="7" fill="{}" stroke="#444"/><text x="{:.1}" y="{:.1}" fill="#222">{text}</text>"##,
            x + 7.0,
            fill(role),
            x + 19.0,
            y + 4.0
        );
        x += 26.0 + width(text, 11.0);
    }
    let _ = writeln!(
        out,
        r##"<rect x="{x:.1}" y="{:.1}" width="14" height="14" fill="{MOTION_FILL}"/><text x="{:.1}" y="{:.1}" fill="#222">motion, p = success rate</text>"##,
        y - 7.0,
        x + 19.0,
        y + 4.0
    );
    x += 30.0 + width("motion, p = success rate", 11.0);
    let again_text = "an output already drawn above (a copy)";
    if has_again {
        let _ = writeln!(
            out,
            r##"<circle cx="{:.1}" cy="{y:.1}" r="7" fill="#ddd" stroke="#444" stroke-dasharray="3,2"/><text x="{:.1}" y="{:.1}" fill="#222">{again_text}</text>"##,
            x + 7.0,
            x + 19.0,
            y + 4.0
        );
        x += 30.0 + width(again_text, 11.0);
    }
    if let Some(marked_text) = marked {
        let _ = writeln!(
            out,
            r##"<circle cx="{:.1}" cy="{y:.1}" r="7" fill="none" stroke="{MARK}" stroke-width="3" stroke-dasharray="6,3"/><text x="{:.1}" y="{:.1}" fill="#222">{marked_text}</text>"##,
            x + 7.0,
            x + 19.0,
            y + 4.0
        );
        x += 30.0 + width(marked_text, 11.0);
    }
    let back_text = "input made only by a later unit or itself (a cycle)";
    if has_back {
        let _ = writeln!(
            out,
            r##"<path d="M{x:.1},{y:.1} h26" stroke="#b05050" stroke-dasharray="5,3"/><text x="{:.1}" y="{:.1}" fill="#222">{back_text}</text>"##,
            x + 32.0,
            y + 4.0
        );
        x += 32.0 + width(back_text, 11.0);
    }
    out.push_str("</g>\n");
    x - MARGIN
}

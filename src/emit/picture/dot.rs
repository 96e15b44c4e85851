//! A [`Picture`] in Graphviz's DOT language, for people who have Graphviz
//! (`dot -Tpdf`). Same conventions and colours as the SVG; Graphviz does
//! its own layout. Nothing in foon runs Graphviz.

use crate::emit::picture::Picture;
use crate::emit::picture::svg::{MOTION_FILL, fill};
use std::fmt::Write;

/// A DOT string literal: quoted, with `"` and `\` escaped.
fn quote(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars() {
        match c {
            '"' | '\\' => {
                out.push('\\');
                out.push(c);
            }
            '\n' => out.push_str("\\n"),
            _ => out.push(c),
        }
    }
    out.push('"');
    out
}

/// Text for an HTML-like label.
fn html(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The DOT document of a picture (a `digraph`), for Graphviz to lay out.
pub fn picture(pic: &Picture) -> String {
    let mut out = String::from("digraph task_tree {\n  rankdir=TB;\n");
    out.push_str("  node [fontname=\"Helvetica\", fontsize=12];\n");
    if !pic.title.is_empty() {
        let _ = writeln!(
            out,
            "  labelloc=t;\n  label={};",
            quote(&pic.title.join("\n"))
        );
    }
    for (i, o) in pic.objects.iter().enumerate() {
        let mut label = format!("<B>{}</B>", html(&o.name));
        for d in &o.details {
            let _ = write!(label, "<BR/><FONT POINT-SIZE=\"9\">{}</FONT>", html(d));
        }
        let _ = writeln!(
            out,
            "  o{i} [shape=circle, style=filled, fillcolor=\"{}\", penwidth={}, tooltip={}, label=<{label}>];",
            fill(o.role),
            if pic.goal == Some(i) { 3 } else { 1 },
            quote(&o.describe)
        );
    }
    for (k, m) in pic.motions.iter().enumerate() {
        let _ = writeln!(
            out,
            "  m{k} [shape=square, style=filled, fillcolor=\"{MOTION_FILL}\", fontcolor=white, tooltip={}, label=<<B>{}</B><BR/><FONT POINT-SIZE=\"9\">p = {}</FONT>>];",
            quote(&format!("unit {} ({})", m.unit.0, m.location)),
            html(&m.name),
            crate::emit::readable::probability(m.success)
        );
    }
    for e in &pic.edges {
        if e.input {
            let _ = writeln!(out, "  o{} -> m{};", e.object, e.motion);
        } else {
            let _ = writeln!(out, "  m{} -> o{};", e.motion, e.object);
        }
    }
    out.push_str("}\n");
    out
}

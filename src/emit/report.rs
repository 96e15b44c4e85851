//! The experiment as a static web page: `index.html` with the table of goals
//! × algorithms, a bar chart per goal drawn as inline SVG, and a picture of
//! every tree in `trees/`, each table cell linking to its picture.
//!
//! The page is plain HTML and SVG with its style inline: no script, no font,
//! nothing fetched, so it opens offline. It is also well-formed XML, so
//! programs (and the tests) can read it back with an XML parser.

use crate::answer::{Outcome, Row};
use crate::emit::picture;
use crate::emit::picture::svg::{esc, escaped_len};
use crate::emit::readable;
use crate::error::Result;
use crate::model::problem::Problem;
use crate::search::Algorithm;
use std::fmt::Write;

/// What a cell's answer is.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Answer {
    /// A tree (executable or not).
    Tree,
    /// The goal cannot be made from this kitchen (the same for every
    /// algorithm of the goal).
    CannotMake,
    /// The goal is not an object of the FOON.
    NotInFoon,
}

/// One cell of the report: what the table shows for a goal and algorithm.
/// Every figure is optional where some rows have none, and a column (or a
/// line of a cell) appears only when some row has a value for it.
#[derive(Clone, Debug, PartialEq)]
pub struct ReportRow {
    /// The goal's label.
    pub goal: String,
    /// The algorithm's command-line name.
    pub algorithm: String,
    /// What the answer is: a tree, "cannot be made", or not in the FOON.
    pub answer: Answer,
    /// Units in the tree; `None` when there is no tree.
    pub units: Option<usize>,
    /// Whether the tree can be executed from the kitchen.
    pub executable: bool,
    /// Why the tree is not executable, or why there is none, in one line
    /// (for a goal that cannot be made: the blocking objects and the
    /// additions).
    pub why: Option<String>,
    /// For a goal that cannot be made, the derivation, line by line;
    /// empty otherwise.
    pub derivation: Vec<crate::emit::why_not::Line>,
    /// Success probability of the tree (product of its motions' rates),
    /// where the search reports one.
    pub probability: Option<f64>,
    /// Time of the search and its check, in seconds.
    pub seconds: f64,
    /// The paper's figure, with `--paper` and where the paper has one.
    pub paper_units: Option<u32>,
    /// Path of the tree's picture, relative to the report.
    pub picture: Option<String>,
}

impl ReportRow {
    /// The cell of row `r`; `paper` adds the paper's figure, and `picture` is
    /// the path of the tree's picture, if one was drawn.
    pub fn new(p: &Problem, r: &Row, paper: bool, picture: Option<String>) -> ReportRow {
        let why = crate::emit::why_not::why(p, r);
        let (answer, derivation) = match &r.outcome {
            Outcome::Tree { .. } => (Answer::Tree, Vec::new()),
            Outcome::CannotMake { why, .. } => (
                Answer::CannotMake,
                crate::emit::why_not::derivation_lines(p, why),
            ),
            Outcome::NotInFoon(_) => (Answer::NotInFoon, Vec::new()),
        };
        ReportRow {
            goal: r.goal.label.clone(),
            algorithm: r.algorithm.name().to_string(),
            answer,
            units: r.units(),
            executable: r.executable(),
            why,
            derivation,
            probability: r.probability(p),
            seconds: r.seconds,
            paper_units: if paper {
                crate::experiment::paper::units(&r.goal.label, r.algorithm)
            } else {
                None
            },
            picture,
        }
    }

    /// What the cell says of its answer: `executable`, `not executable`,
    /// `cannot be made` or `not in the FOON`.
    pub fn verdict(&self) -> &'static str {
        match self.answer {
            Answer::Tree if self.executable && self.units == Some(0) => {
                "executable: already in the kitchen"
            }
            Answer::Tree if self.executable => "executable",
            Answer::Tree => "not executable",
            Answer::CannotMake => "cannot be made",
            Answer::NotInFoon => "not in the FOON",
        }
    }
}

/// The file name of a tree's picture: `tree_<algorithm>_<stem>.svg`, named
/// like the `--out` text files; `stem` is the goal's part of file names
/// ([`crate::answer::GoalNames::stem`], or [`crate::answer::file_stem`] for
/// a goal alone).
pub fn picture_name(stem: &str, algorithm: Algorithm) -> String {
    format!("tree_{algorithm}_{stem}.svg")
}

/// Each row's picture, built as it is asked for: its file name and the
/// picture, or `None` for a row without a tree. `room(what, bytes)` is
/// asked before each picture is made ([`Dataset::check_memory`](crate::Dataset::check_memory)
/// refuses what would pass the memory limit). The caller writes them
/// (`foon::write_experiment_pictures`).
pub fn pictures<'a>(
    p: &'a Problem,
    rows: &'a [Row],
    room: &'a dyn Fn(&str, u64) -> Result<()>,
) -> impl Iterator<Item = Result<Option<(String, picture::Picture)>>> + 'a {
    let goals = crate::answer::GoalNames::of_rows(rows);
    rows.iter().map(move |r| {
        let Outcome::Tree {
            goal,
            found,
            verdict,
            ..
        } = &r.outcome
        else {
            return Ok(None);
        };
        room(
            "drawing the trees",
            picture::bytes_for(p, &found.tree.units),
        )?;
        let pic = picture::of_tree(p, *goal, r.algorithm, &found.tree, verdict);
        Ok(Some((picture_name(&goals.stem(&r.goal), r.algorithm), pic)))
    })
}

/// Writes the report's page to `out`: a row per result, each linking to
/// its picture as named in `pictures` (one per row, as [`pictures`] gives
/// them; the page sits above a `trees/` directory that holds them). `room`
/// as for [`pictures`], asked before the page is made.
pub fn write_index(
    p: &Problem,
    rows: &[Row],
    paper: bool,
    heading: &str,
    pictures: Vec<Option<String>>,
    room: &dyn Fn(&str, u64) -> Result<()>,
    out: &mut impl std::io::Write,
) -> Result<()> {
    // Goals sharing a label are told apart.
    let goals = crate::answer::GoalNames::of_rows(rows);
    let report_rows: Vec<ReportRow> = rows
        .iter()
        .zip(pictures)
        .map(|(r, name)| ReportRow {
            goal: goals.shown(&r.goal).to_string(),
            ..ReportRow::new(p, r, paper, name.map(|n| format!("trees/{n}")))
        })
        .collect();
    room("writing the report page", page_bytes(heading, &report_rows))?;
    out.write_all(html(heading, &report_rows, paper).as_bytes())
        .map_err(|e| crate::error::Error::io("the report page", e))
}

/// The memory [`html`] takes for `rows`, found before it is made: a row's
/// goal is named six times (its table row, its section, its chart), its
/// algorithm four, its reasons twice, each escaped, with 2,048 bytes of markup
/// and chart; all of it twice for a string's growth.
fn page_bytes(heading: &str, rows: &[ReportRow]) -> u64 {
    let text: u64 = rows
        .iter()
        .map(|r| {
            let why = r.why.as_deref().map_or(0, escaped_len)
                + r.derivation
                    .iter()
                    .map(|l| escaped_len(&l.text()))
                    .sum::<usize>();
            2048 + 6 * escaped_len(&r.goal) + 4 * escaped_len(&r.algorithm) + 2 * why
        })
        .sum::<usize>() as u64;
    2 * (text + 4 * escaped_len(heading) as u64 + STYLE.len() as u64 + 1024)
}

/// Goals and algorithms in the order the rows first name them.
fn axes(rows: &[ReportRow]) -> (Vec<&str>, Vec<&str>) {
    let mut goals: Vec<&str> = Vec::new();
    let mut algorithms: Vec<&str> = Vec::new();
    for r in rows {
        if !goals.contains(&r.goal.as_str()) {
            goals.push(&r.goal);
        }
        if !algorithms.contains(&r.algorithm.as_str()) {
            algorithms.push(&r.algorithm);
        }
    }
    (goals, algorithms)
}

const STYLE: &str = "
body { font-family: DejaVu Sans, Verdana, Arial, sans-serif; margin: 2em; color: #222; }
table { border-collapse: collapse; margin: 1em 0; }
th, td { border: 1px solid #ccc; padding: 0.35em 0.6em; vertical-align: top; text-align: left; }
th { background: #f3f3f3; }
td a { font-weight: bold; }
.ok { color: #1a7f37; }
.no { color: #b42318; }
.small { font-size: 0.82em; color: #555; }
.differs { color: #b54708; font-weight: bold; }
section { margin: 1.5em 0; }
h2 { font-size: 1.1em; margin-bottom: 0.3em; }
";

/// The page.
pub fn html(heading: &str, rows: &[ReportRow], paper: bool) -> String {
    let (goals, algorithms) = axes(rows);
    let cell = |g: &str, a: &str| rows.iter().find(|r| r.goal == g && r.algorithm == a);
    let mut out = String::new();
    out.push_str("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n");
    let _ = writeln!(out, "<title>{}</title>", esc(heading));
    let _ = writeln!(out, "<style>{STYLE}</style>\n</head>\n<body>");
    let _ = writeln!(out, "<h1>{}</h1>", esc(heading));
    out.push_str(
        "<p>Units in each task tree, whether it is executable from the kitchen, and the time the search and its check took. Each figure links to a picture of its tree.",
    );
    if paper {
        out.push_str(" The paper's own figure is given beside ours where the paper has one.");
    }
    out.push_str("</p>\n");

    // The table.
    out.push_str("<table id=\"results\">\n<thead><tr><th>goal</th>");
    for a in &algorithms {
        let _ = write!(out, "<th>{}</th>", esc(a));
    }
    out.push_str("</tr></thead>\n<tbody>\n");
    for g in &goals {
        let _ = write!(out, "<tr data-goal=\"{0}\"><th>{0}</th>", esc(g));
        for a in &algorithms {
            let _ = write!(out, "<td data-algorithm=\"{}\">", esc(a));
            if let Some(r) = cell(g, a) {
                write_cell(&mut out, r);
            }
            out.push_str("</td>");
        }
        out.push_str("</tr>\n");
    }
    out.push_str("</tbody>\n</table>\n");

    // A chart per goal, all on one scale.
    let scale = Scale::of(rows, paper);
    for g in &goals {
        let _ = writeln!(
            out,
            "<section class=\"goal\" data-goal=\"{0}\">\n<h2>{0}</h2>",
            esc(g)
        );
        let of_goal: Vec<&ReportRow> = algorithms.iter().filter_map(|a| cell(g, a)).collect();
        out.push_str(&bar_chart(&of_goal, paper, &scale));
        write_reasons(&mut out, &of_goal);
        out.push_str("</section>\n");
    }
    out.push_str("</body>\n</html>\n");
    out
}

/// Why a goal's rows have no executable tree, each reason once: what holds
/// for the goal (it cannot be made, with the derivation; it is not in the
/// FOON) in a paragraph, and the reasons of trees that cannot run, each
/// with the algorithms it holds for.
fn write_reasons(out: &mut String, rows: &[&ReportRow]) {
    let mut of_goal_told = false;
    let mut trees: Vec<(Vec<&str>, &str)> = Vec::new();
    for r in rows {
        let Some(why) = r.why.as_deref() else {
            continue;
        };
        if r.answer == Answer::Tree {
            match trees.iter_mut().find(|(_, w)| *w == why) {
                Some((algorithms, _)) => algorithms.push(&r.algorithm),
                None => trees.push((vec![&r.algorithm], why)),
            }
            continue;
        }
        if std::mem::replace(&mut of_goal_told, true) {
            continue;
        }
        let _ = writeln!(out, "<p class=\"why no\">{}</p>", esc(&capitalized(why)));
        write_derivation(out, &r.derivation);
    }
    if !trees.is_empty() {
        out.push_str("<ul class=\"small\">\n");
        for (algorithms, why) in trees {
            let _ = writeln!(
                out,
                "<li>{}: {}</li>",
                esc(&algorithms.join(", ")),
                esc(why)
            );
        }
        out.push_str("</ul>\n");
    }
}

/// The derivation of "cannot be made", folded (no script: `<details>`).
fn write_derivation(out: &mut String, lines: &[crate::emit::why_not::Line]) {
    use crate::emit::why_not::Line;
    if lines.is_empty() {
        return;
    }
    out.push_str("<details class=\"small\"><summary>why, step by step</summary>\n<ol>\n");
    let mut after = Vec::new();
    for line in lines {
        match line {
            Line::Cause(s) => {
                let _ = writeln!(out, "<li>{}</li>", esc(s));
            }
            Line::Hidden { .. } => after.push(line.text()),
            Line::Conclusion(s) => after.push(format!("So: {s}")),
        }
    }
    out.push_str("</ol>\n");
    for s in after {
        let _ = writeln!(out, "<p>{}</p>", esc(&s));
    }
    out.push_str("</details>\n");
}

fn capitalized(s: &str) -> String {
    let mut c = s.chars();
    match c.next() {
        Some(first) => first.to_uppercase().chain(c).collect(),
        None => String::new(),
    }
}

/// A cell says one thing: the tree's units and its verdict, or, with no
/// tree, only why (`cannot be made`), not "no tree" beside it.
fn write_cell(out: &mut String, r: &ReportRow) {
    if let Some(n) = r.units {
        let units = readable::count(n, "unit");
        match &r.picture {
            Some(href) => {
                let _ = write!(out, "<a href=\"{}\">{units}</a>", esc(href));
            }
            None => out.push_str(&esc(&units)),
        }
        out.push_str("<br/>");
    }
    let class = if r.executable { "ok" } else { "no" };
    let text = r.verdict();
    let title = r
        .why
        .as_ref()
        .map_or(String::new(), |w| format!(" title=\"{}\"", esc(w)));
    let span = format!("<span class=\"{class}\"{title}>{text}</span>");
    match (&r.picture, r.units) {
        (Some(href), None) => {
            let _ = write!(out, "<a href=\"{}\">{span}</a>", esc(href));
        }
        _ => out.push_str(&span),
    }
    if let Some(pr) = r.probability {
        let _ = write!(
            out,
            "<br/><span class=\"probability\">p = {}</span>",
            readable::probability(pr)
        );
    }
    if let Some(n) = r.paper_units {
        let differs = Some(n as usize) != r.units;
        let _ = write!(
            out,
            "<br/><span class=\"paper{}\">paper: {n}</span>",
            if differs { " differs" } else { "" }
        );
    }
    let _ = write!(
        out,
        "<br/><span class=\"small time\">{}</span>",
        esc(&readable::duration(r.seconds))
    );
}

const OURS_OK: &str = "#4e79a7";
const OURS_BLOCKED: &str = "#b0b0b0";
const PAPER_FILL: &str = "#f28e2b";

/// The one scale of every chart of a report: units per pixel and the ticks
/// of the axis, from the largest figure of any goal (ours, or the paper's
/// when shown), so that bars of different goals compare.
struct Scale {
    /// The axis's last tick, in units: a bar of this many units is
    /// [`BAR_W`] wide.
    top: f64,
    /// Units between ticks.
    step: f64,
    /// Width of the algorithms' labels, the same in every chart.
    label_w: f64,
}

/// Width of the bars' area, in pixels.
const BAR_W: f64 = 360.0;

impl Scale {
    fn of(rows: &[ReportRow], paper: bool) -> Scale {
        let max = rows
            .iter()
            .flat_map(|r| {
                [
                    r.units.map(|n| n as f64),
                    r.paper_units.filter(|_| paper).map(f64::from),
                ]
            })
            .flatten()
            .fold(1.0, f64::max);
        // A step of 1, 2 or 5 times a power of ten, for at most 6 ticks.
        let rough = max / 5.0;
        let power = 10f64.powf(rough.log10().floor());
        let step = [1.0, 2.0, 5.0, 10.0]
            .into_iter()
            .map(|m| m * power)
            .find(|&s| s >= rough)
            .unwrap_or(10.0 * power)
            .max(1.0);
        let label_w = rows
            .iter()
            .map(|r| crate::emit::text_size::width(&r.algorithm, 12.0))
            .fold(60.0, f64::max)
            + 12.0;
        Scale {
            top: (max / step).ceil() * step,
            step,
            label_w,
        }
    }

    /// Width of a bar of `n` units (at least a pixel, to be seen).
    fn width(&self, n: f64) -> f64 {
        (n / self.top * BAR_W).max(1.0)
    }
}

/// Horizontal bars, one per algorithm (ours), with the paper's thinner bar
/// under it when asked for and known, and an axis in units under them, on
/// the report's one `scale`. Grey bars are trees that are not executable.
fn bar_chart(rows: &[&ReportRow], paper: bool, scale: &Scale) -> String {
    let label_w = scale.label_w;
    let with_paper = paper && rows.iter().any(|r| r.paper_units.is_some());
    let group_h = if with_paper { 34.0 } else { 22.0 };
    let legend_h = 22.0;
    let axis_h = 34.0;
    let width = label_w + BAR_W + 150.0;
    let bars_h = group_h * rows.len() as f64 + 4.0;
    let height = legend_h + bars_h + axis_h;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "<svg class=\"chart\" xmlns=\"http://www.w3.org/2000/svg\" width=\"{width:.0}\" height=\"{height:.0}\" viewBox=\"0 0 {width:.0} {height:.0}\" font-size=\"12\" font-family=\"DejaVu Sans, Verdana, Arial, sans-serif\">"
    );
    // Legend.
    let mut x = 0.0;
    let mut key = |s: &mut String, fill: &str, text: &str| {
        let _ = write!(
            s,
            "<rect x=\"{x:.1}\" y=\"4\" width=\"12\" height=\"12\" fill=\"{fill}\"/><text x=\"{:.1}\" y=\"14\" fill=\"#333\">{text}</text>",
            x + 16.0
        );
        x += 30.0 + crate::emit::text_size::width(text, 12.0);
    };
    key(&mut s, OURS_OK, "units, executable");
    key(&mut s, OURS_BLOCKED, "units, not executable");
    if with_paper {
        key(&mut s, PAPER_FILL, "paper");
    }
    s.push('\n');
    for (i, r) in rows.iter().enumerate() {
        let y = legend_h + group_h * i as f64;
        let _ = write!(
            s,
            "<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"end\" fill=\"#222\">{}</text>",
            label_w - 8.0,
            y + 13.0,
            esc(&r.algorithm)
        );
        match r.units {
            Some(n) => {
                let w = scale.width(n as f64);
                let fill = if r.executable { OURS_OK } else { OURS_BLOCKED };
                let _ = write!(
                    s,
                    "<rect class=\"bar ours\" data-algorithm=\"{}\" data-units=\"{n}\" x=\"{label_w:.1}\" y=\"{y:.1}\" width=\"{w:.1}\" height=\"16\" fill=\"{fill}\"><title>{}</title></rect><text x=\"{:.1}\" y=\"{:.1}\" fill=\"#222\">{n}{}</text>",
                    esc(&r.algorithm),
                    readable::count(n, "unit"),
                    label_w + w + 5.0,
                    y + 13.0,
                    if r.executable {
                        ""
                    } else {
                        " (not executable)"
                    }
                );
            }
            None => {
                let _ = write!(
                    s,
                    "<text x=\"{label_w:.1}\" y=\"{:.1}\" fill=\"#b42318\">{}</text>",
                    y + 13.0,
                    r.verdict()
                );
            }
        }
        if let (true, Some(n)) = (with_paper, r.paper_units) {
            let w = scale.width(f64::from(n));
            let _ = write!(
                s,
                "<rect class=\"bar paper\" data-algorithm=\"{}\" data-units=\"{n}\" x=\"{label_w:.1}\" y=\"{:.1}\" width=\"{w:.1}\" height=\"9\" fill=\"{PAPER_FILL}\"><title>paper: {}</title></rect><text x=\"{:.1}\" y=\"{:.1}\" font-size=\"10\" fill=\"#7a4a12\">paper {n}</text>",
                esc(&r.algorithm),
                y + 19.0,
                readable::count(n as usize, "unit"),
                label_w + w + 5.0,
                y + 27.0
            );
        }
        s.push('\n');
    }
    // The axis: a line, a tick and a figure every `step` units, its name.
    let y = legend_h + bars_h;
    let _ = write!(
        s,
        "<g class=\"axis\" fill=\"#555\" font-size=\"10\"><path d=\"M{label_w:.1},{y:.1} h{BAR_W:.1}\" stroke=\"#888\"/>"
    );
    let ticks = (scale.top / scale.step).round() as usize;
    for k in 0..=ticks {
        let units = k as f64 * scale.step;
        let x = label_w + units / scale.top * BAR_W;
        let _ = write!(
            s,
            "<path d=\"M{x:.1},{y:.1} v4\" stroke=\"#888\"/><text x=\"{x:.1}\" y=\"{:.1}\" text-anchor=\"middle\">{}</text>",
            y + 15.0,
            readable::number(units)
        );
    }
    let _ = writeln!(
        s,
        "<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"middle\">units in the task tree</text></g>",
        label_w + BAR_W / 2.0,
        y + 29.0
    );
    s.push_str("</svg>\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(goal: &str, alg: &str, units: Option<usize>, ok: bool) -> ReportRow {
        ReportRow {
            goal: goal.into(),
            algorithm: alg.into(),
            answer: if units.is_some() {
                Answer::Tree
            } else {
                Answer::NotInFoon
            },
            derivation: Vec::new(),
            units,
            executable: ok,
            why: (!ok).then(|| "unit 3 needs <milk> & more".to_string()),
            probability: None,
            seconds: 0.001,
            paper_units: None,
            picture: units.map(|_| format!("trees/{alg}_{goal}.svg")),
        }
    }

    #[test]
    fn the_page_estimate_is_above_the_page() {
        // Many goals, long labels with characters that escape to five.
        let long = "&<".repeat(500);
        let rows: Vec<ReportRow> = (0..200)
            .flat_map(|i| {
                let goal = format!("{long}{i}");
                [
                    row(&goal, "ids", Some(4), true),
                    row(&goal, "gbfs-inputs", Some(5), false),
                    row(&goal, "optimal", None, false),
                ]
            })
            .collect();
        for paper in [false, true] {
            let page = html(&long, &rows, paper);
            assert!(
                page_bytes(&long, &rows) >= page.len() as u64,
                "{} < {}",
                page_bytes(&long, &rows),
                page.len()
            );
        }
    }

    #[test]
    fn the_page_is_xml_with_a_cell_per_goal_and_algorithm() {
        let rows = vec![
            row("salad", "ids", Some(4), true),
            row("salad", "gbfs-inputs", Some(5), false),
            row("soup", "ids", None, false),
        ];
        let page = html("t", &rows, false);
        let doc = roxmltree::Document::parse_with_options(
            &page,
            roxmltree::ParsingOptions {
                allow_dtd: true,
                ..Default::default()
            },
        )
        .expect("well-formed");
        let cells: Vec<(String, String)> = doc
            .descendants()
            .filter(|n| n.has_tag_name("td"))
            .map(|td| {
                let goal = td.parent().unwrap().attribute("data-goal").unwrap();
                (
                    goal.to_string(),
                    td.attribute("data-algorithm").unwrap().to_string(),
                )
            })
            .collect();
        assert_eq!(cells.len(), 4, "2 goals x 2 algorithms, one cell empty");
        assert!(page.contains("unit 3 needs &lt;milk&gt; &amp; more"));
        assert!(
            !page.contains("p = "),
            "no probability column without figures"
        );
        assert!(!page.contains("<script"));
    }

    #[test]
    fn a_probability_and_the_paper_figure_show_when_given() {
        let mut r = row("salad", "ids", Some(4), true);
        r.probability = Some(0.125);
        r.paper_units = Some(5);
        let page = html("t", &[r], true);
        assert!(page.contains("p = 0.125<"));
        assert!(page.contains("class=\"paper differs\">paper: 5<"));
        assert!(page.contains("class=\"bar paper\""));
    }
}

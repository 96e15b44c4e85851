//! The answer of `foon consolidate`: one row per recipe and the totals, as
//! a table, as JSON lines, and as an HTML page with a picture of each
//! consolidated tree.

use crate::check::consolidate::Consolidation;
use crate::check::describe::describe;
use crate::emit::picture::{self, svg};
use crate::emit::readable;
use crate::error::Result;
use crate::format::unit_list::ListedUnit;
use crate::model::tree::{TaskTree, Verdict};
use serde::Serialize;
use std::fmt::Write;

/// Costs are equal when they differ by less than this (sums of a few
/// decimals).
const EPS: f64 = 1e-9;

/// The figures over all recipes.
#[derive(Serialize, Debug, Default, PartialEq)]
pub struct Totals {
    /// Recipes consolidated.
    pub recipes: usize,
    /// Candidates, over all recipes.
    pub candidates: usize,
    /// Executable candidates.
    pub executable_candidates: usize,
    /// Recipes with a consolidated tree.
    pub consolidated: usize,
    /// Recipes whose consolidated tree costs less than their best
    /// executable candidate.
    pub improved: usize,
    /// The best executable candidates' costs, summed over the recipes with
    /// a consolidated tree.
    pub best_single_cost: f64,
    /// The consolidated trees' costs, summed.
    pub consolidated_cost: f64,
}

/// The totals of `rows`.
pub fn totals(rows: &[(String, Consolidation)]) -> Totals {
    let mut t = Totals {
        recipes: rows.len(),
        ..Totals::default()
    };
    for (_, c) in rows {
        t.candidates += c.candidates.len();
        t.executable_candidates += c.candidates.iter().filter(|x| x.executable).count();
        if let (Some(tree), Some((_, best))) = (&c.tree, c.best_candidate()) {
            t.consolidated += 1;
            t.best_single_cost += best;
            t.consolidated_cost += tree.cost;
            if tree.cost < best - EPS {
                t.improved += 1;
            }
        }
    }
    t
}

/// `1.5`, `0.25`: a cost as people read it.
fn cost(x: f64) -> String {
    readable::number((x * 1e6).round() / 1e6)
}

/// How many units came from each candidate, the candidates numbered from 1
/// as people count (`12 from #1, 2 from #3`); the JSON's `from` has the
/// candidate of every unit, counted from 0.
fn from_list(from: &[usize]) -> String {
    let mut counts: Vec<(usize, usize)> = Vec::new();
    for &i in from {
        match counts.iter_mut().find(|(c, _)| *c == i) {
            Some((_, n)) => *n += 1,
            None => counts.push((i, 1)),
        }
    }
    counts.sort_unstable();
    let v: Vec<String> = counts
        .iter()
        .map(|(c, n)| format!("{n} from #{}", c + 1))
        .collect();
    v.join(", ")
}

/// The table for people: a row per recipe, the candidates under it, then
/// the totals.
pub fn table(rows: &[(String, Consolidation)]) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{:<12} {:>10} {:>10} {:>12} {:>12} {:>6}  units from candidates",
        "recipe", "candidates", "executable", "best single", "consolidated", "units"
    );
    for (recipe, c) in rows {
        let best = c.best_candidate();
        let (cons, units, from) = match &c.tree {
            Some(t) => (cost(t.cost), t.order.len().to_string(), from_list(&t.from)),
            None => ("-".into(), "-".into(), "-".into()),
        };
        let _ = writeln!(
            out,
            "{:<12} {:>10} {:>10} {:>12} {:>12} {:>6}  {from}",
            readable::printable(recipe),
            c.candidates.len(),
            c.candidates.iter().filter(|x| x.executable).count(),
            best.map_or("-".into(), |(_, b)| cost(b)),
            cons,
            units
        );
        for (i, x) in c.candidates.iter().enumerate() {
            let _ = writeln!(
                out,
                "    #{} {}: cost {}, {}",
                i + 1,
                readable::printable(&x.file),
                cost(x.cost),
                match &x.why_not {
                    None => "executable".to_string(),
                    Some(w) => format!("not executable: {}", readable::printable(w)),
                }
            );
        }
    }
    let t = totals(rows);
    let _ = writeln!(
        out,
        "totals: {} ({} executable); {} consolidated; improved {} of them; best single candidates cost {} in all, consolidated trees {} (saved {})",
        readable::count(t.recipes, "recipe"),
        readable::count(t.executable_candidates, "candidate"),
        t.consolidated,
        t.improved,
        cost(t.best_single_cost),
        cost(t.consolidated_cost),
        cost(t.best_single_cost - t.consolidated_cost)
    );
    out
}

#[derive(Serialize)]
struct CandidateJson<'a> {
    file: &'a str,
    executable: bool,
    cost: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    why: Option<&'a str>,
}

#[derive(Serialize)]
struct ConsolidatedJson<'a> {
    executable: bool,
    cost: Option<f64>,
    units: usize,
    from: Vec<usize>,
    goal: Option<crate::model::object::ObjectSpec>,
    tree: &'a [ListedUnit],
}

#[derive(Serialize)]
struct RecipeJson<'a> {
    recipe: &'a str,
    goal: Option<&'a crate::model::object::ObjectSpec>,
    candidates: Vec<CandidateJson<'a>>,
    best_candidate: Option<usize>,
    consolidated: ConsolidatedJson<'a>,
}

/// One recipe as a JSON line: its candidates (file, executable, cost) and
/// the consolidated tree (executable, cost, units, the candidate each unit
/// came from, from 0, and the tree in the list form).
pub fn json_line(recipe: &str, c: &Consolidation) -> String {
    let j = RecipeJson {
        recipe,
        goal: c.goal.as_ref(),
        candidates: c
            .candidates
            .iter()
            .map(|x| CandidateJson {
                file: &x.file,
                executable: x.executable,
                cost: x.cost,
                why: x.why_not.as_deref(),
            })
            .collect(),
        best_candidate: c.best_candidate().map(|(i, _)| i),
        consolidated: match &c.tree {
            Some(t) => ConsolidatedJson {
                executable: true,
                cost: Some(t.cost),
                units: t.order.len(),
                from: t.from.clone(),
                goal: Some(t.goal.clone()),
                tree: &t.units,
            },
            None => ConsolidatedJson {
                executable: false,
                cost: None,
                units: 0,
                from: Vec::new(),
                goal: None,
                tree: &[],
            },
        },
    };
    serde_json::to_string(&j).expect("a consolidation serialises")
}

/// The totals as a JSON line `{"totals": {...}}`.
pub fn totals_json(rows: &[(String, Consolidation)]) -> String {
    #[derive(Serialize)]
    struct Wrap {
        totals: Totals,
    }
    serde_json::to_string(&Wrap {
        totals: totals(rows),
    })
    .expect("totals serialise")
}

const STYLE: &str = "
body { font-family: DejaVu Sans, Verdana, Arial, sans-serif; margin: 2em; color: #222; }
table { border-collapse: collapse; margin: 1em 0; }
th, td { border: 1px solid #ccc; padding: 0.35em 0.6em; vertical-align: top; text-align: left; }
th { background: #f3f3f3; }
.ok { color: #1a7f37; }
.no { color: #b42318; }
.small { font-size: 0.82em; color: #555; }
";

/// The page: the table of recipes, then per recipe its candidates and the
/// picture of its consolidated tree (`pictures[i]`, a path relative to the
/// page, when there is one).
pub fn html(
    rows: &[(String, Consolidation)],
    pictures: &[Option<String>],
    heading: &str,
) -> String {
    let esc = svg::esc;
    let mut out = String::new();
    out.push_str("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n");
    let _ = writeln!(
        out,
        "<title>{}</title>\n<style>{STYLE}</style>\n</head>\n<body>",
        esc(heading)
    );
    let _ = writeln!(out, "<h1>{}</h1>", esc(heading));
    out.push_str("<p>Per recipe: the candidates, how many are executable, the cost of the best of them, and the cost of the tree consolidated from all of them, with the candidate each of its units came from.</p>\n");
    out.push_str("<table id=\"recipes\">\n<thead><tr><th>recipe</th><th>goal</th><th>candidates</th><th>executable</th><th>best single</th><th>consolidated</th><th>units</th><th>units from candidates</th></tr></thead>\n<tbody>\n");
    for (recipe, c) in rows {
        let goal = c.goal.as_ref().map_or("-".to_string(), describe);
        let best = c.best_candidate().map_or("-".to_string(), |(_, b)| cost(b));
        let (cons, units, from) = match &c.tree {
            Some(t) => (
                format!("<span class=\"ok\">{}</span>", cost(t.cost)),
                t.order.len().to_string(),
                from_list(&t.from),
            ),
            None => (
                "<span class=\"no\">none</span>".to_string(),
                "-".into(),
                "-".into(),
            ),
        };
        let _ = writeln!(
            out,
            "<tr data-recipe=\"{0}\"><th><a href=\"#r-{0}\">{0}</a></th><td>{1}</td><td>{2}</td><td>{3}</td><td>{4}</td><td>{cons}</td><td>{units}</td><td>{5}</td></tr>",
            esc(recipe),
            esc(&goal),
            c.candidates.len(),
            c.candidates.iter().filter(|x| x.executable).count(),
            best,
            esc(&from)
        );
    }
    let t = totals(rows);
    let _ = writeln!(
        out,
        "</tbody>\n</table>\n<p id=\"totals\">{} recipes, {} of {} candidates executable; {} consolidated, {} improved; best single candidates cost {} in all, consolidated trees {}.</p>",
        t.recipes,
        t.executable_candidates,
        t.candidates,
        t.consolidated,
        t.improved,
        cost(t.best_single_cost),
        cost(t.consolidated_cost)
    );
    for ((recipe, c), pic) in rows.iter().zip(pictures) {
        let _ = writeln!(
            out,
            "<section id=\"r-{0}\">\n<h2>{0}</h2>\n<ol>",
            esc(recipe)
        );
        for x in &c.candidates {
            let what = match &x.why_not {
                None => "<span class=\"ok\">executable</span>".to_string(),
                Some(w) => format!(
                    "<span class=\"no\">not executable</span> <span class=\"small\">{}</span>",
                    esc(w)
                ),
            };
            let _ = writeln!(
                out,
                "<li>{}: cost {}, {what}</li>",
                esc(&x.file),
                cost(x.cost)
            );
        }
        out.push_str("</ol>\n");
        if let Some(p) = pic {
            let _ = writeln!(
                out,
                "<p><a href=\"{0}\"><img src=\"{0}\" alt=\"the consolidated tree of {1}\" style=\"max-width: 100%\"/></a></p>",
                esc(p),
                esc(recipe)
            );
        }
        out.push_str("</section>\n");
    }
    out.push_str("</body>\n</html>\n");
    out
}

/// The memory [`html`] takes for `rows`, found before it is made: a
/// recipe is named six times, its goal and each candidate's file and
/// reason twice, each escaped, with 1,024 bytes of markup a recipe, 256 a
/// candidate and 40 for its share of the units' origins; all of it twice
/// for a string's growth.
pub fn page_bytes(rows: &[(String, Consolidation)], heading: &str) -> u64 {
    let text: usize = rows
        .iter()
        .map(|(recipe, c)| {
            let goal = c
                .goal
                .as_ref()
                .map_or(1, |g| svg::escaped_len(&describe(g)));
            let candidates: usize = c
                .candidates
                .iter()
                .map(|x| {
                    296 + 2
                        * (svg::escaped_len(&x.file)
                            + x.why_not.as_deref().map_or(0, svg::escaped_len))
                })
                .sum();
            1024 + 6 * svg::escaped_len(recipe) + 2 * goal + candidates
        })
        .sum();
    2 * (text as u64 + 4 * svg::escaped_len(heading) as u64 + STYLE.len() as u64 + 2048)
}

/// A picture per consolidated tree, built as it is asked for: its file
/// name (the page links it as `trees/NAME`) and the picture, or `None` for
/// a recipe without a tree. The caller writes them and the page
/// ([`html`]; `foon::write_consolidation_report`). `room(what, bytes)` is
/// asked before each picture is made.
pub fn pictures<'a>(
    rows: &'a [(String, Consolidation)],
    room: &'a dyn Fn(&str, u64) -> Result<()>,
) -> impl Iterator<Item = Result<Option<(String, picture::Picture)>>> + 'a {
    rows.iter().enumerate().map(move |(i, (recipe, c))| {
        let Some(t) = c.tree.as_ref() else {
            return Ok(None);
        };
        room(
            "drawing the trees",
            picture::bytes_for(&c.problem, &t.order),
        )?;
        let tree = TaskTree {
            goal: t.goal_id,
            units: t.order.iter().rev().copied().collect(),
        };
        let verdict = Verdict::Executable {
            order: t.order.clone(),
        };
        let mut pic = picture::of_tree(
            &c.problem,
            t.goal_id,
            crate::search::Algorithm::MinCost,
            &tree,
            &verdict,
        );
        pic.title[0] = format!(
            "{recipe}: consolidated, {}, cost {}",
            readable::count(t.order.len(), "unit"),
            cost(t.cost)
        );
        // The index keeps names apart; the recipe, made safe, tells them.
        let safe: String = recipe
            .chars()
            .take(64)
            .map(|ch| {
                if ch.is_ascii_alphanumeric() || ch == '-' {
                    ch
                } else {
                    '_'
                }
            })
            .collect();
        Ok(Some((format!("consolidated_{}_{safe}.svg", i + 1), pic)))
    })
}

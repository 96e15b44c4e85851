//! Approximate retrieval through the front door: the word model loaded from
//! a path, the environment or the embedded subset; the approximator of a
//! dataset; recipes read from files and directories; the answers as text
//! and JSON (the tree in the form of `foon search --format json`) and the
//! best tree as a picture.

use crate::approx::{Answer, Approximation, Approximator, Request};
use crate::emit;
use crate::error::{Error, Result};
use crate::format;
use crate::load::{Dataset, Inputs};
use crate::similar::{Similarity, WordVectors};
use serde_json::{Value, json};
use std::path::{Path, PathBuf};

/// The environment variable naming a word-vector file, when `--vectors` is
/// not given.
pub const VECTORS_ENV: &str = "FOON_VECTORS";

/// The word model: `path`, else the file `FOON_VECTORS` names, else the
/// embedded subset; a file is read within what this machine has available.
pub fn load_similarity(path: Option<&Path>) -> Result<Similarity> {
    load_similarity_within(path, crate::util::limits::MemoryLimit::of_machine())
}

/// [`load_similarity`] within `limit` (a dataset's
/// [`Dataset::memory_limit`], say).
pub fn load_similarity_within(
    path: Option<&Path>,
    limit: Option<crate::util::limits::MemoryLimit>,
) -> Result<Similarity> {
    let from_env = std::env::var_os(VECTORS_ENV)
        .filter(|v| !v.is_empty())
        .map(PathBuf::from);
    let vectors = match path.map(Path::to_path_buf).or(from_env) {
        Some(p) => WordVectors::load_within(&p, limit)?,
        None => WordVectors::embedded(),
    };
    Ok(Similarity::new(vectors))
}

impl Dataset {
    /// The approximator of this dataset with `sim`. `inputs` are the ones
    /// the dataset was loaded from; they are not read again: the kitchen,
    /// utensil and motion lists the load kept are handed on (the adapted
    /// trees are problems of their own, and the kitchen's objects the FOON
    /// lacks may stand in for others).
    pub fn approximator<'a>(
        &'a self,
        _inputs: &Inputs,
        sim: &'a Similarity,
    ) -> Result<Approximator<'a>> {
        Ok(Approximator::new(
            &self.problem,
            sim,
            self.lists.kitchen_objects(),
            self.lists.utensils.clone(),
            self.lists.motions.clone(),
        ))
    }
}

/// Most bytes a recipe file may have.
const RECIPE_MAX_BYTES: u64 = 1 << 20;

/// Reads one recipe file.
pub fn read_recipe(path: &Path) -> Result<Request> {
    let name = path.display().to_string();
    let io = |source| Error::Io {
        path: name.clone(),
        source,
    };
    let meta = std::fs::metadata(path).map_err(io)?;
    if !meta.is_file() || meta.len() > RECIPE_MAX_BYTES {
        return Err(Error::Usage(format!(
            "{name}: expected a recipe file (JSON, at most 1 MiB)"
        )));
    }
    let bytes = std::fs::read(path).map_err(io)?;
    let text = std::str::from_utf8(&bytes).map_err(|e| {
        let at = e.valid_up_to();
        let line = 1 + bytes[..at].iter().filter(|&&b| b == b'\n').count();
        Error::parse(
            &name,
            line,
            "not UTF-8 text: expected a recipe {\"id\", \"type\", \"ingredients\": [{\"object\", \"state\"}]}",
        )
    })?;
    Request::from_json(text, &name)
}

/// Every `*.json` recipe under `dir` (sub-directories too), in path order.
pub fn read_recipes(dir: &Path) -> Result<Vec<Request>> {
    let mut files = Vec::new();
    collect(dir, &mut files, 0)?;
    files.sort();
    if files.is_empty() {
        return Err(Error::Usage(format!(
            "{}: no recipe (*.json) in the directory",
            dir.display()
        )));
    }
    files.iter().map(|f| read_recipe(f)).collect()
}

/// The `*.json` files under `dir`, four levels down at most (recipes sit a
/// level or two down, `<type>/<id>.json`; deeper is no recipe directory).
/// Each directory is visited once, by its real path, so links that lead
/// back up (`a/b -> ..`) or to the same folder twice add nothing.
fn collect(dir: &Path, out: &mut Vec<PathBuf>, depth: usize) -> Result<()> {
    let mut seen = std::collections::HashSet::new();
    let mut to_visit = vec![(dir.to_path_buf(), depth)];
    while let Some((d, depth)) = to_visit.pop() {
        let io = |source| Error::Io {
            path: d.display().to_string(),
            source,
        };
        if depth > 4 || !seen.insert(std::fs::canonicalize(&d).map_err(io)?) {
            continue;
        }
        for e in std::fs::read_dir(&d).map_err(io)? {
            let p = e.map_err(io)?.path();
            if p.is_dir() {
                to_visit.push((p, depth + 1));
            } else if p.extension().is_some_and(|x| x == "json") {
                out.push(p);
            }
        }
    }
    Ok(())
}

fn candidate_json(a: &Approximation, with_tree: bool) -> Value {
    let p = &a.checked.problem;
    let mut j = json!({
        "dish": a.dish.label,
        "dish_object": a.dish,
        "goal_object": a.goal,
        "units": a.units(),
        "dish_units": a.dish_units,
        "executable": a.executable(),
        "coverage": a.coverage,
        "state_coverage": a.state_coverage,
        "type_score": round(a.type_score),
        "score": (a.score * 1000.0).round() / 1000.0,
        "substitutions": a.substitutions.iter().map(|s| json!({"from": s.from, "to": s.to, "score": round(s.score), "from_category": s.from_category, "to_category": s.to_category})).collect::<Vec<_>>(),
        "splices": a.splices.iter().map(|s| json!({"ingredient": s.ingredient, "object": s.object, "score": round(s.score), "units": s.units, "joins": s.joins, "role": s.role, "analogy": s.analogy, "given": s.given})).collect::<Vec<_>>(),
        "states": a.states.iter().map(|s| json!({"ingredient": s.ingredient, "state": s.state, "reached": s.reached, "noise": s.noise})).collect::<Vec<_>>(),
        "dangling": a.dangling,
        "unreached": a.unreached,
        "used_in_cooking": a.used_in_cooking.iter().map(|u| json!({"ingredient": u.ingredient, "joins": u.joins, "why": u.why})).collect::<Vec<_>>(),
        "from_nothing": a.from_nothing,
        "late": a.late,
        "namesakes_dropped": a.namesakes_dropped,
        "dropped": a.dropped,
        "kept": a.kept,
        "uncovered": a.uncovered.iter().map(|u| json!({"ingredient": u.ingredient, "why": u.why})).collect::<Vec<_>>(),
    });
    if with_tree {
        let order = emit::display_order(&a.checked.tree, &a.checked.verdict);
        j["tree"] = serde_json::to_value(
            order
                .iter()
                .map(|&u| emit::json::unit(p, u))
                .collect::<Vec<_>>(),
        )
        .expect("serializable");
    }
    j
}

fn round(x: f32) -> f64 {
    (x as f64 * 1000.0).round() / 1000.0
}

/// One answer as JSON: the best candidate's keys at the top (`recipe`,
/// `dish`, `units`, `executable`, `coverage`, `state_coverage`,
/// `substitutions`, `uncovered`; `tree` with `with_tree`), then `type`,
/// `refusal` and the next candidates under `others`; `time_ms` as given.
pub fn answer_json(answer: &Answer, with_tree: bool, seconds: f64) -> Value {
    let mut j = match answer.best() {
        Some(best) => candidate_json(best, with_tree),
        None => json!({
            "dish": null, "units": null, "executable": false, "coverage": 0.0,
            "state_coverage": 0.0, "substitutions": [],
            "uncovered": answer.request.ingredients.iter().map(|w| json!({"ingredient": w.object, "why": "no tree"})).collect::<Vec<_>>(),
        }),
    };
    j["recipe"] = answer.request.id.clone().into();
    j["type"] = answer.request.dish_type.clone().into();
    j["type_note"] = answer.type_note.clone().into();
    j["refusal"] = answer.refusal.clone().into();
    j["read_as"] = answer
        .read_as
        .iter()
        .map(|(a, b)| json!({"ingredient": a, "as": b}))
        .collect::<Vec<_>>()
        .into();
    j["others"] = answer
        .candidates
        .iter()
        .skip(1)
        .map(|a| candidate_json(a, false))
        .collect::<Vec<_>>()
        .into();
    j["time_ms"] = emit::readable::json_ms(seconds).into();
    j
}

fn verdict_word(a: &Approximation) -> &'static str {
    if a.executable() {
        "executable"
    } else {
        "NOT executable"
    }
}

/// One answer on one line, tab-separated, as `--recipes` prints it for
/// people: recipe, dish, units, verdict, coverages, counts; or the refusal.
pub fn answer_line(a: &Answer) -> String {
    match a.best() {
        Some(b) => format!(
            "{}\t{}\t{}\t{}\tcoverage {:.0}%\tstates {:.0}%\t{}\t{} uncovered\n",
            a.request.id,
            b.dish.label,
            crate::emit::readable::count(b.units(), "unit"),
            verdict_word(b),
            b.coverage * 100.0,
            b.state_coverage * 100.0,
            crate::emit::readable::count(b.substitutions.len(), "substitution"),
            b.uncovered.len()
        ),
        None => format!(
            "{}\tno tree: {}\n",
            a.request.id,
            a.refusal.as_deref().unwrap_or("")
        ),
    }
}

fn candidate_text(a: &Approximation, out: &mut String) {
    use std::fmt::Write;
    let _ = writeln!(
        out,
        "# {} (from {}): {}, {}; coverage {:.0}%, states {:.0}%; score {:.2}",
        a.dish.label,
        crate::emit::readable::count(a.dish_units, "unit"),
        crate::emit::readable::count(a.units(), "unit"),
        verdict_word(a),
        a.coverage * 100.0,
        a.state_coverage * 100.0,
        a.score
    );
    for s in &a.substitutions {
        let _ = writeln!(
            out,
            "#   substituted: {} ← {}, {:.2} ({} ← {})",
            s.to, s.from, s.score, s.to_category, s.from_category
        );
    }
    for s in &a.splices {
        let p = &a.checked.problem;
        let _ = p;
        let from = if s.given {
            "from the recipe (the FOON cannot give it)".to_string()
        } else if s.units == 0 {
            "from the kitchen".to_string()
        } else {
            format!("a sub-tree of {}", emit::readable::count(s.units, "unit"))
        };
        let from = match &s.analogy {
            Some(a) => format!("{from}, adapted: {a}"),
            None => from,
        };
        let at = if s.role == "end" {
            format!("joins at the end ({})", s.joins)
        } else {
            format!("joins beside {} ({})", s.role, s.joins)
        };
        let _ = writeln!(
            out,
            "#   spliced: {} ← {} ({:.2}), {from}; {at}",
            s.ingredient,
            describe(&s.object),
            s.score
        );
    }
    if !a.dropped.is_empty() {
        let _ = writeln!(out, "#   dropped: {}", a.dropped.join(", "));
    }
    if !a.kept.is_empty() {
        let _ = writeln!(
            out,
            "#   kept, not requested (a unit needs them): {}",
            a.kept.join(", ")
        );
    }
    if !a.namesakes_dropped.is_empty() {
        let _ = writeln!(
            out,
            "#   named for, but dropped: {}",
            a.namesakes_dropped.join(", ")
        );
    }
    for u in &a.from_nothing {
        let _ = writeln!(out, "#   makes food from nothing: {u}");
    }
    for u in &a.unreached {
        let _ = writeln!(out, "#   does not reach the dish: {u}");
    }
    for u in &a.uncovered {
        let _ = writeln!(out, "#   uncovered: {}: {}", u.ingredient, u.why);
    }
    for u in &a.used_in_cooking {
        let _ = writeln!(
            out,
            "#   used in the cooking, not in the dish: {} ({}): {}",
            u.ingredient, u.joins, u.why
        );
    }
}

fn describe(o: &crate::model::object::ObjectSpec) -> String {
    let mut parts = Vec::new();
    if !o.states.is_empty() {
        parts.push(o.states.join(", "));
    }
    if let Some(c) = &o.container {
        parts.push(format!("in [{c}]"));
    }
    if parts.is_empty() {
        o.label.clone()
    } else {
        format!("{} ({})", o.label, parts.join("; "))
    }
}

/// One answer for people: the type note, each candidate with its
/// substitutions (`zucchini ← cucumber, 0.71`), splices, drops and
/// uncovered ingredients as `#` comments, then the best tree as FOON text.
pub fn answer_text(answer: &Answer) -> String {
    let mut out = format!("# recipe: {}\n# {}\n", answer.request.id, answer.type_note);
    for (a, b) in &answer.read_as {
        // Each reading comes from a requested state: the recipe's word is
        // written with it, where the item had one state (a restated pair
        // carries its state already).
        let mut states = answer
            .request
            .ingredients
            .iter()
            .filter(|w| w.object == *a)
            .filter_map(|w| w.state.as_deref());
        match (a.contains('('), states.next(), states.next()) {
            (false, Some(s), None) => out.push_str(&format!("# read as: {a} ({s}) → {b}\n")),
            _ => out.push_str(&format!("# read as: {a} → {b}\n")),
        }
    }
    if let Some(r) = &answer.refusal {
        out.push_str(&format!("# no tree: {r}\n"));
        return out;
    }
    for (i, a) in answer.candidates.iter().enumerate() {
        out.push_str(if i == 0 { "# best:\n" } else { "# next:\n" });
        candidate_text(a, &mut out);
    }
    if let Some(best) = answer.best() {
        let order = emit::display_order(&best.checked.tree, &best.checked.verdict);
        format::foon_text::write_units(&best.checked.problem.foon, &order, &mut out);
    }
    out
}

/// The best tree as an SVG picture: the objects of substituted and spliced
/// ingredients ringed in orange, the substitutions named in its heading.
pub fn answer_svg(answer: &Answer) -> Option<String> {
    let best = answer.best()?;
    let c = &best.checked;
    let mut pic = emit::picture::of_tree(
        &c.problem,
        c.tree.goal,
        crate::Algorithm::Optimal,
        &c.tree,
        &c.verdict,
    );
    pic.title.insert(
        0,
        format!("{} adapted from {}", answer.request.id, best.dish.label),
    );
    // An object is marked when its label is a requested ingredient that
    // came by substitution or splice.
    let new: std::collections::HashSet<&str> = best
        .substitutions
        .iter()
        .map(|s| s.to.as_str())
        .chain(best.splices.iter().map(|s| s.ingredient.as_str()))
        .collect();
    let f = &c.problem.foon;
    for node in &mut pic.objects {
        node.marked = new.contains(f.names.resolve(f.object(node.id).label()));
    }
    let subs: Vec<String> = best
        .substitutions
        .iter()
        .map(|s| format!("{} ← {} ({:.2})", s.to, s.from, s.score))
        .collect();
    if !subs.is_empty() {
        pic.title.push(format!("substituted: {}", subs.join(", ")));
    }
    Some(emit::picture::svg::picture(&pic))
}

/// The memory [`recipes_html`] takes for `rows`, found before it is made:
/// each text of a row (recipe, type, dish, substitutions, what is not
/// covered) escaped, twice (the row's own string and the page), with 512 bytes of
/// markup; all of it twice for a string's growth.
pub fn recipes_html_bytes(rows: &[(Answer, f64)]) -> u64 {
    let len = crate::emit::picture::svg::escaped_len;
    let text: usize = rows
        .iter()
        .map(|(a, _)| {
            let best = a.best().map_or(0, |b| {
                len(&b.dish.label)
                    + b.substitutions
                        .iter()
                        .map(|s| len(&s.from) + len(&s.to) + 16)
                        .sum::<usize>()
                    + b.uncovered
                        .iter()
                        .map(|u| len(&u.ingredient) + len(&u.why) + 8)
                        .sum::<usize>()
                    + b.used_in_cooking
                        .iter()
                        .map(|u| len(&u.ingredient) + len(&u.joins) + len(&u.why) + 12)
                        .sum::<usize>()
            });
            let told = len(&a.request.id)
                + a.request.dish_type.as_deref().map_or(0, len)
                + a.refusal.as_deref().map_or(0, len);
            512 + 2 * (best + told)
        })
        .sum();
    2 * (text as u64 + 1024)
}

/// The answers to many recipes as one HTML page: a row per recipe (dish,
/// units, executable, coverage, substitutions, uncovered, used in the
/// cooking but not in the dish) and the means.
pub fn recipes_html(rows: &[(Answer, f64)]) -> String {
    let esc = |s: &str| {
        s.replace('&', "&amp;")
            .replace('<', "&lt;")
            .replace('>', "&gt;")
    };
    let mut h = String::from(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>foon approx</title>\n<style>body{font-family:sans-serif}td,th{border:1px solid #ccc;padding:2px 6px;vertical-align:top}table{border-collapse:collapse}</style></head><body>\n<h1>Approximate retrieval</h1>\n",
    );
    let s = summary(rows);
    h.push_str(&format!("<p>{}</p>\n", esc(&summary_line(&s))));
    h.push_str("<table><tr><th>recipe</th><th>type</th><th>dish</th><th>units</th><th>executable</th><th>coverage</th><th>states</th><th>substitutions</th><th>uncovered</th><th>used in the cooking, not in the dish</th></tr>\n");
    for (a, _) in rows {
        let best = a.best();
        let subs = best.map_or(String::new(), |b| {
            b.substitutions
                .iter()
                .map(|s| format!("{} ← {} ({:.2})", s.to, s.from, s.score))
                .collect::<Vec<_>>()
                .join("<br>")
        });
        let unc = best.map_or(a.refusal.clone().unwrap_or_default(), |b| {
            b.uncovered
                .iter()
                .map(|u| format!("{}: {}", u.ingredient, u.why))
                .collect::<Vec<_>>()
                .join("<br>")
        });
        let used = best.map_or(String::new(), |b| {
            b.used_in_cooking
                .iter()
                .map(|u| format!("{} ({}): {}", u.ingredient, u.joins, u.why))
                .collect::<Vec<_>>()
                .join("<br>")
        });
        h.push_str(&format!(
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            esc(&a.request.id),
            esc(a.request.dish_type.as_deref().unwrap_or("")),
            esc(best.map_or("—", |b| b.dish.label.as_str())),
            best.map_or("—".into(), |b| b.units().to_string()),
            best.is_some_and(|b| b.executable()),
            best.map_or("0%".into(), |b| format!("{:.0}%", b.coverage * 100.0)),
            best.map_or("0%".into(), |b| format!("{:.0}%", b.state_coverage * 100.0)),
            esc(&subs).replace("&lt;br&gt;", "<br>"),
            esc(&unc).replace("&lt;br&gt;", "<br>"),
            esc(&used).replace("&lt;br&gt;", "<br>"),
        ));
    }
    h.push_str("</table></body></html>\n");
    h
}

/// The means over many answers.
#[derive(Clone, Debug, PartialEq)]
pub struct ApproxSummary {
    /// Recipes.
    pub recipes: usize,
    /// Recipes with a tree.
    pub trees: usize,
    /// Trees that are executable.
    pub executable: usize,
    /// Mean object coverage over all recipes (0 for a refusal).
    pub coverage: f64,
    /// Mean state coverage over all recipes.
    pub state_coverage: f64,
    /// Substitutions made.
    pub substitutions: usize,
    /// Mean time per recipe, in seconds.
    pub seconds: f64,
}

/// The means of answers, each with its time in seconds.
pub fn summary(rows: &[(Answer, f64)]) -> ApproxSummary {
    let n = rows.len().max(1) as f64;
    let best = || rows.iter().filter_map(|(a, _)| a.best());
    ApproxSummary {
        recipes: rows.len(),
        trees: best().count(),
        executable: best().filter(|b| b.executable()).count(),
        coverage: best().map(|b| b.coverage).sum::<f64>() / n,
        state_coverage: best().map(|b| b.state_coverage).sum::<f64>() / n,
        substitutions: best().map(|b| b.substitutions.len()).sum(),
        seconds: rows.iter().map(|r| r.1).sum::<f64>() / n,
    }
}

/// The summary as one line for people.
pub fn summary_line(s: &ApproxSummary) -> String {
    format!(
        "{} recipes: {} with a tree, {} executable; mean coverage {:.1}%, states {:.1}%; {} substitutions; {:.2} ms a recipe",
        s.recipes,
        s.trees,
        s.executable,
        s.coverage * 100.0,
        s.state_coverage * 100.0,
        s.substitutions,
        s.seconds * 1000.0
    )
}

/// The summary as the JSON line that closes `--recipes --format json`.
pub fn summary_json(s: &ApproxSummary) -> Value {
    json!({
        "summary": true,
        "recipes": s.recipes,
        "trees": s.trees,
        "executable": s.executable,
        "coverage": s.coverage,
        "state_coverage": s.state_coverage,
        "substitutions": s.substitutions,
        "time_ms": s.seconds * 1000.0,
    })
}

/// Writes `text` to `path` whole or not at all.
pub fn write_report(path: &Path, text: &str) -> Result<()> {
    crate::util::atomic_write::write_atomic(path, text.as_bytes())
}

/// [`write_report`] as `DIR/index.html`, the directory created if missing:
/// the place every command's `--report DIR` writes its page.
pub fn write_report_dir(dir: &Path, text: &str) -> Result<std::path::PathBuf> {
    std::fs::create_dir_all(dir).map_err(|e| crate::Error::io(&dir.display().to_string(), e))?;
    let page = dir.join("index.html");
    write_report(&page, text)?;
    Ok(page)
}

/// What `search --substitute` found, for people: each stand-in
/// (`milk ← cream, 0.83`), the blocking objects without one, then the tree
/// with the stand-ins as FOON text, or why there is none.
pub fn stand_ins_text(s: &crate::approx::StandIns) -> String {
    let mut out = String::from("# substitutes for the blocking objects:\n");
    for x in &s.stand_ins {
        out.push_str(&format!(
            "#   {} ← {}, {:.2}\n",
            describe(&x.by),
            describe(&x.blocking),
            x.score
        ));
    }
    for (b, why) in &s.without {
        out.push_str(&format!("#   none for {}: {why}\n", describe(b)));
    }
    match (&s.tree, &s.why_no_tree) {
        (Some(c), _) => {
            out.push_str(&format!(
                "# with them: {}, executable (checked):\n",
                emit::readable::count(c.tree.units.len(), "unit")
            ));
            let order = emit::display_order(&c.tree, &c.verdict);
            format::foon_text::write_units(&c.problem.foon, &order, &mut out);
        }
        (None, why) => out.push_str(&format!(
            "# no tree with substitutes: {}\n",
            why.as_deref().unwrap_or("none found")
        )),
    }
    out
}

/// What `search --substitute` found, as the JSON value of the key
/// `substitutes`: `stand_ins` (`[{"from", "to", "score"}]`), `without`,
/// `executable`, `units` and `tree` (as `foon search --format json`'s).
pub fn stand_ins_json(s: &crate::approx::StandIns) -> Value {
    let tree = s.tree.as_ref().map(|c| {
        let order = emit::display_order(&c.tree, &c.verdict);
        serde_json::to_value(
            order
                .iter()
                .map(|&u| emit::json::unit(&c.problem, u))
                .collect::<Vec<_>>(),
        )
        .expect("serializable")
    });
    json!({
        "stand_ins": s.stand_ins.iter().map(|x| json!({"from": x.blocking, "to": x.by, "score": round(x.score)})).collect::<Vec<_>>(),
        "without": s.without.iter().map(|(b, why)| json!({"object": b, "why": why})).collect::<Vec<_>>(),
        "executable": s.tree.as_ref().is_some_and(|c| c.verdict.is_executable()),
        "units": s.tree.as_ref().map(|c| c.tree.units.len()),
        "why_no_tree": s.why_no_tree,
        "tree": tree,
    })
}

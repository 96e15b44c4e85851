//! A task tree written elsewhere, as the one loader reads it: the JSON
//! list-of-units form language models and the lab's tree generators write
//! ([`crate::format::unit_list`]), FOON text in either dialect, or a JSON
//! FOON (ours or the lab's), told apart by their first character. Every form
//! becomes the same list of units in the order written, each with its line.

use super::files::{Form, ReadOptions, read_file};
use super::input::{Input, Small};
use crate::error::Result;
use crate::format::Dialect;
use crate::format::unit_list::{ListedUnit, looks_like_unit_list, read_unit_list_str};
use crate::model::graph::FoonBuilder;
use crate::util::limits::MemoryLimit;

/// The form a tree was written in, so that a repaired tree is written back
/// in it.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum TreeForm {
    /// The JSON list of units.
    UnitList,
    /// FOON text in this dialect.
    Text(Dialect),
    /// A JSON FOON.
    Json,
}

/// A task tree as read: its units in the order written.
#[derive(Clone, Debug)]
pub struct TreeFile {
    /// The name messages give the file.
    pub name: String,
    /// The form it was written in.
    pub form: TreeForm,
    /// Its units, in the order written.
    pub units: Vec<ListedUnit>,
    /// The line each unit starts on (its motion's line in FOON text).
    pub lines: Vec<usize>,
    /// Per unit, what was wrong with its shape as read (the list form reads
    /// a unit with unknown keys or missing lists, and says so here).
    pub defects: Vec<Vec<String>>,
}

/// Reads a task tree from `input` in any of its forms, bounded as the small
/// files beside a FOON are. A unit repeated in FOON text or a JSON FOON is
/// kept once (that reader drops duplicates); the list form keeps every one.
pub fn read_tree(input: &Input, limit: Option<MemoryLimit>) -> Result<TreeFile> {
    let name = input.name();
    let text = input.read_small(Small::Tree, limit)?;
    if looks_like_unit_list(&text) {
        let read = read_unit_list_str(&text, &name)?;
        if read.is_empty() {
            return Err(no_unit(&name));
        }
        let mut t = TreeFile {
            name,
            form: TreeForm::UnitList,
            units: Vec::with_capacity(read.len()),
            lines: Vec::with_capacity(read.len()),
            defects: Vec::with_capacity(read.len()),
        };
        for r in read {
            t.units.push(r.unit);
            t.lines.push(r.line);
            t.defects.push(r.defects);
        }
        return Ok(t);
    }
    let mut b = FoonBuilder::default();
    let opts = ReadOptions {
        memory_limit: limit,
        ..ReadOptions::default()
    };
    let read = read_file(&Input::text(name.clone(), text), &mut b, opts)?;
    let f = b.finish();
    let form = match read.form {
        Form::Json => TreeForm::Json,
        Form::Text(d) => TreeForm::Text(d.unwrap_or(Dialect::Plain)),
    };
    let spec = |o| f.object(o).to_spec(&f.names);
    let mut units = Vec::with_capacity(f.units().len());
    let mut lines = Vec::with_capacity(f.units().len());
    for u in f.unit_ids() {
        units.push(ListedUnit {
            input_nodes: f.inputs(u).iter().map(|&o| spec(o)).collect(),
            motion_node: f.motion_written(u).into_owned(),
            output_nodes: f.outputs(u).iter().map(|&o| spec(o)).collect(),
        });
        lines.push(f.unit(u).origin.line as usize);
    }
    if units.is_empty() {
        return Err(no_unit(&name));
    }
    Ok(TreeFile {
        name,
        form,
        defects: vec![Vec::new(); units.len()],
        units,
        lines,
    })
}

/// A tree of no unit: nothing to check, and surely not what was meant.
fn no_unit(name: &str) -> crate::error::Error {
    crate::error::Error::parse(
        name,
        1,
        "expected a task tree of at least one unit (a JSON list of units, or FOON text), found none",
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_form_gives_the_same_units() {
        let list = r#"[{"input_nodes": [{"label": "onion", "states": ["whole"]}, {"label": "knife"}],
            "motion_node": "chop", "output_nodes": [{"label": "onion", "states": ["chopped"]}]}]"#;
        let plain = "//\nO\tonion\nS\twhole\nO\tknife\nM\tchop\nO\tonion\nS\tchopped\n//\n";
        let ided = "//\r\nO1\tonion\t1\r\nS2\twhole\r\nO3\tknife\t0\r\nM4\tchop\t0:01\t0:02\r\nO1\tonion\t1\r\nS5\tchopped\r\n//\r\n";
        let read = |t: &str| read_tree(&Input::text("t", t), None).unwrap();
        let (a, b, c) = (read(list), read(plain), read(ided));
        assert_eq!(a.form, TreeForm::UnitList);
        assert_eq!(b.form, TreeForm::Text(Dialect::Plain));
        assert_eq!(c.form, TreeForm::Text(Dialect::Ided));
        assert_eq!(a.units, b.units);
        assert_eq!(a.units, c.units);
        assert_eq!(b.lines, [5]);
    }

    #[test]
    fn a_broken_tree_names_file_and_line() {
        let e = read_tree(&Input::text("t.txt", "//\nO\tonion\nS\n"), None).unwrap_err();
        assert!(e.to_string().starts_with("t.txt:"), "{e}");
    }
}

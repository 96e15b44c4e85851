//! Helpers for the authoring commands' tests: running the built binary, and
//! a full dump of what a graph holds, to compare two graphs.
#![allow(dead_code)]

use foon::ReadOptions;
use foon::formats::OnBadUnit;
use foon::{Foon, ObjId};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Runs `foon ARGS`.
pub fn foon(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_foon"))
        .args(args)
        .output()
        .expect("the foon binary runs")
}

pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

pub fn p(path: &Path) -> &str {
    path.to_str().expect("test paths are UTF-8")
}

/// Reads files or directories as the commands do.
pub fn read<P: AsRef<Path>>(paths: &[P], skip_bad: bool) -> Foon {
    let paths: Vec<foon::Input> = paths
        .iter()
        .map(|p| foon::Input::Path(p.as_ref().to_path_buf()))
        .collect();
    let opts = ReadOptions {
        on_bad_unit: if skip_bad {
            OnBadUnit::Skip
        } else {
            OnBadUnit::Fail
        },
        ..Default::default()
    };
    foon::formats::read_all(&paths, opts, |_| {})
        .expect("reads")
        .0
}

/// Everything the model holds, as text: every unit (motion, note, where it
/// was first written, inputs and outputs with their notes), every object in
/// id order with its candidate units. Two graphs with equal dumps are the
/// same graph.
pub fn dump(f: &Foon) -> String {
    let mut out = String::new();
    for u in f.unit_ids() {
        let unit = f.unit(u);
        out.push_str(&format!(
            "unit {} {} {:?} at {}\n",
            u.0,
            f.motion_name(u),
            unit.note,
            f.locate(u)
        ));
        let mut notes = f.io_notes(u);
        for (side, list) in [("in", f.inputs(u)), ("out", f.outputs(u))] {
            for &o in list {
                out.push_str(&format!(
                    "  {side} #{} {} {:?}\n",
                    o.0,
                    f.describe(o),
                    notes.next().flatten()
                ));
            }
        }
    }
    for i in 0..f.objects().len() {
        let o = ObjId(i as u32);
        out.push_str(&format!(
            "object #{i} {} made by {:?}\n",
            f.describe(o),
            f.producers(o)
        ));
    }
    out
}

/// Writes `text` to `dir/name` and returns the path.
pub fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

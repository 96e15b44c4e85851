//! FOON text in the plain dialect: `//` first, every unit followed by `//`.
//! What is written reads back through [`crate::parse::read_foon`] to the same
//! units.

use crate::graph::{Foon, UnitId};
use crate::object::ObjId;
use std::fmt::Write;

pub fn write_units(f: &Foon, units: &[UnitId], out: &mut String) {
    out.push_str("//\n");
    for &u in units {
        write_unit(f, u, out);
        out.push_str("//\n");
    }
}

fn write_unit(f: &Foon, u: UnitId, out: &mut String) {
    let mut notes = f.io_notes(u);
    for &o in f.inputs(u) {
        write_object(f, o, notes.next().flatten(), out);
    }
    out.push_str("M\t");
    out.push_str(f.motion_name(u));
    if let Some(n) = &f.unit(u).note {
        out.push('\t');
        out.push_str(n);
    }
    out.push('\n');
    for &o in f.outputs(u) {
        write_object(f, o, notes.next().flatten(), out);
    }
}

fn write_object(f: &Foon, o: ObjId, note: Option<&str>, out: &mut String) {
    let obj = f.object(o);
    let n = &f.names;
    let _ = write!(out, "O\t{}", n.resolve(obj.label()));
    if let Some(note) = note {
        let _ = write!(out, "\t{note}");
    }
    out.push('\n');
    for &s in obj.states() {
        let _ = writeln!(out, "S\t{}", n.resolve(s));
    }
    if !obj.ingredients().is_empty() {
        let list: Vec<&str> = obj.ingredients().iter().map(|&s| n.resolve(s)).collect();
        let _ = writeln!(out, "S\tcontains\t{{{}}}", list.join(","));
    }
    if let Some(c) = obj.container() {
        let _ = writeln!(out, "S\tin\t[{}]", n.resolve(c));
    }
}

//! A task tree as a BehaviorTree.CPP v4 XML document: one `FoonUnit`
//! action per unit (its id, motion, inputs and outputs as ports), in a
//! `Sequence` of stages, each stage the units whose inputs the earlier
//! stages make, side by side in a `Parallel`. Every unit comes after every
//! unit it needs; units of one stage need nothing of each other.

use crate::emit::picture::svg::esc;
use crate::model::graph::UnitId;
use crate::model::problem::Problem;
use std::fmt::Write;

/// The tree's document. `order`: the units in an order in which each can
/// run; `preds[i]`: positions in `order` of the units unit i needs.
/// With `ports` false the action nodes carry only their `name` (for
/// bindings that register actions without ports; docs/schedule.md).
pub fn xml(
    p: &Problem,
    title: &str,
    order: &[UnitId],
    preds: &[Vec<usize>],
    ports: bool,
) -> String {
    let f = &p.foon;
    // Stage of each unit: one past the latest stage it needs.
    let mut stage = vec![0usize; order.len()];
    for i in 0..order.len() {
        stage[i] = preds[i].iter().map(|&q| stage[q] + 1).max().unwrap_or(0);
    }
    let stages = stage.iter().copied().max().map_or(0, |s| s + 1);
    let mut out = String::new();
    let _ = writeln!(out, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        out,
        r#"<root BTCPP_format="4" main_tree_to_execute="FoonTask">"#
    );
    let _ = writeln!(out, "  <!-- {} -->", esc(title).replace("--", "- -"));
    let _ = writeln!(out, r#"  <BehaviorTree ID="FoonTask">"#);
    let _ = writeln!(out, r#"    <Sequence name="{}">"#, esc(title));
    let names = |v: &[crate::model::object::ObjId]| {
        v.iter()
            .map(|&o| f.describe(o))
            .collect::<Vec<_>>()
            .join("; ")
    };
    for s in 0..stages {
        let here: Vec<usize> = (0..order.len()).filter(|&i| stage[i] == s).collect();
        let indent = if here.len() > 1 {
            let _ = writeln!(
                out,
                r#"      <Parallel name="stage {}" success_count="-1" failure_count="1">"#,
                s + 1
            );
            "        "
        } else {
            "      "
        };
        for &i in &here {
            let u = order[i];
            let _ = write!(
                out,
                r#"{indent}<FoonUnit name="{}""#,
                esc(&format!("u{} {}", u.0, f.motion_name(u)))
            );
            if ports {
                let _ = write!(
                    out,
                    r#" unit="{}" motion="{}" inputs="{}" outputs="{}""#,
                    u.0,
                    esc(f.motion_name(u)),
                    esc(&names(f.inputs(u))),
                    esc(&names(f.outputs(u)))
                );
            }
            let _ = writeln!(out, "/>");
        }
        if here.len() > 1 {
            let _ = writeln!(out, "      </Parallel>");
        }
    }
    let _ = writeln!(out, "    </Sequence>");
    let _ = writeln!(out, "  </BehaviorTree>");
    if ports {
        let _ = writeln!(out, "  <TreeNodesModel>");
        let _ = writeln!(out, r#"    <Action ID="FoonUnit">"#);
        for (port, what) in [
            ("unit", "the unit's id in the FOON"),
            ("motion", "the motion"),
            ("inputs", "the input objects, separated by '; '"),
            ("outputs", "the output objects, separated by '; '"),
        ] {
            let _ = writeln!(
                out,
                r#"      <input_port name="{port}" type="std::string">{what}</input_port>"#
            );
        }
        let _ = writeln!(out, "    </Action>");
        let _ = writeln!(out, "  </TreeNodesModel>");
    }
    let _ = writeln!(out, "</root>");
    out
}

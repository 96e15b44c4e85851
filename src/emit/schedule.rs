//! A schedule printed: a table (start, end, agent, unit), JSON, and a
//! timeline (a Gantt chart: one lane per agent, a bar per unit, in the
//! pictures' colours).

use crate::emit::picture::svg::{BOTH_FILL, INPUT_FILL, MOTION_FILL, OUTPUT_FILL, esc};
use crate::emit::readable::{printable, probability};
use crate::emit::text_size::width;
use crate::kitchen::schedule::{Planned, Schedule, ScheduleAnswer, ScheduleOutcome};
use crate::model::graph::UnitId;
use crate::model::problem::Problem;
use crate::model::rates::Performer;
use serde::Serialize;
use std::fmt::Write;

/// Milliseconds as seconds, for people: `12`, `7.5`, `0.125`.
pub fn seconds(ms: u64) -> String {
    if ms.is_multiple_of(1000) {
        format!("{}", ms / 1000)
    } else {
        let s = format!("{:.3}", ms as f64 / 1000.0);
        s.trim_end_matches('0').to_string()
    }
}

fn goals_line(a: &ScheduleAnswer) -> String {
    a.goals
        .iter()
        .map(|g| g.label.as_str())
        .collect::<Vec<_>>()
        .join(" + ")
}

/// What a unit makes, for a table row: `slice -> tomato (sliced; in [cutting board])`.
pub fn unit_words(p: &Problem, u: UnitId) -> String {
    let f = &p.foon;
    let made: Vec<String> = f.made(u).iter().map(|&o| f.describe(o)).collect();
    let made = if made.is_empty() {
        f.outputs(u).iter().map(|&o| f.describe(o)).collect()
    } else {
        made
    };
    printable(&format!("{} -> {}", f.motion_name(u), made.join(", "))).into_owned()
}

/// The schedule as text: `#` lines with the makespan, its bound and the
/// agents, then the table.
pub fn text(p: &Problem, a: &ScheduleAnswer) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "# goal: {}", printable(&goals_line(a)));
    let agents: Vec<String> = a
        .agents
        .iter()
        .map(|g| format!("{} ({})", g.name, kind(g.kind)))
        .collect();
    let _ = writeln!(out, "# agents: {}", printable(&agents.join(", ")));
    match &a.outcome {
        ScheduleOutcome::Scheduled(pl) => {
            summary(&mut out, a, pl);
            table(&mut out, p, a, &pl.schedule);
        }
        ScheduleOutcome::CannotMake(c) => {
            out.push_str(&crate::emit::text::commented(
                &crate::emit::kitchen::meal_cannot_make(p, c),
            ));
        }
        ScheduleOutcome::Unschedulable(units) if units.is_empty() => {
            // Every agent can do every unit: what stopped each tree is
            // its order.
            let _ = writeln!(
                out,
                "# no schedule: no tree that makes the goals can be put in order (in each, a unit needs what only a later unit of it makes)"
            );
        }
        ScheduleOutcome::Unschedulable(units) => {
            let _ = writeln!(
                out,
                "# no schedule: no agent can do {} (or the tree's units need each other)",
                crate::emit::readable::count(units.len(), "unit")
            );
            for &u in units.iter().take(20) {
                let _ = writeln!(out, "#   unit {}: {}", u.0, p.foon.motion_name(u));
            }
        }
        ScheduleOutcome::OutOfBudget { nodes } if a.interrupted => {
            let _ = writeln!(
                out,
                "# no schedule found: the search was interrupted ({nodes} search nodes)"
            );
        }
        ScheduleOutcome::OutOfBudget { nodes } => {
            let _ = writeln!(
                out,
                "# no schedule found within the budget ({nodes} search nodes); raise --max-nodes"
            );
        }
    }
    out
}

fn kind(k: Performer) -> &'static str {
    match k {
        Performer::Human => "person",
        Performer::Robot => "robot",
    }
}

fn summary(out: &mut String, a: &ScheduleAnswer, pl: &Planned) {
    let s = &pl.schedule;
    let _ = writeln!(
        out,
        "# makespan: {} s ({}; lower bound {} s)",
        seconds(s.makespan),
        if pl.proven {
            if a.joint {
                "optimal over every tree"
            } else {
                "optimal for this tree"
            }
        } else if a.interrupted {
            "best found, not proven: the search was interrupted"
        } else {
            "best found, not proven: the budget ran out"
        },
        seconds(pl.lower_bound)
    );
    let work: u64 = s.slots.iter().map(|x| x.end - x.start).sum();
    let _ = writeln!(
        out,
        "# units: {}; work: {} s; probability: {}; trees scheduled: {}; search nodes: {}",
        s.slots.len(),
        seconds(work),
        probability(s.probability),
        pl.trees,
        pl.nodes
    );
}

fn table(out: &mut String, p: &Problem, a: &ScheduleAnswer, s: &Schedule) {
    let w = a
        .agents
        .iter()
        .map(|g| g.name.chars().count())
        .max()
        .unwrap_or(5)
        .max(5);
    let _ = writeln!(
        out,
        "{:>9}  {:>9}  {:<w$}  {:>6}  step",
        "start", "end", "agent", "unit"
    );
    for sl in &s.slots {
        let _ = writeln!(
            out,
            "{:>9}  {:>9}  {:<w$}  {:>6}  {}",
            seconds(sl.start),
            seconds(sl.end),
            printable(&a.agents[sl.agent].name),
            sl.unit.0,
            unit_words(p, sl.unit)
        );
    }
}

/// An agent in JSON.
#[derive(Serialize, Debug)]
pub struct AgentJson {
    /// Its name.
    pub name: String,
    /// `robot` or `person`.
    pub kind: &'static str,
}

/// A slot in JSON.
#[derive(Serialize, Debug)]
pub struct SlotJson {
    /// The unit's id in the FOON.
    pub unit: u32,
    /// Its motion.
    pub motion: String,
    /// The agent's name.
    pub agent: String,
    /// Start, seconds.
    pub start: f64,
    /// End, seconds.
    pub end: f64,
    /// Units (ids) whose outputs it needs.
    pub after: Vec<u32>,
    /// Containers it handles.
    pub containers: Vec<String>,
    /// Its inputs, described.
    pub inputs: Vec<String>,
    /// Its outputs, described.
    pub outputs: Vec<String>,
}

/// The answer in JSON.
#[derive(Serialize, Debug)]
pub struct ScheduleJson {
    /// The goals' labels.
    pub goals: Vec<String>,
    /// The agents.
    pub agents: Vec<AgentJson>,
    /// Every tree searched (true) or one given.
    pub joint: bool,
    /// `scheduled`, `cannot_make`, `unschedulable`, `out_of_budget`.
    pub outcome: &'static str,
    /// Seconds, when scheduled.
    pub makespan: Option<f64>,
    /// A proven lower bound, seconds.
    pub lower_bound: Option<f64>,
    /// Whether the makespan is proven optimal.
    pub proven: bool,
    /// Product of the units' success rates by their agents.
    pub probability: Option<f64>,
    /// Trees scheduled.
    pub trees: usize,
    /// Search nodes spent.
    pub nodes: u64,
    /// Ctrl-C (or the server's time limit) stopped the search before it
    /// ended, not the budget.
    pub interrupted: bool,
    /// The slots, by start.
    pub schedule: Vec<SlotJson>,
    /// Units no agent can do (`unschedulable`).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub unschedulable: Vec<u32>,
    /// Why not (`cannot_make`), one sentence a line.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cannot_make: Option<Vec<String>>,
    /// Time of the search, seconds.
    pub seconds: f64,
}

/// The answer as JSON.
pub fn json(p: &Problem, a: &ScheduleAnswer) -> ScheduleJson {
    let f = &p.foon;
    let secs = |ms: u64| ms as f64 / 1000.0;
    let mut j = ScheduleJson {
        goals: a.goals.iter().map(|g| g.label.clone()).collect(),
        agents: a
            .agents
            .iter()
            .map(|g| AgentJson {
                name: g.name.clone(),
                kind: kind(g.kind),
            })
            .collect(),
        joint: a.joint,
        outcome: "scheduled",
        makespan: None,
        lower_bound: None,
        proven: false,
        probability: None,
        trees: 0,
        nodes: 0,
        interrupted: a.interrupted,
        schedule: Vec::new(),
        unschedulable: Vec::new(),
        cannot_make: None,
        seconds: a.seconds,
    };
    match &a.outcome {
        ScheduleOutcome::Scheduled(pl) => {
            let s = &pl.schedule;
            j.makespan = Some(secs(s.makespan));
            j.lower_bound = Some(secs(pl.lower_bound));
            j.proven = pl.proven;
            j.probability = Some(s.probability);
            j.trees = pl.trees;
            j.nodes = pl.nodes;
            j.schedule = s
                .slots
                .iter()
                .map(|sl| SlotJson {
                    unit: sl.unit.0,
                    motion: f.motion_name(sl.unit).to_string(),
                    agent: a.agents[sl.agent].name.clone(),
                    start: secs(sl.start),
                    end: secs(sl.end),
                    after: sl.after.iter().map(|&k| s.slots[k].unit.0).collect(),
                    containers: sl.containers.clone(),
                    inputs: f.inputs(sl.unit).iter().map(|&o| f.describe(o)).collect(),
                    outputs: f.outputs(sl.unit).iter().map(|&o| f.describe(o)).collect(),
                })
                .collect();
        }
        ScheduleOutcome::CannotMake(c) => {
            j.outcome = "cannot_make";
            j.cannot_make = Some(
                crate::emit::kitchen::meal_cannot_make(p, c)
                    .lines()
                    .map(String::from)
                    .collect(),
            );
        }
        ScheduleOutcome::Unschedulable(units) => {
            j.outcome = "unschedulable";
            j.unschedulable = units.iter().map(|u| u.0).collect();
        }
        ScheduleOutcome::OutOfBudget { nodes } => {
            j.outcome = "out_of_budget";
            j.nodes = *nodes;
        }
    }
    j
}

/// Bar colours, one per agent in turn: the pictures' motion red, then
/// their object blues, greens and purples.
const LANE_FILLS: [&str; 4] = [MOTION_FILL, BOTH_FILL, INPUT_FILL, OUTPUT_FILL];
const FONT: &str = "DejaVu Sans, Verdana, Arial, sans-serif";
/// The most containers drawn as lanes of their own.
const CONTAINER_LANES: usize = 3;

/// The schedule as a standalone SVG timeline; `None` when there is no
/// schedule. Bars carry `data-unit`, `data-agent`, `data-start` and
/// `data-end` (seconds) so that programs can read the picture back.
pub fn svg(p: &Problem, a: &ScheduleAnswer) -> Option<String> {
    let ScheduleOutcome::Scheduled(pl) = &a.outcome else {
        return None;
    };
    let s = &pl.schedule;
    let lane_h = 46.0;
    // The busiest containers get a thin lane each under the agents': an
    // agent idle while a container is taken is otherwise unexplained.
    let mut load: Vec<(u64, &str)> = Vec::new();
    for sl in &s.slots {
        for c in &sl.containers {
            match load.iter_mut().find(|(_, n)| n == c) {
                Some(e) => e.0 += sl.end - sl.start,
                None => load.push((sl.end - sl.start, c)),
            }
        }
    }
    load.sort_by(|a, b| b.0.cmp(&a.0).then(a.1.cmp(b.1)));
    load.truncate(CONTAINER_LANES);
    let busy: Vec<&str> = load.iter().map(|&(_, n)| n).collect();
    let c_lane_h = 20.0;
    let label_w = a
        .agents
        .iter()
        .map(|g| width(&g.name, 13.0))
        .chain(busy.iter().map(|n| width(&format!("[{n}]"), 11.0)))
        .fold(60.0, f64::max)
        + 20.0;
    let plot_w = 900.0;
    let left = 16.0 + label_w;
    let top = 64.0;
    let lanes = a.agents.len() as f64;
    let total_w = left + plot_w + 24.0;
    let c_top = top + lanes * lane_h;
    let total_h = c_top + busy.len() as f64 * c_lane_h + 48.0;
    let span = s.makespan.max(1) as f64;
    let x = |ms: u64| left + plot_w * ms as f64 / span;
    let mut out = String::new();
    let _ = write!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{total_w:.0}" height="{total_h:.0}" viewBox="0 0 {total_w:.0} {total_h:.0}" font-family="{FONT}">"#
    );
    let _ = write!(
        out,
        r#"<rect width="{total_w:.0}" height="{total_h:.0}" fill="white"/>"#
    );
    let title = format!(
        "{}: makespan {} s ({}), {} units, p = {}",
        goals_line(a),
        seconds(s.makespan),
        if pl.proven { "optimal" } else { "not proven" },
        s.slots.len(),
        probability(s.probability)
    );
    let _ = write!(
        out,
        r##"<text class="title" x="16" y="26" font-size="16" font-weight="bold" fill="#222">{}</text>"##,
        esc(&title)
    );
    let _ = write!(
        out,
        r##"<text x="16" y="46" font-size="11" fill="#555">lower bound {} s; bars: one unit each, labelled with its motion and FOON unit id; grey: the busiest containers, held</text>"##,
        seconds(pl.lower_bound)
    );
    // Time axis: about ten ticks at round seconds.
    let step = tick_step(s.makespan);
    let axis_y = c_top + busy.len() as f64 * c_lane_h;
    let _ = write!(out, r##"<g class="axis" font-size="10" fill="#555">"##);
    let mut t = 0;
    while t <= s.makespan {
        let _ = write!(
            out,
            r##"<line x1="{0:.1}" y1="{top:.1}" x2="{0:.1}" y2="{axis_y:.1}" stroke="#e4e4e4"/><text x="{0:.1}" y="{1:.1}" text-anchor="middle">{2} s</text>"##,
            x(t),
            axis_y + 16.0,
            seconds(t)
        );
        t += step;
    }
    let _ = write!(out, "</g>");
    for (k, g) in a.agents.iter().enumerate() {
        let y = top + k as f64 * lane_h;
        let _ = write!(
            out,
            r##"<text class="agent" x="16" y="{:.1}" font-size="13" fill="#222">{}</text><line x1="{left:.1}" y1="{:.1}" x2="{:.1}" y2="{:.1}" stroke="#bbb"/>"##,
            y + lane_h / 2.0 + 4.0,
            esc(&g.name),
            y + lane_h,
            left + plot_w,
            y + lane_h
        );
    }
    for (k, n) in busy.iter().enumerate() {
        let y = c_top + k as f64 * c_lane_h;
        let _ = write!(
            out,
            r##"<g class="container" data-container="{0}"><text x="16" y="{1:.1}" font-size="11" fill="#555">[{0}]</text>"##,
            esc(n),
            y + c_lane_h / 2.0 + 4.0
        );
        for sl in s
            .slots
            .iter()
            .filter(|sl| sl.containers.iter().any(|c| c == n))
        {
            let (x0, x1) = (x(sl.start), x(sl.end));
            let _ = write!(
                out,
                r##"<rect x="{x0:.1}" y="{:.1}" width="{:.1}" height="{:.1}" fill="#b8b8b8" stroke="#777" stroke-width="0.5"><title>{} s – {} s: [{}] held by unit {} ({})</title></rect>"##,
                y + 4.0,
                (x1 - x0).max(1.0),
                c_lane_h - 8.0,
                seconds(sl.start),
                seconds(sl.end),
                esc(n),
                sl.unit.0,
                esc(&a.agents[sl.agent].name)
            );
        }
        out.push_str("</g>");
    }
    for sl in &s.slots {
        let k = sl.agent;
        let y = top + k as f64 * lane_h + 7.0;
        let (x0, x1) = (x(sl.start), x(sl.end));
        let w = (x1 - x0).max(1.0);
        let fill = LANE_FILLS[k % LANE_FILLS.len()];
        let ink = if fill == MOTION_FILL { "white" } else { "#222" };
        let motion = p.foon.motion_name(sl.unit);
        let tip = format!(
            "{} s – {} s, {}: unit {} {}",
            seconds(sl.start),
            seconds(sl.end),
            a.agents[k].name,
            sl.unit.0,
            unit_words(p, sl.unit)
        );
        let _ = write!(
            out,
            r##"<g class="slot" data-unit="{}" data-agent="{}" data-start="{}" data-end="{}"><title>{}</title><rect x="{x0:.1}" y="{y:.1}" width="{w:.1}" height="{:.1}" rx="3" fill="{fill}" stroke="#444" stroke-width="0.8"/>"##,
            sl.unit.0,
            esc(&a.agents[k].name),
            sl.start as f64 / 1000.0,
            sl.end as f64 / 1000.0,
            esc(&tip),
            lane_h - 14.0
        );
        // The label when it fits: the motion, then the unit id below.
        for (line, size, dy) in [
            (motion.to_string(), 11.0, 15.0),
            (format!("#{}", sl.unit.0), 9.0, 27.0),
        ] {
            if width(&line, size) + 6.0 <= w {
                let _ = write!(
                    out,
                    r#"<text x="{:.1}" y="{:.1}" font-size="{size}" text-anchor="middle" fill="{ink}">{}</text>"#,
                    x0 + w / 2.0,
                    y + dy,
                    esc(&line)
                );
            }
        }
        out.push_str("</g>");
    }
    out.push_str("</svg>\n");
    Some(out)
}

/// A round tick step giving at most about ten ticks, in milliseconds.
fn tick_step(span: u64) -> u64 {
    let mut step = 1000u64;
    for m in [1u64, 2, 5].iter().cycle().scan(1u64, |scale, &m| {
        let v = m * *scale;
        if m == 5 {
            *scale *= 10;
        }
        Some(v * 1000)
    }) {
        step = m;
        if span / m <= 10 {
            break;
        }
    }
    step
}

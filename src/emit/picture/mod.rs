//! What a picture of some functional units shows, before it is laid out or
//! written as SVG or DOT: one node per object, one per motion, and the edges
//! between them, with each object's role in the drawn units.
//!
//! The roles follow the paper's colours: an object that is only an input of
//! the drawn units is green, only an output purple, both blue.

pub mod dot;
pub(crate) mod layout;
pub mod svg;

use crate::model::graph::UnitId;
use crate::model::object::ObjId;
use crate::model::problem::Problem;
use rustc_hash::FxHashMap;
use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// An object's part in the drawn units.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Role {
    /// Only an input of the drawn units (the kitchen's share).
    Input,
    /// Only an output (the goal, by-products).
    Output,
    /// Made by one drawn unit and used by another (or handed back, as a tool).
    Both,
}

impl Role {
    /// The role as the SVG's `data-role` attribute writes it: `input`, `output`
    /// or `both`.
    pub fn name(self) -> &'static str {
        match self {
            Role::Input => "input",
            Role::Output => "output",
            Role::Both => "both",
        }
    }
}

/// An object as drawn: a circle coloured by its role.
#[derive(Clone, Debug)]
pub struct ObjectNode {
    /// The FOON object it stands for.
    pub id: ObjId,
    /// Its part in the drawn units, which gives its colour.
    pub role: Role,
    /// Its label, the first line of the circle.
    pub name: String,
    /// The smaller lines under the name: states, ingredients, container
    /// (whichever the object has), unwrapped.
    pub details: Vec<String>,
    /// The whole object on one line, for tooltips.
    pub describe: String,
    /// Marked with an orange dashed ring: an object an approximate tree
    /// substituted or spliced in (`foon approx`).
    pub marked: bool,
    /// Execution position used to orient edges: see [`Picture::rank`].
    first_made: Option<usize>,
    /// Drawn at the top, before any unit: see [`Picture::rank`].
    at_start: bool,
}

/// A drawn unit, shown as its motion: a red square.
#[derive(Clone, Debug)]
pub struct MotionNode {
    /// The unit it stands for.
    pub unit: UnitId,
    /// The motion's name.
    pub name: String,
    /// Success rate of the motion, printed under its name.
    pub success: f64,
    /// `file:line` of the unit, for tooltips.
    pub location: String,
}

/// An edge between object `object` and motion `motion` (indices into
/// [`Picture::objects`] and [`Picture::motions`]).
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct Edge {
    /// The object end, an index into [`Picture::objects`].
    pub object: usize,
    /// The motion end, an index into [`Picture::motions`].
    pub motion: usize,
    /// True when the object is an input of the motion, false for an output.
    pub input: bool,
}

/// A picture of some functional units before it is laid out: nodes, edges and a
/// heading, which [`svg::picture`] and [`dot::picture`] write.
#[derive(Clone, Debug)]
pub struct Picture {
    /// Heading lines (goal, algorithm, verdict); may be empty.
    pub title: Vec<String>,
    /// One node per distinct object of the drawn units, in order of first
    /// appearance.
    pub objects: Vec<ObjectNode>,
    /// In the order the units were given: execution order for a tree.
    pub motions: Vec<MotionNode>,
    /// One edge per distinct input and per distinct output of each drawn unit.
    pub edges: Vec<Edge>,
    /// Index into `objects` of the goal, drawn with a heavier outline.
    pub goal: Option<usize>,
    /// What a marked object is, for the legend and the SVG class: `None`
    /// for an approximate tree's substitutions, else the words (the
    /// blocking objects of "cannot be made").
    pub marked_means: Option<String>,
}

impl Picture {
    /// The picture of `units`, taken to run in the order given (a tree's
    /// execution order, or any order for a piece of a FOON).
    pub fn new(p: &Problem, units: &[UnitId], goal: Option<ObjId>) -> Picture {
        let f = &p.foon;
        let mut index: FxHashMap<ObjId, usize> = FxHashMap::default();
        let mut objects: Vec<ObjectNode> = Vec::new();
        let mut edges = Vec::new();
        let mut node = |o: ObjId, objects: &mut Vec<ObjectNode>| {
            *index.entry(o).or_insert_with(|| {
                objects.push(object_node(p, o));
                objects.len() - 1
            })
        };
        // Per node: the last unit that listed it as an input and as an
        // output (so that an object listed twice by one unit gets one edge),
        // the first unit that uses it, and the first that requires it;
        // `usize::MAX` for none.
        let mut last_unit: Vec<(usize, usize)> = Vec::new();
        let mut first_use: Vec<usize> = Vec::new();
        for (m, &u) in units.iter().enumerate() {
            for &o in f.inputs(u) {
                let i = node(o, &mut objects);
                if i == last_unit.len() {
                    last_unit.push((usize::MAX, usize::MAX));
                    first_use.push(m);
                }
                first_use[i] = first_use[i].min(m);
                if last_unit[i].0 == m {
                    continue;
                }
                last_unit[i].0 = m;
                edges.push(Edge {
                    object: i,
                    motion: m,
                    input: true,
                });
            }
            for &o in f.outputs(u) {
                let i = node(o, &mut objects);
                if i == last_unit.len() {
                    last_unit.push((usize::MAX, usize::MAX));
                    first_use.push(usize::MAX);
                }
                if last_unit[i].1 == m {
                    continue;
                }
                last_unit[i].1 = m;
                objects[i].first_made.get_or_insert(m);
                edges.push(Edge {
                    object: i,
                    motion: m,
                    input: false,
                });
            }
        }
        let mut first_required = vec![usize::MAX; objects.len()];
        for (m, &u) in units.iter().enumerate() {
            for o in p.required(u) {
                let i = index[o];
                first_required[i] = first_required[i].min(m);
            }
        }
        for (i, (obj, &(last_in, _))) in objects.iter_mut().zip(&last_unit).enumerate() {
            let (used, made) = (last_in != usize::MAX, obj.first_made.is_some());
            obj.at_start = match obj.first_made {
                None => true,
                Some(first) => {
                    // Used no later than its first maker: it was there
                    // before, unless a unit needs it before anything makes
                    // it or needs its own output (a cycle, which the
                    // picture then shows).
                    let early_use = first_use[i] <= first;
                    let cycle = !p.in_kitchen(obj.id) && first_required[i] <= first;
                    used && early_use && !cycle
                }
            };
            obj.role = match (used, made) {
                (true, true) => Role::Both,
                (false, true) => Role::Output,
                _ => Role::Input,
            };
        }
        let motions = units
            .iter()
            .map(|&u| MotionNode {
                unit: u,
                name: f.motion_name(u).to_string(),
                success: p.success(u),
                location: f.locate(u),
            })
            .collect();
        let goal = goal.and_then(|g| index.get(&g).copied());
        Picture {
            title: Vec::new(),
            objects,
            motions,
            edges,
            goal,
            marked_means: None,
        }
    }

    /// A rank per node (objects first, then motions) that runs with
    /// execution: motion `m` gets `2m + 1`; an object gets 0 (drawn before
    /// any unit) when no drawn unit makes it, or when a unit uses it no later
    /// than its first maker does (a tool handed back, a bowl in the kitchen)
    /// and no unit needs it before it is made; otherwise the rank just after
    /// its first maker.
    ///
    /// An output edge against this rank ([`Picture::made_again`]) is drawn
    /// as a copy of the object under the motion; an input edge against it is
    /// an input that only a later unit makes (a cycle: the tree cannot run).
    pub fn rank(&self) -> Vec<u32> {
        let objects = self.objects.iter().map(|o| match o.first_made {
            Some(m) if !o.at_start => 2 * m as u32 + 2,
            _ => 0,
        });
        let motions = (0..self.motions.len()).map(|m| 2 * m as u32 + 1);
        objects.chain(motions).collect()
    }
}

impl Picture {
    /// An output edge to an object that is already there (in the kitchen, a
    /// tool handed back, or made by an earlier unit).
    pub fn made_again(&self, e: &Edge) -> bool {
        let o = &self.objects[e.object];
        !e.input && (o.at_start || o.first_made.is_some_and(|m| m < e.motion))
    }
}

fn object_node(p: &Problem, o: ObjId) -> ObjectNode {
    let f = &p.foon;
    let obj = f.object(o);
    let n = &f.names;
    let list =
        |v: &[crate::util::intern::Sym]| -> Vec<&str> { v.iter().map(|&s| n.resolve(s)).collect() };
    let mut details = Vec::new();
    if !obj.states().is_empty() {
        details.push(list(obj.states()).join(", "));
    }
    if !obj.ingredients().is_empty() {
        details.push(format!("contains {}", list(obj.ingredients()).join(", ")));
    }
    if let Some(c) = obj.container() {
        details.push(format!("in [{}]", n.resolve(c)));
    }
    ObjectNode {
        id: o,
        role: Role::Input,
        name: n.resolve(obj.label()).to_string(),
        details,
        describe: f.describe(o),
        marked: false,
        first_made: None,
        at_start: false,
    }
}

/// The units of a piece of FOON in an order that runs with the arrows where
/// it can: a unit comes after the units that make its inputs; in a cycle the
/// lowest unit id goes first.
///
/// That is: the first unit (by id) whose inputs' other makers are all
/// placed, and failing that the first unit not placed. Kept in time linear
/// in the units' objects by counting, per object, its makers not yet placed
/// (and the sum of their indices, which names the last one), rather than
/// listing for each unit the units it waits for: a tool that every unit
/// uses and hands back would make that list quadratic.
pub fn flow_order(p: &Problem, units: &[UnitId]) -> Vec<UnitId> {
    let f = &p.foon;
    let mut sorted: Vec<UnitId> = units.to_vec();
    sorted.sort_unstable();
    sorted.dedup();
    let n = sorted.len();
    // Dense ids for the objects of the drawn units; each unit's distinct
    // inputs and outputs.
    let mut local: FxHashMap<ObjId, usize> = FxHashMap::default();
    let mut id = |o: ObjId| {
        let next = local.len();
        *local.entry(o).or_insert(next)
    };
    let mut stamp: Vec<usize> = Vec::new();
    let mut distinct = |list: &[ObjId], i: usize, stamp: &mut Vec<usize>| -> Vec<usize> {
        let mut out = Vec::with_capacity(list.len());
        for &o in list {
            let k = id(o);
            if k == stamp.len() {
                stamp.push(usize::MAX);
            }
            if stamp[k] != i {
                stamp[k] = i;
                out.push(k);
            }
        }
        out
    };
    let mut ins: Vec<Vec<usize>> = Vec::with_capacity(n);
    let mut outs: Vec<Vec<usize>> = Vec::with_capacity(n);
    for (i, &u) in sorted.iter().enumerate() {
        // Outputs first with a stamp of their own, then inputs.
        outs.push(distinct(f.outputs(u), 2 * i, &mut stamp));
        ins.push(distinct(f.inputs(u), 2 * i + 1, &mut stamp));
    }
    let objects = stamp.len();
    // Makers not yet placed, and the sum of their indices.
    let mut left = vec![0usize; objects];
    let mut left_sum = vec![0usize; objects];
    for (i, out) in outs.iter().enumerate() {
        for &k in out {
            left[k] += 1;
            left_sum[k] += i;
        }
    }
    let mut users: Vec<Vec<usize>> = vec![Vec::new(); objects];
    // Users of each object that also make it.
    let mut self_users: Vec<Vec<usize>> = vec![Vec::new(); objects];
    // Whether unit i makes object k: the objects it makes, marked.
    let mut makes_mark = vec![usize::MAX; objects];
    // Inputs each unit still waits for: those with a maker other than the
    // unit itself not yet placed.
    let mut waiting = vec![0usize; n];
    for i in 0..n {
        for &k in &outs[i] {
            makes_mark[k] = i;
        }
        for &k in &ins[i] {
            users[k].push(i);
            let makes = makes_mark[k] == i;
            if makes {
                self_users[k].push(i);
            }
            let others = left[k] - usize::from(makes);
            if others > 0 {
                waiting[i] += 1;
            }
        }
    }
    let mut ready: BinaryHeap<Reverse<usize>> =
        (0..n).filter(|&i| waiting[i] == 0).map(Reverse).collect();
    let mut done = vec![false; n];
    let mut first_left = 0;
    let mut order = Vec::with_capacity(n);
    while order.len() < n {
        let next = loop {
            match ready.pop() {
                Some(Reverse(i)) if done[i] => continue,
                Some(Reverse(i)) => break i,
                None => {
                    while done[first_left] {
                        first_left += 1;
                    }
                    break first_left;
                }
            }
        };
        done[next] = true;
        order.push(sorted[next]);
        for &k in &outs[next] {
            left[k] -= 1;
            left_sum[k] -= next;
            let mut release = |j: usize, waiting: &mut Vec<usize>| {
                waiting[j] -= 1;
                if waiting[j] == 0 {
                    ready.push(Reverse(j));
                }
            };
            match left[k] {
                // Its last maker placed: every user not placed that does
                // not make it waited for it (those that make it are placed).
                0 => {
                    for &j in &users[k] {
                        if !done[j] {
                            release(j, &mut waiting);
                        }
                    }
                }
                // One maker left: a user that is that maker no longer waits.
                1 => {
                    let j = left_sum[k];
                    if !done[j] && self_users[k].contains(&j) {
                        release(j, &mut waiting);
                    }
                }
                _ => {}
            }
        }
    }
    order
}

/// Memory a picture takes per unit and per object it draws, laid out and
/// written (SVG or DOT), as an upper bound: measured about 1,000 to 1,100
/// bytes on chains of 20,000 and 100,000 units (91 and 359 MiB peak, the
/// search's own memory included), with a margin.
pub const BYTES_PER_DRAWN: u64 = 1536;

/// Memory a picture takes per byte of an object's words it draws (wrapped
/// into lines, laid out, escaped and written): measured about 3 on a chain
/// of objects of 10,000-character ingredient lists, with a margin.
pub const BYTES_PER_WORD_BYTE: u64 = 4;

/// The memory the picture of `units` takes, found before it is laid out:
/// `BYTES_PER_DRAWN` for each unit and each of its inputs and outputs,
/// and `BYTES_PER_WORD_BYTE` for each byte of their words escaped.
pub fn bytes_for(p: &Problem, units: &[UnitId]) -> u64 {
    let f = &p.foon;
    units
        .iter()
        .map(|&u| {
            let objects = f.inputs(u).iter().chain(f.outputs(u));
            BYTES_PER_DRAWN * (1 + f.inputs(u).len() as u64 + f.outputs(u).len() as u64)
                + BYTES_PER_WORD_BYTE
                    * objects
                        .map(|&o| crate::emit::text::object_words(p, o, svg::escaped_len))
                        .sum::<u64>()
        })
        .sum()
}

/// The picture of a retrieved tree, with a heading that names the goal, the
/// algorithm and the verdict. Units in display order (execution order when
/// the tree is executable).
pub fn of_tree(
    p: &Problem,
    goal: ObjId,
    algorithm: crate::search::Algorithm,
    tree: &crate::model::tree::TaskTree,
    verdict: &crate::model::tree::Verdict,
) -> Picture {
    let order = crate::emit::display_order(tree, verdict);
    let mut pic = Picture::new(p, &order, Some(goal));
    let name = p.foon.names.resolve(p.foon.object(goal).label());
    let status = match verdict {
        crate::model::tree::Verdict::Executable { order } if order.is_empty() => {
            "executable: already in the kitchen"
        }
        crate::model::tree::Verdict::Executable { .. } => "executable",
        crate::model::tree::Verdict::Blocked(_) => "NOT executable",
    };
    pic.title.push(format!(
        "{name}: {algorithm}, {}, {status}",
        crate::emit::readable::count(tree.units.len(), "unit")
    ));
    pic.title.push(format!("goal: {}", p.foon.describe(goal)));
    if let crate::model::tree::Verdict::Blocked(b) = verdict {
        pic.title
            .push(format!("why: {}", crate::emit::why_not::blocked(p, b)));
    }
    pic
}

/// The picture of a piece of FOON (or all of it), its units in
/// `flow_order`, with a one-line heading.
pub fn of_units(p: &Problem, units: &[UnitId], heading: String) -> Picture {
    let order = flow_order(p, units);
    let mut pic = Picture::new(p, &order, None);
    pic.title.push(heading);
    pic
}

/// The picture of a goal that cannot be made: the units of the derivation
/// (those that make the goal and the objects it waits on, down to where
/// every route fails: an object no unit makes, or a cycle, drawn as its
/// back edges), the blocking objects ringed, and a heading that names them
/// and the additions; the derivation's words as well when it has no unit
/// to draw (the goal is made by no unit).
pub fn cannot_make(p: &Problem, why: &crate::search::cannot_make::CannotMake) -> Picture {
    let f = &p.foon;
    let name = f.names.resolve(f.object(why.goal).label());
    let mut units: Vec<UnitId> = Vec::new();
    for c in &why.causes {
        for l in &c.units {
            if !units.contains(&l.unit) {
                units.push(l.unit);
            }
        }
    }
    let mut pic = if units.is_empty() {
        Picture::new(p, &[], None)
    } else {
        Picture::new(p, &flow_order(p, &units), Some(why.goal))
    };
    for node in &mut pic.objects {
        node.marked = why.blockers.contains(&node.id);
    }
    pic.marked_means = Some("every route fails here (blocking)".to_string());
    let mut title = vec![format!("{name}: cannot be made from this kitchen")];
    title.push(format!("goal: {}", f.describe(why.goal)));
    let listed = |v: &[ObjId]| {
        crate::emit::readable::bounded(
            v.iter().map(|&o| f.describe(o)),
            crate::emit::readable::LIST_MAX,
            crate::emit::readable::OBJECT_SEP,
        )
    };
    if !why.blockers.is_empty() {
        title.push(format!("every route fails on: {}", listed(&why.blockers)));
    }
    if let Some(a) = &why.additions {
        title.push(format!("adding {} would make it possible", listed(a)));
    }
    if pic.motions.is_empty() {
        title.extend(
            crate::emit::why_not::report(p, why)
                .lines()
                .skip(1)
                .map(|l| l.trim().to_string()),
        );
    }
    pic.title = title;
    pic
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::format::{SuccessRates, Utensils, read_foon_str};

    /// The order as it was first written: for each unit, the list of units
    /// it waits for.
    fn flow_order_quadratic(p: &Problem, units: &[UnitId]) -> Vec<UnitId> {
        let f = &p.foon;
        let mut sorted: Vec<UnitId> = units.to_vec();
        sorted.sort_unstable();
        sorted.dedup();
        // Makers of each object among the drawn units.
        let mut makers: FxHashMap<ObjId, Vec<usize>> = FxHashMap::default();
        for (i, &u) in sorted.iter().enumerate() {
            for &o in f.outputs(u) {
                makers.entry(o).or_default().push(i);
            }
        }
        let n = sorted.len();
        let mut needs: Vec<Vec<usize>> = vec![Vec::new(); n];
        for (i, &u) in sorted.iter().enumerate() {
            for &o in f.inputs(u) {
                for &m in makers.get(&o).map(Vec::as_slice).unwrap_or_default() {
                    if m != i && !needs[i].contains(&m) {
                        needs[i].push(m);
                    }
                }
            }
        }
        let mut done = vec![false; n];
        let mut order = Vec::with_capacity(n);
        while order.len() < n {
            // The first unit whose makers are all placed; failing that (a cycle),
            // the first unit not placed.
            let next = (0..n)
                .find(|&i| !done[i] && needs[i].iter().all(|&m| done[m]))
                .or_else(|| (0..n).find(|&i| !done[i]))
                .expect("some unit is left");
            done[next] = true;
            order.push(sorted[next]);
        }
        order
    }

    proptest::proptest! {
        #![proptest_config(proptest::test_runner::Config::with_cases(512))]
        /// On random FOONs (cycles, units that need their own outputs, tools
        /// handed back, objects listed twice), counting makers left per
        /// object gives the order the lists of units gave.
        #[test]
        fn counting_makers_gives_the_same_flow_order(
            units in proptest::collection::vec(
                (proptest::collection::vec(0u8..10, 1..5), proptest::collection::vec(0u8..10, 1..4)),
                1..30,
            ),
            pick in proptest::collection::vec(proptest::bool::ANY, 30),
        ) {
            let mut text = String::new();
            for (ins, outs) in &units {
                for i in ins { text.push_str(&format!("O\to{i}\nS\ts\n")); }
                text.push_str("M\tm\n");
                for o in outs { text.push_str(&format!("O\to{o}\nS\ts\n")); }
                text.push_str("//\n");
            }
            let foon = read_foon_str(&text, "t.txt").unwrap();
            let p = Problem::new(foon, &[], &Utensils::default(), &SuccessRates::default());
            let all: Vec<UnitId> = p.foon.unit_ids().collect();
            let some: Vec<UnitId> = all.iter().copied().zip(&pick).filter(|(_, k)| **k).map(|(u, _)| u).collect();
            for chosen in [all, some] {
                proptest::prop_assert_eq!(flow_order(&p, &chosen), flow_order_quadratic(&p, &chosen));
            }
        }
    }
}

/// Moved from `tests/hostile_algo.rs` (its section 4), to reach the order
/// and the layout without exporting them.
#[cfg(test)]
mod large_pieces {
    use super::layout::{self, Graph};
    use super::*;
    use crate::format::{SuccessRates, Utensils, read_foon_str};
    use crate::model::object::ObjectSpec;
    use std::time::{Duration, Instant};

    /// `c0 -> c1 -> ... -> cN`, one unit a step, each taking a spoon and handing
    /// it back: every unit waits on every other for the spoon, and the spoon's
    /// edges to every unit cross every layer between them.
    fn chain_with_a_tool(n: usize) -> Problem {
        let mut t = String::with_capacity(n * 64);
        for i in 0..n {
            t.push_str(&format!(
                "O\tc{i}\nS\tready\nO\tspoon\nM\tstir\nO\tc{}\nS\tready\nO\tspoon\n//\n",
                i + 1
            ));
        }
        let foon = read_foon_str(&t, "chain.txt").unwrap();
        let kitchen = [
            ObjectSpec {
                label: "c0".into(),
                states: vec!["done".into()],
                ..Default::default()
            },
            ObjectSpec {
                label: "spoon".into(),
                ..Default::default()
            },
        ];
        Problem::new(
            foon,
            &kitchen,
            &Utensils::default(),
            &SuccessRates::default(),
        )
    }

    /// The picture of 10 000 units of that chain. Ordering the units listed,
    /// for each unit, the units it waits for (here all the others: 10^8
    /// entries), placing objects scanned all earlier units per object, and the
    /// layout gave each spoon edge a dummy node per layer crossed (10^8 of
    /// them too): hours and gigabytes. Now the units are ordered by counting
    /// makers per object, and a graph gets at most a linear number of dummies
    /// (the longest edges are drawn straight): the lines of the picture, one
    /// curve per layer an edge crosses, are counted.
    #[test]
    fn drawing_a_chain_of_10000_units_sharing_a_tool_takes_linear_work() {
        let n = 10_000;
        let p = chain_with_a_tool(n);
        let units: Vec<UnitId> = p.foon.unit_ids().collect();
        let order = flow_order(&p, &units);
        assert_eq!(order, units, "a chain runs in file order");
        let pic = of_units(&p, &units, "chain".into());
        let svg = svg::picture(&pic);
        let curves = svg.matches(" C").count();
        let (nodes, edges) = (pic.objects.len() + 2 * pic.motions.len(), pic.edges.len());
        assert!(
            curves <= layout::max_dummies(nodes, edges) + edges,
            "{curves} curves for {edges} edges"
        );
    }

    /// Two layers of 20 000 nodes each and 40 000 edges between them at random:
    /// the crossings used to be counted by comparing every pair of segments
    /// (8 x 10^8 pairs a count, 25 counts); now as inversions, in s log s.
    #[test]
    fn laying_out_two_wide_layers_counts_crossings_in_s_log_s() {
        let w = 20_000;
        let mut x: u64 = 3;
        let mut pick = || {
            x = x
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (x >> 33) as usize % w
        };
        let g = Graph {
            sizes: vec![(20.0, 20.0); 2 * w],
            rank: (0..2 * w).map(|v| u32::from(v >= w)).collect(),
            edges: (0..2 * w).map(|_| (pick(), w + pick())).collect(),
        };
        let start = Instant::now();
        let l = layout::layout(&g);
        let took = start.elapsed();
        assert_eq!(l.edges.len(), 2 * w);
        assert!(took < Duration::from_secs(60), "{took:?}");
    }
}

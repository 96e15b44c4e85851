//! A test oracle for task-tree retrieval, written from the rules in
//! `../shared/docs/retrieval.md` and, where those are silent, from the
//! project's documented decisions (`docs/decisions.md`, `README.md`), each
//! cited where it is used.
//!
//! It shares no code with the crate it checks: std and `serde_json` only,
//! nothing imported from the crate anywhere in this directory. It is meant
//! to be slow and plain — string objects, hash maps, simulation by repeated
//! scans, brute force over every set of units — so that each rule can be
//! read off the code.
//!
//! * [`parse_units`], [`Foon::read`]: FOON text (plain and ID'd dialects),
//!   object identity and the dedupe of units;
//!   [`read_objects`], [`read_rates`], [`read_costs`], [`read_utensils`]: the
//!   other inputs.
//! * [`World::required`] (the utensil rule), [`World::made`] (bare outputs
//!   are tools handed back, not made).
//! * [`World::executable`]: the check by simulation from the kitchen.
//! * [`World::explore`]: delete-free forward exploration, each object's least
//!   depth.
//! * [`World::brute_force`]: the fewest units, best probability, least cost
//!   and least depth of any executable tree, over every set of units.
//! * [`World::cheapest_plan`]: an exact uniform-cost search over sets of
//!   reached objects, for FOONs too large for brute force.
#![allow(dead_code)] // each test file that includes the oracle uses a part of it

use serde_json::Value;
use std::cmp::{Ordering, Reverse};
use std::collections::{BTreeSet, BinaryHeap, HashMap, HashSet};
use std::path::Path;

// ---------------------------------------------------------------- objects

/// An object node. Its identity is (label, set of states, set of
/// ingredients, container) — retrieval.md, "The FOON text format" — which is
/// exactly this struct's equality (sets as `BTreeSet`).
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Object {
    pub label: String,
    pub states: BTreeSet<String>,
    pub ingredients: BTreeSet<String>,
    pub container: Option<String>,
}

impl Object {
    pub fn new(label: &str) -> Object {
        Object {
            label: norm(label),
            states: BTreeSet::new(),
            ingredients: BTreeSet::new(),
            container: None,
        }
    }

    /// No state, no ingredient, no container (a bare `knife`).
    pub fn is_bare(&self) -> bool {
        self.states.is_empty() && self.ingredients.is_empty() && self.container.is_none()
    }

    /// The object as a `kitchen.json` entry.
    pub fn to_json(&self) -> String {
        serde_json::json!({
            "label": self.label,
            "states": self.states,
            "ingredients": self.ingredients,
            "container": self.container,
        })
        .to_string()
    }

    /// A short description for messages.
    pub fn describe(&self) -> String {
        let mut s = self.label.clone();
        let mut parts = Vec::new();
        if !self.states.is_empty() {
            parts.push(self.states.iter().cloned().collect::<Vec<_>>().join(", "));
        }
        if !self.ingredients.is_empty() {
            let i: Vec<_> = self.ingredients.iter().cloned().collect();
            parts.push(format!("contains {{{}}}", i.join(", ")));
        }
        if let Some(c) = &self.container {
            parts.push(format!("in [{c}]"));
        }
        if !parts.is_empty() {
            s.push_str(&format!(" ({})", parts.join("; ")));
        }
        s
    }
}

/// Labels and states are lower-cased and trailing white space is dropped
/// (retrieval.md). The project also drops leading white space and applies
/// the same to ingredient names, containers and motion names
/// (docs/decisions.md, "Normalisation").
fn norm(s: &str) -> String {
    s.trim().to_lowercase()
}

// ------------------------------------------------------------ FOON text

/// A functional unit as written: its motion and its input and output
/// objects, in the order of the text (duplicates kept).
#[derive(Clone, Debug)]
pub struct RawUnit {
    pub motion: String,
    pub inputs: Vec<Object>,
    pub outputs: Vec<Object>,
    /// 1-based line of the unit's first line.
    pub line: usize,
}

/// The tag of an `O`/`S`/`M` line in either dialect: `O` (plain) or `O278`
/// (ID'd: the letter followed by a number).
fn tag(field: &str) -> Option<char> {
    let mut chars = field.chars();
    let letter = chars.next()?;
    if !matches!(letter, 'O' | 'S' | 'M') || !chars.all(|c| c.is_ascii_digit()) {
        return None;
    }
    Some(letter)
}

/// The functional units of a FOON text, as written (no dedupe). Units are
/// separated by `//` lines, `#` lines are comments; blank lines are skipped
/// (docs/decisions.md, "Dialects"); CRLF line ends are allowed (the FOON-111
/// subgraphs use them).
pub fn parse_units(text: &str) -> Result<Vec<RawUnit>, String> {
    struct Open {
        motion: Option<String>,
        inputs: Vec<Object>,
        outputs: Vec<Object>,
        current: Option<Object>,
        line: usize,
    }
    impl Open {
        fn new(line: usize) -> Open {
            Open {
                motion: None,
                inputs: Vec::new(),
                outputs: Vec::new(),
                current: None,
                line,
            }
        }
        /// The object being described is complete: it is an input before
        /// the `M` line, an output after it.
        fn close_object(&mut self) {
            if let Some(o) = self.current.take() {
                if self.motion.is_some() {
                    self.outputs.push(o);
                } else {
                    self.inputs.push(o);
                }
            }
        }
        fn finish(mut self, units: &mut Vec<RawUnit>) -> Result<(), String> {
            self.close_object();
            match self.motion {
                Some(motion) => units.push(RawUnit {
                    motion,
                    inputs: self.inputs,
                    outputs: self.outputs,
                    line: self.line,
                }),
                None if self.inputs.is_empty() => {}
                None => return Err(format!("line {}: a unit without a motion", self.line)),
            }
            Ok(())
        }
    }

    let mut units = Vec::new();
    let mut open: Option<Open> = None;
    for (i, raw) in text.lines().enumerate() {
        let no = i + 1;
        let line = raw.strip_suffix('\r').unwrap_or(raw);
        if line.trim().is_empty() || line.starts_with('#') {
            continue;
        }
        if line.starts_with("//") {
            if let Some(u) = open.take() {
                u.finish(&mut units)?;
            }
            continue;
        }
        let fields: Vec<&str> = line.split('\t').collect();
        let Some(letter) = tag(fields[0]) else {
            return Err(format!("line {no}: not an O, S, M or // line: {line:?}"));
        };
        let word = fields
            .get(1)
            .ok_or_else(|| format!("line {no}: {letter} without a name"))?;
        let u = open.get_or_insert_with(|| Open::new(no));
        match letter {
            'O' => {
                // What follows the label (the ID'd dialect's 0/1) is not part
                // of the identity.
                u.close_object();
                u.current = Some(Object::new(word));
            }
            'S' => {
                let o = u
                    .current
                    .as_mut()
                    .ok_or_else(|| format!("line {no}: a state before any object"))?;
                // `S<TAB>x<TAB>{a,b}` sets ingredients and `S<TAB>x<TAB>[c]`
                // the container, whatever the word x (retrieval.md); the
                // word is not a state. A second `{…}` adds to the
                // ingredients, a second `[…]` replaces the container, and
                // `{}`/`[]` name none (docs/decisions.md, "Lists").
                let list = fields.get(2).map(|f| f.trim());
                match list {
                    Some(l) if l.starts_with('{') && l.ends_with('}') => {
                        for item in l[1..l.len() - 1].split(',') {
                            let item = norm(item);
                            if !item.is_empty() {
                                o.ingredients.insert(item);
                            }
                        }
                    }
                    Some(l) if l.starts_with('[') && l.ends_with(']') => {
                        let c = norm(&l[1..l.len() - 1]);
                        o.container = (!c.is_empty()).then_some(c);
                    }
                    _ => {
                        o.states.insert(norm(word));
                    }
                }
            }
            'M' => {
                if u.motion.is_some() {
                    return Err(format!("line {no}: a second motion in one unit"));
                }
                // What follows the motion's name is timing or annotation:
                // not interpreted (retrieval.md).
                u.close_object();
                u.motion = Some(norm(word));
            }
            _ => unreachable!(),
        }
    }
    if let Some(u) = open.take() {
        u.finish(&mut units)?;
    }
    Ok(units)
}

/// A unit of a [`Foon`]: objects by index, each listed once, in the order of
/// the text.
#[derive(Clone, Debug)]
pub struct Unit {
    pub motion: String,
    pub inputs: Vec<usize>,
    pub outputs: Vec<usize>,
    pub line: usize,
}

/// Two units are the same if they have the same motion and the same input
/// and output objects (retrieval.md): sets, so order and repetition within a
/// unit do not matter (docs/decisions.md, "Unit count").
type UnitKey = (String, BTreeSet<usize>, BTreeSet<usize>);

/// A FOON after object identity and the dedupe of units.
#[derive(Clone, Debug, Default)]
pub struct Foon {
    pub objects: Vec<Object>,
    ids: HashMap<Object, usize>,
    pub units: Vec<Unit>,
    keys: HashMap<UnitKey, usize>,
    /// Units as written, duplicates included.
    pub units_read: usize,
}

impl Foon {
    /// Reads a FOON text. The first occurrence of a unit wins; object ids
    /// are handed out in order of first appearance, inputs before outputs,
    /// unit by unit (retrieval.md).
    pub fn read(text: &str) -> Result<Foon, String> {
        let mut f = Foon::default();
        for raw in parse_units(text)? {
            f.units_read += 1;
            let mut intern = |o: &Object| match f.ids.get(o) {
                Some(&i) => i,
                None => {
                    f.objects.push(o.clone());
                    f.ids.insert(o.clone(), f.objects.len() - 1);
                    f.objects.len() - 1
                }
            };
            let inputs = once_each(raw.inputs.iter().map(&mut intern));
            let outputs = once_each(raw.outputs.iter().map(&mut intern));
            let key = (
                raw.motion.clone(),
                inputs.iter().copied().collect(),
                outputs.iter().copied().collect(),
            );
            if f.keys.contains_key(&key) {
                continue;
            }
            f.keys.insert(key, f.units.len());
            f.units.push(Unit {
                motion: raw.motion,
                inputs,
                outputs,
                line: raw.line,
            });
        }
        Ok(f)
    }

    pub fn find(&self, o: &Object) -> Option<usize> {
        self.ids.get(o).copied()
    }

    /// The unit of this FOON equal to `raw`, if there is one.
    pub fn unit_of(&self, raw: &RawUnit) -> Option<usize> {
        let ids = |os: &[Object]| os.iter().map(|o| self.find(o)).collect::<Option<_>>();
        let key = (raw.motion.clone(), ids(&raw.inputs)?, ids(&raw.outputs)?);
        self.keys.get(&key).copied()
    }
}

fn once_each(ids: impl Iterator<Item = usize>) -> Vec<usize> {
    let mut seen = HashSet::new();
    ids.filter(|&i| seen.insert(i)).collect()
}

// ------------------------------------------------------------ other inputs

/// A JSON list of objects (`kitchen.json`, `goal_nodes.json`): `label`,
/// `states`, `ingredients`, `container`; a missing key or `null` means none
/// (retrieval.md), and words are normalised as in FOON text.
pub fn read_objects(json: &str) -> Result<Vec<Object>, String> {
    let v: Value = serde_json::from_str(json).map_err(|e| e.to_string())?;
    let list = v.as_array().ok_or("not a JSON list")?;
    let words = |o: &Value, key: &str| -> Result<Vec<String>, String> {
        match o.get(key) {
            None | Some(Value::Null) => Ok(Vec::new()),
            Some(Value::Array(a)) => a
                .iter()
                .map(|w| w.as_str().map(norm).ok_or(format!("`{key}`: not a string")))
                .collect(),
            Some(_) => Err(format!("`{key}`: not a list")),
        }
    };
    list.iter()
        .map(|o| {
            let label = o
                .get("label")
                .and_then(Value::as_str)
                .ok_or("an object without a label")?;
            let mut obj = Object::new(label);
            obj.states = words(o, "states")?.into_iter().collect();
            obj.ingredients = words(o, "ingredients")?.into_iter().collect();
            obj.container = match o.get("container") {
                None | Some(Value::Null) => None,
                Some(Value::String(c)) => Some(norm(c)).filter(|c| !c.is_empty()),
                Some(_) => return Err("`container`: not a string".to_string()),
            };
            Ok(obj)
        })
        .collect()
}

/// The content lines of `motion.txt`, `utensils.txt` and a costs file:
/// blank lines and `#` comments skipped.
fn content_lines(text: &str) -> impl Iterator<Item = &str> {
    text.lines()
        .map(|l| l.strip_suffix('\r').unwrap_or(l))
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
}

/// `motion<TAB>number` per line.
fn motion_numbers(text: &str) -> Result<HashMap<String, f64>, String> {
    content_lines(text)
        .map(|l| {
            let (m, n) = l.rsplit_once('\t').ok_or(format!("no tab in {l:?}"))?;
            let n: f64 = n
                .trim()
                .parse()
                .map_err(|_| format!("not a number: {l:?}"))?;
            Ok((norm(m), n))
        })
        .collect()
}

/// `motion.txt`: `motion<TAB>success rate`.
pub fn read_rates(text: &str) -> Result<HashMap<String, f64>, String> {
    motion_numbers(text)
}

/// A user's costs: `motion<TAB>cost` (README, `min-cost --costs FILE`).
pub fn read_costs(text: &str) -> Result<HashMap<String, f64>, String> {
    motion_numbers(text)
}

/// `utensils.txt`: one utensil label per line.
pub fn read_utensils(text: &str) -> HashSet<String> {
    content_lines(text).map(norm).collect()
}

/// The success rate of a motion `motion.txt` does not list: even odds
/// (docs/decisions.md, "Unknown motions").
pub const UNKNOWN_RATE: f64 = 0.5;

/// The cost of a motion a costs file does not list (README, `min-cost`).
pub const UNLISTED_COST: f64 = 1.0;

// ----------------------------------------------------------------- world

/// A FOON with its kitchen, utensils and motion rates: everything the rules
/// need to say what a unit requires and makes, and what is executable.
#[derive(Clone, Debug)]
pub struct World {
    pub foon: Foon,
    /// Per object: some kitchen entry has its identity.
    pub kitchen: Vec<bool>,
    pub utensils: HashSet<String>,
    pub rates: HashMap<String, f64>,
    /// Per unit: its required inputs (the utensil rule applied).
    pub required: Vec<Vec<usize>>,
    /// Per unit: the outputs it makes (bare outputs left out).
    pub made: Vec<Vec<usize>>,
}

impl World {
    pub fn new(
        foon: Foon,
        kitchen: &[Object],
        utensils: HashSet<String>,
        rates: HashMap<String, f64>,
    ) -> World {
        let stocked: HashSet<&Object> = kitchen.iter().collect();
        let kitchen = foon.objects.iter().map(|o| stocked.contains(o)).collect();
        let mut w = World {
            foon,
            kitchen,
            utensils,
            rates,
            required: Vec::new(),
            made: Vec::new(),
        };
        w.required = (0..w.foon.units.len()).map(|u| w.required_of(u)).collect();
        w.made = (0..w.foon.units.len()).map(|u| w.made_of(u)).collect();
        w
    }

    /// The four inputs as text, as the engine would be handed them.
    pub fn read(foon: &str, kitchen: &str, utensils: &str, rates: &str) -> Result<World, String> {
        Ok(World::new(
            Foon::read(foon)?,
            &read_objects(kitchen)?,
            read_utensils(utensils),
            read_rates(rates)?,
        ))
    }

    /// The standard files of a data directory (`FOON.txt`, `kitchen.json`,
    /// `utensils.txt`, `motion.txt`).
    pub fn load(dir: &Path) -> World {
        let read = |name: &str| {
            std::fs::read_to_string(dir.join(name))
                .unwrap_or_else(|e| panic!("{}: {e}", dir.join(name).display()))
        };
        World::read(
            &read("FOON.txt"),
            &read("kitchen.json"),
            &read("utensils.txt"),
            &read("motion.txt"),
        )
        .expect("the shared data reads")
    }

    /// Required inputs: all the unit's inputs, except a utensil input that
    /// holds exactly one ingredient X when the same unit also has X
    /// `in [that utensil]` as an input (retrieval.md: `bowl contains {onion}`
    /// next to `onion in [bowl]` — only the onion is searched for).
    fn required_of(&self, u: usize) -> Vec<usize> {
        let inputs = &self.foon.units[u].inputs;
        let objects = &self.foon.objects;
        let waived = |i: usize| {
            let utensil = &objects[i];
            if !self.utensils.contains(&utensil.label) || utensil.ingredients.len() != 1 {
                return false;
            }
            let x = utensil.ingredients.iter().next().unwrap();
            inputs.iter().any(|&j| {
                j != i
                    && objects[j].label == *x
                    && objects[j].container.as_deref() == Some(utensil.label.as_str())
            })
        };
        inputs.iter().copied().filter(|&i| !waived(i)).collect()
    }

    /// The outputs a unit makes: all but the bare ones. A bare output (no
    /// state, ingredient or container) gets no candidate units: it is a tool
    /// handed back, not made (retrieval.md, "Producers"; README, "The
    /// algorithms"; docs/pddl.md, effects are "the outputs the unit makes").
    /// So a bare object is never made available by a unit: it is there only
    /// if the kitchen has it.
    fn made_of(&self, u: usize) -> Vec<usize> {
        let outputs = &self.foon.units[u].outputs;
        outputs
            .iter()
            .copied()
            .filter(|&o| !self.foon.objects[o].is_bare())
            .collect()
    }

    /// The candidate units of an object: those that make it, in file order.
    pub fn candidates(&self, o: usize) -> Vec<usize> {
        (0..self.foon.units.len())
            .filter(|&u| self.made[u].contains(&o))
            .collect()
    }

    pub fn find(&self, o: &Object) -> Option<usize> {
        self.foon.find(o)
    }

    pub fn rate(&self, u: usize) -> f64 {
        let m = &self.foon.units[u].motion;
        self.rates.get(m).copied().unwrap_or(UNKNOWN_RATE)
    }

    /// The product of the motion success rates of `units` (retrieval.md,
    /// "Optimal").
    pub fn probability(&self, units: &[usize]) -> f64 {
        units.iter().map(|&u| self.rate(u)).product()
    }

    /// The total of a user's per-motion costs over `units`.
    pub fn cost(&self, costs: &HashMap<String, f64>, units: &[usize]) -> f64 {
        units.iter().map(|&u| unit_cost(self, costs, u)).sum()
    }

    /// The units of a task tree written as FOON text, as indices of this
    /// world's units, in the order written (a repeat is kept, for the caller
    /// to see). An error names a unit this FOON does not have.
    pub fn tree(&self, text: &str) -> Result<Vec<usize>, String> {
        parse_units(text)?
            .iter()
            .map(|raw| {
                self.foon.unit_of(raw).ok_or_else(|| {
                    format!(
                        "line {}: a unit that is not in the FOON ({})",
                        raw.line, raw.motion
                    )
                })
            })
            .collect()
    }

    /// A task tree is executable when its units can be put in an order in
    /// which every required input of every unit is in the kitchen or an
    /// output of an earlier unit (retrieval.md), and the goal is in the
    /// kitchen or made by one of them (docs/decisions.md, "Executability").
    ///
    /// Simulation: run any unit whose required inputs are all there, again
    /// and again. Nothing is ever used up, so running a unit never stops
    /// another from running: if some order exists, this finds one.
    pub fn executable(&self, units: &[usize], goal: usize) -> bool {
        let mut have: HashSet<usize> = (0..self.kitchen.len())
            .filter(|&o| self.kitchen[o])
            .collect();
        let mut left: Vec<usize> = units.to_vec();
        while let Some(k) = left
            .iter()
            .position(|&u| self.required[u].iter().all(|i| have.contains(i)))
        {
            let u = left.remove(k);
            have.extend(self.made[u].iter().copied());
        }
        left.is_empty() && have.contains(&goal)
    }

    /// Rounds from the kitchen using only the units `allowed`: in round n
    /// every unit whose required inputs were all there after round n − 1
    /// runs. Returns each object's round (0 for the kitchen, `None` if never
    /// there) and each unit's round (`None` if it never runs).
    fn rounds(&self, allowed: &[bool]) -> (Vec<Option<u32>>, Vec<Option<u32>>) {
        let mut obj: Vec<Option<u32>> = self.kitchen.iter().map(|&k| k.then_some(0)).collect();
        let mut unit: Vec<Option<u32>> = vec![None; self.foon.units.len()];
        for round in 1.. {
            let fire: Vec<usize> = (0..unit.len())
                .filter(|&u| allowed[u] && unit[u].is_none())
                .filter(|&u| self.required[u].iter().all(|&i| obj[i].is_some()))
                .collect();
            if fire.is_empty() {
                break;
            }
            for u in fire {
                unit[u] = Some(round);
                for &o in &self.made[u] {
                    obj[o].get_or_insert(round);
                }
            }
        }
        (obj, unit)
    }

    /// Relaxed (delete-free) forward exploration from the kitchen with every
    /// unit: which objects can be had, and the least depth (in rounds of
    /// units) of any tree for each.
    pub fn explore(&self) -> Exploration {
        let (object_level, unit_level) = self.rounds(&vec![true; self.foon.units.len()]);
        Exploration {
            object_level,
            unit_level,
        }
    }

    /// The least number of rounds in which the units of `units`, all of
    /// them running, make `goal`: the depth of that tree. `None` when the
    /// set is not an executable tree for `goal`.
    pub fn depth(&self, units: &[usize], goal: usize) -> Option<u32> {
        let mut allowed = vec![false; self.foon.units.len()];
        for &u in units {
            allowed[u] = true;
        }
        let (obj, unit) = self.rounds(&allowed);
        if units.iter().any(|&u| unit[u].is_none()) {
            return None;
        }
        obj[goal]
    }

    /// Brute force over every set of units (at most 16): for each object,
    /// the best that any executable tree for it achieves, or `None` when no
    /// set of units is one.
    pub fn brute_force(&self, costs: &HashMap<String, f64>) -> Vec<Option<Best>> {
        let n = self.foon.units.len();
        assert!(n <= 16, "brute force over {n} units");
        let mut trees: Vec<Vec<Tree>> = vec![Vec::new(); self.foon.objects.len()];
        for mask in 0u32..(1 << n) {
            let units: Vec<usize> = (0..n).filter(|&u| mask & (1 << u) != 0).collect();
            let allowed: Vec<bool> = (0..n).map(|u| mask & (1 << u) != 0).collect();
            let (obj, unit) = self.rounds(&allowed);
            if units.iter().any(|&u| unit[u].is_none()) {
                continue; // some unit never runs: not executable for any goal
            }
            let tree = Tree {
                units: units.len(),
                probability: self.probability(&units),
                cost: self.cost(costs, &units),
                depth: 0,
            };
            for (o, level) in obj.iter().enumerate() {
                if let Some(d) = level {
                    debug_assert!(self.executable(&units, o));
                    trees[o].push(Tree { depth: *d, ..tree });
                }
            }
        }
        trees.iter().map(|t| Best::of(t)).collect()
    }

    /// An exact uniform-cost search over sets of reached objects, one unit
    /// per step: the least total `cost` of an executable tree for `goal`,
    /// with the number of units of the tree found. Only the units that can
    /// run ([`World::explore`]) and are relevant to the goal (they make the
    /// goal or a required input of a relevant unit, not counting kitchen
    /// objects) take part; a unit is only applied when it adds something.
    /// `None` when the goal cannot be made or more than `limit` sets are
    /// met. Costs must not be negative.
    pub fn cheapest_plan(
        &self,
        goal: usize,
        cost: impl Fn(usize) -> f64,
        limit: usize,
    ) -> Option<(f64, usize)> {
        if self.kitchen[goal] {
            return Some((0.0, 0));
        }
        let runs = self.explore().unit_level;
        // Backward from the goal: the facts worth reaching and the units
        // that reach them.
        let mut fact: HashMap<usize, usize> = HashMap::from([(goal, 0)]);
        let mut todo = vec![goal];
        let mut relevant = BTreeSet::new();
        while let Some(o) = todo.pop() {
            for u in self.candidates(o) {
                if runs[u].is_none() || !relevant.insert(u) {
                    continue;
                }
                for &i in &self.required[u] {
                    if !self.kitchen[i] && !fact.contains_key(&i) {
                        fact.insert(i, fact.len());
                        todo.push(i);
                    }
                }
            }
        }
        let words = fact.len().div_ceil(64);
        let bits = |objects: &[usize]| {
            let mut b = vec![0u64; words];
            for o in objects {
                if let Some(&f) = fact.get(o) {
                    b[f / 64] |= 1 << (f % 64);
                }
            }
            b
        };
        let subset = |a: &[u64], b: &[u64]| a.iter().zip(b).all(|(x, y)| x & !y == 0);
        let actions: Vec<(Vec<u64>, Vec<u64>, f64, usize)> = relevant
            .iter()
            .map(|&u| {
                let pre: Vec<usize> = self.required[u]
                    .iter()
                    .copied()
                    .filter(|&i| !self.kitchen[i])
                    .collect();
                (bits(&pre), bits(&self.made[u]), cost(u), u)
            })
            .collect();
        let goal_bits = bits(&[goal]);
        // Dijkstra: (cost, units) ordered by cost, then by fewer units.
        let mut best: HashMap<Vec<u64>, (f64, usize)> = HashMap::new();
        let mut heap = BinaryHeap::new();
        let start = vec![0u64; words];
        best.insert(start.clone(), (0.0, 0));
        heap.push(Reverse((Key(0.0), 0usize, start)));
        while let Some(Reverse((Key(c), n, state))) = heap.pop() {
            if best.get(&state).is_some_and(|&(b, m)| (b, m) < (c, n)) {
                continue; // a stale entry
            }
            if subset(&goal_bits, &state) {
                return Some((c, n));
            }
            for (pre, add, step, _) in &actions {
                if !subset(pre, &state) || subset(add, &state) {
                    continue;
                }
                let next: Vec<u64> = state.iter().zip(add).map(|(s, a)| s | a).collect();
                let (c2, n2) = (c + step, n + 1);
                if best.get(&next).is_none_or(|&(b, m)| (c2, n2) < (b, m)) {
                    best.insert(next.clone(), (c2, n2));
                    if best.len() > limit {
                        return None;
                    }
                    heap.push(Reverse((Key(c2), n2, next)));
                }
            }
        }
        None
    }
}

pub fn unit_cost(w: &World, costs: &HashMap<String, f64>, u: usize) -> f64 {
    let m = &w.foon.units[u].motion;
    costs.get(m).copied().unwrap_or(UNLISTED_COST)
}

/// An `f64` ordered totally, for the search's heap.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Key(f64);
impl Eq for Key {}
impl PartialOrd for Key {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Key {
    fn cmp(&self, other: &Self) -> Ordering {
        self.0.total_cmp(&other.0)
    }
}

/// What the relaxed exploration finds.
#[derive(Clone, Debug)]
pub struct Exploration {
    /// Per object: 0 in the kitchen, n when first made in round n, `None`
    /// when it cannot be had.
    pub object_level: Vec<Option<u32>>,
    /// Per unit: the round it can first run in, `None` when never.
    pub unit_level: Vec<Option<u32>>,
}

/// One executable tree, for [`Best`].
#[derive(Clone, Copy, Debug)]
struct Tree {
    units: usize,
    probability: f64,
    cost: f64,
    depth: u32,
}

/// Two probabilities this close are a tie (products of the same rates
/// taken in another order differ in the last bits).
pub fn same_probability(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs())
}

/// The best any executable tree for one goal achieves, each figure on its
/// own (they may come from different trees).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Best {
    /// The fewest distinct units.
    pub fewest: usize,
    /// The highest product of success rates.
    pub likeliest: f64,
    /// The least total user cost.
    pub cheapest: f64,
    /// The least depth.
    pub shallowest: u32,
    /// Among the trees of `fewest` units, the highest probability.
    pub likeliest_of_fewest: f64,
    /// Among the trees of probability `likeliest`, the fewest units.
    pub fewest_of_likeliest: usize,
}

impl Best {
    fn of(trees: &[Tree]) -> Option<Best> {
        let fewest = trees.iter().map(|t| t.units).min()?;
        let likeliest = trees.iter().map(|t| t.probability).fold(0.0, f64::max);
        Some(Best {
            fewest,
            likeliest,
            cheapest: trees.iter().map(|t| t.cost).fold(f64::INFINITY, f64::min),
            shallowest: trees.iter().map(|t| t.depth).min()?,
            likeliest_of_fewest: trees
                .iter()
                .filter(|t| t.units == fewest)
                .map(|t| t.probability)
                .fold(0.0, f64::max),
            fewest_of_likeliest: trees
                .iter()
                .filter(|t| same_probability(t.probability, likeliest))
                .map(|t| t.units)
                .min()?,
        })
    }
}

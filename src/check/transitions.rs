//! The transition model, learned from a FOON: for every motion and object
//! label, the state changes, container moves and motion successions the
//! FOON's units perform. A change a tree makes is plausible when the FOON
//! makes it: for that label with that motion, or, for a label the FOON
//! never takes through that motion, for any label (what `chop` does to any
//! object). The lab's check instead uses three hand-built lists and only
//! each object's first state; [`Coverage`] measures how much of those lists
//! the learned model covers.

use crate::check::spelling::phrase_key;
use crate::model::graph::{Foon, UnitId};
use crate::model::object::Object;
use rustc_hash::{FxHashMap, FxHashSet};

/// Counts per word, for the nearest known changes (most frequent first).
type Counts = FxHashMap<String, u32>;

/// Pairs of words (a state left and one taken, two containers, two
/// motions), by their first: looked up by `&str`, allocated only when new.
type Pairs = FxHashMap<String, FxHashSet<String>>;

/// The entry of `key`, made when new (no allocation when it is not).
fn entry<'a, V: Default>(map: &'a mut FxHashMap<String, V>, key: &str) -> &'a mut V {
    if !map.contains_key(key) {
        map.insert(key.to_string(), V::default());
    }
    map.get_mut(key).expect("just made")
}

/// Adds the pair (a, b).
fn add_pair(pairs: &mut Pairs, a: &str, b: &str) {
    let set = entry(pairs, a);
    if !set.contains(b) {
        set.insert(b.to_string());
    }
}

fn has_pair(pairs: &Pairs, a: &str, b: &str) -> bool {
    pairs.get(a).is_some_and(|s| s.contains(b))
}

/// What a FOON's units do to objects, by motion and label.
#[derive(Clone, Debug, Default)]
pub struct TransitionModel {
    /// The motions the FOON uses.
    motions: FxHashSet<String>,
    /// Per (motion, label): the states the motion gives such an object.
    added: FxHashMap<String, FxHashMap<String, Counts>>,
    /// Per motion: the states it gives any object.
    added_any: FxHashMap<String, Counts>,
    /// Per state: the motions that give it.
    makers: FxHashMap<String, Counts>,
    /// Per motion: the states it takes from any object (`cut`: whole).
    removed: FxHashMap<String, Counts>,
    /// State changes (a state left, a state taken) of one object in one
    /// unit, any label; `""` as the state left when none was.
    state_pairs: Pairs,
    /// Every state the FOON writes.
    states: FxHashSet<String>,
    /// A state's key, as the FOON first writes it (for writing it back).
    spelled: FxHashMap<String, String>,
    /// Per motion: how often it moves an object from one container to
    /// another.
    moves: Counts,
    /// Container moves (from, to), any label and motion; `""` for none.
    move_pairs: Pairs,
    /// Every container the FOON writes.
    containers: FxHashSet<String>,
    /// Per motion: how often it puts new ingredients into an object.
    fills: Counts,
    /// Motion successions: the motion of a unit that makes an object, then
    /// the motion of a unit that takes it.
    successions: Pairs,
    /// The lab's lists, when given: steps known besides the FOON's.
    lab: crate::check::lab_lists::LabSteps,
    /// Per motion: its units, and those whose outputs hold an ingredient
    /// no input is or holds (a blend's `blender {smoothie}`).
    products: FxHashMap<String, (u32, u32)>,
    /// Per motion: the tool nearly all its units take (`cut`: a knife),
    /// with how many of its units take it and how many it has.
    tools: FxHashMap<String, (String, u32, u32)>,
    /// Per motion: the container its units' inputs are most often in (the
    /// FOON peels on the cutting board).
    works_in: FxHashMap<String, String>,
}

/// The share of a motion's units (of at least [`TOOL_UNITS`]) that take
/// one tool for the motion to need it: the FOON's chop, cut, dice, slice
/// and core take a knife in 85 % to all of their writings; its peel takes
/// a peeler, a knife or neither.
const TOOL_SHARE: f64 = 0.75;
const TOOL_UNITS: u32 = 3;

/// The share of a motion's units that make a new ingredient from which the
/// motion counts as one that turns contents into a product (the FOON's
/// blend, mix, stir, squeeze: a third to a half; pour, pick-and-place,
/// sprinkle: under a tenth).
const PRODUCT_SHARE: f64 = 0.25;

/// The input of a unit that an output is "the same object" as: the input of
/// the same label sharing the most states (the first such), if any.
pub fn same_label_input<'a, T>(
    output: (&str, &[String]),
    inputs: impl Iterator<Item = (T, &'a str, &'a [String])>,
) -> Option<T> {
    let mut best: Option<(usize, T)> = None;
    for (t, label, states) in inputs {
        if label != output.0 {
            continue;
        }
        let shared = states.iter().filter(|s| output.1.contains(s)).count();
        if best.as_ref().is_none_or(|(b, _)| shared > *b) {
            best = Some((shared, t));
        }
    }
    best.map(|(_, t)| t)
}

/// An object's words as the model keys them.
struct Words {
    label: String,
    states: Vec<String>,
    ingredients: Vec<String>,
    container: String,
}

impl Words {
    fn written(f: &Foon, o: &Object) -> impl Iterator<Item = (String, String)> {
        o.states().iter().map(|&s| {
            let w = f.names.resolve(s);
            (phrase_key(w), w.to_string())
        })
    }

    fn of(f: &Foon, o: &Object) -> Words {
        let key = |s| phrase_key(f.names.resolve(s));
        Words {
            label: key(o.label()),
            states: o.states().iter().map(|&s| key(s)).collect(),
            ingredients: o.ingredients().iter().map(|&s| key(s)).collect(),
            container: o.container().map(key).unwrap_or_default(),
        }
    }
}

/// How one object changes in a unit, in the model's words.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Change {
    /// Its label.
    pub label: String,
    /// States it leaves.
    pub left: Vec<String>,
    /// States it takes.
    pub taken: Vec<String>,
    /// Container before and after, when it moves (`""`: none).
    pub moved: Option<(String, String)>,
    /// Ingredients it gains.
    pub gained: Vec<String>,
}

impl Change {
    /// The change from `before` to `after` (same label), words keyed.
    pub fn between(
        label: &str,
        before: (&[String], &[String], &str),
        after: (&[String], &[String], &str),
    ) -> Change {
        // A set past a few words: an object of thousands of ingredients
        // made this quadratic.
        let minus = |a: &[String], b: &[String]| -> Vec<String> {
            if b.len() <= 32 {
                return a.iter().filter(|x| !b.contains(x)).cloned().collect();
            }
            let b: rustc_hash::FxHashSet<&String> = b.iter().collect();
            a.iter().filter(|x| !b.contains(x)).cloned().collect()
        };
        Change {
            label: label.to_string(),
            left: minus(before.0, after.0),
            taken: minus(after.0, before.0),
            moved: (before.2 != after.2).then(|| (before.2.to_string(), after.2.to_string())),
            gained: minus(after.1, before.1),
        }
    }
}

/// A change the FOON does not make, with what it does make nearby.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Implausible {
    /// The motion never gives this state (to this label, or to any object
    /// when the label never goes through the motion).
    State {
        /// The state.
        state: String,
        /// Whether the FOON takes this label through this motion (so only
        /// its own changes count).
        label_seen: bool,
        /// The states the motion gives (this label's when seen), most
        /// frequent first, at most `NEAREST`.
        motion_gives: Vec<String>,
        /// The motions that give the state, most frequent first.
        made_by: Vec<String>,
    },
    /// The motion never moves an object from one container to another.
    Move,
    /// The motion never puts new ingredients into an object.
    Fill,
    /// No unit of this motion takes what a unit of that motion made.
    Succession {
        /// The motion that made the object.
        before: String,
    },
    /// The unit takes no object of the tool nearly every unit of its
    /// motion takes (a cut with no knife).
    NoTool {
        /// The tool's label, as the FOON writes it.
        tool: String,
        /// How many of the motion's units take it.
        taking: u32,
        /// How many units the motion has.
        of: u32,
    },
}

/// How many nearest known changes a fault names.
pub const NEAREST: usize = 3;

fn top(c: Option<&Counts>) -> Vec<String> {
    let mut v = c.map(by_count).unwrap_or_default();
    v.truncate(NEAREST);
    v
}

/// The words counted, the most frequent first (ties by the word).
fn by_count<'a>(c: impl IntoIterator<Item = (&'a String, &'a u32)>) -> Vec<String> {
    let mut v: Vec<(&String, &u32)> = c.into_iter().collect();
    v.sort_by(|a, b| b.1.cmp(a.1).then(a.0.cmp(b.0)));
    v.into_iter().map(|(s, _)| s.clone()).collect()
}

impl TransitionModel {
    /// Learns the model from every unit of `f`.
    pub fn learn(f: &Foon) -> TransitionModel {
        let mut m = TransitionModel::default();
        // Each object's words once, not at each of its uses.
        let words: Vec<Words> = f.objects().iter().map(|o| Words::of(f, o)).collect();
        for w in &words {
            for s in &w.states {
                if !m.states.contains(s) {
                    m.states.insert(s.clone());
                }
            }
            if !w.container.is_empty() && !m.containers.contains(&w.container) {
                m.containers.insert(w.container.clone());
            }
        }
        for o in f.objects() {
            for (k, w) in Words::written(f, o) {
                m.spelled.entry(k).or_insert(w);
            }
        }
        for u in f.unit_ids() {
            m.learn_unit(f, u, &words);
        }
        m.learn_tools(f, &words);
        m
    }

    /// The tool each motion needs: a label nearly all of the motion's units
    /// take that is a tool, not food or a vessel (no object is in it or
    /// holds anything of it, and none of its label holds anything).
    fn learn_tools(&mut self, f: &Foon, words: &[Words]) {
        let mut not_tool: FxHashSet<&str> = FxHashSet::default();
        for w in words {
            not_tool.extend(w.ingredients.iter().map(String::as_str));
            if !w.ingredients.is_empty() {
                not_tool.insert(&w.label);
            }
        }
        let mut units: FxHashMap<&str, u32> = FxHashMap::default();
        let mut taking: FxHashMap<(&str, &str), u32> = FxHashMap::default();
        for u in f.unit_ids() {
            let motion = f.motion_name(u);
            *units.entry(motion).or_default() += 1;
            let mut labels: Vec<&str> = f
                .inputs(u)
                .iter()
                .map(|&o| words[o.index()].label.as_str())
                .collect();
            labels.sort_unstable();
            labels.dedup();
            for l in labels {
                *taking.entry((motion, l)).or_default() += 1;
            }
        }
        let mut places: FxHashMap<(&str, &str), u32> = FxHashMap::default();
        for u in f.unit_ids() {
            for &o in f.inputs(u) {
                let c = words[o.index()].container.as_str();
                if !c.is_empty() {
                    *places.entry((f.motion_name(u), c)).or_default() += 1;
                }
            }
        }
        let mut most: FxHashMap<&str, (&str, u32)> = FxHashMap::default();
        for (&(motion, c), &n) in &places {
            let b = most.entry(motion).or_insert((c, n));
            if n > b.1 || (n == b.1 && c < b.0) {
                *b = (c, n);
            }
        }
        // Written as the FOON first writes it (`cutting board`).
        let mut written: FxHashMap<String, String> = FxHashMap::default();
        for o in f.objects() {
            if let Some(c) = o.container() {
                let w = f.names.resolve(c);
                written
                    .entry(phrase_key(w).to_string())
                    .or_insert_with(|| w.to_string());
            }
        }
        for (motion, (c, _)) in most {
            let w = written.get(c).cloned().unwrap_or_else(|| c.to_string());
            self.works_in.insert(motion.to_string(), w);
        }
        let mut best: FxHashMap<&str, (&str, u32)> = FxHashMap::default();
        for (&(motion, label), &n) in &taking {
            let all = units[motion];
            if all < TOOL_UNITS
                || f64::from(n) < TOOL_SHARE * f64::from(all)
                || not_tool.contains(label)
                || self.containers.contains(label)
            {
                continue;
            }
            let b = best.entry(motion).or_insert((label, n));
            if n > b.1 || (n == b.1 && label < b.0) {
                *b = (label, n);
            }
        }
        for (motion, (label, n)) in best {
            self.tools
                .insert(motion.to_string(), (label.to_string(), n, units[motion]));
        }
    }

    /// The container the FOON's units of `motion` most often take their
    /// inputs in (keyed).
    pub fn works_in(&self, motion: &str) -> Option<&str> {
        self.works_in.get(motion).map(String::as_str)
    }

    /// The tool `motion` needs (its label as the FOON writes it), how many
    /// of its units take it, and how many it has.
    pub fn tool(&self, motion: &str) -> Option<(&str, u32, u32)> {
        self.tools
            .get(motion)
            .map(|(t, n, all)| (t.as_str(), *n, *all))
    }

    /// The states `motion` gives an object of `label` as [`Self::judge`]
    /// reads them (the label's own when the FOON takes the label through the
    /// motion, else any object's), most frequent first, keyed; and whether
    /// they are the label's own.
    pub fn gives(&self, motion: &str, label: &str) -> (Vec<String>, bool) {
        let own = self.added.get(motion).and_then(|m| m.get(label));
        let pool = own.or_else(|| self.added_any.get(motion));
        (pool.map(by_count).unwrap_or_default(), own.is_some())
    }

    /// The states `motion` gives any object in the FOON, most frequent
    /// first, keyed.
    pub fn gives_anything(&self, motion: &str) -> Vec<String> {
        self.added_any.get(motion).map(by_count).unwrap_or_default()
    }

    /// Whether the lab's state list takes an object from state `from` to
    /// state `to` (keys) in one step.
    pub fn lab_takes(&self, from: &str, to: &str) -> bool {
        crate::check::lab_lists::LabSteps::has(&self.lab.states, from, to)
    }

    /// Whether the FOON's units of `motion` take `state` (keyed) from
    /// some object and never give it to any (a cut and `whole`).
    pub fn undoes(&self, motion: &str, state: &str) -> bool {
        self.removed
            .get(motion)
            .is_some_and(|m| m.contains_key(state))
            && !self
                .added_any
                .get(motion)
                .is_some_and(|m| m.contains_key(state))
    }

    /// A state's key as the FOON writes the state (the key itself when the
    /// FOON does not write it).
    pub fn spelled<'a>(&'a self, key: &'a str) -> &'a str {
        self.spelled.get(key).map_or(key, String::as_str)
    }

    fn learn_unit(&mut self, f: &Foon, u: UnitId, words: &[Words]) {
        let motion = f.motion_name(u).to_string();
        self.motions.insert(motion.clone());
        let ins: Vec<&Words> = f.inputs(u).iter().map(|&o| &words[o.index()]).collect();
        let outs: Vec<&Words> = f.outputs(u).iter().map(|&o| &words[o.index()]).collect();
        let had: FxHashSet<&str> = ins
            .iter()
            .flat_map(|i| i.ingredients.iter().chain(std::iter::once(&i.label)))
            .map(String::as_str)
            .collect();
        let new = outs
            .iter()
            .any(|o| o.ingredients.iter().any(|g| !had.contains(g.as_str())));
        let p = entry(&mut self.products, &motion);
        p.1 += 1;
        p.0 += u32::from(new);
        for o in &outs {
            let found = same_label_input(
                (&o.label, &o.states),
                ins.iter()
                    .map(|&i| (i, i.label.as_str(), i.states.as_slice())),
            );
            if let Some(i) = found {
                let c = Change::between(
                    &o.label,
                    (&i.states, &i.ingredients, &i.container),
                    (&o.states, &o.ingredients, &o.container),
                );
                self.record(&motion, &c);
            }
            // What goes into this object from elsewhere moves there.
            for x in ins.iter().filter(|x| o.ingredients.contains(&x.label)) {
                if x.container != o.label {
                    add_pair(&mut self.move_pairs, &x.container, &o.label);
                }
            }
        }
        let mut before: FxHashSet<&str> = FxHashSet::default();
        for &i in f.inputs(u) {
            for &p in f.producers(i) {
                before.insert(f.motion_name(p));
            }
        }
        for b in before {
            add_pair(&mut self.successions, b, &motion);
        }
    }

    fn record(&mut self, motion: &str, c: &Change) {
        let added = entry(entry(&mut self.added, motion), &c.label);
        for s in &c.taken {
            *entry(added, s) += 1;
            *entry(entry(&mut self.added_any, motion), s) += 1;
            *entry(entry(&mut self.makers, s), motion) += 1;
            if c.left.is_empty() {
                add_pair(&mut self.state_pairs, "", s);
            }
            for l in &c.left {
                add_pair(&mut self.state_pairs, l, s);
            }
        }
        for l in &c.left {
            *entry(entry(&mut self.removed, motion), l) += 1;
        }
        if let Some((from, to)) = &c.moved {
            *entry(&mut self.moves, motion) += 1;
            add_pair(&mut self.move_pairs, from, to);
        }
        if !c.gained.is_empty() {
            *entry(&mut self.fills, motion) += 1;
        }
    }

    /// Takes the steps of the lab's three lists as known beside the FOON's
    /// (a state change, a container move or a motion succession they list
    /// is plausible). What the FOON alone covers ([`Self::coverage`]) is
    /// unchanged.
    pub fn know_lab(&mut self, lists: &LabLists) {
        self.lab = crate::check::lab_lists::LabSteps::of(lists);
    }

    /// Whether the FOON's units of `motion` turn what a container holds into
    /// a new ingredient often enough to read a new ingredient in a tree's
    /// unit of it as the product, not as one from nowhere.
    pub fn makes_products(&self, motion: &str) -> bool {
        self.products
            .get(motion)
            .is_some_and(|&(new, all)| new >= 2 && f64::from(new) >= PRODUCT_SHARE * f64::from(all))
    }

    /// Whether the FOON's units of `motion` move objects from one container
    /// to another (a pour, a pick-and-place).
    pub fn moves_things(&self, motion: &str) -> bool {
        self.moves.contains_key(motion)
    }

    /// Whether most of the FOON's units of `motion` move an object from
    /// one container to another (a pour, a pick-and-place; not a peel that
    /// sometimes leaves the peel in a bowl).
    pub fn mostly_moves(&self, motion: &str) -> bool {
        let moved = self.moves.get(motion).copied().unwrap_or(0);
        let all = self.products.get(motion).map_or(0, |&(_, all)| all);
        2 * moved > all
    }

    /// Whether the FOON's units of `motion` put new ingredients into an
    /// object (a pour, an add).
    pub fn fills_things(&self, motion: &str) -> bool {
        self.fills.contains_key(motion)
    }

    /// The motions the lab's motion list names (none without it).
    pub fn lab_motions(&self) -> impl Iterator<Item = &str> {
        self.lab.motion_names.iter().map(String::as_str)
    }

    /// The motions the FOON uses.
    pub fn motions(&self) -> impl Iterator<Item = &str> {
        self.motions.iter().map(String::as_str)
    }

    /// The states some unit of the FOON gives an object (keys).
    pub fn states_made(&self) -> impl Iterator<Item = &str> {
        self.makers.keys().map(String::as_str)
    }

    /// Whether some object of the FOON is in this state (a key).
    pub fn writes_state(&self, key: &str) -> bool {
        self.states.contains(key)
    }

    /// Whether the FOON uses this motion (normalised name).
    pub fn knows_motion(&self, motion: &str) -> bool {
        self.motions.contains(motion)
    }

    /// What is implausible about `c` done by `motion`; nothing for a motion
    /// the FOON does not use (a fault of form already).
    pub fn judge(&self, motion: &str, c: &Change) -> Vec<Implausible> {
        let mut out = Vec::new();
        if !self.knows_motion(motion) {
            return out;
        }
        let own = self.added.get(motion).and_then(|m| m.get(&c.label));
        let label_seen = own.is_some();
        let pool = own.or_else(|| self.added_any.get(motion));
        use crate::check::lab_lists::LabSteps;
        for s in &c.taken {
            let lab_knows = c.left.iter().any(|l| LabSteps::has(&self.lab.states, l, s));
            if !pool.is_some_and(|p| p.contains_key(s)) && !lab_knows {
                out.push(Implausible::State {
                    state: s.clone(),
                    label_seen,
                    motion_gives: top(pool),
                    made_by: top(self.makers.get(s)),
                });
            }
        }
        let lab_moves = c
            .moved
            .as_ref()
            .is_some_and(|(a, b)| LabSteps::has(&self.lab.places, a, b));
        if c.moved.is_some() && !self.moves.contains_key(motion) && !lab_moves {
            out.push(Implausible::Move);
        }
        if !c.gained.is_empty() && !self.fills.contains_key(motion) {
            out.push(Implausible::Fill);
        }
        out
    }

    /// The motions under which the FOON gives an object of `label` the
    /// `state` as [`Self::judge`] reads it (the label's own changes when the
    /// motion takes the label, else any object's), most frequent first;
    /// words keyed.
    pub fn motions_giving(&self, label: &str, state: &str) -> Vec<String> {
        let Some(makers) = self.makers.get(state) else {
            return Vec::new();
        };
        by_count(makers.iter().filter(|(m, _)| {
            let own = self.added.get(m.as_str()).and_then(|x| x.get(label));
            own.or_else(|| self.added_any.get(m.as_str()))
                .is_some_and(|p| p.contains_key(state))
        }))
    }

    /// Whether a unit of motion `after` may take what one of `before` made.
    pub fn follows(&self, before: &str, after: &str) -> bool {
        has_pair(&self.successions, before, after)
            || crate::check::lab_lists::LabSteps::has(&self.lab.motions, before, after)
    }

    /// How much of the lab's three hand-built lists the model covers.
    pub fn coverage(&self, lists: &LabLists) -> Coverage {
        let state = |a: &str, b: &str| has_pair(&self.state_pairs, &phrase_key(a), &phrase_key(b));
        let place = |a: &str, b: &str| has_pair(&self.move_pairs, &phrase_key(a), &phrase_key(b));
        // The FOON's own successions: the lab's are not counted as covering
        // themselves.
        let motion = |a: &str, b: &str| has_pair(&self.successions, a, b);
        Coverage {
            motion: covered(&lists.motion, &motion, |m| self.motions.contains(m)),
            state: covered(&lists.state, &state, |s| {
                self.states.contains(&phrase_key(s))
            }),
            location: covered(&lists.location, &place, |c| {
                self.containers.contains(&phrase_key(c))
            }),
        }
    }
}

/// The lab's three transition lists: each a list of sequences (of motions,
/// of physical states, of containers) one object goes through.
#[derive(Clone, Debug, Default)]
pub struct LabLists {
    /// `motion_transitions.json`.
    pub motion: Vec<Vec<String>>,
    /// `physical_state_transitions.json`.
    pub state: Vec<Vec<String>>,
    /// `location_transitions.json`.
    pub location: Vec<Vec<String>>,
}

/// How much of one list the model covers.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ListCoverage {
    /// Sequences in the list.
    pub sequences: usize,
    /// Sequences every step of which the model knows.
    pub sequences_covered: usize,
    /// Steps (consecutive pairs; a sequence of one is one step, its item).
    pub steps: usize,
    /// Steps the model knows.
    pub steps_covered: usize,
}

/// The model's coverage of each of the lab's lists.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Coverage {
    /// Motion successions.
    pub motion: ListCoverage,
    /// Physical state changes.
    pub state: ListCoverage,
    /// Container moves.
    pub location: ListCoverage,
}

fn covered(
    seqs: &[Vec<String>],
    pair: &dyn Fn(&str, &str) -> bool,
    single: impl Fn(&str) -> bool,
) -> ListCoverage {
    let mut c = ListCoverage {
        sequences: seqs.len(),
        ..Default::default()
    };
    for s in seqs {
        let known: Vec<bool> = if s.len() == 1 {
            vec![single(&crate::util::intern::normalize(&s[0]))]
        } else {
            let norm: Vec<String> = s
                .iter()
                .map(|x| crate::util::intern::normalize(x).into_owned())
                .collect();
            norm.windows(2).map(|w| pair(&w[0], &w[1])).collect()
        };
        c.steps += known.len();
        c.steps_covered += known.iter().filter(|&&k| k).count();
        if known.iter().all(|&k| k) {
            c.sequences_covered += 1;
        }
    }
    c
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::format::read_foon_str;

    const FOON: &str = "//\nO\tonion\nS\twhole\nS\tin\t[board]\nO\tknife\nM\tchop\nO\tonion\nS\tchopped\nS\tin\t[board]\n//\nO\tonion\nS\tchopped\nS\tin\t[board]\nO\tbowl\nM\tpour\nO\tbowl\nS\tcontains\t{onion}\n//\nO\ttomato\nS\twhole\nM\tchop\nO\ttomato\nS\tdiced\n//\n";

    fn model() -> TransitionModel {
        TransitionModel::learn(&read_foon_str(FOON, "f.txt").unwrap())
    }

    fn change(label: &str, from: &[&str], to: &[&str]) -> Change {
        let v = |x: &[&str]| x.iter().map(|s| s.to_string()).collect::<Vec<_>>();
        Change::between(label, (&v(from), &[], ""), (&v(to), &[], ""))
    }

    /// Three cuts, each with a knife, one on a board; two pours into a
    /// bowl that then holds what was poured.
    const TOOLS: &str = "//\nO\tcarrot\nS\twhole\nS\tin\t[cutting board]\nO\tknife\nO\tcutting board\nM\tcut\nO\tcarrot\nS\tsliced\nS\tin\t[cutting board]\n//\nO\tleek\nS\twhole\nO\tknife\nM\tcut\nO\tleek\nS\tsliced\n//\nO\tavocado\nS\twhole\nO\tknife\nM\tcut\nO\tavocado\nS\tslit\n//\nO\tmilk\nS\tin\t[cup]\nO\tbowl\nM\tpour\nO\tbowl\nS\tcontains\t{milk}\nO\tmilk\nS\tin\t[bowl]\n//\nO\twater\nS\tin\t[cup]\nO\tbowl\nM\tpour\nO\tbowl\nS\tcontains\t{water}\nO\twater\nS\tin\t[bowl]\n//\nO\tbowl\nO\tspoon\nM\tpour\nO\tbowl\n//\n";

    #[test]
    fn the_tool_a_motion_needs_is_one_nearly_all_its_units_take() {
        let m = TransitionModel::learn(&read_foon_str(TOOLS, "t.txt").unwrap());
        // Every cut takes a knife; the board is where one of them works.
        assert_eq!(m.tool("cut"), Some(("knife", 3, 3)));
        // Every pour takes a bowl, but the bowl holds what is poured: a
        // vessel, not a tool.
        assert_eq!(m.tool("pour"), None);
        // A cut takes `whole` away and never gives it.
        assert!(m.undoes("cut", "whole"));
        assert!(!m.undoes("cut", "sliced"));
        // Two of the three pours move something into the bowl.
        assert!(m.mostly_moves("pour"));
        assert!(!m.mostly_moves("cut"));
        assert_eq!(m.works_in("cut"), Some("cutting board"));
    }

    #[test]
    fn a_label_seen_with_the_motion_counts_only_its_own_changes() {
        let m = model();
        assert!(
            m.judge("chop", &change("onion", &["whole"], &["chopped"]))
                .is_empty()
        );
        let bad = m.judge("chop", &change("onion", &["whole"], &["diced"]));
        let [
            Implausible::State {
                label_seen,
                made_by,
                motion_gives,
                ..
            },
        ] = &bad[..]
        else {
            panic!("{bad:?}")
        };
        assert!(label_seen);
        assert_eq!(made_by, &["chop"]);
        assert_eq!(motion_gives, &["chopped"]);
    }

    #[test]
    fn an_unseen_label_takes_what_the_motion_does_to_anything() {
        let m = model();
        assert!(
            m.judge("chop", &change("carrot", &["whole"], &["diced"]))
                .is_empty()
        );
        assert_eq!(
            m.judge("chop", &change("carrot", &[], &["peeled"])).len(),
            1
        );
        assert!(
            m.judge("zap", &change("carrot", &[], &["peeled"]))
                .is_empty()
        );
    }

    #[test]
    fn successions_and_coverage_are_learned() {
        let m = model();
        assert!(m.follows("chop", "pour"));
        assert!(!m.follows("pour", "chop"));
        let s = |v: &[&str]| v.iter().map(|x| x.to_string()).collect::<Vec<_>>();
        let lists = LabLists {
            motion: vec![s(&["chop", "pour"]), s(&["pour", "chop"])],
            state: vec![s(&["whole", "chopped"]), s(&["chopped"])],
            location: vec![s(&["board", "bowl"])],
        };
        let c = m.coverage(&lists);
        assert_eq!((c.motion.steps, c.motion.steps_covered), (2, 1));
        assert_eq!(c.state.sequences_covered, 2);
        assert_eq!(c.location.steps_covered, 1);
    }

    #[test]
    fn the_lab_lists_are_known_beside_the_foon() {
        let mut m = model();
        let s = |v: &[&str]| v.iter().map(|x| x.to_string()).collect::<Vec<_>>();
        let bad = change("onion", &["whole"], &["diced"]);
        assert_eq!(m.judge("chop", &bad).len(), 1);
        assert!(!m.follows("pour", "chop"));
        let lists = LabLists {
            motion: vec![s(&["pour", "chop"])],
            state: vec![s(&["whole", "sliced", "diced"]), s(&["whole", "Diced"])],
            location: vec![],
        };
        let before = m.coverage(&lists);
        m.know_lab(&lists);
        assert!(m.judge("chop", &bad).is_empty());
        assert!(m.follows("pour", "chop"));
        // Only listed steps: `sliced` from `whole` is, `peeled` is not.
        assert_eq!(
            m.judge("chop", &change("onion", &["whole"], &["peeled"]))
                .len(),
            1
        );
        assert_eq!(m.coverage(&lists), before);
    }
}

//! The recipe model: a synthetic FOON is written one recipe at a time, as
//! the real one was merged from annotated recipes. A recipe prepares a few
//! ingredients with tools, adds them to a vessel (sometimes leaving the
//! ingredient "in" the vessel beside it, the pattern of the utensil rule),
//! mixes, moves the content to a pot, cooks it on an appliance that it hands
//! back unchanged (a unit that needs its own output), moves things about
//! (sometimes back again: a cycle) and serves a dish. Ingredients, their
//! preparations and earlier dishes are shared between recipes, so products
//! are made by several units and recipes build on each other.

use super::rng::Rng;
use super::vocab::{Role, Vocabulary};
use crate::model::graph::{FoonBuilder, Origin, Slot};
use crate::model::object::ObjectDraft;
use crate::util::intern::Sym;

/// The probabilities of the recipe model, set so that a FOON of the real
/// one's size measures like it (docs/generate.md has both sets of figures).
struct Odds {
    /// A second ingredient goes in with the first (add, mix, cook).
    extra: f64,
    /// An add uses a tool (a spoon), handed back.
    tool: f64,
    /// The first ingredient into a vessel stays "in" it beside it.
    held: f64,
    /// A preparation happens on a board, which then holds the result.
    board: f64,
    /// A transfer hands back the emptied vessel.
    emptied: f64,
    /// A cook step uses an appliance that it hands back as it was.
    appliance: f64,
    /// A move is undone straight away.
    move_back: f64,
    /// A preparation hands its tool back.
    tool_back: f64,
    /// An ingredient is measured into a small vessel before it is added.
    measure: f64,
    /// A recipe ingredient is an earlier recipe's dish.
    sub_recipe: f64,
}

const ODDS: Odds = Odds {
    extra: 0.6,
    tool: 0.3,
    held: 0.85,
    board: 0.8,
    emptied: 0.6,
    appliance: 0.35,
    move_back: 0.25,
    sub_recipe: 0.08,
    measure: 0.8,
    tool_back: 0.4,
};

pub struct Writer {
    p: &'static Odds,
    pub rng: Rng,
    pub vocab: Vocabulary,
    pub builder: FoonBuilder,
    /// Finished dishes, in order: the goals and the sub-recipes of later
    /// recipes.
    pub dishes: Vec<ObjectDraft>,
    target: usize,
    made: usize,
    /// Consecutive units that turned out to repeat an earlier unit.
    repeats: usize,
}

fn draft(label: Sym, states: &[Sym], ingredients: &[Sym], container: Option<Sym>) -> ObjectDraft {
    let mut d = ObjectDraft::new(label);
    for &s in states {
        d.add_state(s);
    }
    for &i in ingredients {
        d.add_ingredient(i);
    }
    d.container = container;
    d
}

/// An ingredient of the recipe: which one (`None` for an earlier dish), its
/// current form, and whether it is in the main vessel yet.
#[derive(Clone)]
struct Form {
    ingredient: Option<usize>,
    label: Sym,
    now: ObjectDraft,
    added: bool,
}

/// A vessel in use: what it holds and the states its content is in.
#[derive(Clone)]
struct Vessel {
    label: Sym,
    content: Vec<Sym>,
    states: Vec<Sym>,
    /// The appliance it stands on, once it has been cooked on one.
    place: Option<Sym>,
}

impl Vessel {
    fn new(label: Sym) -> Vessel {
        Vessel {
            label,
            content: Vec::new(),
            states: Vec::new(),
            place: None,
        }
    }

    fn object(&self, empty: Sym) -> ObjectDraft {
        if self.content.is_empty() {
            draft(self.label, &[empty], &[], None)
        } else {
            draft(self.label, &self.states, &self.content, self.place)
        }
    }
}

impl Writer {
    pub fn new(rng: Rng, vocab: Vocabulary, builder: FoonBuilder, target: usize) -> Writer {
        Writer {
            p: &ODDS,
            rng,
            vocab,
            builder,
            dishes: Vec::new(),
            target,
            made: 0,
            repeats: 0,
        }
    }

    pub fn done(&self) -> bool {
        self.made >= self.target
    }

    /// Units made so far.
    pub fn made(&self) -> usize {
        self.made
    }

    /// Adds a unit unless the target is reached; a repeat of an earlier unit
    /// is dropped by the builder and does not count.
    fn unit(&mut self, role: Role, inputs: Vec<ObjectDraft>, outputs: Vec<ObjectDraft>) {
        if self.done() {
            return;
        }
        let motion = self.vocab.motion(role, &mut self.rng);
        let slots = |v: Vec<ObjectDraft>| -> Vec<Slot> {
            v.into_iter()
                .map(|object| Slot { object, note: None })
                .collect()
        };
        let (_, new) = self.builder.add_unit(
            motion,
            None,
            Origin::default(),
            &slots(inputs),
            &slots(outputs),
        );
        if new {
            self.made += 1;
            self.repeats = 0;
        } else {
            self.repeats += 1;
            // A small vocabulary can run out of new combinations: widen it
            // so that generation always ends.
            if self.repeats > 1000 {
                self.vocab.grow(&mut self.rng, &mut self.builder.names);
                self.repeats = 0;
            }
        }
    }

    fn recipe_length(&mut self) -> usize {
        // 4 to 63 units, mean near 21, as the FOON-111 recipes.
        let mut k = 4 + self.rng.below(18) + self.rng.below(18);
        if self.rng.chance(0.1) {
            k += self.rng.below(25);
        }
        k
    }

    /// Writes one recipe and its dish.
    pub fn recipe(&mut self) {
        let k = self.recipe_length();
        let n_ing = 3 + self.rng.below(9);
        let pool = self.vocab.ingredients.len();
        let mut forms: Vec<Form> = Vec::new();
        for _ in 0..n_ing {
            if !self.dishes.is_empty() && self.rng.chance(self.p.sub_recipe) {
                let d = self.dishes[self.rng.below(self.dishes.len())].clone();
                forms.push(Form {
                    ingredient: None,
                    label: d.label.expect("labelled"),
                    now: d,
                    added: false,
                });
                continue;
            }
            let i = self.rng.skewed(pool);
            let ing = &self.vocab.ingredients[i];
            let (states, container) = &ing.raw[self.rng.below(ing.raw.len())];
            forms.push(Form {
                ingredient: Some(i),
                label: ing.label,
                now: draft(ing.label, states, &[], *container),
                added: false,
            });
        }
        let vessels = &self.vocab.vessels;
        let mut main = Vessel::new(vessels[self.rng.skewed(vessels.len())]);
        let mut pot = Vessel::new(vessels[self.rng.skewed(vessels.len())]);
        let mut held: Option<ObjectDraft> = None;
        let empty = self.vocab.empty;
        for _ in 0..k.saturating_sub(1) {
            let fresh = forms.iter().any(|f| !f.added);
            let weights = [
                4,
                if fresh { 10 } else { 0 },
                if held.is_some() || main.content.len() >= 3 {
                    6
                } else {
                    0
                },
                if main.content.len() >= 2 { 4 } else { 0 },
                if pot.content.is_empty() { 0 } else { 3 },
                2,
            ];
            match self.rng.weighted(&weights) {
                0 => self.prepare(&mut forms),
                1 => held = self.add(&mut forms, &mut main),
                2 => {
                    let mut ins = vec![main.object(empty)];
                    let moved = held.take();
                    ins.extend(moved.clone());
                    ins.push(pot.object(empty));
                    let tool = self.rng.chance(self.p.tool).then(|| self.tool());
                    ins.extend(tool.clone());
                    for &c in &main.content {
                        if !pot.content.contains(&c) {
                            pot.content.push(c);
                        }
                    }
                    pot.states.clear();
                    main = Vessel::new(main.label);
                    let mut outs = vec![pot.object(empty)];
                    if let Some(mut x) = moved {
                        x.container = Some(pot.label);
                        outs.push(x);
                    }
                    if self.rng.chance(self.p.emptied) {
                        outs.push(main.object(empty));
                    }
                    outs.extend(tool);
                    self.unit(Role::Transfer, ins, outs);
                }
                3 => {
                    let tool = self.tool();
                    let mut ins = vec![main.object(empty), tool.clone()];
                    ins.extend(self.extra(&mut forms, &mut main));
                    ins.extend(self.extra(&mut forms, &mut main));
                    main.states = vec![self.new_state(&main.states)];
                    let out = vec![main.object(empty), tool];
                    self.unit(Role::Mix, ins, out);
                }
                4 => {
                    let mut ins = vec![pot.object(empty)];
                    let appliance = self.rng.chance(self.p.appliance).then(|| {
                        let a = self.rng.below(self.vocab.appliances.len());
                        let (label, on) = self.vocab.appliances[a];
                        pot.place = Some(label);
                        draft(label, &[on], &[], None)
                    });
                    ins.extend(appliance.clone());
                    ins.extend(self.extra(&mut forms, &mut pot));
                    ins.extend(self.extra(&mut forms, &mut pot));
                    let tool = self.rng.chance(self.p.tool).then(|| self.tool());
                    ins.extend(tool.clone());
                    pot.states = vec![self.new_state(&pot.states)];
                    let mut out = vec![pot.object(empty)];
                    out.extend(appliance);
                    out.extend(tool);
                    self.unit(Role::Cook, ins, out);
                }
                _ => self.shift(&mut forms),
            }
        }
        self.serve(if pot.content.is_empty() { main } else { pot });
    }

    fn state(&mut self) -> Sym {
        let s = &self.vocab.states;
        s[self.rng.skewed(s.len())]
    }

    /// A state other than the only one in `now`, so that the unit changes
    /// its object.
    fn new_state(&mut self, now: &[Sym]) -> Sym {
        loop {
            let s = self.state();
            if now != [s] {
                return s;
            }
        }
    }

    fn tool(&mut self) -> ObjectDraft {
        let t = &self.vocab.tools;
        ObjectDraft::new(t[self.rng.skewed(t.len())])
    }

    /// Chop, peel, ...: one ingredient with a tool, maybe on a board.
    fn prepare(&mut self, forms: &mut [Form]) {
        let i = self.rng.below(forms.len());
        let (label, before) = (forms[i].label, forms[i].now.clone());
        let mut state = match forms[i].ingredient {
            Some(g) => self.vocab.ingredients[g].preparations[self.rng.below(2)].1,
            None => self.state(),
        };
        if before.states == [state] {
            state = self.new_state(&before.states);
        }
        let tool = self.tool();
        let board = self.rng.chance(self.p.board).then(|| {
            let v = &self.vocab.vessels;
            v[self.rng.below(v.len().min(3))]
        });
        let after = draft(
            label,
            &[state],
            &before.ingredients,
            board.or(before.container),
        );
        let mut ins = vec![before, tool.clone()];
        if let Some(b) = board {
            ins.push(ObjectDraft::new(b));
        }
        forms[i].now = after.clone();
        let mut outs = vec![after];
        outs.extend(self.rng.chance(self.p.tool_back).then_some(tool));
        self.unit(Role::Prepare, ins, outs);
    }

    /// Pour, sprinkle, ...: an ingredient into the main vessel. Returns the
    /// ingredient left "in" the vessel beside it, when the unit says so.
    fn add(&mut self, forms: &mut [Form], main: &mut Vessel) -> Option<ObjectDraft> {
        let fresh: Vec<usize> = (0..forms.len()).filter(|&i| !forms[i].added).collect();
        let i = fresh[self.rng.below(fresh.len())];
        forms[i].added = true;
        let (label, mut ing) = (forms[i].label, forms[i].now.clone());
        let empty = self.vocab.empty;
        let mut ins = vec![main.object(empty)];
        let mut role = Role::Add;
        if self.rng.chance(self.p.measure) {
            // Measured out first into a small vessel, then poured from it.
            let v = &self.vocab.vessels;
            let mut small = Vessel::new(v[self.rng.skewed(v.len())]);
            if small.label != main.label {
                let before = small.object(empty);
                small.content.push(label);
                let inside = draft(label, &ing.states, &[], Some(small.label));
                self.unit(
                    Role::Add,
                    vec![before, ing],
                    vec![small.object(empty), inside.clone()],
                );
                ins.push(small.object(empty));
                ing = inside;
                role = Role::Transfer;
            }
        }
        if !main.content.contains(&label) {
            main.content.push(label);
        }
        main.states.clear();
        ins.push(ing.clone());
        ins.extend(self.extra(forms, main));
        let tool = self.rng.chance(self.p.tool).then(|| self.tool());
        ins.extend(tool.clone());
        let mut outs = vec![main.object(empty)];
        let held = self
            .rng
            .chance(self.p.held)
            .then(|| draft(label, &ing.states, &[], Some(main.label)));
        if let Some(h) = &held {
            forms[i].now = h.clone();
        }
        outs.extend(held.clone());
        outs.extend(tool);
        self.unit(role, ins, outs);
        held
    }

    /// One more ingredient into `into` as part of a unit: its current form
    /// as an input, its label in the vessel's content.
    fn extra(&mut self, forms: &mut [Form], into: &mut Vessel) -> Option<ObjectDraft> {
        if !self.rng.chance(self.p.extra) {
            return None;
        }
        let fresh: Vec<usize> = (0..forms.len()).filter(|&i| !forms[i].added).collect();
        let &i = fresh.get(self.rng.below(fresh.len().max(1)))?;
        forms[i].added = true;
        if !into.content.contains(&forms[i].label) {
            into.content.push(forms[i].label);
        }
        into.states.clear();
        Some(forms[i].now.clone())
    }

    /// Pick-and-place: an ingredient from where it is to another vessel;
    /// sometimes put straight back (a cycle of two units).
    fn shift(&mut self, forms: &mut [Form]) {
        let i = self.rng.below(forms.len());
        let before = forms[i].now.clone();
        let v = &self.vocab.vessels;
        let mut after = before.clone();
        after.container = Some(v[self.rng.below(v.len())]);
        if after.container == before.container {
            return;
        }
        forms[i].now = after.clone();
        let dest = after.container.expect("just set");
        let holding = draft(dest, &[], &[forms[i].label], None);
        let mut ins = vec![before.clone(), draft(dest, &[self.vocab.empty], &[], None)];
        let tool = self.rng.chance(self.p.tool).then(|| self.tool());
        ins.extend(tool.clone());
        let mut outs = vec![after.clone(), holding];
        outs.extend(tool);
        self.unit(Role::Move, ins, outs);
        if self.rng.chance(self.p.move_back) {
            self.unit(Role::Move, vec![after], vec![before]);
        }
    }

    /// The dish: the last vessel's content on a plate.
    fn serve(&mut self, last: Vessel) {
        let empty = self.vocab.empty;
        let v = &self.vocab.vessels;
        let plate = v[self.rng.below(v.len())];
        let label = self.vocab.fresh_label(&mut self.builder.names, "dish");
        let n_states = 1 + self.rng.below(2);
        let states: Vec<Sym> = (0..n_states).map(|_| self.state()).collect();
        let ings = if self.rng.chance(0.5) {
            last.content.clone()
        } else {
            Vec::new()
        };
        let dish = draft(label, &states, &ings, Some(plate));
        let mut ins = vec![last.object(empty), ObjectDraft::new(plate)];
        ins.extend(self.rng.chance(self.p.tool).then(|| self.tool()));
        let before = self.made;
        self.unit(Role::Serve, ins, vec![dish.clone()]);
        if self.made > before {
            self.dishes.push(dish);
        }
    }
}

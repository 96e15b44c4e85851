//! The words of a synthetic FOON: made-up labels, states and motions, each
//! unique by construction (a number written in syllables), grouped by the
//! part they play in a recipe.

use super::rng::Rng;
use crate::util::intern::{Interner, Sym};

const SYLLABLES: [&str; 20] = [
    "ba", "ce", "di", "fo", "gu", "ka", "le", "mi", "no", "pu", "ra", "se", "ti", "vo", "wu", "xa",
    "ye", "zi", "lo", "ma",
];

/// Hands out distinct words: `n` in base 20, one syllable a digit, at least
/// two syllables, and a suffix naming the kind of word so that a label never
/// equals a state.
#[derive(Default)]
pub struct Namer {
    next: usize,
}

impl Namer {
    pub fn word(&mut self, kind: &str) -> String {
        let mut n = self.next;
        self.next += 1;
        let mut s = String::new();
        for _ in 0..2 {
            s.push_str(SYLLABLES[n % 20]);
            n /= 20;
        }
        while n > 0 {
            s.push_str(SYLLABLES[n % 20]);
            n /= 20;
        }
        if !kind.is_empty() {
            s.push(' ');
            s.push_str(kind);
        }
        s
    }
}

/// What a motion does in a recipe.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Role {
    /// Changes one ingredient with a tool (chop, peel).
    Prepare,
    /// Puts an ingredient into a vessel (pour, sprinkle).
    Add,
    /// Moves a vessel's content into another vessel.
    Transfer,
    /// Works a vessel's content with a tool (mix, whisk).
    Mix,
    /// Heats a vessel on an appliance that stays as it is (cook, fry).
    Cook,
    /// Moves an object from one place to another (pick-and-place).
    Move,
    /// Makes the finished dish.
    Serve,
}

pub const ROLES: [Role; 7] = [
    Role::Prepare,
    Role::Add,
    Role::Transfer,
    Role::Mix,
    Role::Cook,
    Role::Move,
    Role::Serve,
];

/// An ingredient: its label and the states it has in the kitchen.
pub struct Ingredient {
    pub label: Sym,
    /// The forms it has in the kitchen: states, and the vessel holding it
    /// (`flour in [cup]`), if any.
    pub raw: Vec<(Vec<Sym>, Option<Sym>)>,
    /// The two preparations a recipe applies to it, so that recipes share
    /// their intermediate products: (motion, resulting state).
    pub preparations: [(Sym, Sym); 2],
    /// Missing from the kitchen: goals that need it cannot be made.
    pub missing: bool,
}

pub struct Vocabulary {
    pub ingredients: Vec<Ingredient>,
    /// Vessels (bowls, pans, plates): containers and utensils.
    pub vessels: Vec<Sym>,
    /// Tools handed back unchanged (knife, spoon): bare objects.
    pub tools: Vec<Sym>,
    /// Appliances and the state they are used in (`stove` `on`).
    pub appliances: Vec<(Sym, Sym)>,
    /// Appliances whose working state is in the kitchen; the others need
    /// their own output (the unit that uses them also hands them back).
    pub appliance_in_kitchen: Vec<bool>,
    pub empty: Sym,
    pub states: Vec<Sym>,
    /// Motions by role, with their success rates.
    pub motions: Vec<(Role, Sym, f64)>,
    by_role: Vec<Vec<Sym>>,
    namer: Namer,
}

impl Vocabulary {
    /// A vocabulary for a FOON of `units` units: the real FOON has about 500
    /// labels and 130 motions for 2.4k units; the pools grow with the square
    /// root of the size, as a cookbook's vocabulary grows slower than it.
    pub fn new(units: usize, rng: &mut Rng, names: &mut Interner) -> Vocabulary {
        let s = (units.max(100) as f64 / 2376.0).sqrt();
        let n = |base: f64| (base * s).ceil().max(4.0) as usize;
        let mut namer = Namer::default();
        let mut intern = |namer: &mut Namer, kind: &str| names.intern(&namer.word(kind));
        let states: Vec<Sym> = (0..n(120.0)).map(|_| intern(&mut namer, "")).collect();
        let mut motions = Vec::new();
        let per_role = [40.0, 12.0, 6.0, 20.0, 24.0, 3.0, 10.0];
        for (&role, &base) in ROLES.iter().zip(&per_role) {
            for _ in 0..(base * s.sqrt()).ceil() as usize {
                let rate = (10 + rng.below(91)) as f64 / 100.0;
                motions.push((role, intern(&mut namer, "ing"), rate));
            }
        }
        let vessels: Vec<Sym> = (0..n(30.0)).map(|_| intern(&mut namer, "bowl")).collect();
        let tools: Vec<Sym> = (0..n(25.0)).map(|_| intern(&mut namer, "tool")).collect();
        let appliances: Vec<(Sym, Sym)> = (0..n(8.0))
            .map(|_| (intern(&mut namer, "stove"), states[rng.below(states.len())]))
            .collect();
        let appliance_in_kitchen = appliances.iter().map(|_| rng.chance(0.75)).collect();
        let by_role = ROLES
            .iter()
            .map(|&r| motions.iter().filter(|m| m.0 == r).map(|m| m.1).collect())
            .collect();
        let empty = names.intern("empty");
        let mut v = Vocabulary {
            ingredients: Vec::new(),
            vessels,
            tools,
            appliances,
            appliance_in_kitchen,
            empty,
            states,
            motions,
            by_role,
            namer,
        };
        for _ in 0..n(450.0) {
            v.add_ingredient(rng, names);
        }
        v
    }

    fn add_ingredient(&mut self, rng: &mut Rng, names: &mut Interner) {
        let label = names.intern(&self.namer.word(""));
        let states = &self.states;
        let raw = (0..1 + rng.weighted(&[4, 3, 2]))
            .map(|_| {
                let n_states = rng.weighted(&[5, 4, 1]);
                let s = (0..n_states)
                    .map(|_| states[rng.below(states.len())])
                    .collect();
                let c = rng
                    .chance(0.7)
                    .then(|| self.vessels[rng.skewed(self.vessels.len())]);
                (s, c)
            })
            .collect();
        let prepare = &self.by_role[0];
        let mut prep = || {
            (
                prepare[rng.skewed(prepare.len())],
                states[rng.below(states.len())],
            )
        };
        let preparations = [prep(), prep()];
        self.ingredients.push(Ingredient {
            label,
            raw,
            preparations,
            missing: rng.chance(0.01),
        });
    }

    /// Adds a tenth more ingredients (at least ten), for when a small
    /// vocabulary runs out of new units.
    pub fn grow(&mut self, rng: &mut Rng, names: &mut Interner) {
        for _ in 0..(self.ingredients.len() / 10).max(10) {
            self.add_ingredient(rng, names);
        }
    }

    /// A motion of this role, the common ones more often.
    pub fn motion(&self, role: Role, rng: &mut Rng) -> Sym {
        let of_role = &self.by_role[ROLES.iter().position(|&r| r == role).expect("a role")];
        of_role[rng.skewed(of_role.len())]
    }

    /// A label never used before (a finished dish).
    pub fn fresh_label(&mut self, names: &mut Interner, kind: &str) -> Sym {
        names.intern(&self.namer.word(kind))
    }
}

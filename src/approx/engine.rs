//! The method, request by request: choose the dishes, adapt each one's
//! tree, check it, and rank what came out.

use crate::approx::adapt::{self, Checked, Rewrite, UnitSpec};
use crate::approx::binder;
use crate::approx::category;
use crate::approx::dishes::{self, Dish};
use crate::approx::fry_first;
use crate::approx::heated;
use crate::approx::joining;
use crate::approx::request::Request;
use crate::approx::soup_liquid;
use crate::approx::{CANDIDATES, THRESHOLD, TYPE_THRESHOLD};
use crate::approx::{
    asked_state, cold_egg, cooked_state, donor_states, fresh, mash, peel, soft_cheese, spread, tap,
    topping, wrapper,
};
use crate::approx::{body, preserved, spice_root};
use crate::model::lists::{SuccessRates, Utensils};
use crate::model::object::{ObjId, ObjectSpec};
use crate::model::problem::Problem;
use crate::search::reachability::Reachability;
use crate::search::{self, Algorithm, Mode, Retrieval};
use crate::similar::Similarity;
use crate::similar::phrase::Phrase;
use rustc_hash::{FxHashMap, FxHashSet};
use std::cell::RefCell;
use std::rc::Rc;

/// An object of the dish replaced by a requested ingredient.
#[derive(Clone, Debug, PartialEq)]
pub struct Substitution {
    /// The dish's object (`cucumber`).
    pub from: String,
    /// The requested ingredient that stands in for it (`zucchini`).
    pub to: String,
    /// Their similarity.
    pub score: f32,
    /// The WordNet category of `from` (`cheese`, `vegetable/squash`).
    pub from_category: String,
    /// The WordNet category of `to`.
    pub to_category: String,
}

/// A sub-tree of the FOON spliced in for a requested ingredient the dish
/// lacks.
#[derive(Clone, Debug, PartialEq)]
pub struct Splice {
    /// The requested ingredient.
    pub ingredient: String,
    /// The FOON object the sub-tree makes (before any substitution).
    pub object: ObjectSpec,
    /// Similarity of the object's label to the ingredient.
    pub score: f32,
    /// Units the sub-tree adds (0: the kitchen has it as it is).
    pub units: usize,
    /// The unit it joins the dish at, as `motion → output` (`mix → bowl`).
    pub joins: String,
    /// The dish's food of its role it joins beside (`flour`), or `end`
    /// when it joins at the unit that makes the dish for want of one.
    pub role: String,
    /// How it was prepared by analogy (`chop like parsley`), when the
    /// FOON's own units make it from another food.
    pub analogy: Option<String>,
    /// The FOON has no object for it that can be had: it is taken as the
    /// recipe gives it, at hand in its requested states.
    pub given: bool,
}

/// A requested (ingredient, state) pair and whether the tree reaches it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct StateReached {
    /// The ingredient.
    pub ingredient: String,
    /// The state asked for.
    pub state: String,
    /// Whether an object of the ingredient in the tree has it.
    pub reached: bool,
    /// Taken as noise of the recipe (see `docs/approximate.md`): not counted.
    pub noise: bool,
}

/// A requested ingredient the tree does not have, and why.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Uncovered {
    /// The ingredient.
    pub ingredient: String,
    /// Why not.
    pub why: String,
}

/// One candidate dish, adapted to the request and checked.
#[derive(Clone, Debug)]
pub struct Approximation {
    /// The FOON dish it started from.
    pub dish: ObjectSpec,
    /// The dish's optimal tree's size before adaptation.
    pub dish_units: usize,
    /// The adapted goal.
    pub goal: ObjectSpec,
    /// The adapted tree as a problem of its own, its tree and its verdict.
    pub checked: Checked,
    /// Objects replaced.
    pub substitutions: Vec<Substitution>,
    /// Sub-trees added.
    pub splices: Vec<Splice>,
    /// The dish's ingredients the request does not ask for, left out.
    pub dropped: Vec<String>,
    /// The dish's ingredients the request does not ask for, kept because a
    /// unit cannot run without them.
    pub kept: Vec<String>,
    /// Requested ingredients not in the tree, with the reason.
    pub uncovered: Vec<Uncovered>,
    /// Share of the requested ingredients (merged by label) in the tree.
    pub coverage: f64,
    /// Share of the requested (ingredient, state) pairs the tree brings the
    /// ingredient to.
    pub state_coverage: f64,
    /// How well the dish matched before adaptation: requested ingredients
    /// it has a counterpart for.
    pub matched: usize,
    /// Similarity of the dish to the requested type (1 without a type).
    pub type_score: f32,
    /// The matches' similarities, added up.
    pub match_score: f32,
    /// Each requested state, reached or not.
    pub states: Vec<StateReached>,
    /// Units whose outputs reach nothing (the goal not among what they lead to).
    pub dangling: Vec<String>,
    /// Requested ingredients in some unit that never reach the dish.
    pub unreached: Vec<String>,
    /// Requested items the units use that the dish does not name (a
    /// muffin pan's oil, drained rice water), with where and why.
    pub used_in_cooking: Vec<crate::approx::used_in_cooking::UsedInCooking>,
    /// Units that put out a food with no food among their inputs.
    pub from_nothing: Vec<String>,
    /// Requested ingredients other than seasonings that join at the unit
    /// that makes the dish (raw egg and flour poured over served noodles).
    pub late: Vec<String>,
    /// Foods the dish is named for that were dropped (a dalgona coffee
    /// without its instant coffee, a lemonade without its lemon): what is
    /// left is another drink made with this one's motions (fruit whisked
    /// into a foam), ranked down.
    pub namesakes_dropped: Vec<String>,
    /// What the candidates are ranked by, 0 to 3.5: half the type score,
    /// the matches' similarities per requested item, the coverage, and the
    /// share of the requested items in the final dish's ingredient list.
    pub score: f64,
}

impl Approximation {
    /// Whether the adapted tree can be executed.
    pub fn executable(&self) -> bool {
        self.checked.verdict.is_executable()
    }

    /// Units of the adapted tree.
    pub fn units(&self) -> usize {
        self.checked.tree.units.len()
    }
}

/// What a request gives: the candidates, best first, or why there is none.
#[derive(Clone, Debug)]
pub struct Answer {
    /// The request.
    pub request: Request,
    /// Adapted candidates, best first (executable ones only).
    pub candidates: Vec<Approximation>,
    /// When there is no candidate: why, naming the closest dishes.
    pub refusal: Option<String>,
    /// A note on the dish type: the FOON's dishes of it, or that it has none.
    pub type_note: String,
    /// Requested ingredients read as another food: (the recipe's word, the
    /// food it is taken as), `pepper` cut as `sweet pepper`.
    pub read_as: Vec<(String, String)>,
}

impl Answer {
    /// The best candidate.
    pub fn best(&self) -> Option<&Approximation> {
        self.candidates.first()
    }
}

/// The states the FOON's objects have, by label and by category.
type StatesKnown = (
    FxHashMap<String, FxHashSet<String>>,
    FxHashMap<String, FxHashSet<String>>,
);

/// A requested item matched to a dish's food: (item, food, similarity).
type Match = (usize, usize, f32);

struct DishEntry {
    dish: Dish,
    spec: ObjectSpec,
    /// Its tree and foods, retrieved when a request first needs them
    /// (`None`: it cannot be made).
    made: std::cell::OnceCell<Option<Made>>,
}

/// A dish's optimal tree, written out, and its foods.
struct Made {
    units: Rc<Vec<UnitSpec>>,
    foods: Vec<(String, Phrase)>,
}

struct Item {
    label: String,
    /// The recipe's own word when the item is read as another food
    /// (`pepper` cut, read as `sweet pepper`).
    asked: Option<String>,
    phrase: Phrase,
    states: Vec<String>,
    /// The item names the requested dish itself (`cake` in a cake recipe:
    /// a cake mix), so no dish is spliced in for it.
    names_dish: bool,
    /// Requested states read in the FOON's word: (as asked, as read).
    restated: Vec<(String, String)>,
    /// Laid on the finished dish after its cooking (`topping`).
    topping: bool,
    /// A salad's produce, served raw (`fresh`).
    fresh: bool,
    /// A raw egg binding the cooked noodles or rice with the dairy (`binder`).
    binds: bool,
    /// A liquid poured in after the raw meat is fried (`fry_first`).
    after_the_fry: bool,
    /// A soup's dairy liquid, joined last (`soup_dairy`).
    late: bool,
    /// A cut vegetable of a chunky soup, kept out of the blender (`in_pieces`).
    in_pieces: bool,
    /// The request's other foods, none of which stands for it (`told_apart`).
    others: Vec<String>,
    /// Why it joins no unit at all (`salad_butter`).
    left_out: Option<&'static str>,
}

/// Approximate retrieval over one problem and one model: the dishes and
/// their trees are found once and reused for every request.
pub struct Approximator<'a> {
    pub(super) p: &'a Problem,
    pub(super) sim: &'a Similarity,
    pub(super) utensils: Utensils,
    pub(super) motions: SuccessRates,
    pub(super) kitchen: Vec<ObjectSpec>,
    reach: Reachability,
    /// Found at the first request: `search --substitute` needs none.
    dishes: std::cell::OnceCell<Vec<DishEntry>>,
    /// The states the FOON's objects have, by label and by WordNet
    /// category, for `noise`: found once, not by a scan of every object for
    /// every requested state.
    states_known: std::cell::OnceCell<StatesKnown>,
    foods: Vec<(String, Phrase, Vec<ObjId>)>,
    trees: RefCell<FxHashMap<ObjId, Option<Rc<Vec<UnitSpec>>>>>,
    /// The kitchen's objects by label (indices into `kitchen`).
    kitchen_by_label: FxHashMap<String, Vec<usize>>,
    /// Labels and states prepared for comparison, as they are met.
    phrases: RefCell<FxHashMap<String, Rc<Phrase>>>,
    /// Labels of the FOON's objects that contain others (bowls, pans).
    containers: FxHashSet<String>,
}

impl<'a> Approximator<'a> {
    /// Approximate retrieval over `p`, whose kitchen file held `kitchen`
    /// (all of it: objects the FOON lacks may stand in for ones it has).
    /// The dishes and their trees are found at the first request.
    pub fn new(
        p: &'a Problem,
        sim: &'a Similarity,
        kitchen: &[ObjectSpec],
        utensils: Utensils,
        motions: SuccessRates,
    ) -> Self {
        let f = &p.foon;
        let norm = |s: &String| crate::util::intern::normalize(s).into_owned();
        let kitchen: Vec<ObjectSpec> = kitchen
            .iter()
            .map(|k| ObjectSpec {
                label: norm(&k.label),
                states: k.states.iter().map(norm).collect(),
                ingredients: k.ingredients.iter().map(norm).collect(),
                container: k.container.as_ref().map(norm),
            })
            .collect();
        let mut kitchen_by_label: FxHashMap<String, Vec<usize>> = FxHashMap::default();
        for (i, k) in kitchen.iter().enumerate() {
            kitchen_by_label.entry(k.label.clone()).or_default().push(i);
        }
        // Food: what the FOON puts in something (ingredient lists), by label.
        let mut food_labels: FxHashSet<crate::util::intern::Sym> = FxHashSet::default();
        for o in f.objects() {
            food_labels.extend(o.ingredients().iter().copied());
        }
        let mut by_label: FxHashMap<crate::util::intern::Sym, Vec<ObjId>> = FxHashMap::default();
        for (i, o) in f.objects().iter().enumerate() {
            if food_labels.contains(&o.label())
                && !utensils.labels.contains(f.names.resolve(o.label()))
            {
                by_label.entry(o.label()).or_default().push(ObjId(i as u32));
            }
        }
        let mut foods: Vec<(String, Phrase, Vec<ObjId>)> = by_label
            .into_iter()
            .map(|(l, ids)| {
                let label = f.names.resolve(l).to_string();
                (label.clone(), sim.phrase(&label), ids)
            })
            .collect();
        foods.sort_by(|a, b| a.0.cmp(&b.0));
        Approximator {
            p,
            sim,
            utensils,
            motions,
            kitchen,
            reach: Reachability::compute(p),
            dishes: std::cell::OnceCell::new(),
            states_known: std::cell::OnceCell::new(),
            foods,
            trees: RefCell::default(),
            kitchen_by_label,
            phrases: RefCell::default(),
            containers: f
                .objects()
                .iter()
                .filter_map(|o| o.container())
                .map(|c| f.names.resolve(c).to_string())
                .collect(),
        }
    }

    /// The FOON's finished dishes; each one's tree and foods are found
    /// when a request first needs them (`made`): a request of one type
    /// needs the trees of that type's dishes only.
    fn dishes(&self) -> &[DishEntry] {
        self.dishes.get_or_init(|| {
            let f = &self.p.foon;
            dishes::finished(self.p, self.sim)
                .into_iter()
                .map(|dish| DishEntry {
                    spec: f.object(dish.id).to_spec(&f.names),
                    dish,
                    made: std::cell::OnceCell::new(),
                })
                .collect()
        })
    }

    /// Dish `i`'s tree and foods, or `None` when it cannot be made.
    fn made(&self, i: usize) -> Option<&Made> {
        let d = &self.dishes()[i];
        d.made
            .get_or_init(|| {
                let units = self.tree_for(d.dish.id)?;
                // The dish's foods: what its tree puts in something, less the
                // mixtures it makes on the way (a greek salad's `salad`).
                let mut seen: FxHashSet<String> = units
                    .iter()
                    .flat_map(|u| u.inputs.iter().chain(&u.outputs))
                    .filter(|o| !o.ingredients.is_empty())
                    .map(|o| o.label.clone())
                    .collect();
                let mut foods = Vec::new();
                for u in units.iter() {
                    for o in u.inputs.iter().chain(&u.outputs) {
                        for i in &o.ingredients {
                            if seen.insert(i.clone()) {
                                foods.push((i.clone(), self.sim.phrase(i)));
                            }
                        }
                    }
                }
                Some(Made { units, foods })
            })
            .as_ref()
    }

    /// The FOON's finished dishes that can be made, by label.
    pub fn dish_labels(&self) -> Vec<&str> {
        (0..self.dishes().len())
            .filter(|&i| self.made(i).is_some())
            .map(|i| self.dishes()[i].dish.label.as_str())
            .collect()
    }

    /// The optimal tree of an object, written out in execution order
    /// (empty for an object the kitchen has); `None` when it cannot be made.
    pub(super) fn tree_for(&self, o: ObjId) -> Option<Rc<Vec<UnitSpec>>> {
        if let Some(t) = self.trees.borrow().get(&o) {
            return t.clone();
        }
        let t = if self.p.in_kitchen(o) {
            Some(Rc::new(Vec::new()))
        } else if !self.reach.can_make(o) {
            None
        } else {
            match search::retrieve(
                self.p,
                &self.reach,
                o,
                Algorithm::Optimal,
                Mode::Sound,
                None,
            ) {
                Retrieval::Tree(found) => match found.tree.check(self.p) {
                    crate::model::tree::Verdict::Executable { order } => {
                        Some(Rc::new(adapt::write_out(self.p, &order)))
                    }
                    crate::model::tree::Verdict::Blocked(_) => None,
                },
                Retrieval::CannotMake(_) => None,
            }
        };
        self.trees.borrow_mut().insert(o, t.clone());
        t
    }

    /// A label or state prepared for comparison, once.
    fn phrase(&self, s: &str) -> Rc<Phrase> {
        if let Some(p) = self.phrases.borrow().get(s) {
            return p.clone();
        }
        let p = Rc::new(self.sim.phrase(s));
        self.phrases.borrow_mut().insert(s.to_string(), p.clone());
        p
    }

    /// Similarity of two labels or states as written.
    fn like(&self, a: &str, b: &str) -> f32 {
        self.sim.score(&self.phrase(a), &self.phrase(b))
    }

    /// The kitchen's objects a rewrite changes, rewritten: a requested
    /// ingredient is at hand as the object it replaces is.
    fn kitchen_added(&self, r: &Rewrite) -> Vec<ObjectSpec> {
        self.kitchen
            .iter()
            .filter(|o| {
                r.label(&o.label).is_some()
                    || o.container.as_ref().is_some_and(|c| r.label(c).is_some())
                    || o.ingredients.iter().any(|i| r.label(i).is_some())
            })
            .filter_map(|o| r.object(o))
            .collect()
    }

    /// Checks a written-out tree from the kitchen file's objects and
    /// `added` (the rewritten ones); `None` unless it is executable. Only
    /// kitchen objects of the labels in `units` are handed on: no other can
    /// be one of their objects, and a kitchen of a thousand objects looked
    /// up at every trial would cost more than the check.
    /// Takes a rewrite of the tree (its units and goal) in place of the
    /// current one when the rewritten tree still checks.
    fn adopt(
        &self,
        rewrite: Option<(Vec<UnitSpec>, ObjectSpec)>,
        units: &mut Vec<UnitSpec>,
        goal: &mut ObjectSpec,
        checked: &mut Checked,
        added: &[ObjectSpec],
    ) {
        if let Some((u, g)) = rewrite
            && let Some(c) = self.check(&u, &g, added)
        {
            *units = u;
            *goal = g;
            *checked = c;
        }
    }

    fn check(
        &self,
        units: &[UnitSpec],
        goal: &ObjectSpec,
        added: &[ObjectSpec],
    ) -> Option<Checked> {
        let labels: FxHashSet<&str> = units
            .iter()
            .flat_map(|u| u.inputs.iter().chain(&u.outputs))
            .map(|o| o.label.as_str())
            .collect();
        let mut kitchen: Vec<ObjectSpec> = Vec::new();
        for l in &labels {
            for &i in self
                .kitchen_by_label
                .get(*l)
                .map(Vec::as_slice)
                .unwrap_or_default()
            {
                kitchen.push(self.kitchen[i].clone());
            }
        }
        kitchen.extend(
            added
                .iter()
                .filter(|o| labels.contains(o.label.as_str()))
                .cloned(),
        );
        let c = adapt::check(units, goal, &kitchen, &self.utensils, &self.motions)?;
        c.verdict.is_executable().then_some(c)
    }

    /// The request's ingredients merged by label (singular), states kept.
    fn items(&self, r: &Request) -> Vec<Item> {
        let mut items: Vec<Item> = Vec::new();
        let sweet = crate::approx::sweet_powder::sweet_dish(
            r.ingredients.iter().map(|x| x.object.as_str()),
        );
        for w in &r.ingredients {
            // `pepper (chopped)` beside `pepper (ground)` is a bell pepper
            // and black pepper: two items, not one.
            let object = w
                .state
                .as_deref()
                .and_then(|s| {
                    self.produce_of(&w.object, s)
                        .or_else(|| sauce_of(&w.object, s))
                        .or_else(|| {
                            soft_cheese::named_by_state(&w.object, s)
                                .filter(|l| {
                                    self.foods.binary_search_by(|f| f.0.as_str().cmp(l)).is_ok()
                                })
                                .map(str::to_string)
                        })
                        .or_else(|| {
                            crate::approx::celery_rib::celery_of(&w.object, s, |l| {
                                self.foods.binary_search_by(|f| f.0.as_str().cmp(l)).is_ok()
                            })
                        })
                        .or_else(|| {
                            crate::approx::sweet_powder::powder_of(&w.object, s, sweet, |l| {
                                self.foods.binary_search_by(|f| f.0.as_str().cmp(l)).is_ok()
                            })
                        })
                        .or_else(|| {
                            asked_state::food_named(&w.object, s, |l| {
                                self.foods.binary_search_by(|f| f.0.as_str().cmp(l)).is_ok()
                            })
                        })
                        .or_else(|| {
                            crate::approx::ready_mix::mix_named(
                                &w.object,
                                s,
                                r.dish_type.as_deref(),
                                |l| self.foods.binary_search_by(|f| f.0.as_str().cmp(l)).is_ok(),
                            )
                        })
                })
                .or_else(|| {
                    let others = r.ingredients.iter().map(|x| x.object.as_str());
                    crate::approx::vanilla_bean::vanilla_of(&w.object, others)
                })
                .or_else(|| {
                    let others = r.ingredients.iter().map(|x| x.object.as_str());
                    crate::approx::celery_rib::celery_among_seafood(&w.object, others, |l| {
                        self.foods.binary_search_by(|f| f.0.as_str().cmp(l)).is_ok()
                    })
                })
                .unwrap_or_else(|| w.object.clone());
            let phrase = self.sim.phrase(&object);
            let at = match items.iter().position(|i| i.phrase.words == phrase.words) {
                Some(at) => at,
                None => {
                    let names_dish = r.dish_type.as_deref().is_some_and(|t| {
                        self.sim.phrase(t).words == phrase.words
                            || category::of(&object)
                                .zip(category::of(t))
                                .is_some_and(|(a, b)| a.name == b.name)
                    });
                    items.push(Item {
                        asked: (object != w.object).then(|| w.object.clone()),
                        label: object.clone(),
                        phrase,
                        states: Vec::new(),
                        names_dish,
                        restated: Vec::new(),
                        topping: false,
                        fresh: false,
                        binds: false,
                        after_the_fry: false,
                        late: false,
                        in_pieces: false,
                        others: Vec::new(),
                        left_out: None,
                    });
                    items.len() - 1
                }
            };
            // A word read as a food already asked (a bean as the vanilla)
            // is said in `read_as` too.
            let read = (w.object.clone(), object.clone());
            if object != w.object
                && items[at].asked.as_ref() != Some(&w.object)
                && !items[at].restated.contains(&read)
            {
                items[at].restated.push(read);
            }
            if let Some(s) = &w.state {
                // A cook's word for a state the FOON writes otherwise (an
                // egg whipped is the FOON's beaten egg), said in `read_as`.
                let s = match asked_state::foon_word(&object, s)
                    .or_else(|| crate::approx::zest::grated(&object, s))
                    .or_else(|| {
                        crate::approx::squash_puree::in_batter(&object, s, r.dish_type.as_deref())
                    }) {
                    Some(f) => {
                        let said = (format!("{object} ({s})"), format!("{object} ({f})"));
                        if !items[at].restated.contains(&said) {
                            items[at].restated.push(said);
                        }
                        f.to_string()
                    }
                    None => s.clone(),
                };
                if !items[at].states.contains(&s) {
                    items[at].states.push(s);
                }
            }
        }
        let requested: Vec<String> = items.iter().map(|i| i.label.clone()).collect();
        let requested: Vec<&str> = requested.iter().map(String::as_str).collect();
        let meat = items
            .iter()
            .any(|i| fry_first::raw_meat(&i.label, &i.states));
        let chunky = crate::approx::in_pieces::chunky(requested.iter().copied());
        for it in &mut items {
            it.in_pieces = chunky && crate::approx::in_pieces::cut_vegetable(&it.label, &it.states);
            it.binds = binder::binds(&it.label, &it.states, &requested);
            it.after_the_fry = meat && fry_first::liquid(&it.label);
            it.topping = topping::is_topping(&it.label, &it.states, r.dish_type.as_deref())
                || crate::approx::garnish::laid_on(&it.label, &it.states, r.dish_type.as_deref())
                || crate::approx::zest::on_soup(&it.label, &it.states, r.dish_type.as_deref());
            it.fresh = fresh::served_fresh(&it.label, &it.states, r.dish_type.as_deref(), cooked);
            it.late = crate::approx::soup_dairy::joins_late(&it.label, r.dish_type.as_deref());
            it.others = requested
                .iter()
                .filter(|l| **l != it.label)
                .map(|l| l.to_string())
                .collect();
            it.left_out = crate::approx::salad_butter::left_out(&it.label, r.dish_type.as_deref());
        }
        items
    }

    /// The vegetable a seasoning's name means when the recipe cuts it: a
    /// `pepper` chopped, seeded or diced is a sweet pepper, not ground
    /// black pepper. The FOON's food of fruit or vegetable kind whose
    /// WordNet kinds hold the word, the FOON's most common; `None` when
    /// the word is no seasoning, the state no cut or the FOON has none.
    fn produce_of(&self, label: &str, state: &str) -> Option<String> {
        let e = category::of(label)?;
        if category::part(label) != Some("seasoning") || !category::cut_state(state) {
            return None;
        }
        let lp = self.phrase(label);
        self.foods
            .iter()
            .filter(|f| {
                category::of(&f.0).is_some_and(|x| {
                    x.kinds.contains(&e.name)
                        && matches!(x.category.as_str(), "vegetable" | "edible_fruit")
                })
            })
            // The FOON's most common one (its sweet pepper, not its chili),
            // then the nearest by the word model.
            .map(|f| (f.2.len(), self.sim.score(&lp, &f.1), &f.0))
            .max_by(|a, b| a.0.cmp(&b.0).then(a.1.total_cmp(&b.1)).then(b.2.cmp(a.2)))
            .map(|(_, _, l)| l.clone())
    }

    /// One-to-one matches of requested items to a dish's foods above the
    /// threshold, best first: (item, food, score).
    fn assign(&self, items: &[Item], made: &Made) -> Vec<(usize, usize, f32)> {
        let foods = &made.foods;
        let mut pairs = Vec::new();
        for (i, it) in items
            .iter()
            .enumerate()
            .filter(|(_, it)| it.left_out.is_none())
        {
            for (j, (_, fp)) in foods.iter().enumerate() {
                let s = self.sim.score(&it.phrase, fp);
                let same = it.phrase.words == fp.words;
                if (same || (s >= THRESHOLD && category::swappable(&it.label, &foods[j].0).is_ok()))
                    && self.donor_states_fit(it, &foods[j].0, &made.units)
                    && soft_cheese::donor_fits(&it.label, &foods[j].0, &[])
                    && (same || !self.cut_for_ground(it, &foods[j].0, &made.units))
                    && preserved::donor_fits(&it.label, &it.states, &foods[j].0, &made.units)
                    && preserved::donor_fits(&it.label, &it.states, &it.label, &made.units)
                    && (same || !peel::donor_keeps_skin(&it.label, &foods[j].0, &made.units))
                    && (same
                        || body::donor_fits(
                            &self.label_states(&it.label),
                            &foods[j].0,
                            &made.units,
                        ))
                    && !(it.binds && binder::cooked_apart(&foods[j].0, &made.units))
                {
                    pairs.push((i, j, s));
                }
            }
        }
        pairs.sort_by(|a, b| b.2.total_cmp(&a.2).then(a.0.cmp(&b.0)).then(a.1.cmp(&b.1)));
        let (mut ui, mut uj) = (vec![false; items.len()], vec![false; foods.len()]);
        let mut out = Vec::new();
        for (i, j, s) in pairs {
            if !ui[i] && !uj[j] {
                ui[i] = true;
                uj[j] = true;
                out.push((i, j, s));
            }
        }
        out
    }

    /// The candidates for a request, adapted and checked, best first.
    pub fn approximate(&self, request: &Request) -> Answer {
        let items = self.items(request);
        let (pool, type_note, type_scores) = self.pool(request);
        let mut ranked: Vec<(usize, Vec<Match>)> = pool
            .iter()
            .map(|&d| (d, self.assign(&items, self.made(d).expect("pooled"))))
            .collect();
        ranked.sort_by(|a, b| {
            let sum = |m: &[(usize, usize, f32)]| m.iter().map(|x| x.2).sum::<f32>();
            b.1.len()
                .cmp(&a.1.len())
                .then(sum(&b.1).total_cmp(&sum(&a.1)))
                .then(
                    self.made(a.0)
                        .map_or(0, |m| m.units.len())
                        .cmp(&self.made(b.0).map_or(0, |m| m.units.len())),
                )
                .then(a.0.cmp(&b.0))
        });
        let mut candidates: Vec<Approximation> = ranked
            .iter()
            // A type with few dishes (the FOON's seven drinks) has each one
            // adapted: the one with the fewest matches before adaptation
            // may be the one whose own foods the request replaces (a
            // smoothie's fruit), where the most matched keeps a main food
            // of its own (a dalgona coffee's instant coffee).
            .take(if pool.len() <= CANDIDATES + 2 {
                pool.len()
            } else {
                CANDIDATES
            })
            .filter_map(|(d, m)| {
                self.adapt(*d, &items, m, type_scores.get(d).copied().unwrap_or(1.0))
            })
            .collect();
        // Like the request in what it had before adaptation (the matches'
        // similarities), in what the adapted tree covers, and (half as much)
        // in type.
        let n = items.len().max(1) as f64;
        let in_goal = |a: &Approximation| {
            let goal: FxHashSet<String> = a
                .goal
                .ingredients
                .iter()
                .map(|i| self.phrase(i).key())
                .collect();
            // Its juice in the glass is the fruit (`made_of_asked`).
            let juiced = |i: &Item| {
                a.goal
                    .ingredients
                    .iter()
                    .any(|g| crate::approx::made_of_asked::juice_of(g, &i.label))
            };
            items
                .iter()
                .filter(|i| goal.contains(&i.phrase.key()) || juiced(i))
                .count() as f64
                / n
        };
        let soup_base = |a: &Approximation, k: &str| {
            soup_liquid::is_kept_base(&a.dish.label, k, items.iter().map(|i| i.label.as_str()))
        };
        for a in &mut candidates {
            // An unrequested main ingredient kept, or a requested one that
            // never reaches the dish, is what a cook objects to.
            // A kept main food (not a seasoning) makes the dish another
            // one: the instant coffee of a dalgona coffee for a smoothie.
            let kept_main = a
                .kept
                .iter()
                .filter(|k| !category::base(k) && !soup_base(a, k))
                .filter(|k| category::part(k) != Some("seasoning"))
                .count();
            a.score =
                0.5 * a.type_score as f64 + a.match_score as f64 / n + a.coverage + in_goal(a)
                    - 0.5
                        * (a.kept
                            .iter()
                            .filter(|k| !category::base(k) && !soup_base(a, k))
                            .count()
                            + a.unreached.len()) as f64
                    - 0.5 * kept_main as f64
                    - a.namesakes_dropped.len() as f64
                    - 0.25 * a.late.len() as f64
                    - a.from_nothing.len() as f64;
        }
        // A dish of another kind of the type (a cookie for a cake) comes
        // after every dish of the kind asked, whatever its score.
        let other_kind = |a: &Approximation| {
            request
                .dish_type
                .as_deref()
                .and_then(|t| category::other_kind(&a.dish.label, t))
                .is_some()
        };
        candidates.sort_by(|a, b| {
            other_kind(a)
                .cmp(&other_kind(b))
                .then(b.score.total_cmp(&a.score))
                .then(b.state_coverage.total_cmp(&a.state_coverage))
                .then(a.units().cmp(&b.units()))
        });
        let refusal = candidates.is_empty().then(|| {
            let near: Vec<String> = ranked
                .iter()
                .take(3)
                .map(|(d, _)| self.dishes()[*d].dish.label.clone())
                .collect();
            if pool.is_empty() && request.dish_type.is_some() {
                format!("{type_note}: no dish of another kind is given in its place")
            } else if near.is_empty() {
                "the FOON has no finished dish that can be made from the kitchen".to_string()
            } else {
                format!(
                    "no dish could be adapted into an executable tree; the closest dishes: {}",
                    near.join(", ")
                )
            }
        });
        Answer {
            request: request.clone(),
            candidates,
            refusal,
            type_note,
            read_as: items
                .iter()
                .filter_map(|i| i.asked.clone().map(|a| (a, i.label.clone())))
                .chain(items.iter().flat_map(|i| i.restated.iter().cloned()))
                .collect(),
        }
    }

    /// The dishes to choose from: those of the requested type, or all of
    /// them when the FOON has none of it; a note saying which; each pooled
    /// dish's type score.
    fn pool(&self, request: &Request) -> (Vec<usize>, String, FxHashMap<usize, f32>) {
        // Every dish's tree only when every dish is a candidate: a typed
        // request retrieves its type's trees alone.
        let all = || -> Vec<usize> {
            (0..self.dishes().len())
                .filter(|&i| self.made(i).is_some())
                .collect()
        };
        let Some(t) = &request.dish_type else {
            return (
                all(),
                "no dish type asked for: every dish considered".into(),
                FxHashMap::default(),
            );
        };
        let tp = self.sim.phrase(t);
        let shown = crate::error::excerpt(t);
        let score = |i: usize| {
            let foods: Vec<Phrase> = self
                .made(i)
                .map(|m| m.foods.iter().map(|f| f.1.clone()).collect())
                .unwrap_or_default();
            dishes::type_score(self.sim, &self.dishes()[i].dish.phrase, &foods, &tp)
        };
        let by_score = |v: &mut Vec<(usize, f32)>| {
            v.sort_by(|a, b| b.1.total_cmp(&a.1).then(a.0.cmp(&b.0)));
        };
        // Of the type by WordNet (a frittata is an omelet, toast a bread),
        // or, for a label WordNet does not know (`raman`), by a food that is
        // the type's word; never a batter, a dough or a mixture. Only these
        // dishes' trees are retrieved.
        let mut typed: Vec<(usize, f32)> = (0..self.dishes().len())
            .filter(|&i| {
                let d = &self.dishes()[i];
                !dishes::intermediate(&d.dish.label)
                    && !d.spec.states.iter().any(|s| s == "mixture")
                    && (category::of_kind(&d.dish.label, t)
                        || category::of(&d.dish.label).is_none())
                    && self.made(i).is_some()
            })
            .map(|i| (i, score(i)))
            .filter(|&(i, s)| {
                let d = &self.dishes()[i];
                category::of_kind(&d.dish.label, t)
                    || (s >= TYPE_THRESHOLD
                        && self
                            .made(i)
                            .is_some_and(|m| m.foods.iter().any(|f| f.1.words == tp.words)))
            })
            .collect();
        by_score(&mut typed);
        // Of the kind is of the kind: the word model's closeness to the
        // type word (dalgona coffee nearer `drink` than a smoothie) says
        // nothing more.
        let typed: Vec<(usize, f32)> = typed.into_iter().map(|(i, _)| (i, 1.0)).collect();
        if typed.is_empty() {
            let mut scored: Vec<(usize, f32)> = all().iter().map(|&i| (i, score(i))).collect();
            by_score(&mut scored);
            let near: Vec<String> = scored
                .iter()
                .take(3)
                .map(|&(i, s)| format!("{} ({s:.2})", self.dishes()[i].dish.label))
                .collect();
            let note = format!(
                "the FOON has no {shown} dish (by WordNet's kinds; the closest by the word model: {})",
                near.join(", ")
            );
            return (Vec::new(), note, FxHashMap::default());
        }
        let names: Vec<String> = typed
            .iter()
            .map(|&(i, s)| format!("{} ({s:.2})", self.dishes()[i].dish.label))
            .collect();
        let note = format!(
            "{shown} dishes of the FOON: {}",
            crate::util::words::bounded(names.iter(), 8, ", ")
        );
        let scores = typed.iter().copied().collect();
        (typed.into_iter().map(|x| x.0).collect(), note, scores)
    }

    fn adapt(
        &self,
        d: usize,
        items: &[Item],
        matches: &[(usize, usize, f32)],
        type_score: f32,
    ) -> Option<Approximation> {
        let dish = &self.dishes()[d];
        let made = self.made(d)?;
        let mut sub = Rewrite::default();
        let mut substitutions = Vec::new();
        let mut matched_item = vec![false; items.len()];
        let mut matched_food = vec![false; made.foods.len()];
        for &(i, j, s) in matches {
            matched_item[i] = true;
            matched_food[j] = true;
            let food = &made.foods[j].0;
            if items[i].phrase.words != made.foods[j].1.words {
                sub.replace.insert(food.clone(), items[i].label.clone());
                substitutions.push(Substitution {
                    from: food.clone(),
                    to: items[i].label.clone(),
                    score: s,
                    from_category: category::describe(food),
                    to_category: category::describe(&items[i].label),
                });
            }
        }
        let mut kitchen = self.kitchen_added(&sub);
        let mut units = sub.units(&made.units);
        let mut goal = sub.object(&dish.spec)?;
        let mut checked = self.check(&units, &goal, &kitchen)?;
        // Splice: each requested ingredient without a counterpart.
        let mut splices = Vec::new();
        let mut uncovered = Vec::new();
        for (i, item) in items.iter().enumerate() {
            if matched_item[i] {
                continue;
            }
            if let Some(why) = item.left_out {
                uncovered.push(Uncovered {
                    ingredient: item.label.clone(),
                    why: why.into(),
                });
                continue;
            }
            // Already in the dish as itself (an egg the dish cracks, though
            // its foods name the yolk): nothing to splice.
            if goal
                .ingredients
                .iter()
                .any(|g| self.phrase(g).words == item.phrase.words)
                || units.iter().any(|u| {
                    // As a food, not as a mixture the dish names so (the
                    // potato soup's `broth` of oil and cream is no broth),
                    // nor as the water a food is washed in.
                    !crate::approx::wash_water::washes(&u.motion)
                        && u.inputs.iter().any(|o| {
                            o.ingredients.is_empty()
                                && self.phrase(&o.label).words == item.phrase.words
                        })
                })
            {
                matched_item[i] = true;
                continue;
            }
            if item.names_dish {
                uncovered.push(Uncovered {
                    ingredient: item.label.clone(),
                    why: "it names the dish itself (a ready mix of it): the tree makes the dish from its ingredients".into(),
                });
                continue;
            }
            match self.splice(item, &units, &goal, &mut kitchen) {
                Ok((s, u, g, c)) => {
                    splices.push(s);
                    units = u;
                    goal = g;
                    checked = c;
                }
                Err(why) => match self.given(item, &units, &goal, &mut kitchen) {
                    Some((s, u, g, c)) => {
                        splices.push(s);
                        units = u;
                        goal = g;
                        checked = c;
                    }
                    None => uncovered.push(Uncovered {
                        ingredient: item.label.clone(),
                        why,
                    }),
                },
            }
        }
        // Drop the dish's extras, all at once if the tree stays executable,
        // else one by one, keeping those a unit needs.
        let extras: Vec<String> = made
            .foods
            .iter()
            .zip(&matched_food)
            .filter(|(_, m)| !**m)
            .map(|(f, _)| f.0.clone())
            .filter(|f| !splices.iter().any(|s: &Splice| s.ingredient == *f))
            // A part the dish makes of a requested ingredient (the egg's
            // yolk and white where it cracks the egg) is that ingredient:
            // dropping the white left omelettes of yolks only.
            .filter(|f| {
                !items
                    .iter()
                    .any(|i| crate::approx::made_of_asked::made_of(f, &i.label, &units))
            })
            .collect();
        // The dish's base (flour, water) stays, named as kept.
        // So does a food the dish is held in (`wrapper`: the seaweed).
        // So does a soup's broth where the recipe names no liquid (`soup_liquid`).
        let asked = items.iter().map(|i| i.label.as_str());
        let broth = soup_liquid::kept_base(&dish.dish.label, asked, &extras, &goal.ingredients);
        let (base, mut extras): (Vec<String>, Vec<String>) = extras.into_iter().partition(|f| {
            (category::base(f)
                && !crate::approx::mix_base::mix_holds_the_base(
                    f,
                    items.iter().map(|i| i.label.as_str()),
                ))
                || wrapper::holds_the_dish(f, &units)
                || broth.as_ref() == Some(f)
        });
        let unbased: Vec<String> = extras
            .iter()
            .filter(|f| category::base(f))
            .cloned()
            .collect();
        extras.extend(crate::approx::mix_base::base_mixtures(&unbased, &units));
        let form = base.clone();
        let nothing_before = self.units_from_nothing(&units);
        let try_drop = |drop: &FxHashSet<String>| -> Option<(Vec<UnitSpec>, ObjectSpec, Checked)> {
            let rw = Rewrite {
                replace: FxHashMap::default(),
                drop: drop.clone(),
            };
            let g = rw.object(&goal)?;
            let u = adapt::needed(&rw.units(&units), &g);
            // No unit left making food from nothing (a spoon stirring a
            // bowl of coffee once the instant coffee and water are gone).
            if !self.units_from_nothing(&u).is_subset(&nothing_before) {
                return None;
            }
            let c = self.check(&u, &g, &kitchen)?;
            Some((u, g, c))
        };
        // Group testing: a group of extras is dropped when the tree stays
        // executable without it (and without those dropped before); a group
        // that cannot go is halved, down to the single extras a unit needs.
        // With few needed extras this takes far fewer checks than one by one.
        let (mut dropped, mut kept) = (Vec::new(), Vec::new());
        let mut drop: FxHashSet<String> = FxHashSet::default();
        let mut final_state = None;
        let mut groups: Vec<&[String]> = vec![&extras[..]];
        while let Some(group) = groups.pop() {
            if group.is_empty() {
                continue;
            }
            let mut trial = drop.clone();
            trial.extend(group.iter().cloned());
            if let Some(r) = try_drop(&trial) {
                drop = trial;
                dropped.extend(group.iter().cloned());
                final_state = Some(r);
            } else if group.len() == 1 {
                kept.push(group[0].clone());
            } else {
                let (a, b) = group.split_at(group.len() / 2);
                // The first half is tried first: pushed last.
                groups.push(b);
                groups.push(a);
            }
        }
        // One kept while another stayed (the instant coffee the coffee's
        // stir needed, `water_alone`) goes once that one went.
        for k in std::mem::take(&mut kept) {
            let mut trial = drop.clone();
            trial.insert(k.clone());
            match try_drop(&trial) {
                Some(r) => {
                    (drop, final_state) = (trial, Some(r));
                    dropped.push(k);
                }
                None => kept.push(k),
            }
        }
        kept.extend(base);
        // In the dish's order, as the extras were found.
        dropped.sort_by_key(|d| extras.iter().position(|e| e == d));
        if let Some((u, g, c)) = final_state {
            units = u;
            goal = g;
            checked = c;
        } else {
            let u = adapt::needed(&units, &goal);
            if let Some(c) = self.check(&u, &goal, &kitchen) {
                units = u;
                checked = c;
            }
        }
        // Nothing from nothing: a unit with no food among its inputs that
        // puts out a food (a grater and an empty bowl making lemon zest) was
        // there for a dropped ingredient; what it makes goes too, when the
        // tree stays executable without it.
        let requested: FxHashSet<&str> = items.iter().map(|i| i.label.as_str()).collect();
        for _ in 0..4 {
            let mut drop: FxHashSet<String> = FxHashSet::default();
            for u in &units {
                if u.inputs.iter().any(|i| self.is_food(i)) {
                    continue;
                }
                for o in u.outputs.iter().filter(|o| self.is_food(o)) {
                    if self.food_label(&o.label) {
                        drop.insert(o.label.clone());
                    }
                    drop.extend(o.ingredients.iter().cloned());
                }
            }
            // The tap's water is no food from nothing: the base stays.
            drop.retain(|d| !requested.contains(d.as_str()) && !form.contains(d));
            if drop.is_empty() {
                break;
            }
            let rw = Rewrite {
                replace: FxHashMap::default(),
                drop: drop.clone(),
            };
            let Some(g) = rw.object(&goal) else { break };
            let u = adapt::needed(&rw.units(&units), &g);
            let nothing = |v: &[UnitSpec]| self.units_from_nothing(v);
            if !nothing(&u).is_subset(&nothing(&units)) {
                break;
            }
            let Some(c) = self.check(&u, &g, &kitchen) else {
                break;
            };
            let mut newly: Vec<String> =
                drop.into_iter().filter(|d| !dropped.contains(d)).collect();
            newly.sort();
            kept.retain(|k| !newly.contains(k));
            dropped.extend(newly);
            units = u;
            goal = g;
            checked = c;
        }
        // A unit still making food from nothing (the squeezer giving orange
        // juice once the orange is dropped): no tree a cook would follow.
        let from_nothing: Vec<String> = units
            .iter()
            .filter(|u| adapt::from_nothing(u, |o| self.is_food(o)))
            .filter(|u| !tap::draws_water(u, |o| self.is_food(o)))
            .map(motion_and_outputs)
            .collect();
        // Each rewrite below is kept only where the tree still checks
        // (`adopt`): a rule that would break the tree is not applied.
        // A transfer left moving nothing goes, the vessel going on as it was.
        let bypassed = adapt::bypass_empty(units.clone(), |o| self.is_food(o));
        let r = (bypassed.len() < units.len()).then(|| (bypassed, goal.clone()));
        self.adopt(r, &mut units, &mut goal, &mut checked, &kitchen);
        // A grind or grate left grinding nothing goes, the dish going on as
        // it was before it.
        let (idle_gone, idle_goal) =
            adapt::bypass_idle_tools(units.clone(), &goal, |o| self.is_food(o));
        let r = (idle_gone.len() < units.len()).then_some((idle_gone, idle_goal));
        self.adopt(r, &mut units, &mut goal, &mut checked, &kitchen);
        // A spread left spreading nothing goes (`idle_spread`).
        let (spread_gone, spread_goal) =
            crate::approx::idle_spread::bypass_idle_spreads(units.clone(), &goal, |o| {
                self.is_food(o)
            });
        let r = (spread_gone.len() < units.len()).then_some((spread_gone, spread_goal));
        self.adopt(r, &mut units, &mut goal, &mut checked, &kitchen);
        // A vessel poured into keeps what it held (the ramen's oil).
        let r = crate::approx::kept_contents::keep_contents(&units, &goal);
        self.adopt(r, &mut units, &mut goal, &mut checked, &kitchen);
        // The egg a bread soaks in is beaten with what is poured on it.
        let r = crate::approx::custard::beat_into_egg(&units).map(|u| (u, goal.clone()));
        self.adopt(r, &mut units, &mut goal, &mut checked, &kitchen);
        // A toast's milk, extract, spices and flour are beaten into its egg.
        let r = crate::approx::custard::soak_in_egg(&units).map(|u| (u, goal.clone()));
        self.adopt(r, &mut units, &mut goal, &mut checked, &kitchen);
        // Produce asked peeled is peeled before the knife (`peel_first`).
        let peeled: Vec<&str> = items
            .iter()
            .filter(|i| crate::approx::asked_peeled::wanted(&i.label, &i.states))
            .map(|i| i.label.as_str())
            .collect();
        let r = crate::approx::peel_first::peel_before_cut(self.p, &peeled, &units, |l| {
            self.utensils.labels.contains(l)
        })
        .map(|u| (u, goal.clone()));
        self.adopt(r, &mut units, &mut goal, &mut checked, &kitchen);
        // A grain's sauce and salt go in with its cooking water.
        let r = crate::approx::cooking_water::with_the_water(&units).map(|u| (u, goal.clone()));
        self.adopt(r, &mut units, &mut goal, &mut checked, &kitchen);
        // A cooking spray greases the empty pan first.
        let r = crate::approx::grease::grease_first(&units).map(|u| (u, goal.clone()));
        self.adopt(r, &mut units, &mut goal, &mut checked, &kitchen);
        // A requested ingredient whose units went with the dropped foods
        // (the butter of a dropped sauté) is taken as the recipe gives it,
        // where a join stays executable.
        for item in items {
            let k = item.phrase.key();
            let in_tree = units
                .iter()
                .flat_map(|u| u.inputs.iter().chain(&u.outputs))
                .chain(std::iter::once(&goal))
                .any(|o| {
                    self.phrase(&o.label).key() == k
                        || o.ingredients.iter().any(|i| self.phrase(i).key() == k)
                });
            if in_tree
                || item.names_dish
                || uncovered
                    .iter()
                    .any(|u: &Uncovered| u.ingredient == item.label)
            {
                continue;
            }
            if let Some((s, u, g, c)) = self.given(item, &units, &goal, &mut kitchen) {
                splices.retain(|x| x.ingredient != item.label);
                splices.push(s);
                units = u;
                goal = g;
                checked = c;
            }
        }
        // A unit whose outputs reach nothing (pouring out a vessel a
        // dropped food emptied) goes, when the tree stays executable.
        let pruned = adapt::needed(&units, &goal);
        let r = (pruned.len() < units.len()).then(|| (pruned, goal.clone()));
        self.adopt(r, &mut units, &mut goal, &mut checked, &kitchen);
        // A transfer gives only what it carries (no paste from peppers).
        let r = crate::approx::carried::only_what_is_carried(&units, |o| self.is_food(o))
            .map(|u| (u, goal.clone()));
        self.adopt(r, &mut units, &mut goal, &mut checked, &kitchen);
        // A soup of raw fruit is served cold: no heating after the blend.
        let cold = crate::approx::cold_soup::raw_fruit(
            items.iter().map(|i| (i.label.as_str(), &i.states[..])),
        );
        let r = cold
            .then(|| crate::approx::cold_soup::unheated(&units))
            .flatten()
            .map(|u| (u, goal.clone()));
        self.adopt(r, &mut units, &mut goal, &mut checked, &kitchen);
        // A pour of nothing, an uncover of a lid never put on, go.
        let r = crate::approx::idle_steps::without_idle_steps(&units, |o| self.is_food(o))
            .map(|u| (u, goal.clone()));
        self.adopt(r, &mut units, &mut goal, &mut checked, &kitchen);
        // A sauce alone in the fat goes on the eggs, not under them.
        let r = crate::approx::sauce_on_egg::sauce_on_the_eggs(&units).map(|u| (u, goal.clone()));
        self.adopt(r, &mut units, &mut goal, &mut checked, &kitchen);
        // A dish served partly cooked from the pot is simmered first.
        let r = crate::approx::simmer::finish_before_serving(self.p, &units, &goal, |a, b| {
            self.like(a, b)
        });
        self.adopt(r, &mut units, &mut goal, &mut checked, &kitchen);
        // Main ingredients joined where the dish is made, not where its
        // kind is combined: a cook would object.
        let end_unit = units
            .iter()
            .rposition(|u| u.outputs.iter().any(|o| adapt::same(o, &goal)))
            .map(|at| {
                let u = &units[at];
                format!(
                    "{} → {}",
                    u.motion,
                    u.outputs
                        .iter()
                        .find(|o| !adapt::is_bare(o))
                        .map(|o| o.label.as_str())
                        .unwrap_or("?")
                )
            });
        let late: Vec<String> = splices
            .iter()
            .filter(|s| Some(&s.joins) == end_unit.as_ref())
            .filter(|s| category::part(&s.ingredient) != Some("seasoning"))
            // A topping belongs at the end.
            .filter(|s| !items.iter().any(|i| i.topping && i.label == s.ingredient))
            .map(|s| s.ingredient.clone())
            .collect();
        let (coverage, state_coverage, states) = self.coverage(items, &units, &goal);
        let needed = adapt::needed(&units, &goal);
        let dangling: Vec<String> = units
            .iter()
            .filter(|u| !needed.contains(u))
            .map(motion_and_outputs)
            .collect();
        let in_dish: FxHashSet<String> = goal
            .ingredients
            .iter()
            .map(|i| self.phrase(i).key())
            .chain(std::iter::once(self.phrase(&goal.label).key()))
            .collect();
        let in_tree: FxHashSet<String> = units
            .iter()
            .flat_map(|u| u.inputs.iter().chain(&u.outputs))
            .map(|o| self.phrase(&o.label).key())
            .collect();
        // Reaching the dish is through the units: an object reaches it when
        // it is the dish or an input of a unit that makes one that does (a
        // brownie's egg, cracked into the batter, is in the dish though
        // the dish names its yolk and white).
        let reaching = adapt::reaching(&units, &goal);
        let reaches: FxHashSet<String> = reaching
            .iter()
            .flat_map(|o| std::iter::once(&o.label).chain(&o.ingredients))
            .map(|l| self.phrase(l).key())
            .collect();
        let unreached: Vec<String> = items
            .iter()
            .filter(|i| {
                let k = i.phrase.key();
                in_tree.contains(&k) && !in_dish.contains(&k) && !reaches.contains(&k)
            })
            .map(|i| i.label.clone())
            .collect();
        let used_in_cooking = crate::approx::used_in_cooking::of_items(
            items.iter().map(|i| (i.label.as_str(), i.phrase.key())),
            &units,
            &goal,
            |l| self.phrase(l).key(),
            |l| self.food_label(l),
            |k| in_tree.contains(k) && reaches.contains(k) && !in_dish.contains(k),
        );
        // Every requested ingredient in the dish or said to be missing.
        for i in items {
            let k = i.phrase.key();
            if !in_tree.contains(&k)
                && !in_dish.contains(&k)
                && !uncovered
                    .iter()
                    .any(|u: &Uncovered| u.ingredient == i.label)
            {
                uncovered.push(Uncovered {
                    ingredient: i.label.clone(),
                    why: "the dish's units that used it went with the foods the request does not ask for".into(),
                });
            }
        }
        // A food still in the dish that the request does not ask for is
        // kept, whether or not it was one of the dish's foods: the toast's
        // bread, which the toast also names its buttered bread by, so it
        // was neither matched nor dropped (a quick bread made as toast with
        // its batter poured over, unranked down).
        let requested_key: FxHashSet<String> = items.iter().map(|i| i.phrase.key()).collect();
        for g in &goal.ingredients {
            let part_of_asked = items
                .iter()
                .any(|i| g.starts_with(&format!("{} ", i.label)));
            // Every ingredient of the goal is a food (the FOON's bread and
            // egg also hold things, so `food_label` does not say so).
            // Only a food taken from the kitchen as it is (the bread, not
            // the `soup broth` a ramen's stir names its pot by).
            let from_kitchen = units.iter().any(|u| {
                u.inputs
                    .iter()
                    .any(|o| o.label == *g && o.ingredients.is_empty())
            });
            if from_kitchen
                && !self.utensils.labels.contains(g.as_str())
                && !requested_key.contains(&self.phrase(g).key())
                && !part_of_asked
                && !kept.contains(g)
            {
                kept.push(g.clone());
            }
        }
        let namesakes_dropped = dropped
            .iter()
            .filter(|d| names_food(&dish.dish.label, d))
            // Asked in another form (garlic asked ground, read as its
            // powder: `sweet_powder`), the dish's food is not lost.
            .filter(|d| !items.iter().any(|i| i.asked.as_deref() == Some(d.as_str())))
            .cloned()
            .collect();
        Some(Approximation {
            namesakes_dropped,
            from_nothing,
            late,
            states,
            dangling,
            unreached,
            used_in_cooking,
            dish: dish.spec.clone(),
            dish_units: made.units.len(),
            goal,
            checked,
            substitutions,
            splices,
            dropped,
            kept,
            uncovered,
            coverage,
            state_coverage,
            matched: matches.len(),
            type_score,
            match_score: matches.iter().map(|m| m.2).sum(),
            score: 0.0,
        })
    }

    /// The sub-tree for a requested ingredient the dish lacks: the FOON's
    /// object most like it (label first, then state) that can be had, its
    /// optimal tree with the object substituted, added to the unit that makes
    /// the goal.
    #[allow(clippy::type_complexity)]
    fn splice(
        &self,
        item: &Item,
        units: &[UnitSpec],
        goal: &ObjectSpec,
        kitchen: &mut Vec<ObjectSpec>,
    ) -> Result<(Splice, Vec<UnitSpec>, ObjectSpec, Checked), String> {
        if !item.phrase.known() {
            return Err(format!("the word model does not know '{}'", item.label));
        }
        let mut labels: Vec<(usize, f32)> = self
            .foods
            .iter()
            .enumerate()
            .map(|(k, f)| {
                let s = if item.phrase.words == f.1.words {
                    1.0
                } else {
                    self.sim.score(&item.phrase, &f.1)
                };
                (k, s)
            })
            .collect();
        labels.sort_by(|a, b| b.1.total_cmp(&a.1).then(a.0.cmp(&b.0)));
        let Some(&(top, top_score)) = labels.first() else {
            return Err("the FOON has no food".into());
        };
        if top_score < THRESHOLD {
            return Err(format!(
                "no FOON object within {THRESHOLD}: the nearest is '{}' ({top_score:.2})",
                self.foods[top].0
            ));
        }
        // Only the same food, or one of its kind a cook would swap for it.
        let nearest = self.foods[top].0.clone();
        labels.retain(|&(k, sc)| {
            sc >= THRESHOLD
                && (item.phrase.words == self.foods[k].1.words
                    || category::swappable(&item.label, &self.foods[k].0).is_ok())
                && soft_cheese::donor_fits(&item.label, &self.foods[k].0, &[])
                && !crate::approx::told_apart::another_asked(
                    &self.foods[k].0,
                    &item.label,
                    &item.others,
                )
        });
        if labels.is_empty() {
            let why = category::swappable(&item.label, &nearest)
                .err()
                .unwrap_or_default();
            return Err(format!(
                "no FOON food of its kind: the nearest, '{nearest}', is no substitute ({why})"
            ));
        }
        let f = &self.p.foon;
        let Some(goal_unit) = units
            .iter()
            .rposition(|u| u.outputs.iter().any(|o| adapt::same(o, goal)))
        else {
            return Err("the dish's tree has no unit that makes it".into());
        };
        let mut tried = Vec::new();
        for &(k, score) in labels.iter().take(2) {
            let (label, _, ids) = &self.foods[k];
            // The object in the requested state, or the closest state the
            // FOON knows for it; a plain ingredient before a mixture.
            // Never a dish of its own spliced in as an ingredient (a
            // hamburger sandwich for ground meat, a pot of soup for a can).
            // A food WordNet files as meat, produce, cheese... (bacon the
            // FOON fries as a dish of its own) is an ingredient all the same.
            if category::part(label).is_none()
                && (0..self.dishes().len())
                    .any(|i| self.dishes()[i].dish.label == *label && self.made(i).is_some())
            {
                tried.push(format!(
                    "'{label}' is a dish of the FOON, not an ingredient"
                ));
                continue;
            }
            let mut objs: Vec<(ObjId, f32)> = ids
                .iter()
                .filter(|&&o| self.p.in_kitchen(o) || self.reach.can_make(o))
                // Never the part a cook throws away (the garlic's skin the
                // peel leaves, the peach's stone the cut leaves).
                .filter(|&&o| {
                    !f.object(o)
                        .states()
                        .iter()
                        .any(|&s| waste(f.names.resolve(s)))
                })
                .filter(|&&o| {
                    let states: Vec<&str> = f
                        .object(o)
                        .states()
                        .iter()
                        .map(|&s| f.names.resolve(s))
                        .collect();
                    soft_cheese::donor_fits(&item.label, label, &states)
                        && !spice_root::whole_root(&item.label, &item.states, &states)
                        && !preserved::preserved_for_fresh(&item.label, &item.states, &states)
                })
                .map(|&o| {
                    (
                        o,
                        self.state_score(
                            item,
                            f.object(o).states().iter().map(|&s| f.names.resolve(s)),
                        ),
                    )
                })
                .collect();
            // A piece of produce, meat or an egg joins a dish cut or
            // cracked, not whole in its shell or skin, unless the recipe
            // asks for it whole (an uncracked egg on toast, a whole apple
            // baked in a cake).
            let whole_asked = item.states.iter().any(|s| uncut(s));
            let pieces = category::part(&item.label) == Some("pieces");
            // Asked grated, minced or cut (a nutmeg, a ginger root); never
            // said of a liquid, a fat or a dry good, where such a word is
            // the recipe's noise (`milk (juice)`, `flour (ground)`).
            let cut_asked = !matches!(category::part(&item.label), Some("liquid" | "fat" | "dry"))
                && item.states.iter().any(|s| knife_asked(s));
            // Skin on (`unpeeled`) comes after, even asked whole: a recipe's
            // "whole" banana is one as bought, and a cook peels it.
            let whole = |o: ObjId| {
                let states = f.object(o).states();
                states.iter().any(|&s| f.names.resolve(s) == "unpeeled")
                    || ((pieces && !whole_asked) || cut_asked)
                        && !states.iter().any(|&s| prepared(f.names.resolve(s)))
            };
            // A raw meat or fish the dish never heats comes cooked, where
            // the FOON cooks it (bacon fried for a sandwich, chicken cooked
            // for a salad).
            let cold = cooked_state::served_cold(&item.label, &item.states, units);
            let boiled_egg =
                cold_egg::hard_boiled_wanted(&goal.label, &item.label, &item.states, units);
            let egg_rank = |o: ObjId| {
                let states: Vec<&str> = f
                    .object(o)
                    .states()
                    .iter()
                    .map(|&s| f.names.resolve(s))
                    .collect();
                if boiled_egg {
                    cold_egg::rank(&states)
                } else {
                    0
                }
            };
            let raw = |o: ObjId| {
                cold && !f
                    .object(o)
                    .states()
                    .iter()
                    .any(|&s| cooked(f.names.resolve(s)))
            };
            // A fruit whose skin a cook throws away goes into a blend
            // without it (the orange juiced, not halved with its peel).
            let peel = peel::blends(units) && peel::skin_thrown_away(label);
            let skin_on = |o: ObjId| {
                peel && {
                    let states: Vec<&str> = f
                        .object(o)
                        .states()
                        .iter()
                        .map(|&s| f.names.resolve(s))
                        .collect();
                    !peel::skin_off(&states)
                        && !self
                            .tree_for(o)
                            .is_some_and(|t| peel::peeled_on_the_way(&t))
                }
            };
            // Asked peeled: peeled, or peeled on the way (`asked_peeled`).
            let peel_asked = crate::approx::asked_peeled::wanted(&item.label, &item.states);
            let unpeeled = |o: ObjId| {
                peel_asked && {
                    let states: Vec<&str> = f
                        .object(o)
                        .states()
                        .iter()
                        .map(|&s| f.names.resolve(s))
                        .collect();
                    !states.contains(&"peeled")
                        && !self
                            .tree_for(o)
                            .is_some_and(|t| peel::peeled_on_the_way(&t))
                }
            };
            // Spread out over the donor's tray comes after (`spread`).
            let spread_out = |o: ObjId| {
                spread::spread_out(f.object(o).states().iter().map(|&s| f.names.resolve(s)))
            };
            objs.sort_by(|a, b| {
                let mix = |o: ObjId| !f.object(o).ingredients().is_empty();
                // Then the one whose own tree brings in fewest other foods.
                let others = |o: ObjId| self.other_foods(o, label);
                mix(a.0)
                    .cmp(&mix(b.0))
                    .then(raw(a.0).cmp(&raw(b.0)))
                    .then(egg_rank(a.0).cmp(&egg_rank(b.0)))
                    .then(skin_on(a.0).cmp(&skin_on(b.0)))
                    .then(unpeeled(a.0).cmp(&unpeeled(b.0)))
                    .then(spread_out(a.0).cmp(&spread_out(b.0)))
                    .then(whole(a.0).cmp(&whole(b.0)))
                    .then(b.1.total_cmp(&a.1))
                    .then(others(a.0).cmp(&others(b.0)))
                    .then(a.0.cmp(&b.0))
            });
            if objs.is_empty() {
                tried.push(format!("'{label}' cannot be made from the kitchen"));
            }
            // Asked grated, minced or cut where the FOON has it only whole:
            // taken as the recipe gives it rather than put in whole.
            let before_cut = objs.len();
            if cut_asked {
                objs.retain(|&(o, _)| {
                    f.object(o)
                        .states()
                        .iter()
                        .any(|&s| prepared(f.names.resolve(s)))
                });
            }
            // Asked mashed: only a mash, else as the recipe gives it.
            if before_cut > 0 && item.states.iter().any(|s| mash::asked(&item.label, s)) {
                objs.retain(|&(o, _)| {
                    let states: Vec<&str> = f
                        .object(o)
                        .states()
                        .iter()
                        .map(|&s| f.names.resolve(s))
                        .collect();
                    mash::gives(&states)
                });
                if objs.is_empty() {
                    tried.push(format!("the FOON has no '{label}' mashed"));
                    continue;
                }
            }
            // A citrus asked as its zest: only a grated one (`zest`).
            if before_cut > 0 && crate::approx::zest::asked(&item.label, &item.states) {
                objs.retain(|&(o, _)| {
                    let states = f.object(o).states();
                    crate::approx::zest::gives(states.iter().map(|&s| f.names.resolve(s)))
                });
                if objs.is_empty() {
                    tried.push(format!("the FOON has no '{label}' grated"));
                    continue;
                }
            }
            if objs.is_empty() && before_cut > 0 {
                tried.push(format!(
                    "the FOON has '{label}' only whole, not {}",
                    item.states.join(", ")
                ));
                continue;
            }
            for &(o, _) in objs.iter().take(2) {
                let Some(sub_units) = self.tree_for(o) else {
                    continue;
                };
                // A sub-tree that makes other foods on the way (a peanut
                // butter mix the vanilla is poured into) brings in what no
                // one asked for.
                if self.other_foods(o, label) > 0 {
                    tried.push(format!(
                        "the FOON's tree for '{}' brings in other foods",
                        f.describe(o)
                    ));
                    continue;
                }
                let mut rw = Rewrite::default();
                // A FOON unit that makes the food from another (chopping
                // parsley gives chive) is read as the same motion on the
                // food itself, when the other is of its category: chop the
                // chive as the FOON chops parsley.
                let mut analogy = None;
                if let Some(bad) = sub_units.iter().find(|u| adapt::from_elsewhere(u)) {
                    let kin = bad.inputs.iter().find(|i| {
                        i.ingredients.is_empty()
                            && i.container.is_some()
                            && category::of(&i.label)
                                .zip(category::of(&item.label))
                                .is_some_and(|(a, b)| {
                                    a.category == b.category
                                        && a.category != "dish"
                                        && a.category != "food"
                                })
                    });
                    match kin {
                        Some(k)
                            if sub_units
                                .iter()
                                .filter(|u| adapt::from_elsewhere(u))
                                .count()
                                == 1 =>
                        {
                            rw.replace.insert(k.label.clone(), item.label.clone());
                            analogy = Some(format!("{} like {}", bad.motion, k.label));
                        }
                        _ => {
                            tried.push(format!(
                                "the FOON's tree for '{}' makes it from something else ({})",
                                f.describe(o),
                                bad.motion
                            ));
                            continue;
                        }
                    }
                }
                if item.phrase.words != self.foods[k].1.words {
                    rw.replace.insert(label.clone(), item.label.clone());
                }
                let object = f.object(o).to_spec(&f.names);
                let Some(x) = rw.object(&object) else {
                    continue;
                };
                let before = kitchen.len();
                // The sub-tree's ingredient at hand as its FOON object is; taken
                // back if the splice fails.
                kitchen.extend(self.kitchen_added(&rw));
                let sub_tree = rw.units(&sub_units);
                // A whole vegetable the kitchen gives is cut before it joins
                // a hot dish, as the recipe's own is (`cut_first`).
                let cut = (sub_units.is_empty())
                    .then(|| self.kitchen_cut(item, &x, units))
                    .flatten()
                    .and_then(|(whole, unit, cut)| {
                        kitchen.push(whole);
                        let joined =
                            self.join(item, &cut, &[unit], units, goal, goal_unit, kitchen);
                        if joined.is_none() {
                            kitchen.pop();
                        }
                        joined
                    });
                let cut_units = if cut.is_some() { 1 } else { sub_units.len() };
                let done = cut
                    .or_else(|| self.join(item, &x, &sub_tree, units, goal, goal_unit, kitchen))
                    .map(|(joins, role, u, new_goal, c)| {
                        (
                            Splice {
                                ingredient: item.label.clone(),
                                object: object.clone(),
                                score,
                                units: cut_units,
                                joins,
                                role,
                                analogy: analogy.clone(),
                                given: false,
                            },
                            u,
                            new_goal,
                            c,
                        )
                    });
                match done {
                    Some(d) => return Ok(d),
                    None => {
                        kitchen.truncate(before);
                        tried.push(format!(
                            "splicing '{}' left the tree unexecutable",
                            f.describe(o)
                        ))
                    }
                }
            }
        }
        Err(if tried.is_empty() {
            "no FOON object like it can be made from the kitchen".into()
        } else {
            tried.join("; ")
        })
    }

    /// For a food taken from the kitchen whole (no sub-tree, no cut state):
    /// the FOON's cut of it before it joins a hot dish, if one applies.
    fn kitchen_cut(
        &self,
        item: &Item,
        x: &ObjectSpec,
        units: &[UnitSpec],
    ) -> Option<(ObjectSpec, UnitSpec, ObjectSpec)> {
        if x.states.iter().any(|s| category::cut_state(s)) || !x.ingredients.is_empty() {
            return None;
        }
        let (whole, mut unit, cut) = crate::approx::cut_first::cut_before_joining(
            self.p,
            &item.label,
            &item.states,
            x,
            units,
            |a, b| self.like(a, b),
        )?;
        if self.kitchen.contains(&whole) {
            return Some((whole, unit, cut));
        }
        // Not at hand on the FOON's board: the knife takes it where the
        // kitchen has it.
        for i in unit.inputs.iter_mut().filter(|i| **i == whole) {
            *i = x.clone();
        }
        Some((x.clone(), unit, cut))
    }

    /// Joins `x` (made by `sub_tree`) into the dish: where the dish
    /// combines foods of its role first, then (for want of such a unit) at
    /// the unit that makes the dish. The first join that stays executable:
    /// (the joined unit as `motion → output`, the role, units, goal, check).
    #[allow(clippy::too_many_arguments, clippy::type_complexity)]
    fn join(
        &self,
        item: &Item,
        x: &ObjectSpec,
        sub_tree: &[UnitSpec],
        units: &[UnitSpec],
        goal: &ObjectSpec,
        goal_unit: usize,
        kitchen: &[ObjectSpec],
    ) -> Option<(String, String, Vec<UnitSpec>, ObjectSpec, Checked)> {
        let mut joins: Vec<(usize, String)> = self.join_points(item, units, goal);
        let meat = fry_first::raw_meat(&item.label, &item.states) && !item.fresh;
        fry_first::order(&mut joins, units, meat, item.after_the_fry);
        if !meat && !item.after_the_fry && crate::approx::broth_after_fry::broth(&item.label) {
            crate::approx::broth_after_fry::arrange(&mut joins, units, goal, goal_unit, |m| {
                joining::may_join(m, &item.label)
            });
        }
        if crate::approx::soup_noodle::in_soup(&item.label, goal) {
            crate::approx::soup_noodle::order(&mut joins, units);
        }
        // A topping on the finished dish first, after its cooking.
        let top = item
            .topping
            .then(|| {
                topping::on_top(units, goal, goal_unit, |m| {
                    joining::may_join(m, &item.label)
                })
            })
            .flatten()
            .filter(|t| crate::approx::garnish::after_the_last_heat(units, t.0));
        if let Some(top) = top.clone() {
            joins.retain(|j| j.0 != top.0);
            joins.insert(0, top);
        } else if item.topping
            && let Some((mut u, g)) = crate::approx::garnish::lay_on(units, goal, x)
        {
            // No unit after the last heat takes it: laid on by one of its own.
            u.splice(0..0, sub_tree.iter().cloned());
            if let Some(c) = self.check(&u, &g, kitchen) {
                let joins = format!("{} → {}", u[u.len() - 1].motion, g.label);
                return Some((joins, "end".into(), u, g, c));
            }
        }
        // A binding egg joins the cooked noodles or rice, first.
        let binder_at = item
            .binds
            .then(|| {
                binder::with_cooked_starch(units, goal, goal_unit, |m| {
                    joining::may_join(m, &item.label)
                })
            })
            .flatten();
        let joins_first = binder_at.as_ref().map(|b| b.0);
        if let Some(b) = binder_at {
            joins.retain(|j| j.0 != b.0);
            joins.insert(0, b);
        }
        if joining::may_join(&units[goal_unit].motion, &item.label) {
            joins.push((goal_unit, "end".into()));
        } else if let Some(late) = last_transfer(item, units, goal, goal_unit) {
            // The dish's last unit acts on it alone (a slice, a grind):
            // the last unit that puts something into what becomes the dish.
            if !joins.contains(&late) {
                joins.push(late);
            }
        }
        for (at, anchor) in joins {
            let (rest, new_goal) = if anchor == "end" {
                let mut new_goal = goal.clone();
                if !new_goal.ingredients.contains(&x.label) {
                    new_goal.ingredients.push(x.label.clone());
                }
                let mut rest = units.to_vec();
                let gu = &mut rest[at];
                if !gu.inputs.iter().any(|i| adapt::same(i, x)) {
                    gu.inputs.push(x.clone());
                }
                for out in gu.outputs.iter_mut() {
                    if adapt::same(out, goal) {
                        *out = new_goal.clone();
                    }
                }
                (rest, new_goal)
            } else if item.binds && joins_first == Some(at) {
                binder::join_following(units, goal, at, &anchor, x)
            } else {
                join_beside(units, goal, at, &anchor, x)
            };
            let mut u = sub_tree.to_vec();
            u.extend(rest);
            if let Some(c) = self.check(&u, &new_goal, kitchen) {
                let joined = &units[at];
                let joins = format!(
                    "{} → {}",
                    joined.motion,
                    joined
                        .outputs
                        .iter()
                        .find(|o| !adapt::is_bare(o))
                        .map(|o| o.label.as_str())
                        .unwrap_or("?")
                );
                return Some((joins, anchor, u, new_goal, c));
            }
        }
        None
    }

    /// A requested ingredient the FOON cannot give, taken as the recipe
    /// gives it (the cook has bought it: at hand in a bowl, in its
    /// requested states less the recipe's noise) and joined beside a food
    /// of its role, as a spliced one is. `None` when no join stays
    /// executable.
    fn given(
        &self,
        item: &Item,
        units: &[UnitSpec],
        goal: &ObjectSpec,
        kitchen: &mut Vec<ObjectSpec>,
    ) -> Option<(Splice, Vec<UnitSpec>, ObjectSpec, Checked)> {
        let goal_unit = units
            .iter()
            .rposition(|u| u.outputs.iter().any(|o| adapt::same(o, goal)))?;
        // A cut the recipe asks of a solid food is kept even where no FOON
        // object of its kind has it: a cook has the chive at hand chopped.
        let solid = !matches!(category::part(&item.label), Some("liquid" | "fat" | "dry"));
        let mut states: Vec<String> = item
            .states
            .iter()
            .filter(|s| {
                !self.noise(&item.label, s)
                    || solid && given_prepared(s)
                    || crate::approx::own_grain::bought_form(&item.label, s)
            })
            .map(|s| crate::util::intern::normalize(s).into_owned())
            .collect();
        spice_root::ready_to_season(&item.label, &mut states);
        // A raw meat the dish never heats is at hand cooked, as a cook
        // buys or makes it for a salad or a sandwich.
        if cooked_state::served_cold(&item.label, &item.states, units) {
            states.push("cooked".into());
        }
        if cold_egg::hard_boiled_wanted(&goal.label, &item.label, &item.states, units) {
            states.extend(cold_egg::GIVEN.iter().map(|s| s.to_string()));
        }
        let x = ObjectSpec {
            label: item.label.clone(),
            states,
            ingredients: Vec::new(),
            container: Some("bowl".into()),
        };
        // A whole vegetable is cut before it joins a cooked dish (as given
        // where the cut one cannot join).
        let cut = crate::approx::cut_first::cut_before_joining(
            self.p,
            &item.label,
            &item.states,
            &x,
            units,
            |a, b| self.like(a, b),
        )
        .and_then(|(whole, unit, cut)| {
            // A pumpkin is peeled and seeded before the cut (`rind_seeds`).
            let sub = crate::approx::rind_seeds::prepare(
                self.p,
                &item.label,
                &whole,
                unit,
                |a, b| self.like(a, b),
                |l| self.utensils.labels.contains(l),
            );
            kitchen.push(whole.clone());
            let joined = self.join(item, &cut, &sub, units, goal, goal_unit, kitchen);
            if joined.is_none() {
                kitchen.pop();
            }
            Some((whole, sub.len(), joined?))
        });
        // The splice names the vegetable as the recipe gives it.
        let (x, sub_tree, joined) = match cut {
            Some((whole, n, joined)) => (whole, n, Some(joined)),
            None => {
                kitchen.push(x.clone());
                let joined = self.join(item, &x, &[], units, goal, goal_unit, kitchen);
                (x, 0, joined)
            }
        };
        match joined {
            Some((joins, role, u, g, c)) => Some((
                Splice {
                    ingredient: item.label.clone(),
                    object: x,
                    score: 1.0,
                    units: sub_tree,
                    joins,
                    role,
                    analogy: None,
                    given: true,
                },
                u,
                g,
                c,
            )),
            None => {
                kitchen.pop();
                None
            }
        }
    }

    /// The units where the dish puts in a food of the item's role: the
    /// dish's foods that reach it, those of the item's category first, then
    /// of its part (`category::part`), then by the word model, each at the first unit that puts it into a
    /// mixture; at most three.
    fn join_points(
        &self,
        item: &Item,
        units: &[UnitSpec],
        goal: &ObjectSpec,
    ) -> Vec<(usize, String)> {
        let cat = category::of(&item.label);
        let mut anchors: Vec<(u8, f32, &String)> = goal
            .ingredients
            .iter()
            .filter(|a| **a != item.label)
            .map(|a| {
                let other = category::of(a);
                let rank = match (cat, other) {
                    _ if category::swappable(&item.label, a).is_ok() => 0,
                    (Some(x), Some(y)) if x.category == y.category => 1,
                    // Milk and cream go into the eggs, not the hot pan.
                    (Some(_), Some(y)) if category::dairy(&item.label) && y.category == "egg" => 1,
                    _ if category::part(&item.label)
                        .is_some_and(|p| category::part(a) == Some(p)) =>
                    {
                        2
                    }
                    // A liquid or dry good with none of its part in the
                    // dish goes into the eggs (the batter), not beside the
                    // fat in the hot pan the word model puts nearest.
                    _ if joining::into_the_eggs(&item.label, a) => 3,
                    _ => 4,
                };
                (rank, self.like(&item.label, a), a)
            })
            .collect();
        anchors.sort_by(|a, b| a.0.cmp(&b.0).then(b.1.total_cmp(&a.1)).then(a.2.cmp(b.2)));
        if item.late {
            anchors.sort_by_key(|a| crate::approx::soup_dairy::rank(a.2));
        }
        // Raw meat, fish or egg, and since session 13 any food but a
        // seasoning or cheese (`heated`), joins where the dish then cooks
        // what it joined (not stirred into finished rice, not scraped onto
        // the served ramen): a join so followed by heat first, then the
        // others.
        let needs_cooking = (category::needs_cooking(&item.label)
            || heated::cooked_with_the_dish(&item.label))
            && !item.states.iter().any(|s| cooked(s))
            && !item.fresh
            && !item.late;
        let mut out = Vec::new();
        let passes: &[bool] = if needs_cooking {
            &[true, false]
        } else {
            &[false]
        };
        // The joins the dish then heats first; the others after them, so
        // that where no heated join stays executable the food still joins
        // beside its role rather than at the end (session 13).
        for &raw in passes {
            let mut pass = Vec::new();
            self.join_points_pass(item, units, &anchors, raw, &mut pass);
            for j in pass {
                if !out.iter().any(|x: &(usize, String)| x.0 == j.0) {
                    out.push(j);
                }
            }
        }
        out
    }

    /// One pass of [`Self::join_points`]: with `raw`, only joins after
    /// which the mixture is heated.
    fn join_points_pass(
        &self,
        item: &Item,
        units: &[UnitSpec],
        anchors: &[(u8, f32, &String)],
        raw: bool,
        out: &mut Vec<(usize, String)>,
    ) {
        let unblended = category::kept_out_of_the_blender(&item.label)
            || crate::approx::kept_whole::grain_or_ground_meat(&item.label)
            || item.in_pieces;
        let blends = |u: &UnitSpec| matches!(u.motion.trim_end_matches('*'), "blend" | "puree");
        for &(_, _, a) in anchors {
            // A noodle, a piece of meat or fish, whipped cream: never where
            // the mixture is later blended, but at the first transfer after
            // the blend (the purée poured into the pot), session 13.
            let blended_later = |k: usize| heated::later(units, k, a, blends);
            let holds = |o: &ObjectSpec| o.ingredients.contains(a) && o.ingredients.len() >= 2;
            let after_blend = |k: usize| {
                units[..k]
                    .iter()
                    .any(|u| blends(u) && u.outputs.iter().any(holds))
            };
            // The unit that combines it with something: an output holding it
            // and another food, that no input held already as fully.
            // At a unit that puts one thing into another (`joining`).
            let at = units.iter().enumerate().position(|(k, u)| {
                let combines = u.outputs.iter().any(|o| {
                    holds(o)
                        && u.inputs.iter().all(|i| {
                            !(i.ingredients.contains(a)
                                && i.ingredients.len() >= o.ingredients.len())
                        })
                });
                let place = if unblended {
                    (combines && !blended_later(k))
                        || (u.outputs.iter().any(holds) && after_blend(k) && !blended_later(k))
                } else {
                    combines
                };
                // The walk to the heat last: it is the dearest test.
                joining::may_join(&u.motion, &item.label)
                    && place
                    && (!raw || heated_after(units, k, a))
                    && !(item.fresh && heated_after(units, k, a))
            });
            // Never where a strainer later pours the water off: the
            // ingredient would go down the sink with it (soy sauce into the
            // noodles' boiling water).
            // Only a strainer that takes in this mixture and keeps its food
            // (not the one the drained rice is later poured from into the
            // vegetables' pan).
            let drained = |at: usize| {
                heated::later(units, at, a, |u| {
                    u.outputs.iter().any(|o| {
                        matches!(o.label.as_str(), "strainer" | "colander" | "sieve")
                            && !o.ingredients.is_empty()
                    })
                })
            };
            if let Some(at) = at
                && !drained(at)
                && !out.iter().any(|x: &(usize, String)| x.0 == at)
            {
                out.push((at, a.clone()));
            }
            if out.len() == 3 {
                break;
            }
        }
    }

    /// Foods other than `label` that the object's own tree takes in (not
    /// counting water, salt and oil, which any preparation may use).
    fn other_foods(&self, o: ObjId, label: &str) -> usize {
        let Some(units) = self.tree_for(o) else {
            return usize::MAX;
        };
        let mut seen: FxHashSet<&str> = FxHashSet::default();
        for u in units.iter() {
            for i in &u.inputs {
                if i.ingredients.is_empty()
                    && i.container.is_some()
                    && i.label != label
                    && self.food_label(&i.label)
                    && !matches!(
                        category::of(&i.label).map(|e| e.category.as_str()),
                        Some("water" | "salt" | "vegetable_oil" | "oil" | "fat")
                    )
                {
                    seen.insert(i.label.as_str());
                }
            }
        }
        seen.len()
    }

    /// How close an object's states come to the item's requested states.
    fn state_score<'s>(&self, item: &Item, states: impl Iterator<Item = &'s str>) -> f32 {
        let states: Vec<&str> = states.collect();
        item.states
            .iter()
            .map(|want| {
                states
                    .iter()
                    .map(|s| self.like(s, want))
                    .fold(0.0f32, f32::max)
            })
            .fold(0.0f32, f32::max)
    }

    /// The units that put out food with no food in, as the report names
    /// them: a drop may not add one (dropping the faucet's water leaves
    /// the coffee stirred from a spoon alone).
    fn units_from_nothing(&self, units: &[UnitSpec]) -> FxHashSet<String> {
        units
            .iter()
            .filter(|x| {
                adapt::from_nothing(x, |o| self.is_food(o))
                    || crate::approx::water_alone::makes_from_water(x, |o| self.is_food(o))
            })
            .filter(|x| !tap::draws_water(x, |o| self.is_food(o)))
            .map(motion_and_outputs)
            .collect()
    }

    /// Whether the dish's food `food` may stand for `item` given the states
    /// the dish's units bring it to (`donor_states::fit`).
    fn donor_states_fit(&self, item: &Item, food: &str, units: &[UnitSpec]) -> bool {
        // Only a state the FOON knows for the item can be missed.
        if item.states.iter().all(|s| self.noise(&item.label, s)) {
            return true;
        }
        let mut donor: Vec<String> = Vec::new();
        for o in units.iter().flat_map(|u| u.inputs.iter().chain(&u.outputs)) {
            if o.label == food {
                for s in &o.states {
                    if !donor.contains(s) {
                        donor.push(s.clone());
                    }
                }
            }
        }
        donor_states::fit(
            &item.states,
            &donor,
            |s| self.noise(&item.label, s),
            |a, b| a == b || self.like(a, b) >= THRESHOLD,
        )
    }

    /// Every state the FOON's objects of `label` have (`body`).
    fn label_states(&self, label: &str) -> Vec<String> {
        let f = &self.p.foon;
        let Ok(k) = self.foods.binary_search_by(|x| x.0.as_str().cmp(label)) else {
            return Vec::new();
        };
        let ids = &self.foods[k].2;
        ids.iter()
            .flat_map(|&o| {
                f.object(o)
                    .states()
                    .iter()
                    .map(|&s| f.names.resolve(s).to_string())
            })
            .collect()
    }

    /// Whether the dish's `food` comes cut where `item` is asked ground
    /// (`donor_states::cut_for_ground`): a chopped green onion is no ground
    /// onion, even where the FOON grinds no vegetable.
    fn cut_for_ground(&self, item: &Item, food: &str, units: &[UnitSpec]) -> bool {
        let donor: Vec<String> = units
            .iter()
            .flat_map(|u| u.inputs.iter().chain(&u.outputs))
            .filter(|o| o.label == food)
            .flat_map(|o| o.states.iter().cloned())
            .collect();
        donor_states::cut_for_ground(&item.states, &donor)
    }

    /// Whether an object is or holds food: it has ingredients, or its label
    /// is a food's and no utensil's.
    fn is_food(&self, o: &ObjectSpec) -> bool {
        !o.ingredients.is_empty() || self.food_label(&o.label)
    }

    fn food_label(&self, l: &str) -> bool {
        !self.utensils.labels.contains(l)
            && (self.foods.binary_search_by(|f| f.0.as_str().cmp(l)).is_ok()
                || category::of(l).is_some_and(|e| e.category != "dish"))
            // A food that holds others (a chicken rubbed with spices) is
            // still food; a vessel is none.
            && (!self.containers.contains(l)
                || category::of(l).is_some_and(|e| e.category != "dish"))
    }

    /// Whether a requested state is noise of the recipe: no FOON object of
    /// the ingredient's label or WordNet category has it (`oil` in `juice`,
    /// `sugar` `ground`), so no cook would read it as asked.
    fn noise(&self, label: &str, state: &str) -> bool {
        let (by_label, by_category) = self.states_known.get_or_init(|| {
            let f = &self.p.foon;
            let mut by_label: FxHashMap<String, FxHashSet<String>> = FxHashMap::default();
            let mut by_category: FxHashMap<String, FxHashSet<String>> = FxHashMap::default();
            for o in f.objects() {
                let l = f.names.resolve(o.label());
                let states = o.states().iter().map(|&s| f.names.resolve(s).to_string());
                let cat = category::of(l).map(|e| e.category.clone());
                let mut all: Vec<String> = states.collect();
                if let Some(c) = cat {
                    by_category
                        .entry(c)
                        .or_default()
                        .extend(all.iter().cloned());
                }
                by_label
                    .entry(l.to_string())
                    .or_default()
                    .extend(all.drain(..));
            }
            (by_label, by_category)
        });
        let st = crate::util::intern::normalize(state);
        let has = |m: &FxHashMap<String, FxHashSet<String>>, k: &str| {
            m.get(k).is_some_and(|s| s.contains(st.as_ref()))
        };
        !(has(by_label, label)
            || category::of(label).is_some_and(|e| has(by_category, &e.category)))
    }

    /// Object and state coverage of the requested items by a tree, and each
    /// requested state reached or not.
    fn coverage(
        &self,
        items: &[Item],
        units: &[UnitSpec],
        goal: &ObjectSpec,
    ) -> (f64, f64, Vec<StateReached>) {
        let mut present: FxHashSet<String> = FxHashSet::default();
        let mut states_of: FxHashMap<String, FxHashSet<String>> = FxHashMap::default();
        let mut see = |o: &ObjectSpec| {
            let key = self.phrase(&o.label).key();
            states_of
                .entry(key.clone())
                .or_default()
                .extend(o.states.iter().cloned());
            present.insert(key);
            for i in &o.ingredients {
                present.insert(self.phrase(i).key());
            }
        };
        see(goal);
        for u in units {
            u.inputs.iter().chain(&u.outputs).for_each(&mut see);
        }
        let covered = items
            .iter()
            .filter(|i| present.contains(&i.phrase.key()))
            .count();
        let (mut want, mut got) = (0usize, 0usize);
        let mut states = Vec::new();
        for i in items {
            let have = states_of.get(&i.phrase.key());
            for s in &i.states {
                let reached =
                    have.is_some_and(|h| h.iter().any(|x| x == s || self.like(x, s) >= THRESHOLD));
                let noise = !reached && self.noise(&i.label, s);
                if !noise {
                    want += 1;
                    got += reached as usize;
                }
                states.push(StateReached {
                    ingredient: i.label.clone(),
                    state: s.clone(),
                    reached,
                    noise,
                });
            }
        }
        let share = |a: usize, b: usize| if b == 0 { 1.0 } else { a as f64 / b as f64 };
        (share(covered, items.len()), share(got, want), states)
    }
}

/// The units with `x` joining at unit `at` beside `anchor`: an input there,
/// and an ingredient of every mixture holding the anchor from there on (and
/// of the goal).
fn join_beside(
    units: &[UnitSpec],
    goal: &ObjectSpec,
    at: usize,
    anchor: &str,
    x: &ObjectSpec,
) -> (Vec<UnitSpec>, ObjectSpec) {
    let add = |o: &mut ObjectSpec| {
        if o.ingredients.iter().any(|i| i == anchor) && !o.ingredients.contains(&x.label) {
            o.ingredients.push(x.label.clone());
        }
    };
    let mut rest = units.to_vec();
    for (k, u) in rest.iter_mut().enumerate().skip(at) {
        if k > at {
            u.inputs.iter_mut().for_each(add);
        }
        u.outputs.iter_mut().for_each(add);
    }
    if !rest[at].inputs.iter().any(|i| adapt::same(i, x)) {
        rest[at].inputs.push(x.clone());
    }
    let mut g = goal.clone();
    add(&mut g);
    (rest, g)
}

/// The last unit before `goal_unit` that may take `item` in and puts out a
/// mixture of the dish's foods, with one of those foods as the anchor.
fn last_transfer(
    item: &Item,
    units: &[UnitSpec],
    goal: &ObjectSpec,
    goal_unit: usize,
) -> Option<(usize, String)> {
    (0..goal_unit).rev().find_map(|at| {
        let u = &units[at];
        if !joining::may_join(&u.motion, &item.label) {
            return None;
        }
        u.outputs.iter().find_map(|o| {
            (o.ingredients.len() >= 2)
                .then(|| o.ingredients.iter().find(|i| goal.ingredients.contains(i)))
                .flatten()
                .map(|a| (at, a.clone()))
        })
    })
}

/// Whether, after unit `at`, a unit that heats (cooks, fries, boils,
/// bakes, or turns on the stove or cooker under it) takes in a mixture
/// holding `anchor`.
fn heated_after(units: &[UnitSpec], at: usize, anchor: &str) -> bool {
    heated::after(units, at, anchor, heated::heats)
}

/// A requested state saying the food comes cooked (`cooked`, `fried`,
/// `browned`, `baked`, `smoked`, `cured`): it needs no more heat.
fn cooked(state: &str) -> bool {
    let s = state.trim().to_lowercase();
    [
        "cook", "fried", "brown", "bak", "roast", "grill", "smok", "cure", "boil", "precook",
        "toast", "dried", "hard",
    ]
    .iter()
    .any(|c| s.starts_with(c))
}

/// A state naming the part of a food a cook throws away: its skin, seed,
/// stone, peel, core or shell.
fn waste(state: &str) -> bool {
    matches!(
        state.trim(),
        "skin"
            | "seed"
            | "seeds"
            | "stone"
            | "pit"
            | "peel"
            | "core"
            | "rind"
            | "shell"
            | "eggshell"
            | "stem"
            | "ends"
            | "husk"
            | "bone"
    )
}

/// The sauce a food's name means when the recipe's state is `sauce`:
/// `fish (sauce)` is fish sauce, `oyster (sauce)` oyster sauce, never the
/// fish; `None` for any other state or a name already a sauce's.
fn sauce_of(label: &str, state: &str) -> Option<String> {
    let l = label.trim();
    (state.trim().eq_ignore_ascii_case("sauce") && !l.to_lowercase().ends_with("sauce"))
        .then(|| format!("{l} sauce"))
}

/// A requested state a knife, grater or peeler makes of a food (`chopped`,
/// `minced`, `grated`, `peeled`), never the part thrown away (`seeds`).
fn knife_asked(state: &str) -> bool {
    let s = state.trim();
    category::cut_state(s) && !waste(s) || matches!(s, "grated" | "minced" | "shredded" | "crushed")
}

/// Of a food taken as the recipe gives it, a state the cook makes before
/// it goes in: a knife's, or peeled or mashed.
fn given_prepared(state: &str) -> bool {
    knife_asked(state) || matches!(state.trim(), "peeled" | "mashed")
}

/// A state of a food as it comes, before a knife or a crack: `whole`,
/// `uncracked`, `unpeeled`.
fn uncut(state: &str) -> bool {
    matches!(
        state.trim(),
        "whole" | "uncracked" | "unpeeled" | "in shell" | "raw whole"
    )
}

/// A state a cook brings produce, meat or an egg to before it joins a
/// dish: cut, cracked, mashed, cooked.
fn prepared(state: &str) -> bool {
    category::cut_state(state)
        || matches!(
            state.trim(),
            "cracked"
                | "beaten"
                | "mashed"
                | "grated"
                | "shredded"
                | "minced"
                | "ground"
                | "cooked"
                | "boiled"
                | "fried"
                | "browned"
                | "pureed"
                | "juice"
                | "pieces"
                | "cut in pieces"
        )
}

/// Whether a dish's label names a food: the food's head word is a word of
/// the label or begins one (`instant coffee` in `dalgona coffee`, `lemon`
/// in `lemonade`), a word of at least four letters.
fn names_food(dish: &str, food: &str) -> bool {
    let Some(head) = food.split_whitespace().last() else {
        return false;
    };
    let head = head.trim_end_matches('s');
    head.len() >= 4 && dish.split_whitespace().any(|w| w.starts_with(head))
}

/// A unit as the report names it: `motion → output, output`.
fn motion_and_outputs(u: &UnitSpec) -> String {
    let outputs: Vec<&str> = u.outputs.iter().map(|o| o.label.as_str()).collect();
    format!("{} → {}", u.motion, outputs.join(", "))
}

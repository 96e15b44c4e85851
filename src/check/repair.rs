//! Repairing a tree written elsewhere, one fault at a time, with the
//! smallest fix drawn from the tree itself or from the FOON:
//!
//! * an input that differs from an earlier output only in spelling is
//!   written as that output;
//! * an input only a later unit makes: that unit moves before it;
//! * a repeated unit, or one whose outputs nothing needs, is dropped;
//!   unless it puts an object into a container without writing the object
//!   there, and a later unit takes it from there: then it is written; or
//!   unless a later unit makes an object of a label it makes from no input
//!   of that label: then its object is that unit's input; or unless it
//!   works on an object where it is (the avocado's stone removed) and a
//!   later unit takes that object as it came in: then that unit takes its
//!   output;
//! * an ingredient that appears from no input gets its input (the object of
//!   that label the tree already has, else a plain one at hand); unless an
//!   earlier unit made all of them into one product in its container: then
//!   that container ([`crate::check::repair_serve`]);
//! * an ingredient that vanishes is kept in the output (and in the later
//!   units that take it);
//! * an input neither the kitchen has nor an earlier unit makes (with a
//!   kitchen): the FOON's optimal sub-tree that makes it, found by the
//!   exact search with the kitchen and the tree's objects available;
//! * a motion nobody knows, written like a known one (`cutting`), is
//!   written as that one; else as the FOON's motion that makes this unit's
//!   changes, nearest in meaning ([`crate::check::repair_motion`]);
//! * an input only a later unit makes, where that unit can run only after
//!   this one (an order cycle): the later unit no longer makes it (and is
//!   dropped if it then makes nothing);
//! * a container whose contents no output holds is written among the
//!   outputs with what it holds.
//!
//! After each fix the tree is checked again; a fault no fix removes is left
//! and stays in the re-check.

// Fix messages quote objects cut short, as the faults do.
use crate::check::describe::brief as describe;
use crate::check::repair_motion::nearest_by_meaning;
use crate::check::repair_state::mend_state;
use crate::check::spelling::{compact, object_key, phrase_key, tidied};
use crate::check::transitions::Implausible;
use crate::check::tree::{Context, Detail, Fault, FaultKind, TreeCheck, check, motion_of};
use crate::check::{
    repair_added_twice, repair_blend, repair_blend_all_held, repair_blend_first,
    repair_blend_in_blender, repair_blend_merge, repair_blend_whole, repair_blended_once,
    repair_cut_manner, repair_drink, repair_emptied_vessel, repair_fill, repair_from_nothing,
    repair_fused, repair_gained_contents, repair_hand_back_last, repair_idle_move, repair_joined,
    repair_kept_vessel, repair_lab_state, repair_last_noop, repair_noop, repair_not_food,
    repair_one_vessel, repair_open_first, repair_own_part, repair_own_share, repair_placed_twice,
    repair_poured_again, repair_poured_contents, repair_prepare_first, repair_put_in,
    repair_requested, repair_restate, repair_scoop, repair_serve, repair_skin, repair_split_work,
    repair_stale, repair_stirred_in, repair_straight_in, repair_taken_again, repair_taken_as_two,
    repair_toolless_cut, repair_transfer, repair_unfold_state, repair_used_up, repair_wash_first,
    repair_wash_water, repair_washed_food, repair_worked_vessel,
};
use crate::format::unit_list::ListedUnit;
use crate::load::TreeFile;
use crate::model::graph::Foon;
use crate::model::object::{ObjId, ObjectSpec};
use crate::model::problem::Problem;
use crate::search::exact::{cost::UnitCount, optimal};
use crate::search::reachability::Reachability;
use crate::util::intern::normalize;
use rustc_hash::FxHashSet;

/// The most fixes one repair makes: each is followed by a check of the
/// whole tree, so this bounds the time a huge tree takes; what is left is
/// in the re-check.
pub const MAX_FIXES: usize = 1000;

/// A tree with more faults than this is not repaired (`check --repair`
/// refuses it, status 2): each fix is followed by a check of the whole tree,
/// so the time grows with the faults times the fixes (docs/limits.md).
pub const MAX_REPAIR_FAULTS: usize = 8_000;

/// One fix made.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Fix {
    /// The unit fixed (its index in the tree as it was then).
    pub unit: usize,
    /// The line the unit was read from (0 for a unit the repair added).
    pub line: usize,
    /// The kind of fault fixed.
    pub kind: FaultKind,
    /// What was done.
    pub fix: String,
    /// Why: the fault.
    pub reason: String,
}

/// A repaired tree.
#[derive(Clone, Debug)]
pub struct Repair {
    /// The check of the tree as read.
    pub before: TreeCheck,
    /// The repaired tree (lines: where each unit was read, 0 if added).
    pub tree: TreeFile,
    /// Its check.
    pub check: TreeCheck,
    /// Every fix, in the order made.
    pub fixes: Vec<Fix>,
    /// Objects rewritten by a fix of their states (before, after), in the
    /// order made: the goal so rewritten is still the goal.
    pub renamed: Vec<(ObjectSpec, ObjectSpec)>,
    /// Fruits still blended in their skin, with why (the checker's rules
    /// do not see them; the repair says so).
    pub in_skin: Vec<repair_skin::InSkin>,
}

impl Repair {
    /// The repaired tree's goal is another object than the tree's as read
    /// (with no goal given, each is its last unit's output): a fix dropped
    /// or moved the unit that made it.
    pub fn goal_changed(&self) -> bool {
        match (&self.before.goal, &self.check.goal) {
            (Some(a), Some(b)) => {
                let mut key = object_key(a);
                for (x, y) in &self.renamed {
                    if object_key(x) == key {
                        key = object_key(y);
                    }
                }
                key != object_key(b)
            }
            (Some(_), None) => true,
            _ => false,
        }
    }

    /// The repair worked: no fault is left and the goal is the one the tree
    /// as read had.
    pub fn succeeded(&self) -> bool {
        self.check.sound() && !self.goal_changed() && !self.tree.units.is_empty()
    }
}

/// The FOON the repairs draw from, with the checker's context.
#[derive(Clone, Copy, Debug)]
pub struct RepairContext<'a> {
    /// The checker's context (model, lists, kitchen, goal).
    pub cx: Context<'a>,
    /// The FOON the sub-trees come from.
    pub foon: &'a Foon,
    /// The motions the FOON and the motion list know, for renaming.
    pub known_motions: &'a [String],
    /// The ingredients a recipe asks for, as it gives them (none without
    /// `--recipe`): one the tree never uses joins its last blend.
    pub wanted: &'a [ObjectSpec],
}

/// Repairs `t`.
pub fn repair(t: &TreeFile, rc: RepairContext) -> Repair {
    let before = check(t, rc.cx);
    let mut fixes = Vec::new();
    for (k, defects) in t.defects.iter().enumerate() {
        for d in defects {
            fixes.push(Fix {
                unit: k,
                line: t.lines.get(k).copied().unwrap_or(0),
                kind: FaultKind::Form,
                fix: "written without it".to_string(),
                reason: d.clone(),
            });
        }
    }
    let mut tree = TreeFile {
        defects: vec![Vec::new(); t.units.len()],
        ..t.clone()
    };
    // A fault is tried at most this often (a fix may bring it back in
    // another place, under the same words), and the rounds are bounded.
    const TRIES: u32 = 3;
    let mut tried: rustc_hash::FxHashMap<String, u32> = Default::default();
    let rounds = (4 * t.units.len() + 16).min(MAX_FIXES);
    let mut c = check(&tree, rc.cx);
    let mut renamed = Vec::new();
    // First, so that a blend that never blends is not dropped as a unit
    // nothing needs with its product bought; again last, for blends the
    // fixes left changing nothing.
    repair_blend::make_blends_blend(&mut tree, &mut c, rc, &mut fixes, &mut renamed);
    repair_noop::hand_back_states(&mut tree, &mut c, rc, &mut fixes);
    // Before the rounds, so that they mend the change the unit is then
    // seen to make (seasonings written as the beet's states).
    repair_from_nothing::wire_what_it_works(&mut tree, &mut c, rc, &mut fixes);
    // A wash of food no input is: the food goes in (cases 08 and 20).
    repair_washed_food::wash_the_food(&mut tree, &mut c, rc, &mut fixes);
    for _ in 0..rounds {
        let mut fixed = false;
        // Fixes that join the tree up come first; drops last, since a unit
        // nothing needs may be needed once its outputs are matched.
        let mut order: Vec<&crate::check::tree::Fault> = c.faults.iter().collect();
        // Units nothing needs go from the last: joining a late one up (its
        // moved object written) may make the earlier ones needed again.
        order.sort_by_key(|f| {
            let p = priority(&f.detail);
            (
                p,
                if f.detail == Detail::Unneeded {
                    usize::MAX - f.unit
                } else {
                    f.unit
                },
            )
        });
        for f in order {
            // Once units nothing needs are being dropped, the others of the
            // round are dropped too, from the last (the earlier ones keep
            // their places): dropping a unit nothing needs makes no other
            // needed, and a re-check after each drop was quadratic in a
            // tree of such units. Any other fix ends the round.
            if fixed && f.detail != Detail::Unneeded {
                break;
            }
            let n = tried.entry(f.message.clone()).or_default();
            if *n >= TRIES {
                continue;
            }
            *n += 1;
            let line = tree.lines.get(f.unit).copied().unwrap_or(0);
            let units = tree.units.len();
            if let Some(fix) = apply(&mut tree, f, rc, &mut renamed) {
                fixes.push(Fix {
                    unit: f.unit,
                    line,
                    kind: f.kind,
                    fix,
                    reason: f.message.clone(),
                });
                fixed = true;
                let dropped = f.detail == Detail::Unneeded && tree.units.len() < units;
                if !dropped {
                    break;
                }
            }
        }
        if !fixed {
            break;
        }
        c = check(&tree, rc.cx);
    }
    repair_blend::make_blends_blend(&mut tree, &mut c, rc, &mut fixes, &mut renamed);
    // Before the units that change nothing go: a pour the blend's product
    // reaches only through a restated pour lets that pour go once the
    // serving pour takes the product.
    // A vessel bought holding what the tree's own vessel holds (case 22).
    repair_one_vessel::fill_one_vessel(&mut tree, &mut c, rc, &mut fixes);
    repair_stale::take_the_product(&mut tree, &mut c, rc, &mut fixes);
    repair_noop::wire_around(&mut tree, &mut c, rc, &mut fixes);
    repair_last_noop::drop_last_restatement(&mut tree, &mut c, rc, &mut fixes);
    // Once the units that change nothing are gone (a pour of the blender
    // into itself would restate the part blend's vessel, needed by none).
    repair_blend_whole::blend_the_whole(&mut tree, &mut c, rc, &mut fixes, &mut renamed);
    // A product made of part of the blender's contents (case 20's honey).
    repair_blend_all_held::blend_all_held(&mut tree, &mut c, rc, &mut fixes, &mut renamed);
    // One food bought as two for one unit (case 20's yogurt).
    repair_taken_as_two::take_one(&mut tree, &mut c, rc, &mut fixes);
    repair_blend_first::blend_into_the_product(&mut tree, &mut c, rc, &mut fixes);
    repair_added_twice::add_once(&mut tree, &mut c, rc, &mut fixes);
    repair_taken_again::take_once(&mut tree, &mut c, rc, &mut fixes);
    repair_wash_water::wash_with_water(&mut tree, &mut c, rc, &mut fixes);
    repair_split_work::split_the_work(&mut tree, &mut c, rc, &mut fixes);
    repair_toolless_cut::keep_the_cut(&mut tree, &mut c, rc, &mut fixes, &mut renamed);
    repair_stirred_in::work_it_once(&mut tree, &mut c, rc, &mut fixes);
    repair_poured_again::pour_once(&mut tree, &mut c, rc, &mut fixes, &mut renamed);
    repair_requested::add_the_requested(&mut tree, &mut c, rc, &mut fixes, &mut renamed);
    repair_prepare_first::prepare_first(&mut tree, &mut c, rc, &mut fixes);
    repair_skin::peel_before_blend(&mut tree, &mut c, rc, &mut fixes);
    repair_restate::fold_restatements(&mut tree, &mut c, rc, &mut fixes);
    repair_put_in::put_in_once(&mut tree, &mut c, rc, &mut fixes);
    repair_placed_twice::place_once(&mut tree, &mut c, rc, &mut fixes);
    repair_fill::merge_fills(&mut tree, &mut c, rc, &mut fixes);
    repair_open_first::open_before_the_work(&mut tree, &mut c, rc, &mut fixes);
    repair_scoop::scoop_the_flesh(&mut tree, &mut c, rc, &mut fixes);
    repair_wash_first::wash_before_work(&mut tree, &mut c, rc, &mut fixes);
    repair_used_up::take_once(&mut tree, &mut c, rc, &mut fixes);
    repair_hand_back_last::hand_back_and_drop(&mut tree, &mut c, rc, &mut fixes);
    repair_blended_once::blend_once(&mut tree, &mut c, rc, &mut fixes, &mut renamed);
    repair_poured_contents::give_what_it_put_in(&mut tree, &mut c, rc, &mut fixes);
    repair_straight_in::move_straight_in(&mut tree, &mut c, rc, &mut fixes);
    repair_gained_contents::take_the_filled_vessel(&mut tree, &mut c, rc, &mut fixes);
    // A board given foods the move put in the bowl; a move restating the
    // cut's board (case 21).
    repair_gained_contents::keep_the_vessel_as_it_came(&mut tree, &mut c, rc, &mut fixes);
    repair_idle_move::fold_idle_moves(&mut tree, &mut c, rc, &mut fixes);
    repair_drink::blend_the_drink(&mut tree, &mut c, rc, &mut fixes, &mut renamed);
    repair_blend_merge::move_for_the_later_blend(&mut tree, &mut c, rc, &mut fixes);
    repair_blend_merge::merge_idle_blends(&mut tree, &mut c, rc, &mut fixes);
    repair_not_food::take_out_non_foods(&mut tree, &mut c, rc, &mut fixes);
    repair_own_part::part_of_the_food(&mut tree, &mut c, rc, &mut fixes);
    // A blend with nothing to blend in, moved on into the blender, is the
    // later blend's work (case 15's banana).
    repair_blend_in_blender::blend_in_the_blender(&mut tree, &mut c, rc, &mut fixes, &mut renamed);
    // A vessel emptied into another comes out empty (case 20's bowl), and
    // then a topping of what went in takes its own share.
    repair_emptied_vessel::empty_into(&mut tree, &mut c, rc, &mut fixes);
    repair_own_share::take_own_share(&mut tree, &mut c, rc, &mut fixes);
    // A food at hand in a vessel kept for another kind (case 11's vanilla).
    repair_kept_vessel::take_from_its_vessel(&mut tree, &mut c, rc, &mut fixes);
    // A pour that only writes what the vessel held into the food (case 22).
    crate::check::repair_poured_nothing::drop_pours_of_nothing(&mut tree, &mut c, rc, &mut fixes);
    let in_skin = repair_skin::left_in_skin(&tree, rc);
    Repair {
        before,
        tree,
        check: c,
        fixes,
        renamed,
        in_skin,
    }
}

/// The order fixes are tried in.
fn priority(d: &Detail) -> u8 {
    match d {
        Detail::Spelling { .. } => 0,
        Detail::Later { .. } => 1,
        // A state mended (an ingredient written as a state, above all)
        // before the conservation fixes read the objects.
        Detail::Malformed(_)
        | Detail::UnknownMotion(_)
        | Detail::Change(Implausible::State { .. })
        | Detail::Change(Implausible::NoTool { .. }) => 2,
        Detail::Vanishes { .. } => 3,
        Detail::Appears { .. } => 4,
        Detail::Missing { .. } => 5,
        Detail::Repeat(_) => 6,
        Detail::Unneeded => 7,
        _ => 8,
    }
}

/// Applies the fix for one fault, if there is one; says what it did.
fn apply(
    t: &mut TreeFile,
    f: &Fault,
    rc: RepairContext,
    renamed: &mut Vec<(ObjectSpec, ObjectSpec)>,
) -> Option<String> {
    let (k, d) = (f.unit, &f.detail);
    match d {
        Detail::Spelling {
            input,
            earlier,
            output,
        } => {
            let slot = t.units[k].input_nodes.get_mut(*input)?;
            let was = describe(slot);
            *slot = output.clone();
            Some(format!(
                "wrote the input {was} as unit {}'s output {}",
                earlier + 1,
                describe(output)
            ))
        }
        Detail::Later { maker, .. }
            if *maker > k
                && let Some(n) = reorder(t) =>
        {
            Some(format!(
                "moved {} so that each unit comes after the units that make its inputs",
                crate::util::words::count(n, "unit")
            ))
        }
        Detail::Later { maker, input } if *maker > k => {
            let m = *maker;
            match feeders(t, k, m) {
                // The later unit and the units between that feed it need
                // nothing unit k makes: they all move before it, in order.
                Some(moved) => {
                    let n = moved.len();
                    for (j, &from) in moved.iter().enumerate() {
                        move_unit(t, from, k + j);
                    }
                    Some(if n == 1 {
                        format!("moved unit {} before unit {}", m + 1, k + 1)
                    } else {
                        format!(
                            "moved unit {} and the {} it needs before unit {}",
                            m + 1,
                            crate::util::words::count(n - 1, "unit"),
                            k + 1
                        )
                    })
                }
                // An order cycle: unit m runs only after unit k, yet makes
                // what unit k needs. No order mends it; the object must be
                // there before unit k, so unit m does not make it.
                None => {
                    let key = object_key(input);
                    t.units[m].output_nodes.retain(|o| object_key(o) != key);
                    let why = format!(
                        "unit {} needs {}, which only unit {} makes, and unit {} can run only after unit {} (it takes what unit {} makes): an order cycle, so the object must be there before unit {}",
                        k + 1,
                        describe(input),
                        m + 1,
                        m + 1,
                        k + 1,
                        k + 1,
                        k + 1
                    );
                    Some(if t.units[m].output_nodes.is_empty() {
                        let motion = t.units[m].motion_node.clone();
                        remove_unit(t, m);
                        format!("dropped unit {} ({motion}): {why}", m + 1)
                    } else {
                        format!(
                            "dropped {} from unit {}'s outputs: {why}",
                            describe(input),
                            m + 1
                        )
                    })
                }
            }
        }
        Detail::Later { maker, input } if *maker == k => {
            // The unit lists the object among its inputs and its outputs
            // alike: it passes through. The input is kept (dropping it had
            // the unit conjure what it takes: a cored pear from nothing);
            // the unit no longer writes it among what it makes, so it is
            // there before, as the tree takes it.
            let key = object_key(input);
            let outs = &t.units[k].output_nodes;
            let kept = outs.iter().filter(|o| object_key(o) != key).count();
            if kept == outs.len() {
                return None;
            }
            if kept == 0
                && let Some(why) = made_here(t, k, input, rc)
            {
                return Some(why);
            }
            let outs = &mut t.units[k].output_nodes;
            if kept == 0 {
                // It gives back only what it took: a unit that changes
                // nothing, dropped; later units take the object from where
                // it was.
                let motion = t.units[k].motion_node.clone();
                remove_unit(t, k);
                return Some(format!(
                    "dropped unit {} ({motion}), which gives back only {} as it took it",
                    k + 1,
                    describe(input)
                ));
            }
            outs.retain(|o| object_key(o) != key);
            Some(format!(
                "dropped from its outputs {}, which it takes as it is",
                describe(input)
            ))
        }
        Detail::Malformed(o) => {
            let key = object_key(o);
            let tidy = tidied(o);
            for u in &mut t.units {
                for x in u.input_nodes.iter_mut().chain(u.output_nodes.iter_mut()) {
                    if object_key(x) == key {
                        *x = tidy.clone();
                    }
                }
            }
            Some(format!(
                "wrote {} as {} throughout",
                describe(o),
                describe(&tidy)
            ))
        }
        Detail::Unneeded if let Some(why) = write_moved_output(t, k) => Some(why),
        Detail::Unneeded if let Some(why) = take_changed_object(t, k) => Some(why),
        Detail::Unneeded if let Some(why) = rewire_changed_object(t, k) => Some(why),
        Detail::Unneeded if let Some(why) = feed_the_only_step(t, k, rc) => Some(why),
        Detail::Unneeded if let Some(why) = rewire_past_the_work(t, k, rc) => Some(why),
        // The last unit stays: a repair never leaves an empty tree, which
        // would read as a tree with nothing wrong.
        Detail::Repeat(_) | Detail::Unneeded if t.units.len() > 1 => {
            let motion = t.units[k].motion_node.clone();
            remove_unit(t, k);
            Some(format!("dropped unit {} ({motion})", k + 1))
        }
        // Every ingredient of that output that appears from no input gets
        // its input in one fix, and every one of that input that vanishes
        // is kept in one fix: one fix per ingredient, each followed by a
        // check of the whole tree, was quadratic in a unit's ingredients.
        Detail::Appears { ingredient, output } => {
            let u = &t.units[k];
            let had = pool(&u.input_nodes);
            let appearing = missing_from(
                u.output_nodes
                    .get(*output)
                    .map_or(&[][..], |o| &o.ingredients[..]),
                &had,
                ingredient,
            );
            if rc.cx.goal.is_none()
                && let Some(why) =
                    repair_serve::pour_the_product(t, k, *output, &appearing, renamed)
            {
                return Some(why);
            }
            if let Some(why) =
                repair_fused::split_fused_label(&mut t.units, k, &appearing, rc.cx.model)
            {
                return Some(why);
            }
            if let Some(why) = repair_joined::join_label_and_state(&mut t.units, k, &appearing) {
                return Some(why);
            }
            let before = existing_objects(t, k);
            let added: Vec<ObjectSpec> = appearing
                .iter()
                .map(|ing| {
                    before
                        .get(&phrase_key(ing))
                        .cloned()
                        .unwrap_or_else(|| ObjectSpec {
                            label: ing.clone(),
                            ..ObjectSpec::default()
                        })
                })
                .collect();
            let d = named(&added.iter().map(describe).collect::<Vec<_>>(), "input");
            t.units[k].input_nodes.extend(added);
            Some(format!("added {d}"))
        }
        Detail::Vanishes { ingredient, input } => {
            let inp = t.units[k].input_nodes.get(*input)?;
            let label = phrase_key(&inp.label);
            let outs = &t.units[k].output_nodes;
            // A blend's product that lists what it is made of takes in what
            // the blender held (the sweetener into the smoothie), rather
            // than the blender keeping it after the blend.
            let had = pool(&t.units[k].input_nodes);
            let product = rc
                .cx
                .model
                .makes_products(&motion_of(&t.units[k]))
                .then(|| {
                    outs.iter().position(|o| {
                        !had.contains(&phrase_key(&o.label)) && !o.ingredients.is_empty()
                    })
                })
                .flatten();
            // A move's vessel that receives (the blender the bowls are
            // poured into) takes what a source bowl held, rather than a
            // bowl holding every source bowl's food written after the pour.
            let moves = rc.cx.model.mostly_moves(&motion_of(&t.units[k]));
            let into = || {
                outs.iter().position(|o| {
                    moves
                        && !o.ingredients.is_empty()
                        && o.container.is_none()
                        && phrase_key(&o.label) != label
                        && t.units[k]
                            .input_nodes
                            .iter()
                            .any(|i| phrase_key(&i.label) == phrase_key(&o.label))
                })
            };
            let Some(j) = product
                .or_else(|| outs.iter().position(|o| phrase_key(&o.label) == label))
                .or_else(into)
            else {
                return repair_worked_vessel::keep_in_worked_food(t, k, *input, renamed)
                    .or_else(|| keep_container(t, k, *input));
            };
            let kept = missing_from(&inp.ingredients, &pool(outs), ingredient);
            let old = outs[j].clone();
            let mut new = old.clone();
            new.ingredients.extend(kept.iter().cloned());
            t.units[k].output_nodes[j] = new.clone();
            // The object, so kept whole, is the same object (the goal too).
            renamed.push((old.clone(), new.clone()));
            let key = object_key(&old);
            for u in &mut t.units[k + 1..] {
                for i in &mut u.input_nodes {
                    if object_key(i) == key {
                        *i = new.clone();
                    }
                }
            }
            Some(format!(
                "kept {} in the output {}, and in the later units that take it",
                named(&kept, "ingredient"),
                describe(&new)
            ))
        }
        Detail::Missing { input } => {
            let units = foon_subtree(t, k, input, rc)?;
            let n = units.len();
            for (j, u) in units.into_iter().enumerate() {
                insert_unit(t, k + j, u);
            }
            Some(format!(
                "inserted before it the FOON's optimal sub-tree for {} ({})",
                describe(input),
                crate::util::words::count(n, "unit")
            ))
        }
        Detail::UnknownMotion(m) => {
            if let Some(known) = nearest_motion(m, rc.known_motions) {
                t.units[k].motion_node = known.clone();
                return Some(format!("wrote the motion `{m}` as `{known}`"));
            }
            let c = nearest_by_meaning(&t.units[k], m, rc.known_motions, rc.cx.model, rc.foon)?;
            t.units[k].motion_node = c.motion.clone();
            let meaning = if c.similarity > 0.0 {
                format!(", the nearest in meaning (similarity {:.2})", c.similarity)
            } else {
                String::new()
            };
            Some(format!(
                "wrote the motion `{m}` as `{}`: of the {} motions the FOON uses, one under which the FOON makes every change of this unit, and whose units take the most of this unit's input labels ({} of {}){meaning}",
                c.motion, c.weighed, c.labels, c.input_labels
            ))
        }
        Detail::Change(Implausible::Succession { .. }) => {
            let x = f.object.as_ref()?;
            repair_transfer::unfold_made_move(t, k, x, rc.cx.model)
                .or_else(|| repair_transfer::bridge_with_place(t, k, x, rc.cx.model))
        }
        Detail::Change(Implausible::Move)
            if !rc
                .cx
                .model
                .moves_things(&normalize(&t.units[k].motion_node)) =>
        {
            repair_transfer::unfold_folded_move(t, k, f.object.as_ref()?, rc.cx.model)
        }
        Detail::Change(Implausible::Fill)
            if !rc
                .cx
                .model
                .fills_things(&normalize(&t.units[k].motion_node)) =>
        {
            repair_transfer::unfold_folded_fill(t, k, f.object.as_ref()?, rc.cx.model)
        }
        Detail::Change(Implausible::State { state, .. }) => {
            let x = f.object.as_ref()?;
            mend_state(t, k, x, state, rc.cx.model, renamed)
                .or_else(|| repair_unfold_state::unfold_the_work(t, k, x, state, rc))
                .or_else(|| repair_lab_state::name_by_the_lab(t, k, x, state, rc.cx.model, renamed))
                .or_else(|| repair_cut_manner::name_the_cut(t, k, x, state, rc.cx.model, renamed))
        }
        Detail::Change(Implausible::NoTool { tool, .. }) => {
            // The tree's own knife, as an earlier unit left it or as one
            // took it, else one at hand.
            let before = existing_objects(t, k);
            let mut found: Vec<&ObjectSpec> = before
                .iter()
                .filter(|(key, _)| crate::check::tree::is_tool(key, tool))
                .map(|(_, o)| o)
                .collect();
            found.sort_by_key(|o| (phrase_key(&o.label) != *tool, o.label.clone()));
            let o = found.first().map_or_else(
                || ObjectSpec {
                    label: tool.clone(),
                    ..ObjectSpec::default()
                },
                |o| (*o).clone(),
            );
            let motion = t.units[k].motion_node.clone();
            let d = describe(&o);
            t.units[k].input_nodes.push(o);
            Some(format!(
                "added {d} as an input: the FOON's units of `{motion}` take one"
            ))
        }
        _ => None,
    }
}

/// Unit `k` nothing needs puts an object into a container (an input of
/// that label, an output container holding it) but does not write the
/// object in its new place, and a later unit takes it there, from nowhere:
/// the object is written among unit `k`'s outputs, as the FOON writes a
/// unit that moves an object (the container holding it, and it in the
/// container). Says what it did, or `None` when no later unit takes such
/// an object.
fn write_moved_output(t: &mut TreeFile, k: usize) -> Option<String> {
    let made = outputs_of(t);
    let u = &t.units[k];
    let states = |o: &ObjectSpec| -> Vec<String> {
        let mut v: Vec<String> = o.states.iter().map(|s| phrase_key(s)).collect();
        v.sort();
        v
    };
    let moved = |x: &ObjectSpec| -> bool {
        let Some(c) = x.container.as_deref().map(phrase_key) else {
            return false;
        };
        let label = phrase_key(&x.label);
        let holds = u.output_nodes.iter().any(|o| {
            phrase_key(&o.label) == c && o.ingredients.iter().any(|i| phrase_key(i) == label)
        });
        let was = u.input_nodes.iter().any(|i| {
            phrase_key(&i.label) == label
                && states(i) == states(x)
                && i.container.as_deref().map(phrase_key) != Some(c.clone())
        });
        holds && was && !made.contains(&object_key(x))
    };
    let (i, x) = t.units[k + 1..].iter().enumerate().find_map(|(j, v)| {
        v.input_nodes
            .iter()
            .find(|x| moved(x))
            .map(|x| (k + 1 + j, x.clone()))
    })?;
    let why = format!(
        "wrote {} among its outputs: it puts that object there, and unit {} takes it from there, which no unit made",
        describe(&x),
        i + 1
    );
    t.units[k].output_nodes.push(x);
    Some(why)
}

/// Unit `k` nothing needs makes an object of some label, and a later unit
/// makes an object of that label from no input of it (`beet (sliced,
/// garlic)` out, only `bowl {beet}` in), with no unit between making one:
/// the later unit changes unit `k`'s object, which is written among its
/// inputs (the FOON writes an object that changes as an input and an
/// output). Says what it did, or `None`.
fn take_changed_object(t: &mut TreeFile, k: usize) -> Option<String> {
    let labels = |v: &[ObjectSpec]| -> FxHashSet<String> {
        v.iter().map(|o| phrase_key(&o.label)).collect()
    };
    for i in k + 1..t.units.len() {
        let ins = labels(&t.units[i].input_nodes);
        for o in &t.units[i].output_nodes {
            let label = phrase_key(&o.label);
            if ins.contains(&label) {
                continue;
            }
            let latest = t.units[..i]
                .iter()
                .rposition(|u| u.output_nodes.iter().any(|x| phrase_key(&x.label) == label));
            if latest != Some(k) {
                continue;
            }
            let x = t.units[k]
                .output_nodes
                .iter()
                .rev()
                .find(|x| phrase_key(&x.label) == label)?
                .clone();
            let why = format!(
                "wrote its output {} among the inputs of unit {}, which makes {} from no {}: the object it changes",
                describe(&x),
                i + 1,
                describe(o),
                o.label
            );
            t.units[i].input_nodes.push(x);
            return Some(why);
        }
    }
    None
}

/// Every object some unit of the tree makes, by its key.
fn outputs_of(t: &TreeFile) -> FxHashSet<crate::check::spelling::ObjectKey> {
    t.units
        .iter()
        .flat_map(|u| u.output_nodes.iter().map(object_key))
        .collect()
}

/// Unit `k` nothing needs changes an object (the banana peeled), and a
/// later unit takes an object of that label that no unit makes (the banana
/// as bought, chopped in its skin), with no unit between making one: the
/// later unit takes unit `k`'s object instead, rather than unit `k` being
/// dropped with the work it did. Says what it did, or `None`.
fn rewire_changed_object(t: &mut TreeFile, k: usize) -> Option<String> {
    let made = outputs_of(t);
    let u = &t.units[k];
    for o in &u.output_nodes {
        let label = phrase_key(&o.label);
        // Only an object this unit changes: one of its inputs of the label
        // differs from it.
        let changed = u
            .input_nodes
            .iter()
            .any(|i| phrase_key(&i.label) == label && object_key(i) != object_key(o));
        if !changed {
            continue;
        }
        for i in k + 1..t.units.len() {
            // A container holding what this one does not is another vessel.
            let holds_all = |x: &ObjectSpec| {
                x.ingredients
                    .iter()
                    .all(|g| o.ingredients.iter().any(|h| phrase_key(h) == phrase_key(g)))
            };
            let Some(j) = t.units[i].input_nodes.iter().position(|x| {
                phrase_key(&x.label) == label && !made.contains(&object_key(x)) && holds_all(x)
            }) else {
                continue;
            };
            let between = t.units[k + 1..i]
                .iter()
                .any(|w| w.output_nodes.iter().any(|x| phrase_key(&x.label) == label));
            if between {
                break;
            }
            let o = o.clone();
            let old = std::mem::replace(&mut t.units[i].input_nodes[j], o.clone());
            return Some(format!(
                "unit {} takes {} from unit {} instead of {} from no unit: the object unit {} changed",
                i + 1,
                describe(&o),
                k + 1,
                describe(&old),
                k + 1
            ));
        }
    }
    None
}

/// Unit `k` nothing needs works on an object where it is (a remove that
/// takes the stone out of the cut avocado; not a transfer, see
/// [`repair_noop::works_in_place`]),
/// and a later unit takes that object as unit `k` took it, from an earlier
/// unit, with no unit between making one of its label: the later unit
/// takes unit `k`'s output instead, so the work stays in the tree. The
/// output keeps the place the object had (`in [cuttingboard]`) when it
/// names none, so the later unit takes it where it was. Dropping unit `k`
/// lost the only step that does its work. Says what it did, or `None`.
fn rewire_past_the_work(t: &mut TreeFile, k: usize, rc: RepairContext) -> Option<String> {
    let model = rc.cx.model;
    let m = motion_of(&t.units[k]);
    let u = &t.units[k];
    if !model.knows_motion(&m) || model.makes_products(&m) || !repair_noop::works_in_place(u) {
        return None;
    }
    for x in &u.input_nodes {
        let key = object_key(x);
        let label = phrase_key(&x.label);
        let Some(maker) = t.units[..k]
            .iter()
            .rposition(|v| v.output_nodes.iter().any(|o| object_key(o) == key))
        else {
            continue;
        };
        if !x.ingredients.is_empty() {
            continue;
        }
        let Some(at) = u
            .output_nodes
            .iter()
            .position(|o| phrase_key(&o.label) == label)
        else {
            continue;
        };
        let mut o = u.output_nodes[at].clone();
        if o.container.is_none() {
            o.container.clone_from(&x.container);
        }
        let Some(i) = (k + 1..t.units.len())
            .find(|&i| t.units[i].input_nodes.iter().any(|y| object_key(y) == key))
        else {
            continue;
        };
        let between = t.units[k + 1..i]
            .iter()
            .any(|w| w.output_nodes.iter().any(|y| phrase_key(&y.label) == label));
        if between {
            continue;
        }
        t.units[k].output_nodes[at] = o.clone();
        for y in &mut t.units[i].input_nodes {
            if object_key(y) == key {
                *y = o.clone();
            }
        }
        return Some(format!(
            "unit {} takes {} from unit {} ({m}), the only step that does that work, instead of from unit {}",
            i + 1,
            describe(&o),
            k + 1,
            maker + 1
        ));
    }
    None
}

/// Unit `k`, of a motion that turns contents into a product (a blend),
/// takes its own product and gives back only that, while another of its
/// inputs holds every ingredient of the product (the blender with the
/// banana, blueberries, milk and yogurt): the product is made here, from
/// those (the FOON's idiom), not taken, so the unit no longer takes it.
/// Dropping the unit instead had the product bought and the blend gone.
fn made_here(
    t: &mut TreeFile,
    k: usize,
    product: &ObjectSpec,
    rc: RepairContext,
) -> Option<String> {
    let m = normalize(&t.units[k].motion_node).into_owned();
    if !rc.cx.model.makes_products(&m) || product.ingredients.is_empty() {
        return None;
    }
    let key = object_key(product);
    let u = &t.units[k];
    let from = u.input_nodes.iter().find(|i| {
        object_key(i) != key
            && product
                .ingredients
                .iter()
                .all(|g| i.ingredients.iter().any(|h| phrase_key(h) == phrase_key(g)))
    })?;
    let why = format!(
        "unit {} no longer takes {}: it makes it from what {} holds, as the FOON's `{m}` makes a product",
        k + 1,
        describe(product),
        describe(from)
    );
    t.units[k].input_nodes.retain(|i| object_key(i) != key);
    Some(why)
}

/// Unit `k` nothing needs is the only unit of its motion, and the FOON
/// does not move things with that motion (the salad's only toss): the step
/// the recipe names, so it is wired on rather than dropped. Its outputs
/// that no unit takes go to the first later unit that takes or makes the
/// vessel they are in (the tossed beet `in [bowl]` to the last unit's
/// bowl). Says what it did, or `None` when no later unit has that vessel.
fn feed_the_only_step(t: &mut TreeFile, k: usize, rc: RepairContext) -> Option<String> {
    let m = motion_of(&t.units[k]);
    let alone = t.units.iter().filter(|u| motion_of(u) == m).count() == 1;
    // A blend or a mix hands its product on through the product idiom;
    // this is for a step the FOON neither moves things with nor makes
    // products by.
    if !alone || rc.cx.model.moves_things(&m) || rc.cx.model.makes_products(&m) {
        return None;
    }
    let taken: FxHashSet<_> = t.units[k + 1..]
        .iter()
        .flat_map(|u| u.input_nodes.iter().map(object_key))
        .collect();
    let loose: Vec<ObjectSpec> = t.units[k]
        .output_nodes
        .iter()
        .filter(|o| !taken.contains(&object_key(o)))
        .cloned()
        .collect();
    let vessels: FxHashSet<String> = loose
        .iter()
        .filter_map(|o| o.container.as_deref().map(phrase_key))
        .collect();
    let i = (k + 1..t.units.len()).find(|&i| {
        let u = &t.units[i];
        u.input_nodes
            .iter()
            .chain(u.output_nodes.iter())
            .any(|x| vessels.contains(&phrase_key(&x.label)))
    })?;
    let d = named(&loose.iter().map(describe).collect::<Vec<_>>(), "object");
    t.units[i].input_nodes.extend(loose);
    Some(format!(
        "unit {} takes {d} from unit {}, in the vessel it works on: unit {} is the only `{m}` of the recipe, a step the dish needs, so it is wired on, not dropped",
        i + 1,
        k + 1,
        k + 1
    ))
}

/// A unit whose output holds nothing of the label of an input container
/// (`blender` with spinach, and only the apple cut `in [blender]` comes
/// out): the container is written among the outputs as the FOON writes a
/// container after a unit, holding what every input of its label held and
/// what the unit's outputs put in it.
fn keep_container(t: &mut TreeFile, k: usize, input: usize) -> Option<String> {
    let u = &t.units[k];
    let c = &u.input_nodes[input];
    let label = phrase_key(&c.label);
    let mut ingredients: Vec<String> = Vec::new();
    let mut seen = FxHashSet::default();
    let held = u
        .input_nodes
        .iter()
        .filter(|i| phrase_key(&i.label) == label)
        .flat_map(|i| i.ingredients.iter().cloned());
    let put = u
        .output_nodes
        .iter()
        .filter(|o| o.container.as_deref().map(phrase_key) == Some(label.clone()))
        .map(|o| o.label.clone());
    for w in held.chain(put) {
        if phrase_key(&w) != label && seen.insert(phrase_key(&w)) {
            ingredients.push(w);
        }
    }
    let kept = ObjectSpec {
        label: c.label.clone(),
        states: c.states.clone(),
        ingredients,
        container: c.container.clone(),
    };
    if object_key(&kept) == object_key(c) {
        // The unit leaves the container as it was (it slices the apple in
        // the blender): given back unchanged it would be made by the unit
        // that takes it. The FOON writes a container only where its
        // contents change, so the unit no longer takes it; later units take
        // it from where it was.
        let ins = &mut t.units[k].input_nodes;
        if ins.len() < 2 {
            return None;
        }
        let c = ins.remove(input);
        return Some(format!(
            "dropped {} from its inputs: the unit leaves it as it is, and the FOON writes a container only where what it holds changes",
            describe(&c)
        ));
    }
    let why = format!(
        "added the output {}: no output held what the input {} held, and the FOON writes a container after a unit with what it holds",
        describe(&kept),
        describe(c)
    );
    t.units[k].output_nodes.push(kept);
    Some(why)
}

/// Puts every unit after the units that make its inputs, in one pass:
/// an input is taken from the nearest earlier unit that makes it, else
/// from the first later one, and the units go in the first order that
/// respects those (Kahn's algorithm, the earliest written unit first).
/// Says how many units moved; `None` when the units need each other in a
/// cycle (then one fix at a time) or nothing moves. Moving one unit per fix,
/// each fix followed by a check of the whole tree, was quadratic in a tree
/// written backwards.
fn reorder(t: &mut TreeFile) -> Option<usize> {
    let n = t.units.len();
    let mut makers: rustc_hash::FxHashMap<_, Vec<usize>> = Default::default();
    for (k, u) in t.units.iter().enumerate() {
        for o in &u.output_nodes {
            let v = makers.entry(object_key(o)).or_default();
            if v.last() != Some(&k) {
                v.push(k);
            }
        }
    }
    let mut after: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut waiting = vec![0usize; n];
    for (k, u) in t.units.iter().enumerate() {
        for i in &u.input_nodes {
            let Some(v) = makers.get(&object_key(i)) else {
                continue;
            };
            // The makers are in order: the nearest before k, else the first after.
            let at = v.partition_point(|&j| j < k);
            let from = if at > 0 {
                Some(v[at - 1])
            } else {
                v[at..].iter().copied().find(|&j| j != k)
            };
            if let Some(j) = from {
                after[j].push(k);
                waiting[k] += 1;
            }
        }
    }
    let mut ready: std::collections::BinaryHeap<std::cmp::Reverse<usize>> = (0..n)
        .filter(|&k| waiting[k] == 0)
        .map(std::cmp::Reverse)
        .collect();
    let mut order = Vec::with_capacity(n);
    while let Some(std::cmp::Reverse(k)) = ready.pop() {
        order.push(k);
        for &m in &after[k] {
            waiting[m] -= 1;
            if waiting[m] == 0 {
                ready.push(std::cmp::Reverse(m));
            }
        }
    }
    let moved = order.iter().enumerate().filter(|&(i, &k)| i != k).count();
    if order.len() < n || moved == 0 {
        return None;
    }
    permute(&mut t.units, &order);
    permute(&mut t.lines, &order);
    permute(&mut t.defects, &order);
    Some(moved)
}

/// `v` in `order` (a permutation of its indices).
fn permute<T>(v: &mut Vec<T>, order: &[usize]) {
    let mut old: Vec<Option<T>> = std::mem::take(v).into_iter().map(Some).collect();
    *v = order
        .iter()
        .map(|&k| old[k].take().expect("each unit once"))
        .collect();
}

/// Unit `m` and the units between `k` and `m` it needs, directly or
/// through each other (an output of one is an input of the next, up to
/// spelling), in order; `None` when unit `k` is among them: an order cycle.
fn feeders(t: &TreeFile, k: usize, m: usize) -> Option<Vec<usize>> {
    let mut wanted: FxHashSet<_> = t.units[m].input_nodes.iter().map(object_key).collect();
    let mut chain = vec![m];
    for j in (k..m).rev() {
        let u = &t.units[j];
        if u.output_nodes
            .iter()
            .any(|o| wanted.contains(&object_key(o)))
        {
            if j == k {
                return None;
            }
            chain.push(j);
            wanted.extend(u.input_nodes.iter().map(object_key));
        }
    }
    chain.reverse();
    Some(chain)
}

/// Moves unit `from` to place `to`, with its line and defects.
pub(crate) fn move_unit(t: &mut TreeFile, from: usize, to: usize) {
    let u = t.units.remove(from);
    let l = t.lines.remove(from);
    let d = t.defects.remove(from);
    t.units.insert(to, u);
    t.lines.insert(to, l);
    t.defects.insert(to, d);
}

pub(crate) fn remove_unit(t: &mut TreeFile, k: usize) {
    t.units.remove(k);
    t.lines.remove(k);
    t.defects.remove(k);
}

/// Inserts `u` at place `at`, as a unit the repair added (line 0).
pub(crate) fn insert_unit(t: &mut TreeFile, at: usize, u: ListedUnit) {
    t.units.insert(at, u);
    t.lines.insert(at, 0);
    t.defects.insert(at, Vec::new());
}

/// The objects the tree has before unit `k`, by label: the latest output
/// of that label, else the latest input.
fn existing_objects(t: &TreeFile, k: usize) -> rustc_hash::FxHashMap<String, ObjectSpec> {
    let before = &t.units[..k];
    let ins = before.iter().flat_map(|u| &u.input_nodes);
    // The outputs come second, so that the latest output of a label wins.
    ins.chain(before.iter().flat_map(|u| &u.output_nodes))
        .map(|o| (phrase_key(&o.label), o.clone()))
        .collect()
}

/// What objects hold or are, by key.
fn pool(v: &[ObjectSpec]) -> FxHashSet<String> {
    v.iter()
        .flat_map(|o| o.ingredients.iter().chain(std::iter::once(&o.label)))
        .map(|s| phrase_key(s))
        .collect()
}

/// The words of `words` not in `pool`, each once, in order; `fault`'s own
/// word when none is (the fault was found on the tree as it is).
fn missing_from(words: &[String], pool: &FxHashSet<String>, fault: &str) -> Vec<String> {
    let mut seen = FxHashSet::default();
    let v: Vec<String> = words
        .iter()
        .filter(|w| {
            let key = phrase_key(w);
            !pool.contains(&key) && seen.insert(key)
        })
        .cloned()
        .collect();
    if v.is_empty() {
        vec![fault.to_string()]
    } else {
        v
    }
}

/// `salt`, or `the 3 inputs salt, oil, …`: the first few named, each cut
/// short, so that a fix of thousands of words stays a line.
fn named(words: &[String], what: &str) -> String {
    const NAMED: usize = 3;
    match words {
        [one] if what == "ingredient" => one.clone(),
        [one] => format!("the {what} {one}"),
        _ => {
            let mut list: Vec<String> = words
                .iter()
                .take(NAMED)
                .map(|w| crate::error::excerpt(w).into_owned())
                .collect();
            if words.len() > NAMED {
                list.push("…".to_string());
            }
            format!(
                "the {} {}",
                crate::util::words::count(words.len(), what),
                list.join(", ")
            )
        }
    }
}

/// The FOON's optimal sub-tree for `input`, from the kitchen and what the
/// tree's units before `k` make, as units to insert.
fn foon_subtree(
    t: &TreeFile,
    k: usize,
    input: &ObjectSpec,
    rc: RepairContext,
) -> Option<Vec<ListedUnit>> {
    let f = rc.foon;
    // The object is looked for first, its label before its whole key: a
    // problem built (the FOON cloned) for each input the FOON lacks made a
    // unit of 300 such inputs take 38 s.
    let key = object_key(input);
    let label = phrase_key(&input.label);
    let goal = f.find_spec(input).or_else(|| {
        (0..f.objects().len() as u32)
            .map(ObjId)
            .filter(|&o| phrase_key(f.names.resolve(f.object(o).label())) == label)
            .find(|&o| object_key(&f.object(o).to_spec(&f.names)) == key)
    })?;
    let mut have: Vec<ObjectSpec> = rc.cx.kitchen.map(<[_]>::to_vec).unwrap_or_default();
    for u in &t.units[..k] {
        have.extend(u.output_nodes.iter().cloned());
    }
    let p = Problem::new(f.clone(), &have, rc.cx.utensils, rc.cx.motions);
    let reach = Reachability::compute(&p);
    let o = optimal::solve(&p, &reach, goal, &UnitCount)?;
    if o.tree.units.is_empty() {
        return None;
    }
    let spec = |x: &ObjId| f.object(*x).to_spec(&f.names);
    Some(
        o.order()
            .into_iter()
            .map(|u| ListedUnit {
                input_nodes: f.inputs(u).iter().map(spec).collect(),
                motion_node: f.motion_written(u).into_owned(),
                output_nodes: f.outputs(u).iter().map(spec).collect(),
            })
            .collect(),
    )
}

/// A known motion written like `m`: the same letters, or `m` as the
/// `-ing` form of it (`cutting` → `cut`, `slicing` → `slice`).
fn nearest_motion(m: &str, known: &[String]) -> Option<String> {
    let c = compact(m);
    let stems: Vec<String> = match c.strip_suffix("ing") {
        Some(stem) if stem.len() > 1 => {
            let mut v = vec![stem.to_string(), format!("{stem}e")];
            let b = stem.as_bytes();
            if b.len() > 2 && b[b.len() - 1] == b[b.len() - 2] {
                v.push(stem[..stem.len() - 1].to_string());
            }
            v
        }
        _ => Vec::new(),
    };
    known
        .iter()
        .find(|k| compact(k) == c)
        .or_else(|| known.iter().find(|k| stems.contains(&compact(k))))
        .cloned()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn motions_are_matched_by_letters_and_their_ing_form() {
        let known: Vec<String> = ["cut", "slice", "pick-and-place"]
            .map(String::from)
            .to_vec();
        assert_eq!(nearest_motion("cutting", &known).as_deref(), Some("cut"));
        assert_eq!(nearest_motion("slicing", &known).as_deref(), Some("slice"));
        assert_eq!(
            nearest_motion("pick and place", &known).as_deref(),
            Some("pick-and-place")
        );
        assert_eq!(nearest_motion("zap", &known), None);
    }
}

//! A copy of a FOON with one unit more, whose one output is an object the
//! FOON does not have: how a conjunction of goals becomes one goal (the
//! meal, made by a synthetic "serve" unit from all the dishes; see
//! [`crate::model::problem::Served`]).

use super::{Foon, Origin, Unit, UnitId};
use crate::model::object::{ObjId, ObjectDraft};

impl Foon {
    /// The FOON with one unit more: `motion` takes `inputs` (each once, in
    /// the order given) and makes one new object labelled `label` with
    /// state `state` and the labels of `inputs` as its ingredients. Should
    /// the FOON already have that object, the state gets ` 2`, ` 3`, … until
    /// it does not, so the new object is made by the new unit alone. The
    /// unit has no note and no source (`Origin::default`, line 0).
    pub(crate) fn with_unit_to_new_object(
        &self,
        motion: &str,
        inputs: &[ObjId],
        label: &str,
        state: &str,
    ) -> (Foon, UnitId, ObjId) {
        let mut f = self.clone();
        let mut ins: Vec<ObjId> = Vec::with_capacity(inputs.len());
        for &o in inputs {
            if !ins.contains(&o) {
                ins.push(o);
            }
        }
        let label = f.names.intern(label);
        let mut draft = ObjectDraft::new(label);
        for &o in &ins {
            draft.add_ingredient(self.object(o).label());
        }
        let mut n = 1;
        loop {
            let s = if n == 1 {
                state.to_string()
            } else {
                format!("{state} {n}")
            };
            draft.states = vec![f.names.intern(&s)];
            if f.find(&draft.key_with(f.identity)).is_none() {
                break;
            }
            n += 1;
        }
        let mut key = Vec::new();
        draft.key_into(f.identity, &mut key);
        f.objects.push(draft.to_object());
        let new = f.object_index.push(&key);
        debug_assert_eq!(new.index() + 1, f.objects.len());
        let unit = UnitId(f.units.len() as u32);
        f.units.push(Unit {
            motion: f.names.intern(motion),
            note: None,
            starred: false,
            origin: Origin::default(),
            io_start: f.io.len() as u32,
            n_in: ins.len() as u32,
            n_out: 1,
        });
        f.io.extend_from_slice(&ins);
        f.io.push(new);
        f.io_notes.extend(std::iter::repeat_n(
            crate::util::intern::Sym::NONE,
            ins.len() + 1,
        ));
        // The new object's row of producers, and the new unit's row of what
        // it makes: both are the last rows, so the others stay as they are.
        f.producers.push(unit);
        f.producers.end_row();
        f.made.push(new);
        f.made.end_row();
        (f, unit, new)
    }
}

#[cfg(test)]
mod tests {
    use crate::format::read_foon_str;
    use crate::model::object::ObjId;

    #[test]
    fn the_new_unit_makes_a_new_object_from_the_inputs() {
        let f = read_foon_str(
            "O\ta\nM\tm\nO\tb\nS\tx\n//\nO\ta\nM\tm\nO\tc\nS\ty\n",
            "t.txt",
        )
        .unwrap();
        let (b, c) = (ObjId(1), ObjId(2));
        let (g, u, meal) = f.with_unit_to_new_object("serve", &[b, c, b], "meal", "served");
        assert_eq!(g.units().len(), 3);
        assert_eq!(g.objects().len(), 4);
        assert_eq!(g.inputs(u), &[b, c]);
        assert_eq!(g.made(u), &[meal]);
        assert_eq!(g.producers(meal), &[u]);
        assert_eq!(g.describe(meal), "meal (served; contains {b, c})");
        assert_eq!(g.motion_name(u), "serve");
        // The old rows are untouched.
        assert_eq!(g.producers(b), f.producers(b));
        assert_eq!(g.made(crate::UnitId(1)), f.made(crate::UnitId(1)));
        // Asked again over the extended FOON, the new object is another one.
        let (h, _, again) = g.with_unit_to_new_object("serve", &[b, c], "meal", "served");
        assert_eq!(h.describe(again), "meal (served 2; contains {b, c})");
    }
}

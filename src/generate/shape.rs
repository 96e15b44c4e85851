//! The shape of a FOON in a few numbers, so that a synthetic FOON can be
//! compared with the real one (and so that the generator's claims are
//! measured, not asserted).

use crate::model::object::ObjId;
use crate::model::problem::Problem;

/// Averages and shares over a problem's FOON. "Objects" are the distinct
/// object nodes; per-unit figures count each unit once.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct FoonStats {
    /// Units of the FOON, duplicates dropped.
    pub units: usize,
    /// Distinct object nodes.
    pub objects: usize,
    /// Distinct labels among the objects.
    pub labels: usize,
    /// Distinct motion names among the units.
    pub motions: usize,
    /// Mean number of input objects per unit, as written.
    pub inputs_per_unit: f64,
    /// Mean number of output objects per unit, as written.
    pub outputs_per_unit: f64,
    /// Mean number of states per object.
    pub states_per_object: f64,
    /// Share of objects with an ingredient list.
    pub with_ingredients: f64,
    /// Mean length of an ingredient list, over objects that have one.
    pub ingredients_per_list: f64,
    /// Share of objects with a container.
    pub with_container: f64,
    /// Share of objects that are bare (tools).
    pub bare: f64,
    /// Share of objects required by two or more units: what lets recipes
    /// share intermediate products.
    pub shared: f64,
    /// Share of made objects (with at least one producer) that have two or
    /// more producers: the choices a search makes.
    pub multi_producer: f64,
    /// Share of units that require one of their own (non-bare) outputs.
    pub own_output: f64,
    /// Share of units that lie on a cycle of the unit graph (u -> v when an
    /// output of u is a required input of v), self-loops excluded.
    pub on_cycle: f64,
}

impl FoonStats {
    /// Measures the FOON of `p` (required inputs and consumers as `p` has
    /// them).
    pub fn measure(p: &Problem) -> FoonStats {
        let f = &p.foon;
        let units = f.units().len().max(1) as f64;
        let objects = f.objects().len().max(1) as f64;
        let share = |n: usize, of: f64| n as f64 / of;
        let (mut n_in, mut n_out) = (0usize, 0usize);
        for u in f.unit_ids() {
            n_in += f.inputs(u).len();
            n_out += f.outputs(u).len();
        }
        let obj = f.objects();
        let with_ing = obj.iter().filter(|o| !o.ingredients().is_empty()).count();
        let ing_total: usize = obj.iter().map(|o| o.ingredients().len()).sum();
        let mut labels: Vec<u32> = obj.iter().map(|o| o.label().0).collect();
        labels.sort_unstable();
        labels.dedup();
        let mut motions: Vec<u32> = f.units().iter().map(|u| u.motion.0).collect();
        motions.sort_unstable();
        motions.dedup();
        let ids = (0..obj.len() as u32).map(ObjId);
        let made = ids.clone().filter(|&o| !f.producers(o).is_empty()).count();
        let multi = ids.clone().filter(|&o| f.producers(o).len() >= 2).count();
        let shared = ids.filter(|&o| p.consumers(o).len() >= 2).count();
        let own = f
            .unit_ids()
            .filter(|&u| {
                let outs = f.outputs(u);
                p.required(u)
                    .iter()
                    .any(|o| outs.contains(o) && !f.object(*o).is_bare())
            })
            .count();
        FoonStats {
            units: f.units().len(),
            objects: obj.len(),
            labels: labels.len(),
            motions: motions.len(),
            inputs_per_unit: n_in as f64 / units,
            outputs_per_unit: n_out as f64 / units,
            states_per_object: obj.iter().map(|o| o.states().len()).sum::<usize>() as f64 / objects,
            with_ingredients: share(with_ing, objects),
            ingredients_per_list: ing_total as f64 / with_ing.max(1) as f64,
            with_container: share(
                obj.iter().filter(|o| o.container().is_some()).count(),
                objects,
            ),
            bare: share(obj.iter().filter(|o| o.is_bare()).count(), objects),
            shared: share(shared, objects),
            multi_producer: share(multi, made.max(1) as f64),
            own_output: share(own, units),
            on_cycle: share(units_on_cycles(p), units),
        }
    }

    /// The memory [`FoonStats::measure`] takes, in bytes, at most: the graph
    /// of units and objects (an edge per output and per required input, an
    /// offset per node) and the component search over it (per node: index,
    /// low link, component, flags, stack and work entries, 34 bytes), sorted
    /// label and motion lists; with a fifth more.
    pub fn bytes_for(p: &Problem) -> u64 {
        let f = &p.foon;
        let nodes = (f.units().len() + f.objects().len()) as u64;
        let edges: u64 = f
            .unit_ids()
            .map(|u| (f.outputs(u).len() + p.required(u).len()) as u64)
            .sum();
        (46 * nodes + 4 * edges) * 6 / 5
    }

    /// The figures as `name value` lines, for people and for the docs.
    pub fn lines(&self) -> Vec<(&'static str, String)> {
        let figure = |name, x: f64| (name, format!("{x:.3}"));
        vec![
            ("units", self.units.to_string()),
            ("objects", self.objects.to_string()),
            ("labels", self.labels.to_string()),
            ("motions", self.motions.to_string()),
            figure("inputs per unit", self.inputs_per_unit),
            figure("outputs per unit", self.outputs_per_unit),
            figure("states per object", self.states_per_object),
            figure("share with ingredients", self.with_ingredients),
            figure("ingredients per list", self.ingredients_per_list),
            figure("share with container", self.with_container),
            figure("share bare", self.bare),
            figure("share required by 2+ units", self.shared),
            figure(
                "share of made objects with 2+ producers",
                self.multi_producer,
            ),
            figure("share of units needing own output", self.own_output),
            figure("share of units on a cycle", self.on_cycle),
        ]
    }
}

/// Units in a strongly connected component of two or more units (a unit
/// whose output it consumes itself is not counted: that is a self-requiring
/// unit, counted apart).
///
/// The components are those of the graph of units and objects (u -> o for
/// a made output, o -> v for a unit requiring it), whose size is that of
/// the FOON: the unit graph itself has an edge per (maker, consumer) pair,
/// which for an object that thousands of units make and use is millions.
/// Two units share a component of one graph exactly when they share one of
/// the other (a path through objects is a path of units, less its steps
/// from a unit to itself).
fn units_on_cycles(p: &Problem) -> usize {
    let f = &p.foon;
    let n = f.units().len() as u32;
    let mut edges = crate::util::csr::Csr::new();
    for u in f.unit_ids() {
        for &o in f.outputs(u) {
            if !f.object(o).is_bare() {
                edges.push(n + o.0);
            }
        }
        edges.end_row();
    }
    for o in 0..f.objects().len() as u32 {
        for v in p.consumers(ObjId(o)) {
            edges.push(v.0);
        }
        edges.end_row();
    }
    let component = crate::util::scc::components(&edges);
    let mut units_in = vec![0u32; component.len()];
    for &c in &component[..n as usize] {
        units_in[c as usize] += 1;
    }
    component[..n as usize]
        .iter()
        .filter(|&&c| units_in[c as usize] >= 2)
        .count()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The count as it was made before: the unit graph's edges built pair by
    /// pair (quadratic in the makers and users of a shared object).
    fn on_cycles_pairwise(p: &Problem) -> usize {
        let f = &p.foon;
        let mut pairs = Vec::new();
        for u in f.unit_ids() {
            for &o in f.outputs(u) {
                if !f.object(o).is_bare() {
                    for &v in p.consumers(o) {
                        if v != u {
                            pairs.push((u.0, v.0));
                        }
                    }
                }
            }
        }
        let edges = crate::util::csr::Csr::from_pairs(f.units().len(), &pairs);
        crate::util::scc::on_cycle(&edges)
            .iter()
            .filter(|&&c| c)
            .count()
    }

    #[test]
    fn units_on_cycles_through_objects_are_those_of_the_unit_graph() {
        let g = crate::generate::generate_until(
            crate::generate::Options {
                units: 3000,
                seed: 7,
            },
            &|| false,
        )
        .expect("never stopped");
        let p = Problem::new(g.foon, &[], &Default::default(), &Default::default());
        let n = units_on_cycles(&p);
        assert!(n > 0);
        assert_eq!(n, on_cycles_pairwise(&p));
        // A unit that only consumes its own output is not on a cycle.
        let own = "O\tpot\nS\thot\nM\theat\nO\tpot\nS\thot\nS\tclean\n//\nO\tpot\nS\thot\nS\tclean\nM\twash\nO\tpot\nS\thot\n//\n";
        let data = crate::Dataset::load(&crate::Inputs {
            foon: vec![crate::Input::text("own.txt", own)],
            ..Default::default()
        })
        .unwrap();
        assert_eq!(units_on_cycles(&data.problem), 2);
        assert_eq!(on_cycles_pairwise(&data.problem), 2);
        let own = "O\tpot\nS\thot\nM\theat\nO\tpot\nS\thot\nO\tlid\nS\ton\n//\n";
        let data = crate::Dataset::load(&crate::Inputs {
            foon: vec![crate::Input::text("self.txt", own)],
            ..Default::default()
        })
        .unwrap();
        assert_eq!(units_on_cycles(&data.problem), 0);
        assert_eq!(on_cycles_pairwise(&data.problem), 0);
    }
}

//! Strongly connected components of a graph given as adjacency rows
//! (Tarjan's algorithm on an explicit stack, so a graph of any depth is
//! fine). One implementation for every caller: "cannot be made" finds the
//! cycles among objects that cannot be made, `foon shape` the units on
//! cycles.

use super::csr::Csr;

/// Per node, whether it lies on a cycle: in a component of two or more
/// nodes, or with an edge to itself.
pub fn on_cycle(edges: &Csr<u32>) -> Vec<bool> {
    let mut cyclic = vec![false; edges.rows()];
    tarjan(edges, |component, self_loop| {
        if component.len() > 1 || self_loop {
            for &w in component {
                cyclic[w as usize] = true;
            }
        }
    });
    cyclic
}

/// Per node, the number of its strongly connected component (numbered
/// from 0 in the order they are completed).
pub fn components(edges: &Csr<u32>) -> Vec<u32> {
    let mut id = vec![0u32; edges.rows()];
    let mut next = 0u32;
    tarjan(edges, |component, _| {
        for &w in component {
            id[w as usize] = next;
        }
        next += 1;
    });
    id
}

/// Tarjan's algorithm: calls `found(component, self_loop)` with each
/// component's nodes, and whether its one node (if one) has an edge to
/// itself.
fn tarjan(edges: &Csr<u32>, mut found: impl FnMut(&[u32], bool)) {
    let n = edges.rows();
    let mut index = vec![u32::MAX; n];
    let mut low = vec![0u32; n];
    let mut on_stack = vec![false; n];
    let mut stack: Vec<u32> = Vec::new();
    let mut self_loop = vec![false; n];
    let mut component = Vec::new();
    let mut next_index = 0u32;
    for root in 0..n as u32 {
        if index[root as usize] != u32::MAX {
            continue;
        }
        // (node, position in its edge list)
        let mut work: Vec<(u32, usize)> = vec![(root, 0)];
        while let Some(&mut (v, ref mut i)) = work.last_mut() {
            let vi = v as usize;
            if *i == 0 && index[vi] == u32::MAX {
                index[vi] = next_index;
                low[vi] = next_index;
                next_index += 1;
                stack.push(v);
                on_stack[vi] = true;
            }
            let row = edges.row(vi);
            if *i < row.len() {
                let w = row[*i];
                *i += 1;
                if w == v {
                    self_loop[vi] = true;
                } else if index[w as usize] == u32::MAX {
                    work.push((w, 0));
                } else if on_stack[w as usize] {
                    low[vi] = low[vi].min(index[w as usize]);
                }
                continue;
            }
            work.pop();
            if let Some(&(parent, _)) = work.last() {
                low[parent as usize] = low[parent as usize].min(low[vi]);
            }
            if low[vi] == index[vi] {
                component.clear();
                loop {
                    let w = stack.pop().expect("v is on the stack");
                    on_stack[w as usize] = false;
                    component.push(w);
                    if w == v {
                        break;
                    }
                }
                found(&component, component.len() == 1 && self_loop[vi]);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cycles_self_loops_and_chains() {
        // 0 -> 1 -> 2 -> 0 is a cycle; 3 -> 3 a self loop; 4 -> 5 a chain.
        let pairs = [(0, 1), (1, 2), (2, 0), (3, 3), (4, 5), (2, 4)];
        let edges = Csr::from_pairs(6, &pairs);
        assert_eq!(on_cycle(&edges), [true, true, true, true, false, false]);
        let c = components(&edges);
        assert!(c[0] == c[1] && c[1] == c[2]);
        let mut distinct = vec![c[0], c[3], c[4], c[5]];
        distinct.dedup();
        assert_eq!(distinct.len(), 4);
    }

    #[test]
    fn a_long_chain_does_not_overflow_the_stack() {
        let n = 200_000u32;
        let pairs: Vec<(u32, u32)> = (0..n - 1).map(|i| (i, i + 1)).chain([(n - 1, 0)]).collect();
        let edges = Csr::from_pairs(n as usize, &pairs);
        assert!(on_cycle(&edges).iter().all(|&c| c));
    }
}

//! A layered ("Sugiyama") layout of a directed graph, top to bottom:
//!
//! 1. orient: an edge that goes against the caller's rank (execution order)
//!    is turned around for the layout and marked as a back edge;
//! 2. layers by longest path, then sources pulled down to just above their
//!    first user, so that what the kitchen has sits beside where it is used;
//! 3. edges longer than one layer get a chain of dummy nodes, one per layer
//!    crossed, which later become the bends of the edge;
//! 4. order within layers by barycentre sweeps, down and up, keeping the
//!    order with the fewest crossings seen;
//! 5. x positions: each node pulled towards the mean of its neighbours, with
//!    the exact least-squares placement that keeps the layer's order and
//!    spacing (pool-adjacent-violators); y from the tallest node per layer.
//!
//! No part of it needs Graphviz; graphs of a few hundred nodes take
//! milliseconds, and the work is about linear in the size of the graph:
//! crossings are counted as inversions (s log s for s segments), the sweeps
//! and placement rounds are bounded by the size of the graph
//! (`SWEEP_WORK`, `PLACEMENT_WORK`), and so are the dummy nodes
//! ([`max_dummies`]: beyond it the longest edges are drawn straight from
//! end to end). Graphs within those bounds, which is every picture a
//! person can read, are laid out exactly as without them.

/// The graph to lay out.
#[derive(Clone, Debug, Default)]
pub struct Graph {
    /// Width and height of each node's box.
    pub sizes: Vec<(f64, f64)>,
    /// A rank per node; edges from a higher rank to a lower one are back
    /// edges. Ties are broken by node index.
    pub rank: Vec<u32>,
    /// Directed edges, as (from, to) node indices.
    pub edges: Vec<(usize, usize)>,
}

#[derive(Clone, Debug)]
pub struct EdgePath {
    /// From the tail node's boundary to the head node's boundary, in the
    /// direction of the edge as given.
    pub points: Vec<(f64, f64)>,
    /// The edge runs upwards, against the rank.
    pub back: bool,
}

#[derive(Clone, Debug)]
pub struct Layout {
    /// Centre of each node.
    pub centers: Vec<(f64, f64)>,
    /// One per edge of the graph, in the same order.
    pub edges: Vec<EdgePath>,
    pub width: f64,
    pub height: f64,
}

/// Room between neighbours in a layer, and between layers.
pub const H_GAP: f64 = 18.0;
pub const V_GAP: f64 = 44.0;
/// Width reserved for an edge passing through a layer.
const DUMMY_WIDTH: f64 = 10.0;
const SWEEPS: usize = 24;
const PLACEMENT_ROUNDS: usize = 12;
/// Bounds on the work of ordering and placing, so that a large graph is
/// laid out in time linear in its size: the sweeps over at most this many
/// segments in all, the placement rounds over at most this many nodes in
/// all. Graphs of up to 100 000 segments and nodes (a piece of about 5 000
/// units of a generated FOON) get every sweep and round; larger ones fewer,
/// down to [`MIN_ROUNDS`] (10 000 units: 13 sweeps, 7 rounds).
const SWEEP_WORK: usize = SWEEPS * 100_000;
const PLACEMENT_WORK: usize = PLACEMENT_ROUNDS * 100_000;
/// One sweep down and one up; one placement round one way and a last one
/// both ways.
const MIN_ROUNDS: usize = 2;

/// How many of `full` rounds fit in `work` when each costs `size`.
fn rounds(full: usize, work: usize, size: usize) -> usize {
    (work / size.max(1)).clamp(MIN_ROUNDS, full)
}

/// Positions for every node and a path for every edge: layers by rank,
/// orders by bounded crossing-reduction sweeps, x by placement rounds.
pub fn layout(g: &Graph) -> Layout {
    let n = g.sizes.len();
    let before = |a: usize, b: usize| (g.rank[a], a) < (g.rank[b], b);
    // 1. Orientation.
    let oriented: Vec<(usize, usize, bool)> = g
        .edges
        .iter()
        .map(|&(a, b)| {
            if before(a, b) {
                (a, b, false)
            } else {
                (b, a, true)
            }
        })
        .collect();
    let mut succ: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut pred: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut linked: rustc_hash::FxHashSet<(usize, usize)> = Default::default();
    for &(a, b, _) in &oriented {
        if a != b && linked.insert((a, b)) {
            succ[a].push(b);
            pred[b].push(a);
        }
    }
    // 2. Layers. Sorting by (rank, index) is a topological order of the
    // oriented graph, since every oriented edge goes forward in it.
    let mut topo: Vec<usize> = (0..n).collect();
    topo.sort_by_key(|&v| (g.rank[v], v));
    let mut layer = vec![0usize; n];
    for &v in &topo {
        layer[v] = pred[v].iter().map(|&p| layer[p] + 1).max().unwrap_or(0);
    }
    for &v in topo.iter().rev() {
        if pred[v].is_empty() && !succ[v].is_empty() {
            layer[v] = succ[v].iter().map(|&s| layer[s]).min().unwrap_or(1) - 1;
        }
    }
    let layers = layer.iter().max().map_or(0, |&l| l + 1);

    // 3. Dummies: node ids n.. ; `chain[e]` lists the nodes edge e passes.
    // An edge longer than `longest` layers (only in a large graph whose
    // edges would need more dummies than [`max_dummies`] allows) gets none:
    // it is drawn straight from end to end and takes no part in ordering.
    let longest = longest_with_dummies(&oriented, &layer, max_dummies(n, oriented.len()));
    let mut sizes = g.sizes.clone();
    let mut node_layer = layer.clone();
    let mut chains: Vec<Vec<usize>> = Vec::with_capacity(oriented.len());
    let mut shared: rustc_hash::FxHashMap<(usize, usize), usize> = Default::default();
    let mut segments: Vec<(usize, usize)> = Vec::new();
    for (e, &(a, b, _)) in oriented.iter().enumerate() {
        // The same oriented pair (an object both input and output of a unit)
        // shares one chain, so it is drawn as one line with two arrowheads.
        if let Some(&first) = shared.get(&(a, b)) {
            chains.push(chains[first].clone());
            continue;
        }
        shared.insert((a, b), e);
        if a != b && layer[b].saturating_sub(layer[a] + 1) > longest {
            chains.push(vec![a, b]);
            continue;
        }
        let mut chain = vec![a];
        for l in layer[a] + 1..layer[b] {
            sizes.push((DUMMY_WIDTH, 0.0));
            node_layer.push(l);
            chain.push(sizes.len() - 1);
        }
        chain.push(b);
        for w in chain.windows(2) {
            segments.push((w[0], w[1]));
        }
        chains.push(chain);
    }
    let total = sizes.len();
    let mut up: Vec<Vec<usize>> = vec![Vec::new(); total];
    let mut down: Vec<Vec<usize>> = vec![Vec::new(); total];
    for &(a, b) in &segments {
        if a != b {
            down[a].push(b);
            up[b].push(a);
        }
    }

    // 4. Order within layers: start from the rank order, then sweep.
    let mut rows: Vec<Vec<usize>> = vec![Vec::new(); layers];
    let mut by_rank: Vec<usize> = (0..total).collect();
    by_rank.sort_by_key(|&v| (v >= n, if v < n { (g.rank[v], v) } else { (0, v) }));
    for v in by_rank {
        rows[node_layer[v]].push(v);
    }
    let mut pos = vec![0usize; total];
    let index_rows = |rows: &Vec<Vec<usize>>, pos: &mut Vec<usize>| {
        for r in rows {
            for (i, &v) in r.iter().enumerate() {
                pos[v] = i;
            }
        }
    };
    index_rows(&rows, &mut pos);
    let mut best = rows.clone();
    // Crossings below each layer, recounted only where a sweep moved
    // something (after a few sweeps most layers stay as they are).
    let mut below: Vec<usize> = rows.iter().map(|r| crossings(r, &down, &pos)).collect();
    let mut best_crossings: usize = below.iter().sum();
    let mut moved = vec![false; layers];
    let mut keyed: Vec<(f64, usize)> = Vec::new();
    for sweep in 0..rounds(SWEEPS, SWEEP_WORK, segments.len()) {
        let downward = sweep % 2 == 0;
        let order: Vec<usize> = if downward {
            (1..layers).collect()
        } else {
            (0..layers.saturating_sub(1)).rev().collect()
        };
        moved.fill(false);
        for l in order {
            let nbrs = if downward { &up } else { &down };
            keyed.clear();
            keyed.extend(rows[l].iter().map(|&v| {
                let ns = &nbrs[v];
                let key = if ns.is_empty() {
                    pos[v] as f64
                } else {
                    ns.iter().map(|&u| pos[u] as f64).sum::<f64>() / ns.len() as f64
                };
                (key, v)
            }));
            // In order already: the stable sort below would keep it.
            if keyed.is_sorted_by(|a, b| a.0.total_cmp(&b.0).is_le()) {
                continue;
            }
            // Stable sort: ties keep their current order.
            keyed.sort_by(|a, b| a.0.total_cmp(&b.0));
            moved[l] = true;
            for (i, (slot, &(_, v))) in rows[l].iter_mut().zip(&keyed).enumerate() {
                *slot = v;
                pos[v] = i;
            }
        }
        for l in 0..layers {
            if moved[l] || moved.get(l + 1).copied().unwrap_or(false) {
                below[l] = crossings(&rows[l], &down, &pos);
            }
        }
        let c = below.iter().sum();
        if c < best_crossings {
            best_crossings = c;
            best = rows.clone();
        }
    }
    let rows = best;
    index_rows(&rows, &mut pos);

    // 5. Coordinates.
    let mut y = vec![0.0; total];
    let mut band = vec![(0.0, 0.0); layers];
    let mut top = 0.0;
    for (l, r) in rows.iter().enumerate() {
        let h = r.iter().map(|&v| sizes[v].1).fold(0.0, f64::max);
        for &v in r {
            y[v] = top + h / 2.0;
        }
        band[l] = (top, top + h);
        top += h + V_GAP;
    }
    let height = (top - V_GAP).max(0.0);
    let mut x = vec![0.0; total];
    for r in &rows {
        let mut left = 0.0;
        for &v in r {
            x[v] = left + sizes[v].0 / 2.0;
            left += sizes[v].0 + H_GAP;
        }
    }
    let placement_rounds = rounds(PLACEMENT_ROUNDS, PLACEMENT_WORK, total);
    for round in 0..placement_rounds {
        let last = round + 1 == placement_rounds;
        let downward = round % 2 == 0;
        let order: Vec<usize> = if downward {
            (0..layers).collect()
        } else {
            (0..layers).rev().collect()
        };
        for l in order {
            let desired: Vec<f64> = rows[l]
                .iter()
                .map(|&v| {
                    // Dummies always look both ways, which straightens
                    // long edges; real nodes alternate, then look both ways.
                    let (a, b): (&[usize], &[usize]) = if last || v >= n {
                        (&up[v], &down[v])
                    } else if downward {
                        (&up[v], &[])
                    } else {
                        (&down[v], &[])
                    };
                    let count = a.len() + b.len();
                    if count == 0 {
                        x[v]
                    } else {
                        a.iter().chain(b).map(|&u| x[u]).sum::<f64>() / count as f64
                    }
                })
                .collect();
            let gaps: Vec<f64> = rows[l]
                .windows(2)
                .map(|w| (sizes[w[0]].0 + sizes[w[1]].0) / 2.0 + gap(w[0] >= n, w[1] >= n))
                .collect();
            let placed = place_in_order(&desired, &gaps);
            for (&v, px) in rows[l].iter().zip(placed) {
                x[v] = px;
            }
        }
    }
    straighten(&chains, &rows, &pos, &sizes, &mut x, n);
    let min_left = (0..total)
        .map(|v| x[v] - sizes[v].0 / 2.0)
        .fold(f64::INFINITY, f64::min);
    let shift = if min_left.is_finite() { -min_left } else { 0.0 };
    for v in &mut x {
        *v += shift;
    }
    let width = (0..total)
        .map(|v| x[v] + sizes[v].0 / 2.0)
        .fold(0.0, f64::max);

    // Edge paths: leave the tail straight down to the bottom of its layer's
    // band, pass each dummy straight through its band, and enter the head
    // from the top of its band, so no line crosses a node of its own layer.
    let edges = oriented
        .iter()
        .zip(&chains)
        .map(|(&(_, _, back), chain)| {
            let mut pts = Vec::with_capacity(chain.len() * 2 + 2);
            for (k, &v) in chain.iter().enumerate() {
                let (t, b) = band[node_layer[v]];
                let half = sizes[v].1 / 2.0;
                if k == 0 {
                    pts.push((x[v], y[v] + half));
                    pts.push((x[v], b));
                } else if k + 1 == chain.len() {
                    pts.push((x[v], t));
                    pts.push((x[v], y[v] - half));
                } else {
                    pts.push((x[v], t));
                    pts.push((x[v], b));
                }
            }
            if back {
                pts.reverse();
            }
            EdgePath { points: pts, back }
        })
        .collect();
    Layout {
        centers: (0..n).map(|v| (x[v], y[v])).collect(),
        edges,
        width,
        height,
    }
}

/// Dummies a graph of `n` nodes and `edges` edges may have: plenty for
/// any picture a person can read (a piece of 10 000 units of a generated
/// FOON has 140 000, one of 100 000 units 1.8M), but linear in its size,
/// where dummies for every layer every edge crosses are not: a tool used by
/// every unit of a chain of 10 000 units would need 10^8.
pub fn max_dummies(n: usize, edges: usize) -> usize {
    (4 * (n + edges)).max(200_000)
}

/// The longest edge (in layers crossed) that still gets its dummies, so
/// that all the edges up to that length need at most `budget` of them:
/// unbounded when every edge fits.
fn longest_with_dummies(
    oriented: &[(usize, usize, bool)],
    layer: &[usize],
    budget: usize,
) -> usize {
    let mut seen: rustc_hash::FxHashSet<(usize, usize)> = Default::default();
    let mut spans: Vec<usize> = oriented
        .iter()
        .filter(|&&(a, b, _)| a != b && seen.insert((a, b)))
        .map(|&(a, b, _)| layer[b].saturating_sub(layer[a] + 1))
        .collect();
    if spans.iter().sum::<usize>() <= budget {
        return usize::MAX;
    }
    spans.sort_unstable();
    let mut used = 0;
    for &s in &spans {
        if used + s > budget {
            return s - 1;
        }
        used += s;
    }
    usize::MAX
}

/// Long edges: where a whole chain of dummies fits on one vertical line
/// between its neighbours in each layer, put it there (the tail's x, the
/// head's x or the chain's mean, whichever fits first), so that a long edge
/// is drawn straight instead of jogging from layer to layer.
fn straighten(
    chains: &[Vec<usize>],
    rows: &[Vec<usize>],
    pos: &[usize],
    sizes: &[(f64, f64)],
    x: &mut [f64],
    n: usize,
) {
    let layer_of: Vec<usize> = {
        let mut l = vec![0; sizes.len()];
        for (i, r) in rows.iter().enumerate() {
            for &v in r {
                l[v] = i;
            }
        }
        l
    };
    let mut done = vec![false; sizes.len()];
    for chain in chains {
        let dummies: Vec<usize> = chain.iter().copied().filter(|&v| v >= n).collect();
        if dummies.is_empty() || done[dummies[0]] {
            continue;
        }
        done[dummies[0]] = true;
        let mean = dummies.iter().map(|&v| x[v]).sum::<f64>() / dummies.len() as f64;
        let fits = |cx: f64, x: &[f64]| {
            dummies.iter().all(|&v| {
                let row = &rows[layer_of[v]];
                let i = pos[v];
                let half = sizes[v].0 / 2.0;
                let left_ok = i == 0 || {
                    let u = row[i - 1];
                    x[u] + sizes[u].0 / 2.0 + gap(u >= n, true) <= cx - half
                };
                let right_ok = i + 1 == row.len() || {
                    let u = row[i + 1];
                    cx + half + gap(true, u >= n) <= x[u] - sizes[u].0 / 2.0
                };
                left_ok && right_ok
            })
        };
        let tail = x[chain[0]];
        let head = x[*chain.last().expect("a chain has two ends")];
        if let Some(cx) = [tail, head, mean].into_iter().find(|&c| fits(c, x)) {
            for &v in &dummies {
                x[v] = cx;
            }
        }
    }
}

/// Room between two neighbours in a layer: lines passing side by side
/// (dummies) sit closer together than nodes.
fn gap(a_dummy: bool, b_dummy: bool) -> f64 {
    match (a_dummy, b_dummy) {
        (true, true) => 2.0,
        (false, false) => H_GAP,
        _ => H_GAP / 2.0,
    }
}

/// Crossings between a layer and the next: pairs of segments whose ends are
/// in opposite orders. Counted as inversions: the lower ends, upper node by
/// upper node from the left (the layer is in position order) and in
/// increasing order within one upper node (whose segments do not cross
/// each other), then a merge sort that counts, for each pair it puts in
/// order, the segments it passes over. O(s log s) for s segments, in
/// sequential passes over memory (it used to compare every pair, which took
/// most of the time of a picture of 10 000 units).
fn crossings(row: &[usize], down: &[Vec<usize>], pos: &[usize]) -> usize {
    let mut ends: Vec<u32> = Vec::new();
    for &a in row {
        let start = ends.len();
        ends.extend(down[a].iter().map(|&b| pos[b] as u32));
        ends[start..].sort_unstable();
    }
    inversions(&mut ends)
}

/// Pairs `i < j` with `v[i] > v[j]` (equal values are no inversion); sorts
/// `v`. Bottom-up merge sort, no recursion.
fn inversions(v: &mut Vec<u32>) -> usize {
    let n = v.len();
    let mut other = vec![0u32; n];
    let mut count = 0;
    let mut width = 1;
    while width < n {
        let mut start = 0;
        while start < n {
            let mid = (start + width).min(n);
            let end = (start + 2 * width).min(n);
            let (mut i, mut j, mut k) = (start, mid, start);
            while i < mid && j < end {
                if v[j] < v[i] {
                    // Every element left in the left run is greater.
                    count += mid - i;
                    other[k] = v[j];
                    j += 1;
                } else {
                    other[k] = v[i];
                    i += 1;
                }
                k += 1;
            }
            other[k..k + mid - i].copy_from_slice(&v[i..mid]);
            k += mid - i;
            other[k..k + end - j].copy_from_slice(&v[j..end]);
            start = end;
        }
        std::mem::swap(v, &mut other);
        width *= 2;
    }
    count
}

/// The positions closest (least squares) to `desired` that keep the order
/// and leave `gaps[i]` between neighbours i and i+1: subtract the cumulative
/// gaps, make the sequence non-decreasing by pooling adjacent violators
/// (each pool at its mean), add the gaps back.
pub fn place_in_order(desired: &[f64], gaps: &[f64]) -> Vec<f64> {
    let mut offset = Vec::with_capacity(desired.len());
    let mut acc = 0.0;
    for i in 0..desired.len() {
        if i > 0 {
            acc += gaps[i - 1];
        }
        offset.push(acc);
    }
    // Pools: (sum, count).
    let mut pools: Vec<(f64, usize)> = Vec::new();
    for (d, o) in desired.iter().zip(&offset) {
        pools.push((d - o, 1));
        while pools.len() > 1 {
            let (s1, c1) = pools[pools.len() - 1];
            let (s0, c0) = pools[pools.len() - 2];
            if s0 / c0 as f64 > s1 / c1 as f64 {
                pools.pop();
                *pools.last_mut().unwrap() = (s0 + s1, c0 + c1);
            } else {
                break;
            }
        }
    }
    let mut out = Vec::with_capacity(desired.len());
    for (s, c) in pools {
        out.extend(std::iter::repeat_n(s / c as f64, c));
    }
    out.iter_mut().zip(&offset).for_each(|(v, o)| *v += o);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn placement_keeps_order_and_spacing_and_is_exact_when_it_can_be() {
        assert_eq!(
            place_in_order(&[0.0, 50.0, 100.0], &[10.0, 10.0]),
            [0.0, 50.0, 100.0]
        );
        // Two nodes wanting the same spot share it symmetrically.
        assert_eq!(place_in_order(&[20.0, 20.0], &[10.0]), [15.0, 25.0]);
        let p = place_in_order(&[5.0, 0.0, 1.0, 30.0], &[4.0, 4.0, 4.0]);
        for w in p.windows(2) {
            assert!(w[1] - w[0] >= 4.0 - 1e-9, "{p:?}");
        }
    }

    fn overlap(l: &Layout, g: &Graph, a: usize, b: usize) -> bool {
        let (ax, ay) = l.centers[a];
        let (bx, by) = l.centers[b];
        (ax - bx).abs() * 2.0 < g.sizes[a].0 + g.sizes[b].0
            && (ay - by).abs() * 2.0 < g.sizes[a].1 + g.sizes[b].1
    }

    #[test]
    fn edges_run_down_except_back_edges_and_nodes_never_overlap() {
        // 0 -> 1 -> 2, 0 -> 2 (long), 2 -> 1 (a back edge).
        let g = Graph {
            sizes: vec![(40.0, 20.0), (60.0, 30.0), (30.0, 30.0), (50.0, 50.0)],
            rank: vec![0, 1, 2, 0],
            edges: vec![(0, 1), (1, 2), (0, 2), (2, 1), (3, 2)],
        };
        let l = layout(&g);
        for (e, p) in g.edges.iter().zip(&l.edges) {
            let (y0, y1) = (p.points[0].1, p.points.last().unwrap().1);
            assert_eq!(p.back, e == &(2, 1));
            assert!(if p.back { y0 > y1 } else { y0 < y1 }, "{e:?} {p:?}");
        }
        for a in 0..4 {
            for b in a + 1..4 {
                assert!(!overlap(&l, &g, a, b), "{a} and {b} overlap");
            }
        }
        // The source 3 is pulled down next to its user's layer.
        assert!(l.centers[3].1 > l.centers[0].1);
    }

    /// Crossings as they were first counted: every pair of segments.
    fn crossings_pairwise(row: &[usize], down: &[Vec<usize>], pos: &[usize]) -> usize {
        let mut segs: Vec<(usize, usize)> = row
            .iter()
            .flat_map(|&a| down[a].iter().map(move |&b| (pos[a], pos[b])))
            .collect();
        segs.sort_unstable();
        let mut total = 0;
        for i in 0..segs.len() {
            for j in i + 1..segs.len() {
                if segs[i].0 < segs[j].0 && segs[i].1 > segs[j].1 {
                    total += 1;
                }
            }
        }
        total
    }

    proptest::proptest! {
        /// Two layers in any order, any segments between them (repeated
        /// ones, several from one node): the inversion count is the count
        /// of crossing pairs.
        #[test]
        fn crossings_are_counted_as_the_pairs_were(
            upper in 1usize..12,
            lower in 1usize..12,
            segs in proptest::collection::vec((0usize..12, 0usize..12), 0..40),
            shuffle in proptest::collection::vec(0usize..1000, 24),
        ) {
            let total = upper + lower;
            let mut down = vec![Vec::new(); total];
            for (a, b) in segs {
                down[a % upper].push(upper + b % lower);
            }
            // Positions: some permutation of each layer.
            let mut row: Vec<usize> = (0..upper).collect();
            let mut next: Vec<usize> = (upper..total).collect();
            row.sort_by_key(|&v| shuffle[v % 24] * 100 + v);
            next.sort_by_key(|&v| shuffle[(v * 7) % 24] * 100 + v);
            let mut pos = vec![0; total];
            for (i, &v) in row.iter().enumerate() {
                pos[v] = i;
            }
            for (i, &v) in next.iter().enumerate() {
                pos[v] = i;
            }
            proptest::prop_assert_eq!(
                crossings(&row, &down, &pos),
                crossings_pairwise(&row, &down, &pos)
            );
        }
    }

    #[test]
    fn sweeps_remove_an_avoidable_crossing() {
        // Two chains drawn crossed in rank order: a0->b1, a1->b0.
        let g = Graph {
            sizes: vec![(10.0, 10.0); 4],
            rank: vec![0, 0, 1, 1],
            edges: vec![(0, 3), (1, 2)],
        };
        let l = layout(&g);
        let (a0, a1) = (l.centers[0].0, l.centers[1].0);
        let (b3, b2) = (l.centers[3].0, l.centers[2].0);
        assert_eq!(a0 < a1, b3 < b2, "the edges cross");
    }
}

//! Fill-reducing orderings of the stiffness matrix before its Cholesky factorisation.
//!
//! * [`OrderingMethod::NestedDissection`] (default): geometric nested dissection of the node
//!   graph (George 1973; the coordinate-bisection variant of Pothen, Simon & Liou 1990 and
//!   Miller, Teng, Thurston & Vavasis 1998). The nodes are split at the median of their
//!   longest extent; the vertex separator is a minimum vertex cover of the bipartite graph of
//!   the edges that cross the cut (König's theorem, by maximum matching); both halves are
//!   dissected recursively and numbered before the separator. Sub-graphs of at most
//!   [`LEAF_NODES`] nodes are ordered by approximate minimum degree (faer's AMD, Amestoy,
//!   Davis & Duff 1996). The three dofs of a node stay consecutive (node-blocked), so the
//!   supernodes of the factor are at least 3 wide. On regular 3-D grids of n nodes nested
//!   dissection gives O(n^{4/3}) factor entries and O(n²) flops (George & Liu 1981, §8),
//!   against the larger fill that minimum degree leaves on long, regular meshes.
//! * [`OrderingMethod::Amd`]: faer's approximate minimum degree on the dof graph.

use serde::{Deserialize, Serialize};

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::sparse::SymbolicSparseColMatRef;
use faer::sparse::linalg::amd;

/// Sub-graphs of at most this many nodes are not dissected further but ordered by AMD.
pub const LEAF_NODES: usize = 96;

/// The fill-reducing ordering applied before the Cholesky factorisation.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum OrderingMethod {
    /// Geometric nested dissection on the node coordinates, node-blocked dofs.
    #[default]
    NestedDissection,
    /// Approximate minimum degree (faer's AMD) on the dof graph.
    Amd,
}

/// Nested-dissection order of the `active` nodes of a graph with node coordinates
/// `points` and sorted neighbour lists `adjacency` (which may contain the node itself).
/// Returns the active nodes, each once, in elimination order.
pub(crate) fn nested_dissection(
    points: &[[f64; 3]],
    adjacency: &[Vec<u32>],
    active: &[bool],
) -> Vec<u32> {
    let nodes: Vec<u32> = (0..points.len() as u32)
        .filter(|&v| active[v as usize])
        .collect();
    let mut nd = Dissection {
        points,
        adjacency,
        tag: vec![0; points.len()],
        next_tag: 1,
        local: vec![u32::MAX; points.len()],
        out: Vec::with_capacity(nodes.len()),
    };
    nd.dissect(nodes);
    nd.out
}

struct Dissection<'a> {
    points: &'a [[f64; 3]],
    adjacency: &'a [Vec<u32>],
    /// Set label of every node; each split draws fresh labels, so a label identifies one
    /// side of one split and stale labels never match.
    tag: Vec<u32>,
    next_tag: u32,
    /// Scratch: local index of a node in the current leaf or boundary set.
    local: Vec<u32>,
    out: Vec<u32>,
}

impl Dissection<'_> {
    fn fresh_tag(&mut self) -> u32 {
        let t = self.next_tag;
        self.next_tag += 1;
        t
    }

    fn dissect(&mut self, mut nodes: Vec<u32>) {
        if nodes.len() <= LEAF_NODES {
            self.order_leaf(&nodes);
            return;
        }
        // Longest extent of the bounding box.
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for &v in &nodes {
            let p = self.points[v as usize];
            for i in 0..3 {
                lo[i] = lo[i].min(p[i]);
                hi[i] = hi[i].max(p[i]);
            }
        }
        let axis = (0..3)
            .max_by(|&a, &b| (hi[a] - lo[a]).total_cmp(&(hi[b] - lo[b])))
            .unwrap_or(0);
        let mid = nodes.len() / 2;
        let pts = self.points;
        nodes.select_nth_unstable_by(mid, |&a, &b| {
            pts[a as usize][axis].total_cmp(&pts[b as usize][axis])
        });
        let separator = self.split(&nodes, mid);
        let ts = self.fresh_tag();
        for &v in &separator {
            self.tag[v as usize] = ts;
        }
        let left: Vec<u32> = nodes[..mid]
            .iter()
            .copied()
            .filter(|&v| self.tag[v as usize] != ts)
            .collect();
        let right: Vec<u32> = nodes[mid..]
            .iter()
            .copied()
            .filter(|&v| self.tag[v as usize] != ts)
            .collect();
        drop(nodes);
        self.dissect(left);
        self.dissect(right);
        self.out.extend_from_slice(&separator);
    }

    /// The vertex separator between `nodes[..mid]` and `nodes[mid..]`.
    fn split(&mut self, nodes: &[u32], mid: usize) -> Vec<u32> {
        let (t0, t1) = (self.fresh_tag(), self.fresh_tag());
        for &v in &nodes[..mid] {
            self.tag[v as usize] = t0;
        }
        for &v in &nodes[mid..] {
            self.tag[v as usize] = t1;
        }
        let crosses = |this: &Self, v: u32, other: u32| {
            this.adjacency[v as usize]
                .iter()
                .any(|&m| this.tag[m as usize] == other)
        };
        let b0: Vec<u32> = nodes[..mid]
            .iter()
            .copied()
            .filter(|&v| crosses(self, v, t1))
            .collect();
        let b1: Vec<u32> = nodes[mid..]
            .iter()
            .copied()
            .filter(|&v| crosses(self, v, t0))
            .collect();
        self.min_vertex_cover(&b0, &b1, t1)
    }

    /// Minimum vertex cover of the bipartite graph between `b0` and `b1` (the nodes of
    /// side 1 carry label `t1`): a maximum matching by augmenting paths, then König's
    /// construction, cover = (b0 \ Z) ∪ (b1 ∩ Z) with Z the vertices reachable from the
    /// unmatched vertices of b0 by alternating paths.
    fn min_vertex_cover(&mut self, b0: &[u32], b1: &[u32], t1: u32) -> Vec<u32> {
        for (k, &v) in b1.iter().enumerate() {
            self.local[v as usize] = k as u32;
        }
        // Bipartite edges b0 -> local index in b1.
        let edges: Vec<Vec<u32>> = b0
            .iter()
            .map(|&v| {
                self.adjacency[v as usize]
                    .iter()
                    .filter(|&&m| self.tag[m as usize] == t1)
                    .map(|&m| self.local[m as usize])
                    .collect()
            })
            .collect();
        for &v in b1 {
            self.local[v as usize] = u32::MAX;
        }
        const NONE: u32 = u32::MAX;
        let mut mate0 = vec![NONE; b0.len()];
        let mut mate1 = vec![NONE; b1.len()];
        // Greedy initial matching.
        for (u, e) in edges.iter().enumerate() {
            if let Some(&w) = e.iter().find(|&&w| mate1[w as usize] == NONE) {
                mate0[u] = w;
                mate1[w as usize] = u as u32;
            }
        }
        // Augmenting paths by iterative depth-first search (Kuhn's algorithm).
        let mut visited = vec![0u32; b1.len()];
        let mut stamp = 0u32;
        let mut stack: Vec<(u32, usize)> = Vec::new();
        for root in 0..b0.len() {
            if mate0[root] != NONE {
                continue;
            }
            stamp += 1;
            stack.clear();
            stack.push((root as u32, 0));
            let mut found = NONE;
            while let Some(top) = stack.len().checked_sub(1) {
                let (u, next) = stack[top];
                let e = &edges[u as usize];
                if next >= e.len() {
                    stack.pop();
                    continue;
                }
                stack[top].1 = next + 1;
                let w = e[next];
                if visited[w as usize] == stamp {
                    continue;
                }
                visited[w as usize] = stamp;
                let m = mate1[w as usize];
                if m == NONE {
                    found = w;
                    break;
                }
                stack.push((m, 0));
            }
            if found != NONE {
                // Flip the path: each stacked u takes the b1 vertex it last tried.
                let mut w = found;
                while let Some((u, next)) = stack.pop() {
                    let tried = edges[u as usize][next - 1];
                    debug_assert_eq!(tried, w);
                    let previous = mate0[u as usize];
                    mate0[u as usize] = w;
                    mate1[w as usize] = u;
                    w = previous;
                }
            }
        }
        // König: alternating BFS from unmatched b0 vertices.
        let mut z0 = vec![false; b0.len()];
        let mut z1 = vec![false; b1.len()];
        let mut queue: Vec<u32> = (0..b0.len() as u32)
            .filter(|&u| mate0[u as usize] == NONE)
            .collect();
        for &u in &queue {
            z0[u as usize] = true;
        }
        while let Some(u) = queue.pop() {
            for &w in &edges[u as usize] {
                if !z1[w as usize] {
                    z1[w as usize] = true;
                    let m = mate1[w as usize];
                    if m != NONE && !z0[m as usize] {
                        z0[m as usize] = true;
                        queue.push(m);
                    }
                }
            }
        }
        b0.iter()
            .zip(&z0)
            .filter(|&(_, &z)| !z)
            .map(|(&v, _)| v)
            .chain(b1.iter().zip(&z1).filter(|&(_, &z)| z).map(|(&v, _)| v))
            .collect()
    }

    /// Orders a leaf by AMD on its induced sub-graph (natural order if AMD fails).
    fn order_leaf(&mut self, nodes: &[u32]) {
        let n = nodes.len();
        if n <= 2 {
            self.out.extend_from_slice(nodes);
            return;
        }
        for (k, &v) in nodes.iter().enumerate() {
            self.local[v as usize] = k as u32;
        }
        let mut col_ptr = Vec::with_capacity(n + 1);
        let mut row_idx = Vec::new();
        col_ptr.push(0u32);
        for &v in nodes {
            for &m in &self.adjacency[v as usize] {
                let l = self.local[m as usize];
                if l != u32::MAX {
                    row_idx.push(l);
                }
            }
            col_ptr.push(row_idx.len() as u32);
        }
        for &v in nodes {
            self.local[v as usize] = u32::MAX;
        }
        let mut perm = vec![0u32; n];
        let mut perm_inv = vec![0u32; n];
        let graph = SymbolicSparseColMatRef::new_unsorted_checked(n, n, &col_ptr, None, &row_idx);
        let req = amd::order_maybe_unsorted_scratch::<u32>(n, row_idx.len());
        let ordered = MemBuffer::try_new(req).ok().and_then(|mut mem| {
            amd::order_maybe_unsorted(
                &mut perm,
                &mut perm_inv,
                graph,
                amd::Control::default(),
                MemStack::new(&mut mem),
            )
            .ok()
        });
        match ordered {
            Some(_) => self.out.extend(perm.iter().map(|&k| nodes[k as usize])),
            None => self.out.extend_from_slice(nodes),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 2-D grid graph (5-point stencil plus the node itself).
    fn grid(nx: usize, ny: usize) -> (Vec<[f64; 3]>, Vec<Vec<u32>>) {
        let id = |i: usize, j: usize| (j * nx + i) as u32;
        let mut pts = Vec::new();
        let mut adj = Vec::new();
        for j in 0..ny {
            for i in 0..nx {
                pts.push([i as f64, j as f64, 0.0]);
                let mut nb = vec![id(i, j)];
                if i > 0 {
                    nb.push(id(i - 1, j));
                }
                if i + 1 < nx {
                    nb.push(id(i + 1, j));
                }
                if j > 0 {
                    nb.push(id(i, j - 1));
                }
                if j + 1 < ny {
                    nb.push(id(i, j + 1));
                }
                nb.sort_unstable();
                adj.push(nb);
            }
        }
        (pts, adj)
    }

    #[test]
    fn order_is_a_permutation_of_the_active_nodes() {
        let (pts, adj) = grid(40, 30);
        let active: Vec<bool> = (0..pts.len()).map(|v| v % 7 != 3).collect();
        let order = nested_dissection(&pts, &adj, &active);
        let mut seen = vec![false; pts.len()];
        for &v in &order {
            assert!(active[v as usize] && !seen[v as usize]);
            seen[v as usize] = true;
        }
        assert_eq!(order.len(), active.iter().filter(|&&a| a).count());
    }

    #[test]
    fn top_separator_of_a_grid_is_one_line() {
        // 200 × 20 grid: the first cut is across x, and the minimum vertex cover of the
        // two boundary columns is one column of 20 nodes, numbered last.
        let (pts, adj) = grid(200, 20);
        let order = nested_dissection(&pts, &adj, &vec![true; pts.len()]);
        let last = &order[order.len() - 20..];
        let x0 = pts[last[0] as usize][0];
        assert!(last.iter().all(|&v| pts[v as usize][0] == x0));
        assert!((x0 - 99.5).abs() <= 1.0);
    }
}

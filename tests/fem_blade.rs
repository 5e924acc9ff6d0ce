//! Blade study, the structure of the seed's Tables 8 and 9: the propeller-geom B4-60 blade
//! (the seed's surrogate, D = 0.22 m, P/D = 0.9, NAB) clamped at its root, with a radial
//! pressure distribution on the pressure side applied as uniform pressures on radial strips.
//!
//! * Table 8: peak von Mises stress against element count, 3 strips (as the seed).
//! * Table 9: peak von Mises stress against strip count 3, 7, 11 at equal total load.
//!
//! The radial distribution is p(ξ) = p₀ sin(π ξ), ξ = (r/R − r_h/R)/(r_t/R − r_h/R),
//! p₀ = 10 kPa (the order of the mean bollard blade loading of the seed's model propeller,
//! 85 N over 4 blades of 5.7e-3 m², times the peak-to-mean ratio π/2). On a strip the
//! pressure is the area-weighted mean of p over the strip's faces, so every strip count
//! applies the same ∫ p dA.
//!
//! The TET10 midside nodes sit at the straight edge midpoints, as propeller-geom's
//! `blade_solid_mesh` places them. Placed on the curved surfaces, on the thin, strongly
//! curved edge and tip cells they leave det J at some element vertices near zero (measured
//! below on `blade_solid_mesh_with_ratio(.., 0)`), and the nodal stresses, which are each
//! element's field evaluated at its vertices, then blow up (hundreds of MPa to GPa at a few
//! trailing-edge and tip nodes, growing under refinement). Straight-sided TET10 have a
//! constant Jacobian; the geometric error of the flat facets is O(h²) and vanishes with
//! refinement.

#![allow(clippy::needless_range_loop)]

use fem_tet::element::{TET_NODE_COORDS, physical_gradients, tet_shape_gradients};
use fem_tet::material::von_mises;
use fem_tet::{Dirichlet, ElementOrder, Load, Material, StaticAnalysis, TetMesh};
use propeller_geom::{BoundaryTag, Propeller, SolidMesh, SolidMeshOptions, TetOrder};

/// Nickel-aluminium bronze (NAB): Young's modulus \[Pa\] and Poisson ratio.
const E_NAB: f64 = 117.6e9;
const NU_NAB: f64 = 0.34;

const P0: f64 = 10e3;

struct Blade {
    mesh: TetMesh,
    /// (r/R, area) of the pressure-side faces, in the order of face group "face".
    faces: Vec<(f64, f64)>,
    /// r/R at the root and at the tip of the mesh.
    hub: f64,
    tip: f64,
}

fn solid(prop: &Propeller, grid: [usize; 3]) -> SolidMesh {
    prop.blade_solid_mesh(&SolidMeshOptions {
        span: grid[0],
        chord: grid[1],
        thickness: grid[2],
        order: TetOrder::Quadratic,
    })
    .unwrap()
}

/// Smallest ratio over the elements of det J at a vertex or midside node to det J at the
/// element centroid (1 for a straight-sided element).
fn min_jacobian_ratio(points: &[[f64; 3]], tets: &[Vec<usize>]) -> f64 {
    let mut d = [[0.0; 3]; 10];
    let mut g = [[0.0; 3]; 10];
    let mut worst = f64::INFINITY;
    for t in tets {
        let x: Vec<[f64; 3]> = t.iter().map(|&n| points[n]).collect();
        let mut det = |xi: [f64; 3]| {
            tet_shape_gradients(xi, &mut d);
            physical_gradients(&x, &d, &mut g)
        };
        let centre = det([0.25; 3]);
        for xi in TET_NODE_COORDS {
            worst = worst.min(det(xi) / centre);
        }
    }
    worst
}

fn blade(prop: &Propeller, grid: [usize; 3]) -> Blade {
    let solid = solid(prop, grid);
    let points = solid.points.clone();
    let cells: Vec<usize> = solid.tets.iter().flatten().copied().collect();
    let mut mesh = TetMesh::new(points, ElementOrder::Quadratic, cells).unwrap();
    let (mut root, mut face_nodes, mut faces) = (Vec::new(), Vec::new(), Vec::new());
    for (f, b) in solid.boundary.iter().enumerate() {
        match b.tag {
            BoundaryTag::Root => root.extend_from_slice(&b.nodes),
            BoundaryTag::Face => {
                face_nodes.extend_from_slice(&b.nodes);
                faces.push((b.params[0], solid.face_area(f)));
            }
            _ => {}
        }
    }
    mesh.add_face_group("root", &root).unwrap();
    mesh.add_face_group("face", &face_nodes).unwrap();
    let r = solid.boundary.iter().map(|b| b.params[0]);
    let (hub, tip) = (
        r.clone()
            .fold(f64::INFINITY, f64::min)
            .min(prop.hub_ratio()),
        r.fold(0.0, f64::max),
    );
    Blade {
        mesh,
        faces,
        hub: prop.hub_ratio().max(hub),
        tip,
    }
}

impl Blade {
    fn xi(&self, r: f64) -> f64 {
        ((r - self.hub) / (self.tip - self.hub)).clamp(0.0, 1.0)
    }

    /// Face pressures: uniform per strip (area-weighted mean of the profile), or the
    /// profile sampled at every face for `None`.
    fn pressures(&self, strips: Option<usize>) -> Vec<f64> {
        let sampled: Vec<f64> = self
            .faces
            .iter()
            .map(|&(r, _)| P0 * (std::f64::consts::PI * self.xi(r)).sin())
            .collect();
        let Some(n) = strips else { return sampled };
        let strip = |r: f64| ((self.xi(r) * n as f64).floor() as usize).min(n - 1);
        let (mut pa, mut a) = (vec![0.0; n], vec![0.0; n]);
        for (&(r, area), p) in self.faces.iter().zip(&sampled) {
            pa[strip(r)] += p * area;
            a[strip(r)] += area;
        }
        self.faces
            .iter()
            .map(|&(r, _)| pa[strip(r)] / a[strip(r)])
            .collect()
    }

    /// (∫ p dA \[N\], ∫ p (r/R − r_h/R) dA \[N\]): the resultant and its first radial
    /// moment about the root, which drives the root bending stress.
    fn resultants(&self, pressures: &[f64]) -> (f64, f64) {
        self.faces
            .iter()
            .zip(pressures)
            .fold((0.0, 0.0), |(f, m), (&(r, a), p)| {
                (f + p * a, m + p * a * (r - self.hub))
            })
    }
}

struct Peak {
    /// Largest nodal (averaged) von Mises stress \[MPa\] and its ξ.
    von_mises: f64,
    xi: f64,
    /// Largest element-centroid von Mises stress \[MPa\].
    centroid: f64,
    /// Largest displacement \[mm\].
    u_max: f64,
}

fn solve(b: &Blade, analysis: &StaticAnalysis, pressures: Vec<f64>) -> Peak {
    let load = Load::FacePressures {
        group: "face".into(),
        pressures,
    };
    let s = analysis.solve(&[load]).unwrap();
    // Reactions balance the applied pressure load: componentwise and in the solver's
    // measure |applied + reactions| / |applied|.
    let scale = s.applied_force.iter().map(|f| f * f).sum::<f64>().sqrt();
    for k in 0..3 {
        let imbalance = (s.applied_force[k] + s.reaction_force[k]).abs();
        assert!(imbalance < 1e-8 * scale, "component {k}: {imbalance} N");
    }
    assert!(s.equilibrium_error < 1e-8, "{}", s.equilibrium_error);
    let (vm, node) = s.max_von_mises();
    let p = b.mesh.points()[node];
    let radius = b
        .mesh
        .points()
        .iter()
        .map(|q| q[1].hypot(q[2]))
        .fold(0.0, f64::max)
        / b.tip;
    Peak {
        von_mises: vm / 1e6,
        xi: b.xi(p[1].hypot(p[2]) / radius),
        centroid: s.element_stress.iter().map(von_mises).fold(0.0, f64::max) / 1e6,
        u_max: 1e3 * s.max_displacement().0,
    }
}

/// Table 8 and Table 9 analogues. Asserted: (1) the peak von Mises stress converges: the
/// change between successive grids (refined ×2, then ×1.5 in every direction) decreases and
/// the last is below 5 %; (2) reactions balance the pressure load to 1e-8; (3) all strip
/// counts apply the same ∫ p dA (1e-12), and the peak stress of 3, 7 and 11 strips tends
/// to the stress of the continuous profile: its deviation decreases with the strip count
/// and is bounded by the deviation of the root moment ∫ p (r − r_h) dA, the quantity that
/// sets the root bending stress, plus 0.1 % (the stress at ξ ≈ 0.1 also feels the local
/// load shape).
#[test]
fn blade_mesh_and_strip_study() {
    let prop = Propeller::wageningen_b(4, 0.6, 0.9, 0.22).unwrap();
    let nab = Material::new(E_NAB, NU_NAB, 7600.0).unwrap();
    let grids = [[8, 6, 1], [16, 12, 2], [24, 18, 3]];
    let curved = prop
        .blade_solid_mesh_with_ratio(
            &SolidMeshOptions {
                span: grids[1][0],
                chord: grids[1][1],
                thickness: grids[1][2],
                order: TetOrder::Quadratic,
            },
            0.0,
        )
        .unwrap();
    let ratio = min_jacobian_ratio(&curved.points, &curved.tets);
    eprintln!(
        "curved-edge TET10 of the {:?} grid: min det J(node) / det J(centroid) = {ratio:.2e}",
        grids[1]
    );
    eprintln!("Table 8 analogue (3 strips):");
    eprintln!(
        "| grid (span×chord×thickness) | elements | DOF | peak σ_vM (MPa) | change | at ξ | peak centroid σ_vM (MPa) | max |u| (mm) |"
    );
    eprintln!("|---|---|---|---|---|---|---|---|");
    let blades: Vec<Blade> = grids.iter().map(|&g| blade(&prop, g)).collect();
    let mut peaks: Vec<f64> = Vec::new();
    let mut finest = None;
    for (grid, b) in grids.iter().zip(&blades) {
        let a = StaticAnalysis::new(&b.mesh, nab, &[Dirichlet::fixed("root")]).unwrap();
        let p = solve(b, &a, b.pressures(Some(3)));
        let change = peaks.last().map_or("—".into(), |q| {
            format!("{:+.2} %", 100.0 * (p.von_mises / q - 1.0))
        });
        eprintln!(
            "| {}×{}×{} | {} | {} | {:.4} | {change} | {:.2} | {:.4} | {:.5} |",
            grid[0],
            grid[1],
            grid[2],
            b.mesh.num_cells(),
            a.stats().dofs,
            p.von_mises,
            p.xi,
            p.centroid,
            p.u_max
        );
        peaks.push(p.von_mises);
        finest = Some((b, a));
    }
    let changes: Vec<f64> = peaks
        .windows(2)
        .map(|w| (w[1] / w[0] - 1.0).abs())
        .collect();
    assert!(changes[1] < changes[0], "changes {changes:?}");
    assert!(changes[1] < 0.05, "changes {changes:?}");

    let (b, a) = finest.unwrap();
    let profile = b.pressures(None);
    let (f_ref, m_ref) = b.resultants(&profile);
    let reference = solve(b, &a, profile);
    eprintln!(
        "Table 9 analogue ({}×{}×{} grid):",
        grids[2][0], grids[2][1], grids[2][2]
    );
    eprintln!(
        "| strips | ∫p dA (N) | root moment vs profile | peak σ_vM (MPa) | vs profile | max |u| (mm) |"
    );
    eprintln!("|---|---|---|---|---|---|");
    let mut deviations = Vec::new();
    for strips in [3, 7, 11] {
        let pressures = b.pressures(Some(strips));
        let (f, m) = b.resultants(&pressures);
        assert!((f / f_ref - 1.0).abs() < 1e-12, "{f} vs {f_ref}");
        let p = solve(b, &a, pressures);
        let (dm, ds) = (m / m_ref - 1.0, p.von_mises / reference.von_mises - 1.0);
        eprintln!(
            "| {strips} | {f:.5} | {:+.3} % | {:.4} | {:+.3} % | {:.5} |",
            100.0 * dm,
            p.von_mises,
            100.0 * ds,
            p.u_max
        );
        assert!(
            ds.abs() <= dm.abs() + 1e-3,
            "{strips} strips: stress {ds}, moment {dm}"
        );
        deviations.push(ds.abs());
    }
    eprintln!(
        "| profile | {f_ref:.5} | 0 | {:.4} | 0 | {:.5} |",
        reference.von_mises, reference.u_max
    );
    assert!(
        deviations[0] > deviations[1] && deviations[1] > deviations[2],
        "{deviations:?}"
    );
}

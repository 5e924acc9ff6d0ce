//! Convergence of the edge submodel (`brash::submodel`): a unit contact force on the back
//! of the seed's surrogate (model scale) at 0.9 R, 5 % of the chord behind the leading edge,
//! spread over the default footprint (the ice particle's radius), on whole-blade meshes and
//! on edge windows of each, against the window's cell size, extent and thickness cells.
//!
//! Run: `cargo run --release --example edge_submodel_study`.
use brash::blade::BladeFem;
use brash::ice::ContactSample;
use brash::scenario::Scenario;
use brash::submodel::{WindowSettings, contacts_inside, edge_window, window_analysis};
use brash::workflow::elastic_material;
use fem_tet::ElementOrder;
use propeller_geom::{BoundaryTag, Side};
use std::time::Instant;

const AT: (f64, f64) = (0.9, 0.05);

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let scenario = Scenario::seed_default();
    let prop = scenario.propeller()?;
    let material = elastic_material(&scenario)?;
    let a = scenario.contact_footprint_radius();
    let sample = ContactSample {
        tag: BoundaryTag::Back,
        r_over_r: AT.0,
        chord_fraction: AT.1,
        pressure: 0.0,
        force: 1.0,
        position: prop.surface_point(AT.0, AT.1, Side::Back),
    };
    println!(
        "D {:.3} m, footprint a {:.2} mm, chord at 0.9 R {:.1} mm, thickness there {:.3} mm",
        prop.diameter(),
        1e3 * a,
        1e3 * prop.chord(AT.0),
        1e3 * prop.thickness_at(AT.0, AT.1)
    );
    let peak_of =
        |fem: &BladeFem, sol: &fem_tet::StaticSolution| BladeFem::peak_von_mises_mpa(sol) * 1e6;
    let grids = [[36, 10, 2]];
    println!("| whole blade | elements | whole-blade peak, kPa | time, s |");
    let mut globals = Vec::new();
    for g in grids {
        let t = Instant::now();
        let fem = BladeFem::new(&prop, g, ElementOrder::Quadratic)?;
        let analysis = fem.analysis(material)?;
        let p = fem.contact_pressures(&[sample], a);
        let sol = analysis.solve(&[fem.face_pressures(p)])?;
        println!(
            "| {}×{}×{} | {} | {:.0} | {:.2} |",
            g[0],
            g[1],
            g[2],
            fem.elements(),
            1e-3 * peak_of(&fem, &sol),
            t.elapsed().as_secs_f64()
        );
        globals.push((g, fem, sol));
    }
    let at = brash::blade::PeakLocation {
        r_over_r: AT.0,
        chord_fraction: AT.1,
        surface: BoundaryTag::Back,
    };
    let base = WindowSettings::default();
    let w = |finest: f64, growth: f64, coarsest: f64, t: usize| WindowSettings {
        finest_cell: finest,
        growth,
        coarsest_cell: coarsest,
        thickness_cells: t,
        ..base
    };
    let variants: Vec<(&str, WindowSettings)> = vec![
        ("A 1/12 1.15 1/3 t6", w(1.0 / 12.0, 1.15, 1.0 / 3.0, 6)),
        ("B 1/16 1.1 1/4 t6", w(1.0 / 16.0, 1.1, 0.25, 6)),
        ("C 1/16 1.1 1/4 t8", w(1.0 / 16.0, 1.1, 0.25, 8)),
        ("D 1/24 1.08 1/5 t8", w(1.0 / 24.0, 1.08, 0.2, 8)),
    ];

    println!("| window | driven by | elements | window peak, kPa | time, s |");
    for (name, s) in &variants {
        for (g, fem, sol) in &globals {
            if *name != "default" && *g != [36, 10, 2] {
                continue;
            }
            let t = Instant::now();
            let w = edge_window(&prop, &at, a, s);
            let local = BladeFem::window(&prop, &w)?;
            let analysis = window_analysis(&local, material, fem, sol)?;
            let (inside, crossing) = contacts_inside(&prop, &w, &[sample], a);
            assert!(crossing == 0.0 && inside.len() == 1);
            let p = local.contact_pressures(&inside, a);
            let lsol = analysis.solve(&[local.face_pressures(p)])?;
            let cut_nodes: std::collections::HashSet<usize> = local
                .mesh
                .group_nodes(brash::blade::CUT)?
                .into_iter()
                .collect();
            let (_, e) = lsol.max_von_mises();
            let vm: Vec<f64> = lsol
                .element_stress
                .iter()
                .map(fem_tet::material::von_mises)
                .collect();
            let emax = (0..vm.len())
                .max_by(|x, y| vm[*x].total_cmp(&vm[*y]))
                .unwrap();
            let on_cut = local.mesh.cell(emax).iter().any(|n| cut_nodes.contains(n));
            let _ = e;
            let (core, ce) = brash::submodel::core_peak(&prop, &local, &w, a, &lsol).unwrap();
            println!(
                "   peak at {:?}, element touches cut: {on_cut}; core {:.0} kPa at {}",
                local.peak_location(&lsol).map(|p| p.to_string()),
                core * 1e3,
                local.location_of(ce).unwrap()
            );
            println!(
                "| {name} | {}×{}×{} | {} | {:.0} | {:.2} |",
                g[0],
                g[1],
                g[2],
                local.elements(),
                1e-3 * peak_of(&local, &lsol),
                t.elapsed().as_secs_f64()
            );
        }
    }
    Ok(())
}

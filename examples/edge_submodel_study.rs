//! Accuracy against cost of the edge submodel (`brash::submodel`): a unit contact force on
//! the back of the seed's surrogate (model scale, D 0.22 m) at 0.9 R, 5 % of the chord
//! behind the leading edge (0.33 mm thick), spread over the default footprint (the ice
//! particle's radius, 2.5 mm). The whole blade refined everywhere against edge windows
//! driven by the quick 36×10×2 blade, each against the finest window (1/24 of a footprint
//! at the contact, 8 cells through the thickness), over the wall time (mesh, factorisation,
//! solve; a window's includes its driving blade's). Also: the quick window driven by finer
//! blades, and with a larger window.
//!
//! Run: `cargo run --release --example edge_submodel_study` (writes
//! `docs/edge-submodel-cost.{csv,svg}`; about six minutes on 2 cores).
use brash::blade::{BladeFem, PeakLocation};
use brash::ice::ContactSample;
use brash::report::{PlotLabels, RunFolder, Series};
use brash::scenario::{Fidelity, Scenario};
use brash::submodel::{WindowSettings, contacts_inside, core_peak, edge_window, window_analysis};
use brash::workflow::elastic_material;
use fem_tet::{ElementOrder, Material, StaticSolution};
use propeller_geom::{BoundaryTag, Propeller, Side};
use std::time::Instant;

const AT: (f64, f64) = (0.9, 0.05);
const WHOLE: [[usize; 3]; 4] = [[36, 10, 2], [48, 16, 3], [72, 20, 3], [144, 20, 3]];

struct Setup {
    prop: Propeller,
    material: Material,
    footprint: f64,
    contact: ContactSample,
}

/// The whole blade under the contact: the blade, its solution, peak (MPa) and seconds.
fn whole_blade(
    s: &Setup,
    grid: [usize; 3],
) -> Result<(BladeFem, StaticSolution, f64, f64), Box<dyn std::error::Error>> {
    let t = Instant::now();
    let fem = BladeFem::new(&s.prop, grid, ElementOrder::Quadratic)?;
    let load = fem.face_pressures(fem.contact_pressures(&[s.contact], s.footprint));
    let sol = fem.analysis(s.material)?.solve(&[load])?;
    let peak = BladeFem::peak_von_mises_mpa(&sol);
    Ok((fem, sol, peak, t.elapsed().as_secs_f64()))
}

/// A window about the contact driven by `global`: elements, core peak (MPa), seconds.
fn window(
    s: &Setup,
    w: &WindowSettings,
    global: &BladeFem,
    sol: &StaticSolution,
) -> Result<(usize, f64, f64), Box<dyn std::error::Error>> {
    let t = Instant::now();
    let at = PeakLocation {
        r_over_r: AT.0,
        chord_fraction: AT.1,
        surface: BoundaryTag::Back,
    };
    let window = edge_window(&s.prop, &at, s.footprint, w)?;
    let local = BladeFem::window(&s.prop, &window)?;
    let analysis = window_analysis(&local, s.material, global, sol)?;
    let (inside, _) = contacts_inside(&s.prop, &window, &[s.contact], s.footprint);
    let lsol =
        analysis.solve(&[local.face_pressures(local.contact_pressures(&inside, s.footprint))])?;
    let (peak, e) = core_peak(&s.prop, &local, &window, s.footprint, &lsol).ok_or("empty core")?;
    eprintln!(
        "  window peak at {}",
        local.location_of(e).ok_or("no place")?
    );
    Ok((local.elements(), peak, t.elapsed().as_secs_f64()))
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let scenario = Scenario::seed_default();
    let prop = scenario.propeller()?;
    let contact = ContactSample {
        tag: BoundaryTag::Back,
        r_over_r: AT.0,
        chord_fraction: AT.1,
        pressure: 0.0,
        force: 1.0,
        position: prop.surface_point(AT.0, AT.1, Side::Back),
    };
    let s = Setup {
        material: elastic_material(&scenario)?,
        footprint: scenario.contact_footprint_radius(),
        prop,
        contact,
    };
    let level = |l: Fidelity| brash::plan::Resolution::of(l).edge_window;
    let graded = |finest: f64, growth: f64, coarsest: f64, thickness_cells: usize| WindowSettings {
        finest_cell: finest,
        growth,
        coarsest_cell: coarsest,
        thickness_cells,
        ..WindowSettings::default()
    };
    let reference = graded(1.0 / 24.0, 1.08, 0.2, 8);
    let windows: Vec<(String, WindowSettings)> = vec![
        ("cells a/4, 4 through".into(), graded(0.25, 1.2, 0.5, 4)),
        ("cells a/8, 4 through".into(), graded(0.125, 1.2, 0.5, 4)),
        ("quick (a/8, 6 through)".into(), level(Fidelity::Quick)),
        ("standard (a/12)".into(), level(Fidelity::Standard)),
        ("fine (a/16)".into(), level(Fidelity::Fine)),
        ("a/16, 8 through".into(), graded(1.0 / 16.0, 1.1, 0.25, 8)),
    ];
    let mut whole = Vec::new();
    for grid in WHOLE {
        let (fem, sol, peak, seconds) = whole_blade(&s, grid)?;
        eprintln!(
            "whole blade {grid:?}: {} elements, {peak:.3} MPa, {seconds:.2} s",
            fem.elements()
        );
        whole.push((grid, fem, sol, peak, seconds));
    }
    let (_, quick_fem, quick_sol, _, quick_s) = &whole[0];
    let (ref_elements, ref_peak, ref_s) = window(&s, &reference, quick_fem, quick_sol)?;
    eprintln!("reference window: {ref_elements} elements, {ref_peak:.3} MPa, {ref_s:.1} s");
    let mut rows = Vec::new();
    let mut csv = Vec::new();
    let (mut whole_points, mut window_points) = (Vec::new(), Vec::new());
    for (grid, fem, _, peak, seconds) in &whole {
        let e = peak / ref_peak - 1.0;
        rows.push(format!(
            "| whole blade {}×{}×{} | {} | {peak:.2} | {:+.1} % | {seconds:.1} |",
            grid[0],
            grid[1],
            grid[2],
            fem.elements(),
            100.0 * e
        ));
        csv.push(vec![0.0, fem.elements() as f64, *seconds, *peak, e]);
        whole_points.push((seconds.log10(), e.abs()));
    }
    for (name, w) in windows.iter().chain(std::iter::once(&(
        "reference (a/24, 8 through)".to_string(),
        reference,
    ))) {
        let (elements, peak, seconds) = if w == &reference {
            (ref_elements, ref_peak, ref_s)
        } else {
            window(&s, w, quick_fem, quick_sol)?
        };
        let total = seconds + quick_s;
        let e = peak / ref_peak - 1.0;
        rows.push(format!(
            "| window {name}, on 36×10×2 | {elements} | {peak:.2} | {:+.1} % | {total:.1} |",
            100.0 * e
        ));
        csv.push(vec![1.0, elements as f64, total, peak, e]);
        if w != &reference {
            window_points.push((total.log10(), e.abs()));
        }
    }
    let quick = level(Fidelity::Quick);
    for (grid, fem, sol, _, seconds) in &whole[1..3] {
        let (elements, peak, window_s) = window(&s, &quick, fem, sol)?;
        rows.push(format!(
            "| window quick, on {}×{}×{} | {elements} | {peak:.2} | {:+.1} % | {:.1} |",
            grid[0],
            grid[1],
            grid[2],
            100.0 * (peak / ref_peak - 1.0),
            window_s + seconds
        ));
    }
    for (name, w) in [
        (
            "half span 6 a",
            WindowSettings {
                half_span: 6.0,
                ..quick
            },
        ),
        (
            "chord 9 a",
            WindowSettings {
                chord_extent: 9.0,
                ..quick
            },
        ),
    ] {
        let (elements, peak, seconds) = window(&s, &w, quick_fem, quick_sol)?;
        rows.push(format!(
            "| window quick, {name}, on 36×10×2 | {elements} | {peak:.2} | {:+.1} % | {:.1} |",
            100.0 * (peak / ref_peak - 1.0),
            seconds + quick_s
        ));
    }
    println!(
        "| model | elements | peak under the contact, MPa | against the reference | wall time, s |"
    );
    println!("|---|---|---|---|---|");
    for r in rows {
        println!("{r}");
    }
    let folder = RunFolder::create(std::path::Path::new("docs"))?;
    folder.write_csv(
        "edge-submodel-cost.csv",
        &[
            "window",
            "elements",
            "wall_time_s",
            "peak_mpa",
            "change_vs_reference",
        ],
        &csv,
    )?;
    folder.line_plot(
        "edge-submodel-cost.svg",
        &PlotLabels {
            title: "Unit contact at the leading edge (0.9 R, 5 % chord): error against the finest window",
            x: "log10 of the wall time (s)",
            y: "|stress / reference - 1|",
        },
        &[
            Series::line("whole blade refined everywhere (36x10x2 to 144x20x3)", whole_points),
            Series::line("edge window on the 36x10x2 blade (a/4 to a/16 at the contact)", window_points),
        ],
    )?;
    Ok(())
}

//! The seed's surrogate blade at full scale checked by IACS UR I3 (2007 Corr.1) for every
//! polar class, on the blade itself: the FEM load cases and how far their governing peak
//! moves on a 1.5 times finer mesh, the root-area peak, the fatigue amplitude and the edge
//! thickness, through `brash::rules` (the check `brash run` and `brash uri3 --fem` make).
//!
//! Blade: `data/propellers/p1489r-surrogate.toml` (B4-60, P/D 0.80) scaled to D 3.19 m, open,
//! fixed pitch, NAB; n 2.63 rps nominal (Froude scaling of the seed's 10 rps at 0.22 m).
//!
//! Run: `cargo run --release --example uri3_blade`.
use brash::plan::Resolution;
use brash::rules::{self, FemBlade};
use brash::scenario::Fidelity;
use fem_tet::{ElementOrder, Material};
use uri3_rules::{Edition, IceClass, IceLoads, PropellerData};

const D_M: f64 = 3.19;
const NOMINAL_RPS: f64 = 2.63;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let model = propeller_geom::Propeller::from_spec("data/propellers/p1489r-surrogate.toml")?;
    let blade = rules::scaled(&model, D_M)?;
    let sigma_ref = uri3_rules::Material::from_library("nab")?.sigma_ref_mpa(Edition::Ur2007Corr1);
    let fem = FemBlade {
        elastic: Material::new(117.6e9, 0.34, 7600.0)?,
        // The quick fidelity's blade, as `brash uri3 --fem` meshes it.
        grid: Resolution::of(Fidelity::Quick).fem_grid,
        order: ElementOrder::Quadratic,
    };
    let r07 = blade.section(0.7);
    println!(
        "{} at D {D_M} m, open FP, n {NOMINAL_RPS} rps, NAB sigma_ref {sigma_ref:.2} MPa; \
         FEM TET10 {:?}, mesh check on {:?}\n",
        model.description().name,
        fem.grid,
        rules::finer_grid(fem.grid)
    );
    println!(
        "{:<5} {:>8} {:>8} {:>10} {:>7} {:>11} {:>8} {:>11} {:>11} {:>9}",
        "class",
        "Fb kN",
        "Ff kN",
        "governing",
        "SF",
        "finer SF",
        "root SF",
        "sig_ice MPa",
        "LE ratio",
        "edges"
    );
    for class in IceClass::ALL {
        let data = PropellerData::new(
            class,
            D_M,
            blade.hub_ratio(),
            blade.expanded_area_ratio(),
            blade.blades() as u32,
            NOMINAL_RPS,
        )?
        .with_section_07(r07.pitch_m / D_M, r07.thickness_max_m / D_M)
        .with_chord_07_m(r07.chord_m);
        let loads = IceLoads::compute(&data, Edition::Ur2007Corr1)?;
        let cases = rules::load_cases(&blade, &loads, sigma_ref, &fem, None)?;
        let mesh = rules::mesh_check(&blade, &loads, sigma_ref, &fem, &cases)?;
        let governing = rules::governing(&cases.cases);
        let g = cases
            .cases
            .iter()
            .position(|c| c.case == governing)
            .unwrap_or(0);
        let root_peak = mesh
            .root_area_peak_mpa
            .iter()
            .flatten()
            .copied()
            .fold(0.0, f64::max);
        let edges = rules::edge_check(&blade, class, sigma_ref, true)?;
        let le = edges
            .governing_of(uri3_rules::Edge::Leading)
            .map_or(f64::NAN, |s| s.ratio);
        println!(
            "{:<5} {:>8.1} {:>8.1} {:>10} {:>7.2} {:>11.2} {:>8.2} {:>11.1} {:>11.3} {:>9}",
            class.to_string(),
            loads.fb_kn,
            loads.ff_kn,
            governing.trim_start_matches("UR I3 "),
            cases.cases[g].safety_factor,
            sigma_ref / mesh.finer_peak_mpa[g],
            sigma_ref / root_peak,
            cases.fatigue.map_or(f64::NAN, |f| f.sigma_ice_max_mpa),
            le,
            if edges.passes() { "pass" } else { "FAIL" }
        );
    }
    println!(
        "\nSF: sigma_ref over the governing case's peak von Mises stress (required 1.5); finer \
         SF: the same case on the finer mesh; root SF: over the largest root-area (r/R < 0.5) \
         peak of any case; sig_ice: the fatigue amplitude (sigma_ice)max of cases 1 and 3 or 2 \
         and 4 in the root area; LE ratio: the thinnest leading-edge station's thickness over \
         the required one (I3.6.5)."
    );
    Ok(())
}

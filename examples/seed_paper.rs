//! Reproduces the seed paper's tables side by side with the seed's values: the embedded
//! default scenario (P1489R surrogate, D 0.22 m, 10 rps; J = 0.4, 0.5, 0.6 and bollard) run
//! through the whole chain, then Tables 6–9 and the safety factors printed with the seed's.
//!
//! ```sh
//! cargo run --release --example seed_paper                 # quick fidelity
//! cargo run --release --example seed_paper -- standard     # standard fidelity
//! ```

use brash::output::seed_tables;
use brash::scenario::{Fidelity, Scenario};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let level = match std::env::args().nth(1).as_deref() {
        Some("standard") => Fidelity::Standard,
        Some("fine") => Fidelity::Fine,
        _ => Fidelity::Quick,
    };
    let scenario = Scenario::seed_default();
    let out = std::path::PathBuf::from("runs").join(format!("seed-paper-{level:?}").to_lowercase());
    let r = brash::workflow::run(&scenario, level, &out, true)?;
    let seed = seed_tables();

    println!("Table 6, open water: J, KT (Brash / seed), 10KQ (Brash / seed)");
    for (k, j) in r.open_water.j.iter().enumerate() {
        let s = seed.open_water.J.iter().position(|x| (x - j).abs() < 1e-9);
        let (skt, skq) = s.map_or((f64::NAN, f64::NAN), |s| {
            (seed.open_water.KT[s], seed.open_water.KQ10[s])
        });
        println!(
            "  {j:.1}  {:.4} / {skt:.4}   {:.4} / {skq:.4}",
            r.open_water.kt[k],
            10.0 * r.open_water.kq[k]
        );
    }
    println!("Table 7, ice flow: J, eta drop (Brash / seed), KT ice, 10KQ ice");
    for p in r.ice_flow.iter().filter(|p| p.j > 0.0) {
        let s = seed.ice_flow.J.iter().position(|x| (x - p.j).abs() < 1e-9);
        let drop = s.map_or(f64::NAN, |s| seed.ice_flow.eta_drop[s]);
        println!(
            "  {:.1}  {:.2} % / {:.2} %   {:.4}   {:.4}",
            p.j,
            100.0 * p.eta_drop,
            100.0 * drop,
            p.kt,
            10.0 * p.kq
        );
    }
    if let Some(p) = r.ice_flow.iter().find(|p| p.j == 0.0) {
        let b = &seed.bollard;
        println!(
            "Bollard (section 4.3): thrust ow / ice {:.2} / {:.2} N (seed {:.2} / {:.2}), \
             torque {:.3} / {:.3} N m (seed {:.2} / {:.2}), {} impacts",
            p.shaft.thrust_open_water_n,
            p.shaft.thrust_n,
            b.thrust_ow_n,
            b.thrust_ice_n,
            p.shaft.torque_open_water_nm,
            p.shaft.torque_nm,
            b.torque_ow_nm,
            b.torque_ice_nm,
            p.impacts
        );
    }
    println!("Strength (seed SF: 23.5 at J 0.6 ice, 44.4 at J 0 ice, 68.3 at J 0 open water)");
    for c in &r.strength {
        println!(
            "  {:<44} {:>9.3} MPa  SF {:>7.1}",
            c.case, c.max_von_mises_mpa, c.safety_factor
        );
    }
    println!("UR I3 at full scale");
    for c in &r.uri3 {
        println!(
            "  {:<44} {:>9.1} MPa  SF {:>7.2}",
            c.case, c.max_von_mises_mpa, c.safety_factor
        );
    }
    for m in &r.missing {
        println!("missing: {m}");
    }
    println!("report: {}", out.join("report.md").display());
    Ok(())
}

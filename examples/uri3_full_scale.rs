//! The seed paper's propeller at full scale checked by IACS UR I3 (2007 Corr.1) for every
//! polar class: rule loads, load-case forces, the simplified root stress and the sigma_ref it
//! requires, against the seed's NAB (sigma_ref 364.04 MPa).
//!
//! Propeller (seed Table 2, full scale): D 3.19 m, EAR 0.6, Z 4, P/D 0.9, fixed pitch, open.
//! The seed gives no hub, chord or thickness, so those come from its public surrogate, the
//! Wageningen B4-60 (data in data/reference/wageningen-b.md): d/D 0.167,
//! c0.7/D 0.3216, t0.7/D 0.0156, root section at 0.3R with c/D 0.2823, t/D 0.0324.
//! Speed: the seed runs the 0.22 m model at 10 rps; Froude scaling (n ~ D^-1/2) gives
//! 10 / sqrt(3.19 / 0.22) = 2.63 rps (158 rpm) at full scale, a usual speed for this size,
//! taken as the nominal MCR speed; the rule's FP design n is 85 % of it.
//!
//! Run: `cargo run --release --example uri3_full_scale`.
use uri3_rules::{
    Edge, EdgeThickness, Edition, IceClass, Material, PropellerData, PropellerLocation,
    RootSection, assess,
};

const D_M: f64 = 3.19;
const HUB_RATIO: f64 = 0.167;
const EAR: f64 = 0.6;
const BLADES: u32 = 4;
const PITCH_RATIO: f64 = 0.9;
const T07_OVER_D: f64 = 0.0156;
const C07_OVER_D: f64 = 0.3216;
const ROOT_R_OVER_R: f64 = 0.3;
const ROOT_C_OVER_D: f64 = 0.2823;
const ROOT_T_OVER_D: f64 = 0.0324;

fn nominal_rps() -> f64 {
    10.0 / (D_M / 0.22_f64).sqrt()
}

/// The root thickness that would just meet the required safety factor: sigma_st scales with
/// 1/t^2 (UR I3 2007, I3.6.3), so t_req = t sqrt(required sigma_ref / sigma_ref).
fn root_thickness_for_sf(r: &uri3_rules::RootCheck, sigma_ref_mpa: f64) -> f64 {
    r.section.thickness_m * (r.stress_check.required_sigma_ref_mpa / sigma_ref_mpa).sqrt()
}

fn main() -> Result<(), uri3_rules::Uri3Error> {
    let edition = Edition::Ur2007Corr1;
    let nab = Material::from_library("nab")?;
    let root = RootSection::new(ROOT_R_OVER_R, ROOT_C_OVER_D * D_M, ROOT_T_OVER_D * D_M)?;
    println!(
        "Seed propeller at full scale: D {D_M} m, EAR {EAR}, Z {BLADES}, P/D {PITCH_RATIO}, FP, \
         n {:.3} rps nominal; NAB sigma_ref {:.2} MPa (UR I3 2007 Corr.1)\n",
        nominal_rps(),
        nab.sigma_ref_mpa(edition)
    );
    println!(
        "{:<5} {:>8} {:>8} {:>8} {:>8} {:>9} {:>9} {:>10} {:>6} {:>7} {:>9} {:>10} {:>9}",
        "class",
        "n rps",
        "Fb kN",
        "Ff kN",
        "Tb kN",
        "Qmax kNm",
        "sig_st",
        "req sigref",
        "SF",
        "check",
        "Fex kN",
        "N_ice",
        "t_LE mm"
    );
    for class in IceClass::ALL {
        let prop = PropellerData::new(class, D_M, HUB_RATIO, EAR, BLADES, nominal_rps())?
            .with_section_07(PITCH_RATIO, T07_OVER_D)
            .with_chord_07_m(C07_OVER_D * D_M);
        let a = assess(
            &prop,
            &nab,
            edition,
            Some(root),
            PropellerLocation::CentreBowFirst,
            None,
        )?;
        let r = a.root.expect("root section given");
        let le = EdgeThickness::required(
            edition,
            class,
            Edge::Leading,
            C07_OVER_D * D_M,
            a.sigma_ref_mpa,
        )?;
        let l = &a.loads;
        println!(
            "{:<5} {:>8.3} {:>8.1} {:>8.1} {:>8.1} {:>9.1} {:>9.1} {:>10.1} {:>6.2} {:>7} {:>9.0} {:>10.3e} {:>9.1} {:>13.1}",
            class.to_string(),
            l.design_rps,
            l.fb_kn,
            l.ff_kn,
            l.tb_kn,
            l.qmax_knm.unwrap_or(f64::NAN),
            r.sigma_st_mpa,
            r.stress_check.required_sigma_ref_mpa,
            r.stress_check.safety_factor,
            if r.stress_check.passes {
                "pass"
            } else {
                "FAIL"
            },
            r.fex_kn,
            a.n_ice,
            1e3 * le.t_min_m,
            1e3 * root_thickness_for_sf(&r, a.sigma_ref_mpa),
        );
    }
    println!(
        "\nsig_st: simplified root stress at {ROOT_R_OVER_R}R (C1 1.6) in MPa; req sigref = 1.5 sig_st; \
         t_LE: minimum leading-edge thickness at 2.5 % of the 0.7R chord; \
         t_root req: root thickness for SF 1.5 (B4-60 has {:.1} mm).",
        1e3 * ROOT_T_OVER_D * D_M
    );
    println!("Load cases for PC5:");
    let pc5 = PropellerData::new(IceClass::PC5, D_M, HUB_RATIO, EAR, BLADES, nominal_rps())?;
    let loads = uri3_rules::IceLoads::compute(&pc5, edition)?;
    for c in &loads.load_cases {
        println!(
            "  case {}: {:>7.1} kN on the {:?}, r/R {:.1}-{:.1}, {:.0} % of the chord from the {:?} edge",
            c.id,
            c.force_kn,
            c.side,
            c.r_over_r[0],
            c.r_over_r[1],
            100.0 * c.chord_fraction,
            c.from_edge
        );
    }
    Ok(())
}

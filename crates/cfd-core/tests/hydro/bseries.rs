//! The B-series regression against its reference tables (data/reference/wageningen-b*).

use cfd_core::bseries::BSeries;

/// Reads a coefficient csv of data/reference, skipping its `#` header lines.
fn read_terms(name: &str) -> Vec<(f64, i32, i32, i32, i32)> {
    let path = format!("{}/../../data/reference/{name}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).expect("reference csv present");
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("n,") && !l.trim().is_empty())
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            let i = |k: usize| f[k].trim().parse::<i32>().unwrap();
            (f[1].trim().parse::<f64>().unwrap(), i(2), i(3), i(4), i(5))
        })
        .collect()
}

#[test]
fn coefficients_match_reference_csv_term_by_term() {
    for (thrust, file, count) in [
        (true, "wageningen-b-kt.csv", 39),
        (false, "wageningen-b-kq.csv", 47),
    ] {
        let csv = read_terms(file);
        let code = BSeries::terms(thrust);
        assert_eq!(csv.len(), count);
        assert_eq!(code.len(), count);
        for (a, b) in csv.iter().zip(&code) {
            assert_eq!((a.1, a.2, a.3, a.4), (b.1, b.2, b.3, b.4));
            assert!(
                (a.0 - b.0).abs() <= 1e-12 * a.0.abs().max(1e-12),
                "{a:?} vs {b:?}"
            );
        }
    }
}

#[test]
fn b4_60_pd09_matches_the_value_quoted_in_the_reference() {
    // wageningen-b.md: "at J = 0.5 ... 0.2194 for B4-60 P/D 0.9" (4 digits quoted).
    let b = BSeries::new(4, 0.6, 0.9).unwrap();
    assert!((b.kt(0.5) - 0.2194).abs() < 5e-5, "{}", b.kt(0.5));
}

#[test]
fn reynolds_correction_matches_the_reference_table() {
    // wageningen-b.md, B4-60 P/D 0.9 (dKT, d10KQ), quoted to 5 decimals: tolerance 6e-6.
    let b = BSeries::new(4, 0.6, 0.9).unwrap();
    let table = [
        (
            2e6,
            [
                (0.0, 0.00035, 0.00017),
                (0.3, 0.00010, 0.00003),
                (0.5, 0.00004, 0.00002),
                (0.7, 0.00008, 0.00006),
            ],
        ),
        (
            1e7,
            [
                (0.0, 0.00035, -0.00650),
                (0.3, 0.00021, -0.00668),
                (0.5, 0.00031, -0.00672),
                (0.7, 0.00056, -0.00669),
            ],
        ),
        (
            1e8,
            [
                (0.0, 0.00035, -0.01368),
                (0.3, 0.00039, -0.01393),
                (0.5, 0.00073, -0.01401),
                (0.7, 0.00132, -0.01400),
            ],
        ),
    ];
    for (rn, rows) in table {
        for (j, dkt, d10kq) in rows {
            let got_kt = b.delta_kt(j, rn).unwrap();
            let got_kq = 10.0 * b.delta_kq(j, rn).unwrap();
            assert!(
                (got_kt - dkt).abs() < 6e-6,
                "Rn {rn} J {j}: dKT {got_kt} vs {dkt}"
            );
            assert!(
                (got_kq - d10kq).abs() < 6e-6,
                "Rn {rn} J {j}: d10KQ {got_kq} vs {d10kq}"
            );
        }
    }
}

#[test]
fn zero_thrust_advance_coefficient_is_a_root() {
    let b = BSeries::new(4, 0.55, 1.0).unwrap();
    let j0 = b.j_zero_thrust().unwrap();
    assert!(b.kt(j0).abs() < 1e-12 && j0 > 0.9 && j0 < 1.3, "{j0}");
}

#[test]
fn out_of_range_inputs_name_the_field() {
    let e = BSeries::new(4, 0.6, 2.0).unwrap_err().to_string();
    assert!(e.contains("p_over_d"), "{e}");
    let e = BSeries::new(9, 0.6, 1.0).unwrap_err().to_string();
    assert!(e.contains("blades"), "{e}");
    let e = BSeries::new(4, f64::NAN, 1.0).unwrap_err().to_string();
    assert!(e.contains("ear"), "{e}");
    let b = BSeries::new(4, 0.6, 1.0).unwrap();
    assert!(b.delta_kt(0.5, 1.0).unwrap_err().to_string().contains("rn"));
}

//! Tier 1 (vortex-lattice lifting surface) against the B-series regression.

use cfd_core::bseries::BSeries;
use cfd_core::potential::{Conditions, vlm};

use crate::common::{bseries_blade, j_range};

#[test]
fn print_b4_55_curve() {
    for (ear, pd) in [(0.55, 1.0), (0.4, 0.6), (0.7, 1.2)] {
    let blade0 = bseries_blade(4, ear, pd);
    let reference = BSeries::new(4, ear, pd).unwrap();
    eprintln!("EAR {ear} PD {pd}");
    for j in j_range(reference.j_zero_thrust().unwrap(), 4) {
        let c = Conditions::new(j, 10.0).unwrap();
        let b = reference.point(j);
        let mut line = format!("J {j:.3} ref {:.4} {:.4} |", b.kt, 10.0 * b.kq);
        for (k, it) in [(1.0, 0), (1.0, 3), (0.75, 3), (0.6, 3)] {
            let mut blade = blade0.clone();
            for s in &mut blade.sections { for f in &mut s.camber { *f *= k; } }
            let mut s = vlm::VlmSettings::default();
            s.wake_iterations = it;
            let r = vlm::solve(&blade, &c, &s).unwrap();
            line += &format!(" k{k} i{it}: {:+.1}% {:+.1}% |", 100.0*(r.point.kt/b.kt-1.0), 100.0*(r.point.kq/b.kq-1.0));
        }
        eprintln!("{line}");
    }
    }
}

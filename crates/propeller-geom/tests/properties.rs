//! Invariances of the geometry (property tests).

use crate::common::naca_left;
use propeller_geom::{Propeller, PropellerDescription, Rotation, Side};
use proptest::prelude::*;

fn right_twin(p: &Propeller) -> Propeller {
    let mut d: PropellerDescription = p.description().clone();
    d.rotation = Rotation::Right;
    Propeller::new(d).unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// A left-handed propeller is the mirror image (y -> -y) of its right-handed twin.
    #[test]
    fn left_hand_is_mirror_image(x in 0.22f64..1.0, u in 0.0f64..1.0, back in any::<bool>()) {
        let left = naca_left();
        let right = right_twin(&left);
        let side = if back { Side::Back } else { Side::Face };
        let (l, r) = (left.surface_point(x, u, side), right.surface_point(x, u, side));
        prop_assert!((l[0] - r[0]).abs() < 1e-14 && (l[1] + r[1]).abs() < 1e-14 && (l[2] - r[2]).abs() < 1e-14);
    }

    /// Thickness is back minus face and never below the edge thickness; the camber
    /// surface lies halfway.
    #[test]
    fn thickness_and_camber_are_consistent(x in 0.2f64..1.0, u in 0.0f64..1.0) {
        let p = Propeller::wageningen_b(4, 0.6, 0.8, 0.22).unwrap();
        let (yf, yb) = p.section_offsets(x, u);
        prop_assert!((p.thickness_at(x, u) - (yb - yf)).abs() < 1e-15);
        prop_assert!(p.thickness_at(x, u) >= 0.999 * p.section(x).edge_thickness_m);
        prop_assert!((p.camber_at(x, u) - 0.5 * (yf + yb)).abs() < 1e-15);
        let f = p.surface_point(x, u, Side::Face);
        let b = p.surface_point(x, u, Side::Back);
        let c = p.mean_line_point(x, u);
        for k in 0..3 {
            // The mean line point is the midpoint up to the cylinder's curvature.
            prop_assert!((c[k] - 0.5 * (f[k] + b[k])).abs() < 1e-3 * p.diameter());
        }
    }

    /// Rotating blade 0 to blade k keeps the radius and the axial position.
    #[test]
    fn blade_rotation_is_rigid(x in 0.2f64..1.0, u in 0.0f64..1.0, k in 0usize..4) {
        let p = Propeller::wageningen_b(4, 0.6, 0.8, 0.22).unwrap();
        let q = p.surface_point(x, u, Side::Back);
        let qk = p.to_blade(k, q);
        prop_assert!((q[0] - qk[0]).abs() < 1e-15);
        prop_assert!((q[1].hypot(q[2]) - qk[1].hypot(qk[2])).abs() < 1e-14);
        let turned = (qk[1].atan2(qk[2]) - q[1].atan2(q[2])).rem_euclid(2.0 * std::f64::consts::PI);
        prop_assert!((turned - p.blade_angle(k)).abs() < 1e-9);
    }
}

/// Mass properties: the centroid lies between hub and tip, and the volume by 3-D
/// quadrature equals the radial integral of section areas.
#[test]
fn mass_properties_are_consistent() {
    let p = Propeller::wageningen_b(4, 0.6, 0.8, 0.22).unwrap();
    let mp = p.mass_properties();
    assert!((mp.volume_m3 / p.blade_volume() - 1.0).abs() < 1e-6);
    let rc = mp.centroid_m[1].hypot(mp.centroid_m[2]);
    assert!(rc > p.hub_radius() && rc < p.radius());
    // Seed NAB density: mass = 7600 V.
    assert!((p.blade_mass(7600.0).unwrap() - 7600.0 * p.blade_volume()).abs() < 1e-12);
    // Projected area ratio is below the expanded one (cos phi < 1).
    assert!(p.projected_area_ratio() < p.expanded_area_ratio());
}

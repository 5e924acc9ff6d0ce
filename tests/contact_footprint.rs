//! The contact footprint (`BladeFem::contact_pressures`): DEM point forces spread over a
//! patch of the FEM surface, force-conserving, centred on the contact, with the spread of
//! the Hertz profile whatever the mesh.

use brash::blade::BladeFem;
use brash::ice::ContactSample;
use fem_tet::ElementOrder;
use propeller_geom::{BoundaryTag, Propeller, Side};

fn prop() -> Propeller {
    Propeller::wageningen_b(4, 0.55, 1.0, 0.22).unwrap()
}

fn blade(prop: &Propeller, grid: [usize; 3]) -> BladeFem {
    BladeFem::new(prop, grid, ElementOrder::Linear).unwrap()
}

fn sample(prop: &Propeller, r_over_r: f64, chord_fraction: f64, force: f64) -> ContactSample {
    ContactSample {
        tag: BoundaryTag::Face,
        r_over_r,
        chord_fraction,
        pressure: 0.0,
        force,
        position: prop.surface_point(r_over_r, chord_fraction, Side::Face),
    }
}

/// Total force, load centroid and rms radius about `at` of a face-pressure field.
fn moments(fem: &BladeFem, p: &[f64], at: [f64; 3]) -> (f64, [f64; 3], f64) {
    let mut total = 0.0;
    let mut first = [0.0; 3];
    let mut second = 0.0;
    for (f, &p) in fem.wetted.iter().zip(p) {
        let w = p * f.area;
        total += w;
        let d = [0, 1, 2].map(|k| f.centroid[k] - at[k]);
        for (m, c) in first.iter_mut().zip(f.centroid) {
            *m += w * c;
        }
        second += w * (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    }
    (total, first.map(|c| c / total), (second / total).sqrt())
}

#[test]
fn spread_forces_sum_to_the_contact_forces() {
    let prop = prop();
    let fem = blade(&prop, [12, 10, 2]);
    let samples = [
        sample(&prop, 0.95, 0.02, 0.3),
        sample(&prop, 0.7, 0.5, 0.5),
        sample(&prop, 0.99, 0.9, 0.2),
        ContactSample {
            tag: BoundaryTag::Back,
            ..sample(&prop, 0.5, 0.3, 0.4)
        },
    ];
    for radius in [1e-5, 2.5e-3, 1e-2] {
        let p = fem.contact_pressures(&samples, radius);
        let total: f64 = fem.wetted.iter().zip(&p).map(|(f, p)| f.area * p).sum();
        approx::assert_relative_eq!(total, 1.4, max_relative = 1e-12);
        let back: f64 = fem
            .wetted
            .iter()
            .zip(&p)
            .filter(|(f, _)| f.tag == BoundaryTag::Back)
            .map(|(f, p)| f.area * p)
            .sum();
        // Each force stays on its own surface.
        approx::assert_relative_eq!(back, 0.4, max_relative = 1e-12);
    }
}

#[test]
fn a_footprint_below_the_face_size_loads_the_nearest_face_alone() {
    let prop = prop();
    let fem = blade(&prop, [8, 6, 1]);
    let p = fem.contact_pressures(&[sample(&prop, 0.7, 0.5, 1.0)], 1e-6);
    assert_eq!(p.iter().filter(|&&p| p != 0.0).count(), 1);
}

/// On faces much smaller than the footprint, the load is centred on the contact and its rms
/// radius is the Hertz profile's, sqrt(2/5) a (from int rho^2 p dA / int p dA with
/// p ∝ sqrt(1 - rho^2/a^2)), on two meshes alike: the footprint, not the mesh, sets the load.
#[test]
fn the_footprint_is_centred_and_as_wide_as_the_hertz_profile_on_any_fine_mesh() {
    let prop = prop();
    let a = 5e-3;
    let s = sample(&prop, 0.7, 0.45, 1.0);
    let mut rms = Vec::new();
    for grid in [[40, 30, 1], [60, 45, 1]] {
        let fem = blade(&prop, grid);
        let p = fem.contact_pressures(std::slice::from_ref(&s), a);
        let (total, centre, spread) = moments(&fem, &p, s.position);
        approx::assert_relative_eq!(total, 1.0, max_relative = 1e-12);
        let offset = (0..3)
            .map(|k| (centre[k] - s.position[k]).powi(2))
            .sum::<f64>()
            .sqrt();
        // Faces here are about 1.5 mm by 1.3 mm: the centre within a tenth of a.
        assert!(offset < 0.1 * a, "{grid:?}: load centre {offset} m off");
        // Discrete faces and a curved surface: within 4 % of sqrt(2/5) a (measured: 0.3 % and
        // 1.7 %; the centre 0.13 and 0.05 mm off).
        let expected = (0.4f64).sqrt() * a;
        assert!(
            (spread / expected - 1.0).abs() < 0.04,
            "{grid:?}: rms radius {spread} m, Hertz {expected} m"
        );
        rms.push(spread);
    }
    assert!((rms[1] / rms[0] - 1.0).abs() < 0.05, "rms radii {rms:?}");
}

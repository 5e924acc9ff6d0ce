//! Surface meshes: closed, outward, with the right volume.

use crate::common::{assert_closed_oriented, b4_60, naca_left, volume_to};
use propeller_geom::mesh::TIP_CUT_R_OVER_R;
use propeller_geom::{BoundaryTag, Propeller, SurfaceMeshOptions};

const OPTS: SurfaceMeshOptions = SurfaceMeshOptions {
    span: 24,
    chord: 24,
    edge: 2,
};

/// One blade: closed 2-manifold with consistently outward normals (positive enclosed
/// volume), for right- and left-handed propellers. Volume against the quadrature of the
/// section areas to the tip cut: piecewise-linear facets of a convex-ish section
/// underestimate by O(h^2); at 24 x 24 intervals that is below 1 %.
#[test]
fn blade_surface_is_closed_and_outward() {
    for p in [b4_60(), naca_left()] {
        let m = p.blade_surface_mesh(&OPTS).unwrap();
        m.check_closed_manifold().unwrap();
        assert_closed_oriented(&m);
        let v = m.volume();
        let reference = volume_to(&p, TIP_CUT_R_OVER_R);
        assert!(
            (v / reference - 1.0).abs() < 0.01,
            "volume {v} vs {reference}"
        );
        // The face looks downstream: its normals have a positive x component overall.
        let nx: f64 = (0..m.triangles.len())
            .filter(|&i| m.tags[i] == BoundaryTag::Face)
            .map(|i| m.triangle_normal(i)[0] * m.triangle_area(i))
            .sum();
        assert!(nx > 0.0);
        for tag in [
            BoundaryTag::Face,
            BoundaryTag::Back,
            BoundaryTag::Root,
            BoundaryTag::Tip,
        ] {
            assert!(m.tagged_area(tag) > 0.0, "{tag:?} missing");
        }
    }
}

/// Whole propeller with hub: closed and outward for Z = 3..7. Its volume is Z blades
/// plus the hub cylinder; the flat root caps and the faceted hub differ from the true
/// cylinder by the chord-to-arc sagitta, below 2 % at these counts.
#[test]
fn propeller_with_hub_is_watertight() {
    for z in [3, 4, 5, 7] {
        let p = Propeller::wageningen_b(z, 0.55, 0.8, 0.3).unwrap();
        let m = p.propeller_surface_mesh(&OPTS).unwrap();
        m.check_closed_manifold().unwrap();
        assert_closed_oriented(&m);
        let blade = p.blade_surface_mesh(&OPTS).unwrap();
        let xs: Vec<f64> = (0..m.vertices.len())
            .filter(|&i| (m.vertices[i][1].hypot(m.vertices[i][2]) - p.hub_radius()).abs() < 1e-12)
            .map(|i| m.vertices[i][0])
            .collect();
        let length = xs.iter().cloned().fold(f64::MIN, f64::max)
            - xs.iter().cloned().fold(f64::MAX, f64::min);
        let hub = std::f64::consts::PI * p.hub_radius().powi(2) * length;
        let expected = z as f64 * blade.volume() + hub;
        assert!(
            (m.volume() / expected - 1.0).abs() < 0.02,
            "Z {z}: {} vs {expected}",
            m.volume()
        );
        assert_eq!(
            m.blade.iter().filter(|&&b| b == z).count(),
            m.tags.iter().filter(|&&t| t == BoundaryTag::Hub).count()
        );
    }
    let m = naca_left().propeller_surface_mesh(&OPTS).unwrap();
    assert_closed_oriented(&m);
    assert!(m.volume() > 0.0);
}

/// parry3d TriMesh conversion keeps every triangle; STL and VTK files are written and
/// the STL reads back with the same triangle count.
#[test]
fn trimesh_and_exports() {
    let p = b4_60();
    let m = p
        .propeller_surface_mesh(&SurfaceMeshOptions {
            span: 8,
            chord: 8,
            edge: 1,
        })
        .unwrap();
    let tm = m.to_trimesh().unwrap();
    assert_eq!(tm.indices().len(), m.triangles.len());
    let dir = std::env::temp_dir().join(format!("propeller-geom-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let stl = dir.join("b4.stl");
    m.write_stl(&stl).unwrap();
    let mut f = std::fs::File::open(&stl).unwrap();
    let back = stl_io::read_stl(&mut f).unwrap();
    assert_eq!(back.faces.len(), m.triangles.len());
    for ext in ["vtu", "vtk"] {
        let path = dir.join(format!("b4.{ext}"));
        m.write_vtk(&path).unwrap();
        assert!(std::fs::metadata(&path).unwrap().len() > 1000);
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Counts out of range are rejected by name; a hub too thin for the root sections is a
/// clear error rather than overlapping triangles.
#[test]
fn surface_mesh_failure_modes() {
    let p = b4_60();
    let e = p
        .blade_surface_mesh(&SurfaceMeshOptions {
            span: 24,
            chord: 2,
            edge: 1,
        })
        .unwrap_err()
        .to_string();
    assert!(e.contains("chord"), "{e}");
    let crowded = Propeller::from_toml_str(
        r#"
        blades = 7
        diameter_m = 1.0
        hub_ratio = 0.08
        section = "naca66-a08"
        [radial]
        r_over_r = [0.08, 0.5, 1.0]
        chord_over_d = [0.2, 0.3, 0.1]
        pitch_over_d = [1.0, 1.0, 1.0]
        skew_deg = [0.0, 0.0, 0.0]
        rake_over_d = [0.0, 0.0, 0.0]
        thickness_over_d = [0.06, 0.03, 0.005]
        camber_over_c = [0.0, 0.0, 0.0]
        "#,
    )
    .unwrap();
    let e = crowded
        .propeller_surface_mesh(&OPTS)
        .unwrap_err()
        .to_string();
    assert!(e.contains("hub"), "{e}");
}

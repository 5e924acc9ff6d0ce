//! A sphere struck by a rotating blade-like plate: moving-plane analytic solution.

use dem_hertz::{
    ContactParams, Domain, Material, MaterialTable, SimConfig, Simulation, SphereSpec, Wall,
    WallMotion,
};

/// A flat plate in the x-z plane (normal y), x in [-w, w], z in [z0, z1], as an nx x nz grid
/// of quads split into triangles.
fn plate(w: f64, z0: f64, z1: f64, nx: usize, nz: usize, material: usize) -> Wall {
    let mut v = Vec::new();
    for j in 0..=nz {
        for i in 0..=nx {
            let x = -w + 2.0 * w * i as f64 / nx as f64;
            let z = z0 + (z1 - z0) * j as f64 / nz as f64;
            v.push([x, 0.0, z]);
        }
    }
    let mut t = Vec::new();
    let id = |i: usize, j: usize| (j * (nx + 1) + i) as u32;
    for j in 0..nz {
        for i in 0..nx {
            t.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
            t.push([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
        }
    }
    Wall::from_mesh(v, t, material).unwrap()
}

/// Sphere radius of the spinning-plate scenes, m.
const R: f64 = 2.5e-3;
/// Height of the sphere's centre above the spin axis, m: on a grid line of both plates.
const ZC: f64 = 0.08;

/// A plate of nx x nz cells spinning about +x at `omega`, and the seed's ice sphere of
/// radius [`R`] at rest at height [`ZC`], 0.1 mm in front of it (-y side, where the plate
/// arrives first); ice on steel with restitution `e`. Returns the scene and the wall's index.
fn spinning_plate(omega: f64, nx: usize, nz: usize, e: f64) -> (Simulation, usize) {
    let mut materials = MaterialTable::new();
    let ice = materials
        .add_particle_material(Material::seed_ice())
        .unwrap();
    let steel = materials
        .add_wall_material(Material::new(7850.0, 2.0e11, 0.3).unwrap())
        .unwrap();
    materials
        .set_contact(ice, steel, ContactParams::new(0.05, e, e, 0.0).unwrap())
        .unwrap();
    let domain = Domain::new([-0.2; 3], [0.2; 3], [false; 3]).unwrap();
    let mut config = SimConfig::new(2e-7, domain);
    config.gravity = [0.0; 3];
    let mut sim = Simulation::new(config, materials).unwrap();
    let wall = plate(0.01, 0.02, 0.12, nx, nz, steel)
        .with_motion(WallMotion {
            angular_velocity: [omega, 0.0, 0.0],
            ..Default::default()
        })
        .unwrap();
    let id = sim.add_wall(wall).unwrap();
    sim.add_sphere(SphereSpec {
        radius: R,
        material: ice,
        position: [0.0, -(R + 1e-4), ZC],
        velocity: [0.0; 3],
        angular_velocity: [0.0; 3],
    })
    .unwrap();
    (sim, id)
}

/// The plate spins about +x at omega, so its point at height z moves with -omega z e_y. A
/// sphere at rest at height z_c in front of it is struck normally at U = omega z_c. In the
/// plate frame this is a normal impact at U, so the sphere leaves at -(1 + e) U e_y, the
/// impulse on the plate is +m (1 + e) U e_y and its moment about the axis is z_c x impulse.
/// The plate turns by omega t_c ~ 1e-3 rad during the contact and the sphere's contact point
/// moves by a fraction of its radius, so 0.5 % covers the difference from the ideal plane.
/// z_c lies on a grid line, so the contact sits on shared triangle edges (one contact, not two).
#[test]
fn rotating_plate_strikes_sphere_like_a_moving_plane() {
    let (omega, e) = (50.0, 0.6);
    let (mut sim, blade) = spinning_plate(omega, 8, 20, e);
    let zc = ZC;
    sim.run(1500).unwrap();
    let u = omega * zc;
    let p = sim.particles();
    let (v, m) = (p.velocities()[0], p.masses()[0]);
    assert!(
        (v[1] / (-(1.0 + e) * u) - 1.0).abs() < 5e-3,
        "rebound {v:?}, plane {}",
        -(1.0 + e) * u
    );
    assert!(
        v[0].abs() < 1e-3 * u && v[2].abs() < 1e-2 * u,
        "tangential {v:?}"
    );
    let loads = sim.walls()[blade].loads();
    assert_eq!(loads.impact_count, 1, "{:?}", loads.impacts);
    let j = loads.impulse;
    assert!(
        (j[1] / (m * (1.0 + e) * u) - 1.0).abs() < 5e-3,
        "impulse {j:?}"
    );
    // Impulse = momentum given to the sphere (Newton's third law), to round-off.
    assert!((j[1] + m * v[1]).abs() < 1e-9 * j[1].abs());
    // Per-triangle impulses (body frame) sum to the total; the plate turned only slightly.
    let sum_y: f64 = loads.triangle_impulse.iter().map(|t| t[1]).sum();
    assert!(
        (sum_y / j[1] - 1.0).abs() < 5e-3,
        "triangles {sum_y} vs {}",
        j[1]
    );
    let impact = loads.impacts[0];
    assert!(
        (impact.position_body[2] - zc).abs() < 0.01 * zc,
        "{impact:?}"
    );
    assert!((impact.normal_speed / u - 1.0).abs() < 0.02, "{impact:?}");
}

/// A cell-data array of a PolyData piece by name.
fn cell_array(piece: &vtkio::model::PolyDataPiece, name: &str) -> Vec<f64> {
    piece
        .data
        .cell
        .iter()
        .find_map(|a| match a {
            vtkio::model::Attribute::DataArray(d) if d.name == name => d.data.clone().into_vec(),
            _ => None,
        })
        .unwrap()
}

/// The first piece of a VTK PolyData file.
fn poly_piece(path: &std::path::Path) -> vtkio::model::PolyDataPiece {
    let vtk = vtkio::Vtk::import(path).unwrap();
    let vtkio::model::DataSet::PolyData { pieces, .. } = vtk.data else {
        panic!("not PolyData");
    };
    pieces[0].load_piece_data(None).unwrap()
}

/// The wall's VTP holds the plate at its current pose, the rotation R(omega t) about +x of
/// its body-frame vertices, and each triangle's impulse and force magnitudes as cell data.
#[test]
fn a_turned_plate_is_written_at_its_pose_with_its_loads() {
    let omega = 50.0;
    let (mut sim, id) = spinning_plate(omega, 4, 10, 0.6);
    sim.run(1500).unwrap();
    let dir = std::env::temp_dir().join(format!("dem-hertz-wall-vtp-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("plate.vtp");
    let wall = &sim.walls()[id];
    dem_hertz::write_wall_vtp(wall, &path).unwrap();
    let piece = poly_piece(&path);
    std::fs::remove_dir_all(&dir).ok();
    let points: Vec<f64> = piece.points.clone().into_vec().unwrap();
    let angle = omega * sim.time();
    let (sin, cos) = angle.sin_cos();
    for (k, v) in wall.vertices().iter().enumerate() {
        let turned = [v[0], v[1] * cos - v[2] * sin, v[1] * sin + v[2] * cos];
        for a in 0..3 {
            assert!(
                (points[3 * k + a] - turned[a]).abs() < 1e-12,
                "vertex {k}: {:?} against {turned:?}",
                &points[3 * k..3 * k + 3]
            );
        }
    }
    let cells = |name: &str| cell_array(&piece, name);
    let impulse = cells("impulse");
    assert_eq!(impulse.len(), wall.triangle_count());
    assert_eq!(cells("force").len(), wall.triangle_count());
    let norm = |v: &[f64; 3]| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    for (written, load) in impulse.iter().zip(&wall.loads().triangle_impulse) {
        assert!((written - norm(load)).abs() <= 1e-12 * norm(load).max(1e-30));
    }
    // The sphere was struck: some triangle carries impulse.
    assert!(impulse.iter().any(|&j| j > 0.0));
}

/// `mean_force` is each triangle's impulse since the earlier copy over the interval: from a
/// copy taken during the run, the impulse since then over that time; from zeros at the
/// start, the whole impulse over the whole run. Bad marks are refused.
#[test]
fn the_mean_force_since_a_mark_is_the_impulse_since_it_over_the_interval() {
    let (mut sim, id) = spinning_plate(50.0, 4, 10, 0.6);
    sim.run(300).unwrap();
    let (mark, t0) = (sim.walls()[id].loads().triangle_impulse.clone(), sim.time());
    sim.run(1200).unwrap();
    let wall = &sim.walls()[id];
    let interval = sim.time() - t0;
    let dir = std::env::temp_dir().join(format!("dem-hertz-mean-force-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("plate.vtp");
    dem_hertz::write_wall_vtp_since(wall, &mark, interval, &path).unwrap();
    let zeros = vec![[0.0; 3]; wall.triangle_count()];
    let from_start = dir.join("from_start.vtp");
    dem_hertz::write_wall_vtp_since(wall, &zeros, sim.time(), &from_start).unwrap();
    let read = |p: &std::path::Path, name: &str| cell_array(&poly_piece(p), name);
    let norm = |v: [f64; 3]| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    let since = read(&path, "mean_force");
    let whole = read(&from_start, "mean_force");
    std::fs::remove_dir_all(&dir).ok();
    let loads = &wall.loads().triangle_impulse;
    for k in 0..wall.triangle_count() {
        let d = [0, 1, 2].map(|a| loads[k][a] - mark[k][a]);
        assert!((since[k] - norm(d) / interval).abs() <= 1e-9 * (norm(d) / interval).max(1e-30));
        assert!((whole[k] - norm(loads[k]) / sim.time()).abs() <= 1e-9 * whole[k].max(1e-30));
    }
    assert!(whole.iter().any(|&f| f > 0.0), "the sphere was struck");
    let short = dem_hertz::write_wall_vtp_since(wall, &mark[1..], interval, &path).unwrap_err();
    assert!(short.to_string().contains("earlier impulses"), "{short}");
    let zero = dem_hertz::write_wall_vtp_since(wall, &mark, 0.0, &path).unwrap_err();
    assert!(zero.to_string().contains("interval_s"), "{zero}");
}

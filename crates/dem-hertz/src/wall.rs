//! Rigid triangle-mesh walls with prescribed motion, and the loads the particles put on them.

use crate::error::{DemError, Result, finite3, positive};
use crate::math::{Rot, Vec3, v3};
use parry3d_f64::bounding_volume::Aabb;
use parry3d_f64::shape::TriMesh;
use serde::{Deserialize, Serialize};

/// Prescribed rigid motion of a wall: rotation at constant `angular_velocity` about an axis
/// through `center`, plus translation of that centre at constant `velocity`.
///
/// At time t a body point x_b sits at `center + velocity t + R(angular_velocity t)(x_b - center)`
/// and moves with `velocity + angular_velocity x (x - center(t))`.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct WallMotion {
    /// A point on the rotation axis at t = 0 \[m\].
    pub center: [f64; 3],
    /// Angular velocity vector (axis times rate) [rad/s].
    pub angular_velocity: [f64; 3],
    /// Translation velocity [m/s].
    pub velocity: [f64; 3],
}

/// A first contact between a particle and a wall.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Impact {
    /// Time of the first contact step \[s\].
    pub time: f64,
    /// Identity of the particle.
    pub particle_id: u64,
    /// Index of the triangle hit.
    pub triangle: u32,
    /// Contact point in the world frame \[m\].
    pub position: [f64; 3],
    /// Contact point in the wall's body frame \[m\].
    pub position_body: [f64; 3],
    /// Normal approach speed relative to the wall surface [m/s].
    pub normal_speed: f64,
}

/// Loads the particles exert on one wall.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct WallLoads {
    /// Force on each triangle during the last step, in the wall's body frame \[N\].
    pub triangle_force: Vec<[f64; 3]>,
    /// Impulse accumulated on each triangle since the start, in the body frame [N s].
    pub triangle_impulse: Vec<[f64; 3]>,
    /// Total force on the wall during the last step, world frame \[N\].
    pub force: [f64; 3],
    /// Total torque about the wall's current centre during the last step, world frame [N m].
    pub torque: [f64; 3],
    /// Total impulse since the start, world frame [N s].
    pub impulse: [f64; 3],
    /// Number of impacts (first contacts of a particle with this wall).
    pub impact_count: u64,
    /// The impacts, in the order they happened.
    pub impacts: Vec<Impact>,
}

/// A rigid wall: a triangle mesh (parry `TriMesh` with its BVH) in its body frame, a material
/// and a prescribed motion. Walls have R = infinity and M = infinity (seed, after eq. 13).
#[derive(Clone)]
pub struct Wall {
    pub(crate) mesh: TriMesh,
    pub(crate) material: usize,
    pub(crate) rigid: bool,
    pub(crate) motion: WallMotion,
    /// Largest distance of a vertex from the rotation centre (bounds the surface speed).
    pub(crate) reach: f64,
    pub(crate) rotation: Rot,
    pub(crate) center_now: Vec3,
    pub(crate) loads: WallLoads,
}

impl std::fmt::Debug for Wall {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Wall")
            .field("triangles", &self.mesh.indices().len())
            .field("material", &self.material)
            .field("rigid", &self.rigid)
            .field("motion", &self.motion)
            .finish()
    }
}

impl Wall {
    /// A static rigid wall from a triangle mesh given in its body frame (= world frame at t = 0).
    pub fn from_mesh(
        vertices: Vec<[f64; 3]>,
        triangles: Vec<[u32; 3]>,
        material: usize,
    ) -> Result<Self> {
        if triangles.is_empty() {
            return Err(DemError::InvalidMesh("no triangle".into()));
        }
        for v in &vertices {
            finite3("wall.vertices", *v)?;
        }
        let n = vertices.len();
        if let Some(t) = triangles
            .iter()
            .find(|t| t.iter().any(|&k| k as usize >= n))
        {
            return Err(DemError::InvalidMesh(format!(
                "triangle {t:?} refers to a vertex past the {n} given"
            )));
        }
        let verts: Vec<Vec3> = vertices.iter().map(|&p| v3(p)).collect();
        let mesh =
            TriMesh::new(verts, triangles).map_err(|e| DemError::InvalidMesh(format!("{e:?}")))?;
        let mut wall = Self {
            mesh,
            material,
            rigid: true,
            motion: WallMotion::default(),
            reach: 0.0,
            rotation: Rot::IDENTITY,
            center_now: Vec3::ZERO,
            loads: WallLoads::default(),
        };
        wall.loads.triangle_force = vec![[0.0; 3]; wall.triangle_count()];
        wall.loads.triangle_impulse = vec![[0.0; 3]; wall.triangle_count()];
        wall.set_pose(0.0);
        wall.update_reach();
        Ok(wall)
    }

    /// A square plane of side `2 half_size` through `point` with the given `normal` (two triangles).
    pub fn plane(
        point: [f64; 3],
        normal: [f64; 3],
        half_size: f64,
        material: usize,
    ) -> Result<Self> {
        finite3("wall.point", point)?;
        positive("wall.half_size", half_size)?;
        let n = v3(finite3("wall.normal", normal)?);
        if n.length() == 0.0 {
            return Err(DemError::InvalidInput {
                field: "wall.normal",
                value: 0.0,
                limit: "a non-zero vector",
            });
        }
        let n = n / n.length();
        let helper = if n.x.abs() < 0.9 { Vec3::X } else { Vec3::Y };
        let u = n.cross(helper).normalize() * half_size;
        let w = n.cross(u);
        let p = v3(point);
        let corners = [p - u - w, p + u - w, p + u + w, p - u + w].map(|c| c.to_array());
        Self::from_mesh(corners.to_vec(), vec![[0, 1, 2], [0, 2, 3]], material)
    }

    /// Sets the prescribed motion.
    pub fn with_motion(mut self, motion: WallMotion) -> Result<Self> {
        finite3("wall.motion.center", motion.center)?;
        finite3("wall.motion.angular_velocity", motion.angular_velocity)?;
        finite3("wall.motion.velocity", motion.velocity)?;
        self.motion = motion;
        self.set_pose(0.0);
        self.update_reach();
        Ok(self)
    }

    /// Uses the wall material's elastic constants in E* and G* instead of a rigid wall
    /// (E = infinity, the default).
    pub fn elastic(mut self) -> Self {
        self.rigid = false;
        self
    }

    /// Number of triangles.
    pub fn triangle_count(&self) -> usize {
        self.mesh.indices().len()
    }

    /// The mesh vertices in the body frame.
    pub fn vertices(&self) -> Vec<[f64; 3]> {
        self.mesh.vertices().iter().map(|v| v.to_array()).collect()
    }

    /// The triangles (vertex indices).
    pub fn triangles(&self) -> &[[u32; 3]] {
        self.mesh.indices()
    }

    /// Unit normals of the triangles in the body frame (right-hand rule on the vertex order).
    pub fn triangle_normals(&self) -> Vec<[f64; 3]> {
        self.mesh
            .triangles()
            .map(|t| t.normal().map_or([0.0; 3], |n| n.to_array()))
            .collect()
    }

    /// Areas of the triangles [m^2].
    pub fn triangle_areas(&self) -> Vec<f64> {
        self.mesh.triangles().map(|t| t.area()).collect()
    }

    /// The material index.
    pub fn material(&self) -> usize {
        self.material
    }

    /// The prescribed motion.
    pub fn motion(&self) -> &WallMotion {
        &self.motion
    }

    /// The loads of the particles on this wall.
    pub fn loads(&self) -> &WallLoads {
        &self.loads
    }

    /// Maps a body-frame point to the world frame at the current time.
    pub fn to_world(&self, body: [f64; 3]) -> [f64; 3] {
        self.body_to_world(v3(body)).to_array()
    }

    /// Clears the accumulated impulses and impacts (e.g. after a run-in period).
    pub fn reset_loads(&mut self) {
        let n = self.triangle_count();
        self.loads = WallLoads {
            triangle_force: vec![[0.0; 3]; n],
            triangle_impulse: vec![[0.0; 3]; n],
            ..WallLoads::default()
        };
    }

    pub(crate) fn set_pose(&mut self, time: f64) {
        let m = &self.motion;
        self.rotation = Rot::from_rotation_vector(v3(m.angular_velocity) * time);
        self.center_now = v3(m.center) + v3(m.velocity) * time;
    }

    fn update_reach(&mut self) {
        let c = v3(self.motion.center);
        self.reach = self
            .mesh
            .vertices()
            .iter()
            .map(|&v| (v - c).length())
            .fold(0.0, f64::max);
    }

    /// Upper bound of the speed of any wall point [m/s].
    pub(crate) fn max_surface_speed(&self) -> f64 {
        v3(self.motion.velocity).length() + v3(self.motion.angular_velocity).length() * self.reach
    }

    #[inline]
    pub(crate) fn world_to_body(&self, x: Vec3) -> Vec3 {
        v3(self.motion.center) + self.rotation.apply_inverse(x - self.center_now)
    }

    #[inline]
    pub(crate) fn body_to_world(&self, x: Vec3) -> Vec3 {
        self.center_now + self.rotation.apply(x - v3(self.motion.center))
    }

    /// Velocity of the wall material point at world position `x`: v + omega x (x - c(t)).
    #[inline]
    pub(crate) fn point_velocity(&self, x: Vec3) -> Vec3 {
        v3(self.motion.velocity) + v3(self.motion.angular_velocity).cross(x - self.center_now)
    }

    /// Triangles whose bounding boxes come within `reach` of the body-frame point `p`.
    pub(crate) fn candidates(&self, p: Vec3, reach: f64, out: &mut Vec<u32>) {
        let aabb = Aabb::new(p - Vec3::splat(reach), p + Vec3::splat(reach));
        out.extend(self.mesh.bvh().intersect_aabb(&aabb));
    }

    /// Closest point of triangle `t` to the body-frame point `p`.
    #[inline]
    pub(crate) fn closest_point(&self, t: u32, p: Vec3) -> Vec3 {
        let [a, b, c] = self.mesh.indices()[t as usize];
        let v = self.mesh.vertices();
        closest_point_on_triangle(p, v[a as usize], v[b as usize], v[c as usize])
    }
}

/// Closest point to `p` on the triangle `abc` (Ericson, Real-Time Collision Detection, 5.1.5).
#[inline]
pub(crate) fn closest_point_on_triangle(p: Vec3, a: Vec3, b: Vec3, c: Vec3) -> Vec3 {
    let ab = b - a;
    let ac = c - a;
    let ap = p - a;
    let d1 = ab.dot(ap);
    let d2 = ac.dot(ap);
    if d1 <= 0.0 && d2 <= 0.0 {
        return a;
    }
    let bp = p - b;
    let d3 = ab.dot(bp);
    let d4 = ac.dot(bp);
    if d3 >= 0.0 && d4 <= d3 {
        return b;
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        return a + ab * (d1 / (d1 - d3));
    }
    let cp = p - c;
    let d5 = ab.dot(cp);
    let d6 = ac.dot(cp);
    if d6 >= 0.0 && d5 <= d6 {
        return c;
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        return a + ac * (d2 / (d2 - d6));
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    }
    let denom = 1.0 / (va + vb + vc);
    a + ab * (vb * denom) + ac * (vc * denom)
}

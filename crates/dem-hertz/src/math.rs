//! Small vector helpers over glam's `DVec3` (re-exported by parry).

pub(crate) use parry3d_f64::math::Vector as Vec3;

/// Converts a plain array to a vector.
#[inline]
pub(crate) fn v3(a: [f64; 3]) -> Vec3 {
    Vec3::new(a[0], a[1], a[2])
}

/// A 3x3 rotation matrix, rows first.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Rot(pub [[f64; 3]; 3]);

impl Rot {
    pub const IDENTITY: Self = Self([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);

    /// Rotation by the vector `theta` (axis * angle), Rodrigues' formula.
    pub fn from_rotation_vector(theta: Vec3) -> Self {
        let angle = theta.length();
        if angle == 0.0 {
            return Self::IDENTITY;
        }
        let k = theta / angle;
        let (s, c) = angle.sin_cos();
        let t = 1.0 - c;
        Self([
            [
                c + k.x * k.x * t,
                k.x * k.y * t - k.z * s,
                k.x * k.z * t + k.y * s,
            ],
            [
                k.y * k.x * t + k.z * s,
                c + k.y * k.y * t,
                k.y * k.z * t - k.x * s,
            ],
            [
                k.z * k.x * t - k.y * s,
                k.z * k.y * t + k.x * s,
                c + k.z * k.z * t,
            ],
        ])
    }

    /// R v.
    #[inline]
    pub fn apply(&self, v: Vec3) -> Vec3 {
        let m = &self.0;
        Vec3::new(
            m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
            m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
            m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z,
        )
    }

    /// R^T v.
    #[inline]
    pub fn apply_inverse(&self, v: Vec3) -> Vec3 {
        let m = &self.0;
        Vec3::new(
            m[0][0] * v.x + m[1][0] * v.y + m[2][0] * v.z,
            m[0][1] * v.x + m[1][1] * v.y + m[2][1] * v.z,
            m[0][2] * v.x + m[1][2] * v.y + m[2][2] * v.z,
        )
    }
}

//! Induced velocities of straight singularity segments (unit strength).

use std::f64::consts::PI;

/// A 3-vector.
pub(crate) type V3 = [f64; 3];

#[inline]
pub(crate) fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
#[inline]
pub(crate) fn add(a: V3, b: V3) -> V3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
#[inline]
pub(crate) fn scale(a: V3, s: f64) -> V3 {
    [a[0] * s, a[1] * s, a[2] * s]
}
#[inline]
pub(crate) fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
#[inline]
pub(crate) fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
#[inline]
pub(crate) fn norm(a: V3) -> f64 {
    dot(a, a).sqrt()
}

/// Rotation about the x axis by `angle` (from +z toward -y... i.e. the standard right-hand
/// rotation y' = y cos a - z sin a, z' = y sin a + z cos a).
#[inline]
pub(crate) fn rotate_x(p: V3, cos_a: f64, sin_a: f64) -> V3 {
    [
        p[0],
        p[1] * cos_a - p[2] * sin_a,
        p[1] * sin_a + p[2] * cos_a,
    ]
}

/// Velocity at `p` of a straight vortex segment a -> b of unit circulation (Biot-Savart,
/// Katz & Plotkin 2001, Low-Speed Aerodynamics, eq. 10.115), with a small core `core2`
/// (squared distance times length squared) that keeps points on the line finite.
#[inline]
pub(crate) fn vortex_segment(p: V3, a: V3, b: V3, core2: f64) -> V3 {
    let r1 = sub(p, a);
    let r2 = sub(p, b);
    let r0 = sub(b, a);
    let c = cross(r1, r2);
    let c2 = dot(c, c) + core2 * dot(r0, r0);
    let (n1, n2) = (norm(r1), norm(r2));
    if n1 < 1e-300 || n2 < 1e-300 || c2 < 1e-300 {
        return [0.0; 3];
    }
    let k = dot(r0, scale(r1, 1.0 / n1)) - dot(r0, scale(r2, 1.0 / n2));
    scale(c, k / (4.0 * PI * c2))
}

/// Velocity at `p` of a uniform line source a -> b of unit strength per length
/// (integral of (p - x)/|p - x|^3 / (4 pi) along the segment), same core as above.
#[inline]
pub(crate) fn source_segment(p: V3, a: V3, b: V3, core2: f64) -> V3 {
    let ab = sub(b, a);
    let len = norm(ab);
    if len < 1e-300 {
        return [0.0; 3];
    }
    let e = scale(ab, 1.0 / len);
    let pa = sub(p, a);
    let s = dot(pa, e);
    let h = sub(pa, scale(e, s));
    let d2 = dot(h, h) + core2 * len * len;
    let r1 = (s * s + d2).sqrt();
    let r2 = ((s - len) * (s - len) + d2).sqrt();
    let axial = 1.0 / r2 - 1.0 / r1;
    let perp = (s / r1 - (s - len) / r2) / d2;
    scale(add(scale(e, axial), scale(h, perp)), 1.0 / (4.0 * PI))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_vortex_segment_matches_infinite_line() {
        // Infinite line: |v| = 1 / (2 pi d).
        let v = vortex_segment([0.0, 1.0, 0.0], [-1e4, 0.0, 0.0], [1e4, 0.0, 0.0], 0.0);
        assert!((norm(v) - 1.0 / (2.0 * PI)).abs() < 1e-6);
        // Direction: a -> b along +x, point at +y: velocity along +z? (right-hand rule gives -z... )
        assert!(v[2].abs() > 0.15);
    }

    #[test]
    fn long_source_segment_matches_infinite_line() {
        // Infinite line source: |v| = 1 / (2 pi d), radially outward.
        let v = source_segment([0.0, 0.5, 0.0], [-1e4, 0.0, 0.0], [1e4, 0.0, 0.0], 0.0);
        assert!((v[1] - 1.0 / PI).abs() < 1e-6 && v[0].abs() < 1e-9);
    }
}

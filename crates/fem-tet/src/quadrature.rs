//! Quadrature rules on the reference tetrahedron {ξ, η, ζ >= 0, ξ + η + ζ <= 1} (volume
//! 1/6) and the reference triangle {s, t >= 0, s + t <= 1} (area 1/2).
//!
//! Weights sum to the reference measure. Exactness degrees are checked against
//! ∫ ξ^a η^b ζ^c = a! b! c! / (a + b + c + 3)! in the tests.

/// A quadrature rule: points in reference coordinates and weights.
#[derive(Clone, Debug)]
pub struct Rule<const D: usize> {
    /// Reference coordinates of the points.
    pub points: Vec<[f64; D]>,
    /// Weights (sum = reference measure).
    pub weights: Vec<f64>,
    /// Polynomial degree integrated exactly.
    pub degree: usize,
}

/// Tetrahedron rule from barycentric orbits: (weight, barycentric point) pairs expanded to
/// all distinct permutations.
fn tet_from_orbits(orbits: &[(f64, [f64; 4])], degree: usize) -> Rule<3> {
    let mut points = Vec::new();
    let mut weights = Vec::new();
    for &(w, l) in orbits {
        let mut seen: Vec<[f64; 3]> = Vec::new();
        for p in permutations4() {
            let q = [l[p[1]], l[p[2]], l[p[3]]];
            if !seen.iter().any(|s| s == &q) {
                seen.push(q);
            }
        }
        for q in seen {
            points.push(q);
            weights.push(w);
        }
    }
    Rule {
        points,
        weights,
        degree,
    }
}

fn permutations4() -> Vec<[usize; 4]> {
    let mut out = Vec::with_capacity(24);
    for a in 0..4 {
        for b in 0..4 {
            for c in 0..4 {
                for d in 0..4 {
                    if a != b && a != c && a != d && b != c && b != d && c != d {
                        out.push([a, b, c, d]);
                    }
                }
            }
        }
    }
    out
}

/// Centroid rule, degree 1.
pub fn tet1() -> Rule<3> {
    Rule {
        points: vec![[0.25; 3]],
        weights: vec![1.0 / 6.0],
        degree: 1,
    }
}

/// Four-point rule, degree 2: a = (5 - √5)/20, w = 1/24 (femorph TET10 docs; the rule
/// CalculiX uses for C3D10 stiffness).
pub fn tet4() -> Rule<3> {
    let a = (5.0 - 5f64.sqrt()) / 20.0;
    let b = 1.0 - 3.0 * a;
    tet_from_orbits(&[(1.0 / 24.0, [b, a, a, a])], 2)
}

/// Keast's 11-point rule, degree 4 (one negative weight), for TET10 mass and body loads.
pub fn tet11() -> Rule<3> {
    let a = 0.071_428_571_428_571_43; // 1/14
    let b = 0.399_403_576_166_799_2;
    tet_from_orbits(
        &[
            (-0.013_155_555_555_555_556, [0.25; 4]),
            (0.007_622_222_222_222_222, [1.0 - 3.0 * a, a, a, a]),
            (0.024_888_888_888_888_89, [b, b, 0.5 - b, 0.5 - b]),
        ],
        4,
    )
}

/// Three-point triangle rule, degree 2 (interior points 1/6, 2/3).
pub fn tri3() -> Rule<2> {
    let w = 1.0 / 6.0;
    Rule {
        points: vec![
            [1.0 / 6.0, 1.0 / 6.0],
            [2.0 / 3.0, 1.0 / 6.0],
            [1.0 / 6.0, 2.0 / 3.0],
        ],
        weights: vec![w, w, w],
        degree: 2,
    }
}

/// Dunavant's six-point triangle rule, degree 4.
pub fn tri6() -> Rule<2> {
    let (a, wa) = (0.445_948_490_915_965, 0.223_381_589_678_011 / 2.0);
    let (b, wb) = (0.091_576_213_509_771, 0.109_951_743_655_322 / 2.0);
    let (a2, b2) = (1.0 - 2.0 * a, 1.0 - 2.0 * b);
    Rule {
        points: vec![[a, a], [a2, a], [a, a2], [b, b], [b2, b], [b, b2]],
        weights: vec![wa, wa, wa, wb, wb, wb],
        degree: 4,
    }
}

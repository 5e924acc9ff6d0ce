//! The validated [`Propeller`]: smooth radial distributions and the geometry services.

use crate::description::{PropellerDescription, Rotation};
use crate::error::GeomError;
use crate::section::{SectionFamily, naca_a08_camber, naca66_thickness, wageningen_v};
use crate::spline::{Akima, gauss_01};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Which surface of the blade.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Side {
    /// Pressure side, facing downstream (+x).
    Face,
    /// Suction side, facing upstream (-x).
    Back,
}

/// Chord along the radius. With a zero chord at the tip the outline closes like an
/// ellipse: c = G(r/R) sqrt(1 - r/R) with G interpolated through the inner stations.
#[derive(Clone, Debug)]
enum ChordLaw {
    Smooth(Akima),
    TipClosed(Akima),
}

impl ChordLaw {
    fn new(x: &[f64], c: &[f64]) -> Self {
        let n = x.len();
        if c[n - 1] == 0.0 {
            let g: Vec<f64> = (0..n - 1).map(|i| c[i] / (1.0 - x[i]).sqrt()).collect();
            ChordLaw::TipClosed(Akima::new(&x[..n - 1], &g))
        } else {
            ChordLaw::Smooth(Akima::new(x, c))
        }
    }

    fn eval(&self, x: f64) -> f64 {
        match self {
            ChordLaw::Smooth(a) => a.eval(x).max(0.0),
            ChordLaw::TipClosed(g) => (g.eval(x) * (1.0 - x).max(0.0).sqrt()).max(0.0),
        }
    }
}

/// A propeller with validated, smoothly interpolated radial distributions (Akima along
/// r/R). It serialises as its [`PropellerDescription`].
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(try_from = "PropellerDescription", into = "PropellerDescription")]
pub struct Propeller {
    desc: PropellerDescription,
    chord: ChordLaw,
    pitch: Akima,
    skew: Akima,
    rake: Akima,
    thickness: Akima,
    camber: Option<Akima>,
    tmax_position: Option<Akima>,
}

impl TryFrom<PropellerDescription> for Propeller {
    type Error = GeomError;
    fn try_from(desc: PropellerDescription) -> Result<Self, GeomError> {
        Propeller::new(desc)
    }
}

impl From<Propeller> for PropellerDescription {
    fn from(p: Propeller) -> Self {
        p.desc
    }
}

/// The section at one radius, in the propeller frame (m, rad).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SectionGeometry {
    /// r/R.
    pub r_over_r: f64,
    /// Radius r in m.
    pub radius_m: f64,
    /// Expanded chord c.
    pub chord_m: f64,
    /// Pitch P of the pitch line.
    pub pitch_m: f64,
    /// Pitch angle phi = atan(P / (2 pi r)).
    pub pitch_angle_rad: f64,
    /// Skew angle of the mid-chord, positive towards the trailing edge.
    pub skew_rad: f64,
    /// Rake of the reference line, positive downstream.
    pub rake_m: f64,
    /// Maximum thickness.
    pub thickness_max_m: f64,
    /// Maximum distance of the meanline from the nose-tail line, towards the back.
    pub camber_max_m: f64,
    /// Thickness of the blunt leading and trailing edges.
    pub edge_thickness_m: f64,
    /// Leading edge: the meanline point at chord fraction 0.
    pub leading_edge: [f64; 3],
    /// Trailing edge: the meanline point at chord fraction 1. The nose-tail line runs
    /// from `leading_edge` to `trailing_edge`.
    pub trailing_edge: [f64; 3],
}

/// Area properties of the flat (expanded) section at one radius. The section lies on
/// the cylinder r = const, which is developable, so these are also the properties of
/// the cut of the blade by that cylinder.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SectionProperties {
    /// Area in m^2.
    pub area_m2: f64,
    /// Offset of the centroid from the pitch line towards the back, m.
    pub centroid_offset_m: f64,
    /// Second moment of area about the centroidal axis parallel to the pitch line, m^4
    /// (the bending axis of the blade's weak direction).
    pub second_moment_m4: f64,
    /// Section modulus to the face's extreme fibre, I / max(y_n - y_face), m^3.
    pub modulus_face_m3: f64,
    /// Section modulus to the back's extreme fibre, I / max(y_back - y_n), m^3.
    pub modulus_back_m3: f64,
}

/// Volume, mass and centroid of one blade (hub excluded).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct MassProperties {
    /// Volume in m^3.
    pub volume_m3: f64,
    /// Centroid of blade 0 in the propeller frame, m.
    pub centroid_m: [f64; 3],
}

/// Everything needed to place points of the section at one radius: evaluated once,
/// then cheap per chordwise point.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Station {
    pub x: f64,
    pub r: f64,
    pub chord: f64,
    pub pitch: f64,
    pub phi: f64,
    pub sin_phi: f64,
    pub cos_phi: f64,
    pub skew: f64,
    s_mid: f64,
    pub rake: f64,
    pub tmax: f64,
    pub t_edge: f64,
    fmax: f64,
    b: f64,
    family: SectionFamily,
    hand: f64,
}

impl Station {
    /// Face and back offsets (y_face, y_back) from the pitch line at chord fraction u.
    pub fn offsets(&self, u: f64) -> (f64, f64) {
        let span = self.tmax - self.t_edge;
        match self.family {
            SectionFamily::Naca66A08 => {
                let t = naca66_thickness(u) * span + self.t_edge;
                let yc = self.fmax * naca_a08_camber(u);
                (yc - 0.5 * t, yc + 0.5 * t)
            }
            SectionFamily::WageningenB => {
                let (v1, v2) = wageningen_v(self.x, u, self.b);
                (v1 * span, (v1 + v2) * span + self.t_edge)
            }
        }
    }

    /// Chordwise coordinate along the pitch helix from the reference line, positive
    /// towards the leading edge.
    pub fn s(&self, u: f64) -> f64 {
        self.s_mid + self.chord * (0.5 - u)
    }

    /// The point at chord fraction u and offset y (towards the back) from the pitch
    /// line, wrapped onto the cylinder of radius r:
    /// x = rake - s sin(phi) - y cos(phi), theta = (s cos(phi) - y sin(phi)) / r.
    pub fn point(&self, u: f64, y: f64) -> [f64; 3] {
        self.point_sy(self.s(u), y)
    }

    /// The point at chordwise coordinate s and offset y of this station's frame.
    pub fn point_sy(&self, s: f64, y: f64) -> [f64; 3] {
        let x = self.rake - s * self.sin_phi - y * self.cos_phi;
        let theta = (s * self.cos_phi - y * self.sin_phi) / self.r;
        [x, self.hand * self.r * theta.sin(), self.r * theta.cos()]
    }
}

impl Propeller {
    /// Validates `desc` and builds the interpolants.
    pub fn new(desc: PropellerDescription) -> Result<Self, GeomError> {
        desc.validate()?;
        let rd = &desc.radial;
        let x = &rd.r_over_r;
        let spline = |v: &Vec<f64>| Akima::new(x, v);
        Ok(Propeller {
            chord: ChordLaw::new(x, &rd.chord_over_d),
            pitch: spline(&rd.pitch_over_d),
            skew: spline(&rd.skew_deg),
            rake: spline(&rd.rake_over_d),
            thickness: spline(&rd.thickness_over_d),
            camber: rd.camber_over_c.as_ref().map(spline),
            tmax_position: rd.tmax_position.as_ref().map(spline),
            desc,
        })
    }

    /// The description this propeller was built from.
    pub fn description(&self) -> &PropellerDescription {
        &self.desc
    }

    /// Number of blades Z.
    pub fn blades(&self) -> usize {
        self.desc.blades as usize
    }

    /// Diameter D in m.
    pub fn diameter(&self) -> f64 {
        self.desc.diameter_m
    }

    /// Tip radius R = D/2 in m.
    pub fn radius(&self) -> f64 {
        0.5 * self.desc.diameter_m
    }

    /// Hub radius in m.
    pub fn hub_radius(&self) -> f64 {
        self.desc.hub_ratio * self.radius()
    }

    /// Hub diameter ratio d/D (= hub radius / R).
    pub fn hub_ratio(&self) -> f64 {
        self.desc.hub_ratio
    }

    /// r/R where the meshes of the blade end: 1, or [`crate::mesh::TIP_CUT_R_OVER_R`] if
    /// the outline closes to a zero chord at the tip.
    pub fn meshed_tip(&self) -> f64 {
        crate::mesh::mesh_tip(self)
    }

    /// Sense of rotation.
    pub fn rotation(&self) -> Rotation {
        self.desc.rotation
    }

    /// Unit angular velocity vector going ahead: (-1, 0, 0) for right-handed.
    pub fn omega_direction(&self) -> [f64; 3] {
        [self.desc.rotation.omega_sign(), 0.0, 0.0]
    }

    /// Section family.
    pub fn section_family(&self) -> SectionFamily {
        self.desc.section
    }

    /// Angular position of blade k's reference line, rad, in the rotation direction.
    pub fn blade_angle(&self, k: usize) -> f64 {
        2.0 * PI * k as f64 / self.blades() as f64
    }

    /// Rotates a point of blade 0 to blade k (about +x, in the rotation direction).
    pub fn to_blade(&self, k: usize, p: [f64; 3]) -> [f64; 3] {
        let a = -self.desc.rotation.omega_sign() * self.blade_angle(k);
        let (s, c) = a.sin_cos();
        // Rotation direction at blade 0 (+z) is +y for right-handed: theta from +z to +y.
        [p[0], c * p[1] + s * p[2], -s * p[1] + c * p[2]]
    }

    fn clamp_x(&self, r_over_r: f64) -> f64 {
        r_over_r.clamp(self.desc.hub_ratio, 1.0)
    }

    /// Expanded chord c at r/R, m (0 at a closed tip).
    pub fn chord(&self, r_over_r: f64) -> f64 {
        self.chord.eval(self.clamp_x(r_over_r)) * self.diameter()
    }

    /// Pitch P at r/R, m.
    pub fn pitch(&self, r_over_r: f64) -> f64 {
        self.pitch.eval(self.clamp_x(r_over_r)) * self.diameter()
    }

    /// Pitch angle phi = atan(P / (2 pi r)) at r/R, rad.
    pub fn pitch_angle(&self, r_over_r: f64) -> f64 {
        let x = self.clamp_x(r_over_r);
        (self.pitch(x) / (2.0 * PI * x * self.radius())).atan()
    }

    /// Skew angle of the mid-chord at r/R, rad, positive towards the trailing edge.
    pub fn skew(&self, r_over_r: f64) -> f64 {
        self.skew.eval(self.clamp_x(r_over_r)).to_radians()
    }

    /// Rake of the reference line at r/R, m, positive downstream.
    pub fn rake(&self, r_over_r: f64) -> f64 {
        self.rake.eval(self.clamp_x(r_over_r)) * self.diameter()
    }

    /// Maximum thickness at r/R, m.
    pub fn thickness_max(&self, r_over_r: f64) -> f64 {
        self.thickness.eval(self.clamp_x(r_over_r)).max(0.0) * self.diameter()
    }

    /// The station used to place points of the section at r/R (clamped to the blade).
    pub(crate) fn station(&self, r_over_r: f64) -> Station {
        let x = self.clamp_x(r_over_r);
        let r = x * self.radius();
        let chord = self.chord(x);
        let pitch = self.pitch(x);
        let phi = (pitch / (2.0 * PI * r)).atan();
        let (sin_phi, cos_phi) = phi.sin_cos();
        let skew = self.skew(x);
        let tmax = self.thickness_max(x);
        let fmax = self.camber.as_ref().map_or(0.0, |f| f.eval(x) * chord);
        let b = self
            .tmax_position
            .as_ref()
            .map_or(0.5, |b| b.eval(x).clamp(0.05, 0.95));
        Station {
            x,
            r,
            chord,
            pitch,
            phi,
            sin_phi,
            cos_phi,
            skew,
            s_mid: -skew * r / cos_phi,
            rake: self.rake(x),
            tmax,
            t_edge: self.desc.edge_thickness_ratio * tmax,
            fmax,
            b,
            family: self.desc.section,
            hand: match self.desc.rotation {
                Rotation::Right => 1.0,
                Rotation::Left => -1.0,
            },
        }
    }

    /// The point X(r/R, chord fraction, side) on blade 0's surface in the propeller
    /// frame, m. Chord fraction runs from 0 (leading edge) to 1 (trailing edge); both
    /// arguments are clamped to the blade, and a NaN argument gives a NaN point.
    pub fn surface_point(&self, r_over_r: f64, chord_fraction: f64, side: Side) -> [f64; 3] {
        let st = self.station(r_over_r);
        let u = chord_fraction.clamp(0.0, 1.0);
        let (yf, yb) = st.offsets(u);
        st.point(u, if side == Side::Face { yf } else { yb })
    }

    /// The point of blade 0's camber (mean) surface, halfway between face and back.
    pub fn mean_line_point(&self, r_over_r: f64, chord_fraction: f64) -> [f64; 3] {
        let st = self.station(r_over_r);
        let u = chord_fraction.clamp(0.0, 1.0);
        let (yf, yb) = st.offsets(u);
        st.point(u, 0.5 * (yf + yb))
    }

    /// Local thickness (back minus face, normal to the pitch line) at (r/R, chord
    /// fraction), m.
    pub fn thickness_at(&self, r_over_r: f64, chord_fraction: f64) -> f64 {
        let (yf, yb) = self
            .station(r_over_r)
            .offsets(chord_fraction.clamp(0.0, 1.0));
        yb - yf
    }

    /// Offset of the meanline from the pitch line towards the back at (r/R, chord
    /// fraction), m.
    pub fn camber_at(&self, r_over_r: f64, chord_fraction: f64) -> f64 {
        let (yf, yb) = self
            .station(r_over_r)
            .offsets(chord_fraction.clamp(0.0, 1.0));
        0.5 * (yf + yb)
    }

    /// Face and back offsets (y_face, y_back) from the pitch line at (r/R, chord
    /// fraction), m, positive towards the back.
    pub fn section_offsets(&self, r_over_r: f64, chord_fraction: f64) -> (f64, f64) {
        self.station(r_over_r)
            .offsets(chord_fraction.clamp(0.0, 1.0))
    }

    /// The section at r/R: chord, pitch, skew, rake, thickness, camber, leading and
    /// trailing edge and so the nose-tail line.
    pub fn section(&self, r_over_r: f64) -> SectionGeometry {
        let st = self.station(r_over_r);
        let mean = |u: f64| {
            let (yf, yb) = st.offsets(u);
            0.5 * (yf + yb)
        };
        let (m0, m1) = (mean(0.0), mean(1.0));
        let camber = (0..=200)
            .map(|i| {
                let u = i as f64 / 200.0;
                mean(u) - (m0 * (1.0 - u) + m1 * u)
            })
            .fold(0.0, f64::max);
        SectionGeometry {
            r_over_r: st.x,
            radius_m: st.r,
            chord_m: st.chord,
            pitch_m: st.pitch,
            pitch_angle_rad: st.phi,
            skew_rad: st.skew,
            rake_m: st.rake,
            thickness_max_m: st.tmax,
            camber_max_m: camber,
            edge_thickness_m: st.t_edge,
            leading_edge: st.point(0.0, m0),
            trailing_edge: st.point(1.0, m1),
        }
    }

    /// Nominal expanded area ratio from the description, if it gives one.
    pub fn ear_nominal(&self) -> Option<f64> {
        self.desc.ear_nominal
    }

    /// Expanded area ratio A_E/A_0 = Z / (pi R^2) int c dr over hub..tip.
    pub fn expanded_area_ratio(&self) -> f64 {
        let z = self.blades() as f64;
        z * self.radial_integral(|x| self.chord(x)) / (PI * self.radius().powi(2))
    }

    /// Developed area ratio A_D/A_0. The sections are laid on the unrolled cylinders
    /// with their helical chord length c, so the developed and expanded outlines have
    /// the same chord at every radius and A_D = A_E.
    pub fn developed_area_ratio(&self) -> f64 {
        self.expanded_area_ratio()
    }

    /// Projected area ratio A_P/A_0: the outline projected on the plane x = const,
    /// Z / (pi R^2) int c cos(phi) dr.
    pub fn projected_area_ratio(&self) -> f64 {
        let z = self.blades() as f64;
        let f = |x: f64| self.chord(x) * self.pitch_angle(x).cos();
        z * self.radial_integral(f) / (PI * self.radius().powi(2))
    }

    /// int_{hub}^{R} f(r/R) dr, with nodes clustered at the tip (r/R = 1 - (1 - hub)
    /// (1 - w)^2) so the sqrt(1 - r/R) closure of the outline integrates accurately.
    pub(crate) fn radial_integral(&self, f: impl Fn(f64) -> f64) -> f64 {
        let h = 1.0 - self.desc.hub_ratio;
        gauss_01(16)
            .into_iter()
            .map(|(w, wt)| {
                let x = 1.0 - h * (1.0 - w).powi(2);
                f(x) * 2.0 * h * (1.0 - w) * wt * self.radius()
            })
            .sum()
    }

    /// Area, centroid offset, second moment and section moduli of the section at r/R.
    pub fn section_properties(&self, r_over_r: f64) -> SectionProperties {
        let st = self.station(r_over_r);
        let (mut a, mut ay) = (0.0, 0.0);
        let samples: Vec<(f64, f64, f64)> = chordwise_rule()
            .map(|(u, wt)| {
                let (yf, yb) = st.offsets(u);
                (yf, yb, wt * st.chord)
            })
            .collect();
        for &(yf, yb, w) in &samples {
            a += w * (yb - yf);
            ay += w * 0.5 * (yb * yb - yf * yf);
        }
        let yn = ay / a;
        let i: f64 = samples
            .iter()
            .map(|&(yf, yb, w)| w * ((yb - yn).powi(3) - (yf - yn).powi(3)) / 3.0)
            .sum();
        let to_back = samples.iter().map(|s| s.1 - yn).fold(0.0, f64::max);
        let to_face = samples.iter().map(|s| yn - s.0).fold(0.0, f64::max);
        SectionProperties {
            area_m2: a,
            centroid_offset_m: yn,
            second_moment_m4: i,
            modulus_face_m3: i / to_face,
            modulus_back_m3: i / to_back,
        }
    }

    /// Volume and centroid of blade 0 by Gauss quadrature over (r, chord, thickness).
    pub fn mass_properties(&self) -> MassProperties {
        let chordwise: Vec<(f64, f64)> = chordwise_rule().collect();
        let through = gauss_01(1);
        let h = 1.0 - self.desc.hub_ratio;
        let mut volume = 0.0;
        let mut moment = [0.0; 3];
        for (w, wt) in gauss_01(16) {
            let x = 1.0 - h * (1.0 - w).powi(2);
            let dr = 2.0 * h * (1.0 - w) * wt * self.radius();
            let st = self.station(x);
            for &(u, wu) in &chordwise {
                let (yf, yb) = st.offsets(u);
                let da = dr * wu * st.chord * (yb - yf);
                for &(xi, wx) in &through {
                    let p = st.point(u, yf + xi * (yb - yf));
                    volume += da * wx;
                    for (m, pk) in moment.iter_mut().zip(p) {
                        *m += da * wx * pk;
                    }
                }
            }
        }
        MassProperties {
            volume_m3: volume,
            centroid_m: moment.map(|m| m / volume),
        }
    }

    /// Volume of one blade, m^3.
    pub fn blade_volume(&self) -> f64 {
        let h = 1.0 - self.desc.hub_ratio;
        gauss_01(16)
            .into_iter()
            .map(|(w, wt)| {
                let x = 1.0 - h * (1.0 - w).powi(2);
                self.section_properties(x).area_m2 * 2.0 * h * (1.0 - w) * wt * self.radius()
            })
            .sum()
    }

    /// Mass of one blade for a material density in kg/m^3 (e.g. 7600 for NAB).
    pub fn blade_mass(&self, density_kg_m3: f64) -> Result<f64, GeomError> {
        if !(density_kg_m3.is_finite() && density_kg_m3 > 0.0) {
            return Err(GeomError::field(
                "density_kg_m3",
                format!("must be finite and > 0, got {density_kg_m3}"),
            ));
        }
        Ok(density_kg_m3 * self.blade_volume())
    }

    /// Centroid of blade 0, m.
    pub fn blade_centroid(&self) -> [f64; 3] {
        self.mass_properties().centroid_m
    }
}

/// Chordwise quadrature on u in [0, 1] with u = (1 - cos(pi w)) / 2, which clusters nodes
/// at both edges where the thickness varies like sqrt(u).
fn chordwise_rule() -> impl Iterator<Item = (f64, f64)> {
    gauss_01(24).into_iter().map(|(w, wt)| {
        let u = 0.5 * (1.0 - (PI * w).cos());
        (u, wt * 0.5 * PI * (PI * w).sin())
    })
}

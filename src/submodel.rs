//! Local refinement under an edge peak: a submodel of the blade around a full-field peak
//! that lies at the thin leading or trailing edge, meshed finely enough to resolve the
//! contact footprint and driven at its cuts by the whole-blade solution
//! ([`fem_tet::submodel`], the specified-boundary-displacement method of Cormier et al.
//! 1999).
//!
//! Why: a contact footprint of radius a = 2.5 mm on an edge 0.3 to 1 mm thick needs cells
//! well below a along both span and chord. The whole-blade meshes of every fidelity have
//! neither, and their stress under such a contact rises with every refinement
//! (docs/workflow.md, "Blade peak stress"). The window is a few footprints across, so a
//! mesh of a/4 cells there costs a fraction of a whole-blade solve.
//!
//! Loads in the window are the whole blade's: the same tier-1 pressure field and strip
//! scale, the centrifugal load, and every contact whose footprint lies inside the window.
//! A contact whose footprint crosses a cut is left to the cut displacement (its force is
//! reported); contacts outside act through it too.

use crate::blade::{BladeFem, CUT, PeakLocation, ROOT};
use crate::error::BrashError;
use crate::ice::ContactSample;
use crate::results::StrengthCase;
use crate::workflow::{LoadSet, case_of, solve_set};
use fem_tet::{
    Dirichlet, FactorPrecision, Material, SolverOptions, StaticAnalysis, StaticSolution,
};
use propeller_geom::{BladeWindow, Propeller, TetOrder};
use serde::{Deserialize, Serialize};

/// How an edge window is sized and meshed, lengths in contact footprint radii a.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct WindowSettings {
    /// Half the window's radial extent, in a.
    pub half_span: f64,
    /// The window's chordwise extent from the edge, in a.
    pub chord_extent: f64,
    /// Cell size along span and chord at the window's centre, in a.
    pub finest_cell: f64,
    /// Largest cell size along span and chord, in a.
    pub coarsest_cell: f64,
    /// Ratio of neighbouring cell sizes away from the centre.
    pub growth: f64,
    /// Cells through the thickness.
    pub thickness_cells: usize,
}

impl Default for WindowSettings {
    fn default() -> Self {
        Self {
            half_span: 4.0,
            chord_extent: 6.0,
            finest_cell: 0.125,
            coarsest_cell: 0.5,
            growth: 1.2,
            thickness_cells: 6,
        }
    }
}

/// The window about a peak at `at`, graded towards it: r/R within `half_span` footprints
/// of the peak, the chord from the nearer edge to `chord_extent` footprints (both clipped
/// to the blade), cells of `finest_cell` at the peak growing by `growth` up to
/// `coarsest_cell`, straight-sided TET10.
pub fn edge_window(
    prop: &Propeller,
    at: &PeakLocation,
    footprint: f64,
    s: &WindowSettings,
) -> BladeWindow {
    let (hub, tip) = (prop.hub_ratio(), prop.meshed_tip());
    let (radius, r_c) = (prop.radius(), at.r_over_r.clamp(hub, tip));
    let chord = prop.chord(r_c).max(f64::MIN_POSITIVE);
    let dr = s.half_span * footprint / radius;
    let du = (s.chord_extent * footprint / chord).min(1.0);
    let u = if at.chord_fraction <= 0.5 {
        [0.0, du]
    } else {
        [1.0 - du, 1.0]
    };
    // Cell sizes in each direction's own fraction: r/R per a and chord fraction per a.
    let (per_r, per_u) = (footprint / radius, footprint / chord);
    let grade = |range: [f64; 2], centre: f64, per: f64| {
        graded_stations(
            range,
            centre,
            s.finest_cell * per,
            s.coarsest_cell * per,
            s.growth,
        )
    };
    BladeWindow {
        r_over_r: grade([(r_c - dr).max(hub), (r_c + dr).min(tip)], r_c, per_r),
        chord_fraction: grade(u, at.chord_fraction.clamp(u[0], u[1]), per_u),
        thickness: s.thickness_cells,
        order: TetOrder::Quadratic,
    }
}

/// Stations over `[lo, hi]` graded towards `centre`: cells of `finest` there, each the
/// previous times `growth` (at most `coarsest`), outwards to both ends; each side's cells
/// are then scaled so that it ends exactly at its end.
pub fn graded_stations(
    [lo, hi]: [f64; 2],
    centre: f64,
    finest: f64,
    coarsest: f64,
    growth: f64,
) -> Vec<f64> {
    let side = |length: f64| -> Vec<f64> {
        let (mut sizes, mut total, mut h) = (Vec::new(), 0.0, finest.max(f64::MIN_POSITIVE));
        while total < length * (1.0 - 1e-9) {
            sizes.push(h);
            total += h;
            h = (h * growth.max(1.0)).min(coarsest.max(finest));
        }
        // Scale to end on the end; a last sliver is merged into its neighbour.
        if sizes.len() > 1
            && total - sizes[sizes.len() - 1] > length * (1.0 - 1e-9) - 0.5 * sizes[sizes.len() - 1]
        {
            let last = sizes.pop().unwrap_or(0.0);
            total -= last;
        }
        let scale = if total > 0.0 { length / total } else { 0.0 };
        sizes.iter().map(|h| h * scale).collect()
    };
    // A centre within half a cell of an end moves onto it: no sliver cell there.
    let c = match centre.clamp(lo, hi) {
        c if c - lo < 0.5 * finest => lo,
        c if hi - c < 0.5 * finest => hi,
        c => c,
    };
    let mut stations = vec![c];
    let mut x = c;
    for h in side(c - lo) {
        x -= h;
        stations.push(x);
    }
    stations.reverse();
    x = c;
    for h in side(hi - c) {
        x += h;
        stations.push(x);
    }
    // Exact ends, and no zero-length cells where the centre sits on an end.
    if let Some(first) = stations.first_mut() {
        *first = lo;
    }
    if let Some(last) = stations.last_mut() {
        *last = hi;
    }
    stations.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * (hi - lo).abs().max(1e-300));
    stations
}

/// The contacts whose footprint (radius `footprint`) lies wholly inside `window`, and the
/// total force of those whose footprint crosses one of its cuts, N.
pub fn contacts_inside(
    prop: &Propeller,
    window: &BladeWindow,
    samples: &[ContactSample],
    footprint: f64,
) -> (Vec<ContactSample>, f64) {
    let ([r0, r1], [u0, u1]) = (ends(&window.r_over_r), ends(&window.chord_fraction));
    let (mut inside, mut crossing) = (Vec::new(), 0.0);
    for s in samples {
        let (r, u) = (s.r_over_r, s.chord_fraction);
        if !(r0..=r1).contains(&r) || !(u0..=u1).contains(&u) {
            continue;
        }
        if clear_of_cuts(prop, window, r, u, footprint) {
            inside.push(*s);
        } else {
            crossing += s.force;
        }
    }
    (inside, crossing)
}

/// The first and last of a window's stations.
fn ends(stations: &[f64]) -> [f64; 2] {
    [stations[0], stations[stations.len() - 1]]
}

/// Whether the point (r/R `r`, chord fraction `u`) of `window` lies at least `distance` (m)
/// from each of its cuts; its ends on the blade's own root, tip and edges are not cuts.
fn clear_of_cuts(prop: &Propeller, window: &BladeWindow, r: f64, u: f64, distance: f64) -> bool {
    let (hub, tip) = (prop.hub_ratio(), prop.meshed_tip());
    let ([r0, r1], [u0, u1]) = (ends(&window.r_over_r), ends(&window.chord_fraction));
    let (radius, chord) = (prop.radius(), prop.chord(r));
    let end = 1e-9;
    (r0 <= hub + end || (r - r0) * radius >= distance)
        && (r1 >= tip - end || (r1 - r) * radius >= distance)
        && (u0 <= end || (u - u0) * chord >= distance)
        && (u1 >= 1.0 - end || (u1 - u) * chord >= distance)
}

/// The window's static analysis: its cut faces held at the displacement of the whole-blade
/// `solution` on `global`, its root (if it reaches the hub) clamped; factored as the whole
/// blade is ([`crate::blade::DOUBLE_FACTOR_MAX_VALUES`]).
pub fn window_analysis<'w>(
    window: &'w BladeFem,
    material: Material,
    global: &BladeFem,
    solution: &StaticSolution,
) -> Result<StaticAnalysis<'w>, BrashError> {
    // Matched in the grid's parameters, not in space: on the thin, curved edge the two
    // meshes' facets differ, and a spatial match there puts spurious strain into the cut.
    let mut constraints = fem_tet::submodel::cut_constraints_mapped(
        &window.mesh,
        CUT,
        &window.reference_points(),
        &global.parameter_mesh()?,
        solution,
        PARAMETER_REACH,
    )?;
    if window.mesh.face_group(ROOT).is_ok() {
        constraints.push(Dirichlet::fixed(ROOT));
    }
    let options = SolverOptions {
        precision: FactorPrecision::DoubleUpTo(crate::blade::DOUBLE_FACTOR_MAX_VALUES),
        ..SolverOptions::default()
    };
    Ok(StaticAnalysis::with_options(
        &window.mesh,
        material,
        &constraints,
        options,
    )?)
}

/// How far outside the whole blade's parameter box a window node may lie (round-off).
const PARAMETER_REACH: f64 = 1e-9;

/// The peak von Mises stress (MPa) of a window's solution and its element, over the
/// window's core: the elements whose centroid lies at least one footprint radius from every
/// cut. Next to a cut the window carries the whole blade's displacement, whose strain is
/// piecewise and coarse, and the finer mesh resolves its kinks and the corners where the
/// cut meets a free edge; the stress there belongs to the whole blade's model, not to the
/// window's (Cormier et al. 1999 read the submodel away from its cut boundary).
pub fn core_peak(
    prop: &Propeller,
    local: &BladeFem,
    window: &BladeWindow,
    footprint: f64,
    solution: &StaticSolution,
) -> Option<(f64, usize)> {
    let in_core = |e: usize| {
        let [r, u, _] = local.element_params(e);
        clear_of_cuts(prop, window, r, u, footprint)
    };
    crate::blade::peak_element_where(solution, in_core).map(|(e, s)| (s / 1e6, e))
}

/// What a submodel adds to a strength case: where it was cut and how fine.
#[derive(Debug, Clone, Serialize)]
pub struct SubmodelInfo {
    /// The window's r/R range.
    pub r_over_r: [f64; 2],
    /// The window's chord-fraction range from the leading edge.
    pub chord_fraction: [f64; 2],
    /// Elements of the window mesh.
    pub elements: usize,
    /// Contacts applied in the window.
    pub contacts: usize,
    /// Force of the contacts whose footprint crosses a cut, left to the cut displacement, N.
    pub crossing_force_n: f64,
    /// The whole blade's largest stress at an edge, which the window refines, MPa.
    pub whole_blade_edge_mpa: f64,
    /// The whole blade's peak, MPa.
    pub whole_blade_mpa: f64,
}

/// Chord fraction from either edge within which a peak counts as an edge peak.
pub const EDGE_BAND: f64 = 0.05;

/// Whether a peak lies within [`EDGE_BAND`] of the leading or trailing edge.
pub fn is_edge_peak(at: &PeakLocation) -> bool {
    at.chord_fraction < EDGE_BAND || at.chord_fraction > 1.0 - EDGE_BAND
}

/// Where to centre the window for a whole-blade peak at `at`: on the strongest contact
/// within two footprints of it (the stress under an edge contact peaks under the contact,
/// which a coarse blade places only to within a cell), else on the peak itself.
pub fn window_centre(
    prop: &Propeller,
    at: &PeakLocation,
    samples: &[ContactSample],
    footprint: f64,
) -> PeakLocation {
    let radius = prop.radius();
    let distance = |s: &ContactSample| {
        let chord = prop.chord(s.r_over_r);
        ((s.r_over_r - at.r_over_r) * radius).hypot((s.chord_fraction - at.chord_fraction) * chord)
    };
    samples
        .iter()
        .filter(|s| s.force > 0.0 && distance(s) <= 2.0 * footprint)
        .max_by(|a, b| a.force.total_cmp(&b.force))
        .map_or(*at, |s| PeakLocation {
            r_over_r: s.r_over_r,
            chord_fraction: s.chord_fraction,
            surface: s.tag,
        })
}

/// Everything an edge submodel of one whole-blade case needs.
pub struct EdgeCase<'a> {
    /// The propeller of the blade.
    pub prop: &'a Propeller,
    /// The whole blade and its solution under the case.
    pub global: (&'a BladeFem, &'a StaticSolution),
    /// Elastic constants.
    pub material: Material,
    /// The case's loads (its contact pressures are recomputed on the window).
    pub set: &'a LoadSet<'a>,
    /// The case's contacts.
    pub samples: &'a [ContactSample],
    /// Contact footprint radius a, m (> 0).
    pub footprint: f64,
    /// Shaft speed for the centrifugal load, rev/s.
    pub rps: f64,
    /// Window size and cells.
    pub settings: WindowSettings,
    /// Where to write the window's mesh and stress field for ParaView, if anywhere.
    pub vtu: Option<std::path::PathBuf>,
}

/// How much the whole blade may underestimate the stress under a contact on the thin edge:
/// the largest ratio measured, window over whole blade, is 3.0 (a unit contact at 0.9 R,
/// 5 % chord, on the quick 36×10×2 blade: 4.67 against 1.54 MPa; docs/workflow.md, "Edge
/// submodel"), with a margin. An edge peak below the whole-blade peak over this factor
/// cannot become the blade's peak, so it is not re-solved.
pub const EDGE_UNDER_RESOLUTION: f64 = 4.0;

/// The largest element stress (MPa) within [`EDGE_BAND`] of an edge, by the element's mean
/// grid chord fraction, and where it lies.
pub fn edge_band_peak(blade: &BladeFem, solution: &StaticSolution) -> Option<(f64, PeakLocation)> {
    let near_edge = |e: usize| !(EDGE_BAND..=1.0 - EDGE_BAND).contains(&blade.element_params(e)[1]);
    let (e, s) = crate::blade::peak_element_where(solution, near_edge)?;
    let [r_over_r, chord_fraction, _] = blade.element_params(e);
    let at = PeakLocation {
        r_over_r,
        chord_fraction,
        surface: blade.location_of(e)?.surface,
    };
    Some((s / 1e6, at))
}

/// The case re-solved on an edge window, named `name`, if the whole blade's largest stress
/// at an edge ([`edge_band_peak`]) could be its peak once resolved: at least the whole-blade
/// peak over [`EDGE_UNDER_RESOLUTION`]. `None` otherwise, or without a footprint to size the
/// window by. Its stress is the window's core peak ([`core_peak`]), its safety factor
/// against `sigma_ref_mpa`.
pub fn edge_case(
    c: &EdgeCase<'_>,
    name: String,
    sigma_ref_mpa: f64,
) -> Result<Option<StrengthCase>, BrashError> {
    let (global, global_solution) = c.global;
    let Some((edge_mpa, at)) = edge_band_peak(global, global_solution) else {
        return Ok(None);
    };
    let whole_mpa = BladeFem::peak_von_mises_mpa(global_solution);
    if edge_mpa * EDGE_UNDER_RESOLUTION < whole_mpa || c.footprint.is_nan() || c.footprint <= 0.0 {
        return Ok(None);
    }
    let centre = window_centre(c.prop, &at, c.samples, c.footprint);
    let window = edge_window(c.prop, &centre, c.footprint, &c.settings);
    let local = BladeFem::window(c.prop, &window)?;
    let analysis = window_analysis(&local, c.material, global, global_solution)?;
    let (inside, crossing) = contacts_inside(c.prop, &window, c.samples, c.footprint);
    let set = LoadSet {
        name: name.clone(),
        hydro: c.set.hydro,
        strip_scale: c.set.strip_scale,
        contact: local.contact_pressures(&inside, c.footprint),
    };
    let solution = solve_set(&local, &analysis, &set, None, c.rps)?;
    if let Some(path) = &c.vtu {
        fem_tet::io::write_vtu(path, &local.mesh, Some(&solution))?;
    }
    let Some((peak, element)) = core_peak(c.prop, &local, &window, c.footprint, &solution) else {
        return Ok(None);
    };
    Ok(Some(StrengthCase {
        peak_at: local.location_of(element),
        max_von_mises_mpa: peak,
        safety_factor: sigma_ref_mpa / peak,
        edge_submodel: Some(SubmodelInfo {
            r_over_r: ends(&window.r_over_r),
            chord_fraction: ends(&window.chord_fraction),
            elements: local.elements(),
            contacts: inside.len(),
            crossing_force_n: crossing,
            whole_blade_edge_mpa: edge_mpa,
            whole_blade_mpa: whole_mpa,
        }),
        ..case_of(&local, &solution, name, sigma_ref_mpa)
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Graded stations span their range exactly, increase, hold the centre (or an end within
    /// half a cell of it), start at the finest cell there and grow by at most the ratio asked (times the side's scale to its
    /// end), never beyond the coarsest.
    #[test]
    fn graded_stations_grow_from_the_centre_to_both_ends() {
        for (range, centre) in [
            ([0.0, 1.0], 0.3),
            ([0.0, 0.2], 0.0),
            ([0.0, 0.2], 0.001),
            ([0.5, 0.9], 0.9),
            ([0.2, 0.3], 0.2501),
        ] {
            let (finest, coarsest, growth) = (0.004, 0.03, 1.2);
            let s = graded_stations(range, centre, finest, coarsest, growth);
            assert_eq!((s[0], s[s.len() - 1]), (range[0], range[1]));
            assert!(s.windows(2).all(|w| w[1] > w[0]), "{s:?}");
            let near = s.iter().map(|x| (x - centre).abs()).fold(1.0, f64::min);
            assert!(near <= 0.5 * finest, "{s:?}");
            let h: Vec<f64> = s.windows(2).map(|w| w[1] - w[0]).collect();
            let max = h.iter().copied().fold(0.0, f64::max);
            assert!(max <= 1.5 * coarsest, "{max}");
            for w in h.windows(2) {
                let ratio = (w[1] / w[0]).max(w[0] / w[1]);
                assert!(ratio <= 1.5 * growth, "{ratio}: {h:?}");
            }
        }
    }
}

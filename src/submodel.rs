//! Local refinement at the thin edges: a submodel of the blade about a full-field case's
//! largest stress at the leading or trailing edge, meshed finely enough to resolve the
//! contact footprint and driven at its cuts by the whole-blade solution
//! ([`fem_tet::submodel`], the specified-boundary-displacement method of Cormier et al.
//! 1999).
//!
//! Why: a contact footprint of radius a = 2.5 mm on an edge 0.3 to 1 mm thick needs cells
//! well below a along both span and chord. The whole-blade meshes of every fidelity have
//! neither, and their stress under such a contact rises with every refinement
//! (docs/workflow.md, "Blade peak stress"). The window is a few footprints across, so
//! cells of a/8 at its centre cost about as much as the quick whole-blade solve's
//! factorisation times ten (4.2 s), where the whole blade would need far more to approach
//! them (docs/workflow.md, "Edge submodel").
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
use std::cell::{Cell, RefCell};
use typed_arena::Arena;

/// How an edge window is sized and meshed, lengths in contact footprint radii a.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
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

impl WindowSettings {
    /// Checks every field against its range; the error names the field and its limit.
    pub fn validate(&self) -> Result<(), BrashError> {
        let check = |field: &str, v: f64, lo: f64, hi: f64| {
            if (lo..=hi).contains(&v) {
                Ok(())
            } else {
                Err(BrashError::stage(
                    "edge submodel",
                    format!("window setting `{field}` = {v} must lie in [{lo}, {hi}]"),
                ))
            }
        };
        check("half_span", self.half_span, 0.5, 50.0)?;
        check("chord_extent", self.chord_extent, 0.5, 50.0)?;
        check("finest_cell", self.finest_cell, 0.01, 1.0)?;
        check("coarsest_cell", self.coarsest_cell, self.finest_cell, 5.0)?;
        check("growth", self.growth, 1.0, 2.0)?;
        check("thickness_cells", self.thickness_cells as f64, 1.0, 100.0)
    }
}

impl WindowSettings {
    /// Elements of a window of these settings about a contact one footprint radius from
    /// the edge, clear of the root and tip: the planner's size of a window.
    pub fn nominal_elements(&self) -> usize {
        let span = graded_stations(
            [-self.half_span, self.half_span],
            0.0,
            self.finest_cell,
            self.coarsest_cell,
            self.growth,
        );
        let chord = graded_stations(
            [0.0, self.chord_extent],
            1.0_f64.min(self.chord_extent),
            self.finest_cell,
            self.coarsest_cell,
            self.growth,
        );
        6 * (span.len() - 1) * (chord.len() - 1) * self.thickness_cells
    }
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
///
/// Errors: settings out of range ([`WindowSettings::validate`]), or a footprint that is not
/// a positive length.
pub fn edge_window(
    prop: &Propeller,
    at: &PeakLocation,
    footprint: f64,
    s: &WindowSettings,
) -> Result<BladeWindow, BrashError> {
    s.validate()?;
    if footprint.is_nan() || footprint <= 0.0 {
        return Err(BrashError::stage(
            "edge submodel",
            format!("the contact footprint radius must be positive, got {footprint} m"),
        ));
    }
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
    Ok(BladeWindow {
        r_over_r: grade([(r_c - dr).max(hub), (r_c + dr).min(tip)], r_c, per_r),
        chord_fraction: grade(u, at.chord_fraction.clamp(u[0], u[1]), per_u),
        thickness: s.thickness_cells,
        order: TetOrder::Quadratic,
    })
}

/// Stations over `[lo, hi]` graded towards `centre`: cells of `finest` there, each the
/// previous times `growth` (at most `coarsest`), outwards to both ends; each side's cells
/// are then scaled so that it ends exactly at its end. `finest` and `coarsest` positive
/// ([`WindowSettings::validate`] bounds them).
fn graded_stations(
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
    let constraints = window_constraints(window, global, solution)?;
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

/// The window's cut faces held at the whole blade's displacement, its root (if it reaches
/// the hub) clamped.
fn window_constraints(
    window: &BladeFem,
    global: &BladeFem,
    solution: &StaticSolution,
) -> Result<Vec<Dirichlet>, BrashError> {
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
    Ok(constraints)
}

/// Where a [`WindowCache`] keeps its window models: an arena, so that the factored
/// analyses, which borrow their models, can be kept beside them (`WindowModels::new()`).
pub type WindowModels = Arena<BladeFem>;

/// Bytes of window factors a [`WindowCache`] keeps by default: 3 GiB, five quick windows
/// (about 600 MB each, 76 M values) or one standard one.
pub const WINDOW_CACHE_BYTES: usize = 3 << 30;

/// Edge windows met again are not factored again. Ice contacts are sampled at the blade
/// surface's nodes, so the candidate instants of one J, and of neighbouring J, put many
/// windows on the same stations (the default run: 18 windows on 8). The window's stiffness
/// does not depend on the whole-blade solution that drives its cuts, only its right-hand
/// side does ([`StaticAnalysis::set_prescribed`]), so one factorisation serves every case
/// windowed there. The cache keeps every window's model (a few MB) and, within a byte
/// budget, the factored analyses, dropping the least recently used first. One cache
/// belongs to one propeller.
pub struct WindowCache<'a> {
    prop: &'a Propeller,
    models: &'a WindowModels,
    entries: RefCell<Vec<CachedWindow<'a>>>,
    budget_bytes: usize,
    clock: Cell<u64>,
    factorisations: Cell<usize>,
    solves: Cell<usize>,
}

struct CachedWindow<'a> {
    window: BladeWindow,
    material: Material,
    model: &'a BladeFem,
    analysis: Option<StaticAnalysis<'a>>,
    last_used: u64,
}

impl<'a> WindowCache<'a> {
    /// A cache for windows of `prop`, their models allocated in `models`, keeping at most
    /// `budget_bytes` of factors (0: none kept between solves).
    pub fn new(prop: &'a Propeller, models: &'a WindowModels, budget_bytes: usize) -> Self {
        Self {
            prop,
            models,
            entries: RefCell::new(Vec::new()),
            budget_bytes,
            clock: Cell::new(0),
            factorisations: Cell::new(0),
            solves: Cell::new(0),
        }
    }

    /// Windows solved and factorisations made so far.
    pub fn counts(&self) -> (usize, usize) {
        (self.solves.get(), self.factorisations.get())
    }

    /// Runs `f` on the model of `window` and its analysis, driven at its cuts by the
    /// whole-blade `solution` on `global`: factored on first use, re-prescribed after.
    fn with_analysis<R>(
        &self,
        window: &BladeWindow,
        material: Material,
        (global, solution): (&BladeFem, &StaticSolution),
        f: impl FnOnce(&BladeFem, &StaticAnalysis<'a>) -> Result<R, BrashError>,
    ) -> Result<R, BrashError> {
        let now = self.clock.get() + 1;
        self.clock.set(now);
        let mut entries = self.entries.borrow_mut();
        let k = match entries
            .iter()
            .position(|e| e.window == *window && e.material == material)
        {
            Some(k) => k,
            None => {
                let model = &*self.models.alloc(BladeFem::window(self.prop, window)?);
                entries.push(CachedWindow {
                    window: window.clone(),
                    material,
                    model,
                    analysis: None,
                    last_used: now,
                });
                entries.len() - 1
            }
        };
        let entry = &mut entries[k];
        entry.last_used = now;
        let model = entry.model;
        let analysis = match entry.analysis.take() {
            Some(mut a) => {
                a.set_prescribed(&window_constraints(model, global, solution)?)?;
                a
            }
            None => {
                self.factorisations.set(self.factorisations.get() + 1);
                window_analysis(model, material, global, solution)?
            }
        };
        self.solves.set(self.solves.get() + 1);
        let result = f(model, &analysis);
        entries[k].analysis = Some(analysis);
        Self::evict(&mut entries, self.budget_bytes);
        result
    }

    /// Drops the least recently used factors until the kept ones fit `budget` bytes.
    fn evict(entries: &mut [CachedWindow<'a>], budget: usize) {
        let bytes =
            |e: &CachedWindow<'_>| e.analysis.as_ref().map_or(0, |a| a.stats().factor_bytes);
        while entries.iter().map(bytes).sum::<usize>() > budget {
            let Some(oldest) = entries
                .iter_mut()
                .filter(|e| e.analysis.is_some())
                .min_by_key(|e| e.last_used)
            else {
                return;
            };
            oldest.analysis = None;
        }
    }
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
    /// What the window is centred on.
    pub centre: WindowCentre,
    /// Contacts applied in the window.
    pub contacts: usize,
    /// Force of the contacts whose footprint crosses a cut, left to the cut displacement, N.
    pub crossing_force_n: f64,
    /// The whole blade's largest stress near the window's centre, which the window
    /// refines, MPa.
    pub whole_blade_edge_mpa: f64,
    /// The whole blade's peak, MPa.
    pub whole_blade_mpa: f64,
    /// The peak of the case's other window, if it had two (an edge contact's and the
    /// largest edge stress outside it, [`edge_case`]) and this one governs, MPa.
    pub other_window_mpa: Option<f64>,
}

/// What an edge window is centred on ([`edge_case`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum WindowCentre {
    /// The edge contact under which the whole blade is most stressed.
    Contact,
    /// The whole blade's largest stress at an edge outside the contact window's core
    /// (anywhere at an edge in a case without contacts): the hydrodynamic suction at the
    /// leading edge, or another contact's stress.
    EdgeStress,
}

/// Chord fraction from either edge within which a peak counts as an edge peak.
pub const EDGE_BAND: f64 = 0.05;

/// Whether a peak lies within [`EDGE_BAND`] of the leading or trailing edge.
pub fn is_edge_peak(at: &PeakLocation) -> bool {
    at.chord_fraction < EDGE_BAND || at.chord_fraction > 1.0 - EDGE_BAND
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
/// submodel"), with a margin. A contact whose whole-blade stress is below the whole-blade
/// peak over this factor cannot set the blade's peak once resolved, so it is not re-solved.
pub const EDGE_UNDER_RESOLUTION: f64 = 4.0;

/// Chord fraction from either edge within which a contact counts as an edge contact for the
/// submodel: twice [`EDGE_BAND`], so that the unit-contact study's point at 5 % of the chord
/// (0.33 mm thick, the quick blade 3 times low) lies well inside it; at mid-chord every
/// blade mesh gives the same stress under a contact (docs/workflow.md, "Blade peak stress").
pub const CONTACT_EDGE_BAND: f64 = 0.1;

/// The contact within [`CONTACT_EDGE_BAND`] of an edge under which the whole blade is most
/// stressed, and that stress (MPa): the largest element stress within two footprint radii
/// of the contact (in grid coordinates), or of the nearest element if none is that close.
pub fn strongest_edge_contact<'s>(
    prop: &Propeller,
    blade: &BladeFem,
    solution: &StaticSolution,
    samples: &'s [ContactSample],
    footprint: f64,
) -> Option<(&'s ContactSample, f64)> {
    let radius = prop.radius();
    let params: Vec<[f64; 3]> = (0..blade.elements())
        .map(|e| blade.element_params(e))
        .collect();
    let stress_near = |s: &ContactSample| {
        let chord = prop.chord(s.r_over_r);
        let distance =
            |p: &[f64; 3]| ((p[0] - s.r_over_r) * radius).hypot((p[1] - s.chord_fraction) * chord);
        let (mut near, mut nearest) = (f64::NEG_INFINITY, (f64::INFINITY, 0.0));
        for (p, sigma) in params.iter().zip(&solution.element_stress) {
            let (d, vm) = (distance(p), fem_tet::material::von_mises(sigma));
            if d <= 2.0 * footprint {
                near = near.max(vm);
            }
            if d < nearest.0 {
                nearest = (d, vm);
            }
        }
        (if near.is_finite() { near } else { nearest.1 }) / 1e6
    };
    samples
        .iter()
        .filter(|s| {
            s.force > 0.0
                && !(CONTACT_EDGE_BAND..=1.0 - CONTACT_EDGE_BAND).contains(&s.chord_fraction)
        })
        .map(|s| (s, stress_near(s)))
        .max_by(|a, b| a.1.total_cmp(&b.1))
}

/// The case re-solved on edge windows, named `name`, centred on
///
/// 1. its contact on an edge under which the whole blade is most stressed
///    ([`strongest_edge_contact`]);
/// 2. the whole blade's largest stress within [`CONTACT_EDGE_BAND`] of an edge outside
///    the core of that contact's window (where its stress is read, [`core_peak`]; anywhere
///    at an edge in a case without contacts: open water,
///    or an ice instant that has none). That is the hydrodynamic suction at the leading
///    edge, which tier 1 resolves at fixed leading-edge stations with Lighthill's
///    correction ([`cfd_core::potential::leading_edge`]), and which in an ice case is the
///    open-water load times the strip scale; or another contact's stress. At bollard the
///    quick window gives 4.53 / 4.86 / 4.95 MPa on 12×10 / 20×16 / 30×24 panels
///    (docs/workflow.md, "Edge submodel");
///
/// each if its stress could set the blade's peak once resolved: at least the whole-blade
/// peak over [`EDGE_UNDER_RESOLUTION`]. The case is the window with the larger core peak
/// ([`core_peak`]), the other's in [`SubmodelInfo::other_window_mpa`]; its safety factor
/// against `sigma_ref_mpa`. `None` if no window passes the screen, or without a footprint
/// to size the windows by.
pub fn edge_case(
    c: &EdgeCase<'_>,
    name: String,
    sigma_ref_mpa: f64,
) -> Result<Option<StrengthCase>, BrashError> {
    let models = WindowModels::new();
    let cache = WindowCache::new(c.prop, &models, 0);
    let Some(edge) = edge_solution(c, name, sigma_ref_mpa, &cache)? else {
        return Ok(None);
    };
    if let Some(path) = &c.vtu {
        edge.write_vtu(path)?;
    }
    Ok(Some(edge.case))
}

/// An edge window's strength case with the window and its solution, kept to be written
/// for ParaView later ([`EdgeSolution::write_vtu`]).
pub struct EdgeSolution {
    /// The window's strength case.
    pub case: StrengthCase,
    /// The window's FEM model.
    pub window: BladeFem,
    /// Its solution under the case.
    pub solution: StaticSolution,
}

impl EdgeSolution {
    /// Writes the window's mesh and stress field to `path` (VTU).
    pub fn write_vtu(&self, path: &std::path::Path) -> Result<(), BrashError> {
        fem_tet::io::write_vtu(path, &self.window.mesh, Some(&self.solution))?;
        Ok(())
    }
}

/// [`edge_case`] with the window and its solution, writing nothing (`c.vtu` is not used);
/// the windows' factors taken from, and kept in, `cache`.
///
/// Errors: as [`edge_case`], and a cache of another propeller than `c.prop`.
pub fn edge_solution(
    c: &EdgeCase<'_>,
    name: String,
    sigma_ref_mpa: f64,
    cache: &WindowCache<'_>,
) -> Result<Option<EdgeSolution>, BrashError> {
    if !std::ptr::eq(c.prop, cache.prop) {
        return Err(BrashError::stage(
            "edge submodel",
            "the window cache belongs to another propeller",
        ));
    }
    if c.footprint.is_nan() || c.footprint <= 0.0 {
        return Ok(None);
    }
    let whole_mpa = BladeFem::peak_von_mises_mpa(c.global.1);
    let mut solved = Vec::new();
    for centre in window_centres(c, whole_mpa)? {
        if let Some(s) = solve_window(c, &name, sigma_ref_mpa, cache, centre, whole_mpa)? {
            solved.push(s);
        }
    }
    let governing = (0..solved.len()).max_by(|&a, &b| {
        let mpa = |k: usize| solved[k].case.max_von_mises_mpa;
        mpa(a).total_cmp(&mpa(b))
    });
    let Some(k) = governing else {
        return Ok(None);
    };
    let other = solved
        .iter()
        .enumerate()
        .find(|&(j, _)| j != k)
        .map(|(_, s)| s.case.max_von_mises_mpa);
    let mut edge = solved.swap_remove(k);
    if let Some(info) = edge.case.edge_submodel.as_mut() {
        info.other_window_mpa = other;
    }
    Ok(Some(edge))
}

/// Where a window goes, what is there and the whole blade's stress near it (MPa).
struct Centre {
    on: WindowCentre,
    whole_blade_edge_mpa: f64,
    window: BladeWindow,
}

/// The window about `centre`, solved under the case: its core peak as a strength case.
fn solve_window(
    c: &EdgeCase<'_>,
    name: &str,
    sigma_ref_mpa: f64,
    cache: &WindowCache<'_>,
    centre: Centre,
    whole_mpa: f64,
) -> Result<Option<EdgeSolution>, BrashError> {
    let window = &centre.window;
    cache.with_analysis(window, c.material, c.global, |local, analysis| {
        let (inside, crossing) = contacts_inside(c.prop, window, c.samples, c.footprint);
        let set = LoadSet {
            name: name.to_owned(),
            hydro: c.set.hydro,
            strip_scale: c.set.strip_scale,
            contact: local.contact_pressures(&inside, c.footprint),
        };
        let solution = solve_set(local, analysis, &set, None, c.rps)?;
        let Some((peak, element)) = core_peak(c.prop, local, window, c.footprint, &solution) else {
            return Ok(None);
        };
        let case = StrengthCase {
            peak_at: local.location_of(element),
            max_von_mises_mpa: peak,
            safety_factor: sigma_ref_mpa / peak,
            edge_submodel: Some(SubmodelInfo {
                r_over_r: ends(&window.r_over_r),
                chord_fraction: ends(&window.chord_fraction),
                elements: local.elements(),
                centre: centre.on,
                contacts: inside.len(),
                crossing_force_n: crossing,
                whole_blade_edge_mpa: centre.whole_blade_edge_mpa,
                whole_blade_mpa: whole_mpa,
                other_window_mpa: None,
            }),
            ..case_of(local, &solution, name.to_owned(), sigma_ref_mpa)
        };
        Ok(Some(EdgeSolution {
            case,
            window: local.clone(),
            solution,
        }))
    })
}

/// Where [`edge_case`] centres its windows, each only if it passes the screen (the whole
/// blade's stress there at least its peak over [`EDGE_UNDER_RESOLUTION`]):
///
/// - with contacts, the edge contact under which the whole blade is most stressed;
/// - the whole blade's largest stress within [`CONTACT_EDGE_BAND`] of an edge outside that
///   contact window's core (anywhere at an edge without contacts): the hydrodynamic suction at
///   the leading edge, whose load in an ice case is the open-water one times the strip
///   scale, or another contact's stress.
fn window_centres(c: &EdgeCase<'_>, whole_mpa: f64) -> Result<Vec<Centre>, BrashError> {
    let (global, solution) = c.global;
    let passes = |mpa: f64| mpa > 0.0 && mpa * EDGE_UNDER_RESOLUTION >= whole_mpa;
    let mut centres = Vec::new();
    if c.samples.iter().any(|s| s.force > 0.0)
        && let Some((s, mpa)) =
            strongest_edge_contact(c.prop, global, solution, c.samples, c.footprint)
        && passes(mpa)
    {
        let at = PeakLocation {
            r_over_r: s.r_over_r,
            chord_fraction: s.chord_fraction,
            surface: s.tag,
        };
        let window = edge_window(c.prop, &at, c.footprint, &c.settings)?;
        centres.push(Centre {
            on: WindowCentre::Contact,
            whole_blade_edge_mpa: mpa,
            window,
        });
    }
    // Outside the contact window's core, where its stress is read ([`core_peak`]): a peak
    // next to its cuts is not resolved there.
    let outside_contact_core = |e: usize| {
        let [r, u, _] = global.element_params(e);
        let at_edge = !(CONTACT_EDGE_BAND..=1.0 - CONTACT_EDGE_BAND).contains(&u);
        let in_core = |w: &BladeWindow| {
            let ([r0, r1], [u0, u1]) = (ends(&w.r_over_r), ends(&w.chord_fraction));
            (r0..=r1).contains(&r)
                && (u0..=u1).contains(&u)
                && clear_of_cuts(c.prop, w, r, u, c.footprint)
        };
        at_edge && !centres.iter().any(|k| in_core(&k.window))
    };
    if let Some((e, sigma)) = crate::blade::peak_element_where(solution, outside_contact_core)
        && passes(sigma / 1e6)
        && let Some(at) = global.location_of(e)
    {
        let window = edge_window(c.prop, &at, c.footprint, &c.settings)?;
        centres.push(Centre {
            on: WindowCentre::EdgeStress,
            whole_blade_edge_mpa: sigma / 1e6,
            window,
        });
    }
    Ok(centres)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Window settings out of range, and a non-positive footprint, are errors that name the
    /// field; the levels' own settings are valid.
    #[test]
    fn bad_window_settings_are_named() {
        let prop = crate::scenario::Scenario::seed_default()
            .propeller()
            .unwrap();
        let at = PeakLocation {
            r_over_r: 0.9,
            chord_fraction: 0.02,
            surface: propeller_geom::BoundaryTag::Back,
        };
        let good = WindowSettings::default();
        for (field, bad) in [
            (
                "finest_cell",
                WindowSettings {
                    finest_cell: f64::NAN,
                    ..good
                },
            ),
            (
                "finest_cell",
                WindowSettings {
                    finest_cell: 0.0,
                    ..good
                },
            ),
            (
                "coarsest_cell",
                WindowSettings {
                    coarsest_cell: 0.1,
                    ..good
                },
            ),
            (
                "growth",
                WindowSettings {
                    growth: 0.9,
                    ..good
                },
            ),
            (
                "half_span",
                WindowSettings {
                    half_span: -1.0,
                    ..good
                },
            ),
            (
                "thickness_cells",
                WindowSettings {
                    thickness_cells: 0,
                    ..good
                },
            ),
        ] {
            let e = edge_window(&prop, &at, 0.0025, &bad)
                .unwrap_err()
                .to_string();
            assert!(e.contains(field), "{field}: {e}");
        }
        let e = edge_window(&prop, &at, f64::NAN, &good)
            .unwrap_err()
            .to_string();
        assert!(e.contains("footprint"), "{e}");
        for level in [
            crate::scenario::Fidelity::Quick,
            crate::scenario::Fidelity::Standard,
            crate::scenario::Fidelity::Fine,
        ] {
            crate::plan::Resolution::of(level)
                .edge_window
                .validate()
                .unwrap();
        }
    }

    /// The planner's window size is the quick window's measured size (13,824 to 16,416
    /// elements on the default case), and grows with the level.
    #[test]
    fn nominal_window_sizes_follow_the_levels() {
        use crate::plan::Resolution;
        use crate::scenario::Fidelity;
        let n = |l| Resolution::of(l).edge_window.nominal_elements();
        let (quick, standard, fine) =
            (n(Fidelity::Quick), n(Fidelity::Standard), n(Fidelity::Fine));
        assert!((12_000..=18_000).contains(&quick), "{quick}");
        assert!(
            quick < standard && standard < fine,
            "{quick} {standard} {fine}"
        );
    }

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

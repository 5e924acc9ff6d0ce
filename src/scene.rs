//! The coupled propeller–ice scene behind [`simulate`]: it assembles the crates'
//! models and records what the superposition needs. No physics is written here; each piece
//! is a crate's:
//!
//! - fluid: `cfd_core::FlowSolver` (volume-averaged eqs. 1–2) in a box around the
//!   propeller, uniform inflow V_A at x-, pressure outlet at x+, free-slip sides;
//! - rotor: `cfd_core::rotor::ActuatorLine`, calibrated on the tier-1 solution at the same
//!   J, added to the fluid's momentum sources every step ([`RotorFlow`]);
//! - ice: `dem_hertz` spheres (seed Tables 4–5) released by a lattice injector, the whole
//!   propeller surface as one rigid wall turning at omega = −2 pi n e_x (+2 pi n e_x for a
//!   left-handed propeller, whose whole scene is the mirror image in y);
//! - coupling: `fsi_coupling::coupled::Simulation` (drag, pressure gradient, virtual mass,
//!   void fraction on the coarse coupling grid, sub-cycling). One-way coupling (the plan's
//!   choice for dilute scenes) keeps eps_f = 1 and drops the reaction in [`RotorFlow`].

use crate::error::BrashError;
use crate::ice::{
    ContactSample, CriticalInstant, HistorySample, IceFlowOutcome, ImpactSample, Realisation,
    coefficients, window_mean, window_means,
};
use crate::paraview::FrameSeries;
use crate::plan::Plan;
use crate::report::RunFolder;
use crate::results::{IceFlowPoint, ShaftLoads};
use crate::scenario::{ContactPair, Ice, Scenario};
use cfd_core::potential::Conditions;
use cfd_core::potential::vlm::VlmResult;
use cfd_core::rotor::{ActuatorLine, RotorForces};
use cfd_core::{
    Boundaries, BoundaryCondition, ConvectionScheme, FlowConfig, FlowSolver, Grid, Limiter,
    OutletKind, TimeScheme,
};
use dem_hertz::{
    ContactParams, Domain, Injector, Material, MaterialTable, SimConfig, Wall, WallMotion,
};
use fsi_coupling::backend::{FlowBackend, FlowFields, ParticleBackend};
use fsi_coupling::cfd::CfdFlow;
use fsi_coupling::coupled::{CouplingConfig, Simulation, SubCycling};
use fsi_coupling::dem::DemParticles;
use fsi_coupling::grid::CartesianGrid;
use propeller_geom::{BoundaryTag, Propeller, SurfaceMeshOptions};
use std::f64::consts::PI;
use std::time::Instant;

/// Radial strips of the actuator line.
const ROTOR_STRIPS: usize = 12;
/// The coupling (and fluid) step: the blade tip sweeps one fluid cell per step, so the
/// actuator line's force points never skip a cell (pi times the cells per diameter steps
/// per revolution: 57 on the quick grid). The Courant number `dt sum |u_a| / h` then
/// reaches about 1.02 next to the lines (measured at J = 0.4 and 0), inside RK3's limit
/// of sqrt 3 but not RK2's 1: three pressure solves at 57 steps beat two at the 95 steps
/// RK2 would need.
pub fn coupling_step(rps: f64, cells_per_diameter: usize) -> f64 {
    1.0 / (PI * rps * cells_per_diameter as f64)
}
/// Under-relaxation of the actuator line's trim to tier 1 during the run-in. The flow's
/// induced velocity answers a change of circulation and about halves the trim's effective
/// gain; 0.3 then settles in about 15 coupling steps with a small overshoot (0.1 left 17 %
/// of the circulation error after 47 steps on 10 cells per diameter; 0.3 leaves 3.7 %).
const TRIM_RELAXATION: f64 = 0.3;

/// The flow solver with the rotor's body forces added before every step.
pub struct RotorFlow {
    inner: CfdFlow,
    rotor: ActuatorLine,
    rps: f64,
    time: f64,
    two_way: bool,
    reaction: Vec<[f64; 3]>,
    last: Option<RotorForces>,
    /// The line is trimmed to tier 1 until this time (the run-in), then frozen.
    trim_until: f64,
    /// Remaining relative circulation error of the last trim step.
    trim_error: f64,
}

impl RotorFlow {
    /// The flow solver.
    pub fn solver(&self) -> &FlowSolver {
        self.inner.solver()
    }

    /// Relative circulation error of the rotor's last trim step against tier 1.
    pub fn trim_error(&self) -> f64 {
        self.trim_error
    }

    /// The rotor's forces of the last step.
    pub fn rotor_forces(&self) -> Option<&RotorForces> {
        self.last.as_ref()
    }
}

fn coupling_err(e: impl std::fmt::Display) -> fsi_coupling::CouplingError {
    fsi_coupling::CouplingError::Flow(e.to_string())
}

impl FlowBackend for RotorFlow {
    fn grid(&self) -> CartesianGrid {
        self.inner.grid()
    }
    fn density(&self) -> f64 {
        self.inner.density()
    }
    fn viscosity(&self) -> f64 {
        self.inner.viscosity()
    }
    fn export_fields(&self, out: &mut FlowFields) {
        self.inner.export_fields(out)
    }
    fn set_fluid_fraction(&mut self, eps: &[f64]) -> fsi_coupling::Result<()> {
        if self.two_way {
            self.inner.set_fluid_fraction(eps)
        } else {
            Ok(())
        }
    }
    fn set_momentum_source(&mut self, source: &[[f64; 3]]) -> fsi_coupling::Result<()> {
        self.reaction.clear();
        if self.two_way {
            self.reaction.extend_from_slice(source);
        } else {
            self.reaction.resize(source.len(), [0.0; 3]);
        }
        Ok(())
    }
    fn step(&mut self, dt: f64) -> fsi_coupling::Result<()> {
        if self.reaction.is_empty() {
            self.reaction
                .resize(self.inner.grid().cell_count(), [0.0; 3]);
        }
        self.inner.set_momentum_source(&self.reaction)?;
        // Blade 0 on +z at t = 0, turning towards +y (right-handed, omega = -2 pi n e_x) or
        // -y (left-handed); forces at mid-step.
        let psi = 2.0 * PI * self.rps * (self.time + 0.5 * dt);
        let forces = self
            .rotor
            .apply(self.inner.solver_mut(), psi, self.rps)
            .map_err(coupling_err)?;
        if self.time < self.trim_until {
            self.trim_error = self
                .rotor
                .trim(&forces, TRIM_RELAXATION)
                .map_err(coupling_err)?;
        }
        self.last = Some(forces);
        self.inner.step(dt)?;
        self.time += dt;
        Ok(())
    }
    fn stable_dt(&mut self) -> f64 {
        self.inner.stable_dt()
    }
    fn momentum(&self) -> [f64; 3] {
        self.inner.momentum()
    }
}

/// Cell counts are rounded to multiples of this, so the pressure multigrid can halve every
/// axis three times (an odd count leaves it one level: a plain iterative solve, 18 times
/// slower on the quick grid).
const CELL_MULTIPLE: usize = 8;

/// The box around the propeller: `distance + 0.5` D upstream (`distance`: the farthest
/// ice), 2 D downstream, 0.8 D to the
/// sides, with `cells_per_diameter` cubic cells per D, each count a multiple of
/// [`CELL_MULTIPLE`].
fn flow_box(d: f64, distance: f64, cells_per_diameter: usize) -> Result<Grid, BrashError> {
    let h = d / cells_per_diameter as f64;
    let x0 = -(distance + 0.5) * d;
    let lengths = [(distance + 2.5) * d, 1.6 * d, 1.6 * d];
    let m = CELL_MULTIPLE as f64;
    let n = lengths.map(|l| ((l / h / m).round().max(1.0) * m) as usize);
    let lengths = [n[0] as f64 * h, n[1] as f64 * h, n[2] as f64 * h];
    let side = 0.5 * lengths[1];
    Grid::new(n, [x0, -side, -side], lengths)
        .map_err(|e| BrashError::stage("ice flow", e.to_string()))
}

fn flow_solver(
    scenario: &Scenario,
    grid: Grid,
    v_a: f64,
    dt_max: f64,
) -> Result<FlowSolver, BrashError> {
    let inflow = [v_a, 0.0, 0.0];
    // At bollard a velocity inlet at rest would be a wall: the rotor would pump a closed
    // tube. The upstream face is then an opening (total pressure 0 where water enters).
    let upstream = if v_a > 0.0 {
        BoundaryCondition::Inlet { velocity: inflow }
    } else {
        BoundaryCondition::Outlet(OutletKind::Opening)
    };
    // Downstream, an outlet without backflow. With a zero-gradient outlet, 28 cells per D
    // at J = 0.4 grew a backflow jet along the side wall from the outlet (-24 m/s against
    // V_A = 0.88 m/s), and the thrust turned negative at 0.59 s with no ice in the box.
    let downstream = BoundaryCondition::Outlet(OutletKind::NoBackflow);
    // At bollard the sides are open too: the jet entrains water from all round, where
    // free-slip sides 0.8 D from the axis make a duct with no pressure rise to hold the
    // thrust, whose flow keeps accelerating.
    let sides = if v_a > 0.0 {
        BoundaryCondition::FreeSlip
    } else {
        BoundaryCondition::Outlet(OutletKind::Opening)
    };
    let bcs = Boundaries::all(sides).with_axis(0, upstream, downstream);
    let mut cfg = FlowConfig {
        density: scenario.water.density,
        viscosity: scenario.water.viscosity / scenario.water.density,
        gravity: [0.0, 0.0, -scenario.water.gravity],
        convection: ConvectionScheme::Tvd(Limiter::VanLeer),
        time_scheme: TimeScheme::Rk3,
        ..FlowConfig::default()
    };
    cfg.time_step.dt_max = dt_max;
    // A Courant target of 1.2 against RK3's limit of sqrt 3: the tip rule governs except
    // in the bollard jet.
    cfg.time_step.cfl = 1.2;
    let stage = |e: cfd_core::FlowError| BrashError::stage("ice flow", e.to_string());
    let mut solver = FlowSolver::new(grid, bcs, cfg).map_err(stage)?;
    solver.set_velocity_with(|_| inflow).map_err(stage)?;
    Ok(solver)
}

fn contact(pair: &ContactPair) -> Result<ContactParams, BrashError> {
    ContactParams::new(
        pair.friction,
        pair.restitution_normal,
        pair.restitution_tangential,
        0.0,
    )
    .map_err(dem)
}

fn dem(e: dem_hertz::DemError) -> BrashError {
    BrashError::stage("ice flow (DEM)", e.to_string())
}

fn coupling(e: fsi_coupling::CouplingError) -> BrashError {
    BrashError::stage("ice flow (coupling)", e.to_string())
}

/// The injectors over the load-case-2 patch, one plane `distance` D upstream (seed section
/// 3.1): the scenario's lattice over the patch, or the stream layout if a concentration is
/// given (see [`stream_injectors`]).
///
/// Ice released at rest (bollard without `ice.injector.initial_speed`) leaves at once, as
/// the seed does at J = 0 (section 4.3): the stream layout's waves stand as a block
/// ([`block_injectors`]). The patch lattice cannot: its waves would all fall on the same
/// points.
fn injectors(
    ice: &Ice,
    prop: &Propeller,
    material: usize,
    speed: f64,
    start: f64,
    disk_speed: f64,
) -> Result<Vec<Injector>, BrashError> {
    match ice.injector.concentration {
        Some(c) if speed <= 0.0 => block_injectors(ice, prop, material, disk_speed, start, c),
        None if speed <= 0.0 => Err(BrashError::stage(
            "ice flow",
            format!(
                "ice released at rest (speed {speed} m/s) by the patch lattice would put \
                 every wave on the same points: give ice.injector.concentration (the block \
                 released at once) or ice.injector.initial_speed > 0"
            ),
        )),
        None => Ok(vec![patch_injector(ice, prop, material, speed, start)]),
        Some(c) => stream_injectors(ice, prop, material, speed, start, c),
    }
}

/// Depth of the block of [`block_injectors`] behind the release plane, m (0 for a stream).
fn block_depth(
    ice: &Ice,
    prop: &Propeller,
    speed: f64,
    disk_speed: f64,
) -> Result<f64, BrashError> {
    match ice.injector.concentration {
        Some(c) if speed <= 0.0 => {
            let (waves, spacing) = block_layers(ice, prop, disk_speed, c)?;
            Ok((waves - 1) as f64 * spacing)
        }
        _ => Ok(0.0),
    }
}

/// The block's layers: how many whole waves, and their axial spacing U N / rate (m) at the
/// stream layout of speed `layout_speed`.
fn block_layers(
    ice: &Ice,
    prop: &Propeller,
    layout_speed: f64,
    concentration: f64,
) -> Result<(usize, f64), BrashError> {
    let layout = StreamLayout::new(ice, prop, layout_speed, concentration)?;
    let per_wave = layout.rows * layout.columns;
    let spacing = layout_speed * per_wave as f64 / ice.injector.rate_per_s;
    Ok((wave_count(ice, per_wave), spacing))
}

/// The speed the ice leaves at: `ice.injector.initial_speed`, or the advance speed.
fn release_speed(ice: &Ice, v_a: f64) -> f64 {
    ice.injector.initial_speed.unwrap_or(v_a)
}

/// Waves of whole lattices nearest the requested `rate x window` spheres (at least one).
fn wave_count(ice: &Ice, per_wave: usize) -> usize {
    let inj = &ice.injector;
    let requested = inj.rate_per_s * (inj.window_s[1] - inj.window_s[0]);
    ((requested / per_wave as f64).round() as usize).max(1)
}

/// The ice released at rest, all at `start`: the stream layout at the disk speed
/// `layout_speed` (V_A + u_d, what carries the ice through the blades), its whole waves
/// standing one behind the other a stream spacing U N / rate apart from the release plane
/// upstream. The count and the volume fraction are the stream's, as the seed keeps them at
/// bollard.
fn block_injectors(
    ice: &Ice,
    prop: &Propeller,
    material: usize,
    layout_speed: f64,
    start: f64,
    concentration: f64,
) -> Result<Vec<Injector>, BrashError> {
    let columns = stream_injectors(ice, prop, material, layout_speed, start, concentration)?;
    let (waves, spacing) = block_layers(ice, prop, layout_speed, concentration)?;
    Ok((0..waves)
        .flat_map(|k| {
            columns.iter().map(move |c| Injector {
                origin: [c.origin[0] - k as f64 * spacing, c.origin[1], c.origin[2]],
                velocity: [0.0; 3],
                // One wave: the next would come a whole interval later.
                end: start + 0.5 * c.interval(),
                ..*c
            })
        })
        .collect())
}

/// The seed's lattice: rows along the radius over the patch's r/R range, columns across the
/// blade's projected chord at the patch's mid-radius.
fn patch_injector(
    ice: &Ice,
    prop: &Propeller,
    material: usize,
    speed: f64,
    start: f64,
) -> Injector {
    let r = prop.radius();
    let [r0, r1] = ice.injector.r_over_r;
    let section = prop.section(0.5 * (r0 + r1));
    let width = section.chord_m * section.pitch_angle_rad.cos();
    Injector {
        origin: [
            -ice.injector.distance_diameters * prop.diameter(),
            -0.5 * width,
            r0 * r,
        ],
        edge_u: [0.0, 0.0, (r1 - r0) * r],
        edge_v: [0.0, width, 0.0],
        count_u: ice.injector.rows,
        count_v: ice.injector.columns,
        radius: 0.5 * ice.particle_diameter,
        material,
        velocity: [speed, 0.0, 0.0],
        rate: ice.injector.rate_per_s,
        start,
        end: whole_wave_end(ice, start, ice.injector.rows * ice.injector.columns),
    }
}

/// The end of a release window of whole waves of `per_wave` spheres: [`wave_count`] waves,
/// so the spheres released differ from rate x window by at most half a wave (a window that
/// simply ended at `start + window` would release the last wave whole, up to a wave too
/// many).
fn whole_wave_end(ice: &Ice, start: f64, per_wave: usize) -> f64 {
    let interval = per_wave as f64 / ice.injector.rate_per_s;
    start + (wave_count(ice, per_wave) as f64 - 0.5) * interval
}

/// The stream layout's lattice: the seed's rate at a volume fraction c with no two spheres
/// overlapping. A stream of speed U through area A at volume fraction c carries c U A / V_p
/// spheres per second (V_p = pi d^3 / 6), so A = rate V_p / (c U); rows and columns sit a
/// pitch of 1.05 diameters apart across the radial band and along the arc at its middle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StreamLayout {
    /// Rows across the radial band.
    pub rows: usize,
    /// Columns along the arc.
    pub columns: usize,
    /// Arc the columns span, rad.
    pub arc: f64,
    /// Radius of the band's middle, m.
    pub r_mid: f64,
    /// Distance between neighbouring release points, m.
    pub pitch: f64,
}

impl StreamLayout {
    /// The layout that passes the scenario's rate at volume fraction `concentration` and
    /// release speed `speed`; an error names the field to change if none exists.
    pub fn new(
        ice: &Ice,
        prop: &Propeller,
        speed: f64,
        concentration: f64,
    ) -> Result<Self, BrashError> {
        let inj = &ice.injector;
        let d = ice.particle_diameter;
        let pitch = STREAM_PITCH * d;
        if speed.is_nan() || speed <= 0.0 {
            return Err(BrashError::stage(
                "ice flow",
                format!(
                    "the stream layout (ice.injector.concentration) needs a release speed \
                     > 0, got {speed} m/s: give ice.injector.initial_speed or leave \
                     concentration out"
                ),
            ));
        }
        let [r0, r1] = inj.r_over_r;
        let band = (r1 - r0) * prop.radius();
        let rows = ((band / pitch).floor() as usize).max(1);
        let sphere = PI * d.powi(3) / 6.0;
        let area = inj.rate_per_s * sphere / (concentration * speed);
        let r_mid = 0.5 * (r0 + r1) * prop.radius();
        let columns = ((area / (rows as f64 * pitch * pitch)).ceil() as usize).max(1);
        let arc = columns as f64 * pitch / r_mid;
        if arc > 2.0 * PI {
            return Err(BrashError::stage(
                "ice flow",
                format!(
                    "the stream layout needs an arc of {:.0} deg at r/R {:.3} to pass \
                     ice.injector.rate_per_s = {} at concentration {concentration} and \
                     {speed:.3} m/s, more than a full turn: lower the rate or widen \
                     ice.injector.r_over_r",
                    arc.to_degrees(),
                    0.5 * (r0 + r1),
                    inj.rate_per_s
                ),
            ));
        }
        Ok(Self {
            rows,
            columns,
            arc,
            r_mid,
            pitch,
        })
    }
}

/// Lattice pitch of the stream layout, in diameters: a 5 % gap, so neighbours released
/// together never start in contact (the injector skips a point an earlier sphere covers).
const STREAM_PITCH: f64 = 1.05;

/// The stream layout: the seed's rate at volume fraction `concentration` with no two
/// spheres overlapping. A stream of speed U through area A at volume fraction c carries
/// c U A / V_p spheres per second (V_p = pi d^3 / 6), so A = rate V_p / (c U). Rows sit a
/// pitch of [`STREAM_PITCH`] diameters apart across the patch's radial band, columns as far
/// apart along the arc at the band's middle radius, and the arc, centred on the patch, is
/// as long as A needs. Every column is its own injector at the same wave interval, so a wave of the
/// whole lattice leaves together; successive waves are U N / rate apart along the axis,
/// which is at least a diameter whenever c <= 0.5.
fn stream_injectors(
    ice: &Ice,
    prop: &Propeller,
    material: usize,
    speed: f64,
    start: f64,
    concentration: f64,
) -> Result<Vec<Injector>, BrashError> {
    let inj = &ice.injector;
    let d = ice.particle_diameter;
    let StreamLayout {
        rows,
        columns,
        arc,
        r_mid,
        pitch,
    } = StreamLayout::new(ice, prop, speed, concentration)?;
    let x = -inj.distance_diameters * prop.diameter();
    let dtheta = arc / columns as f64;
    // The patch's azimuth is +z (blade 0's reference line at the release instant).
    let (inner, outer) = (
        r_mid - 0.5 * rows as f64 * pitch,
        r_mid + 0.5 * rows as f64 * pitch,
    );
    Ok((0..columns)
        .map(|k| {
            let theta = (k as f64 + 0.5) * dtheta - 0.5 * arc;
            let radial = [0.0, theta.sin(), theta.cos()];
            let tangential = [0.0, theta.cos(), -theta.sin()];
            let half = 0.5 * r_mid * dtheta;
            Injector {
                origin: [
                    x,
                    inner * radial[1] - half * tangential[1],
                    inner * radial[2] - half * tangential[2],
                ],
                edge_u: radial.map(|c| c * (outer - inner)),
                edge_v: tangential.map(|c| c * 2.0 * half),
                count_u: rows,
                count_v: 1,
                radius: 0.5 * d,
                material,
                velocity: [speed, 0.0, 0.0],
                rate: inj.rate_per_s / columns as f64,
                start,
                end: whole_wave_end(ice, start, rows * columns),
            }
        })
        .collect())
}

/// The ice's materials, the rotating propeller wall and the injector: the DEM half of the
/// scene, before a time step is chosen.
struct DemScene {
    materials: MaterialTable,
    config: SimConfig,
    surface: propeller_geom::SurfaceMesh,
    wall: Wall,
    release: Vec<Injector>,
}

impl DemScene {
    fn new(
        scenario: &Scenario,
        ice: &Ice,
        prop: &Propeller,
        grid: &Grid,
        j: f64,
        run_in: f64,
        disk_speed: f64,
    ) -> Result<Self, BrashError> {
        let (n, d) = (scenario.operation.rps, prop.diameter());
        let v_a = j * n * d;
        let mut materials = MaterialTable::new();
        let ice_mat = materials
            .add_particle_material(
                Material::new(ice.density, ice.youngs_modulus, ice.poisson).map_err(dem)?,
            )
            .map_err(dem)?;
        let m = &scenario.material;
        let blade_mat = materials
            .add_wall_material(Material::new(m.density, m.youngs_modulus, m.poisson).map_err(dem)?)
            .map_err(dem)?;
        materials
            .set_contact(ice_mat, ice_mat, contact(&ice.particle_particle)?)
            .map_err(dem)?;
        materials
            .set_contact(ice_mat, blade_mat, contact(&ice.particle_wall)?)
            .map_err(dem)?;
        let lo = grid.origin();
        let hi = [0, 1, 2].map(|a| lo[a] + grid.cells()[a] as f64 * grid.spacing()[a]);
        let domain = Domain::new(lo, hi, [false; 3]).map_err(dem)?;
        let mut config = SimConfig::new(1.0, domain);
        config.gravity = [0.0, 0.0, -scenario.water.gravity];
        config.expected_speed = PI * n * d + v_a;
        let surface = prop.propeller_surface_mesh(&SurfaceMeshOptions {
            span: 16,
            chord: 16,
            edge: 1,
        })?;
        let wall = Wall::from_mesh(
            surface.vertices.clone(),
            surface.triangles.clone(),
            blade_mat,
        )
        .map_err(dem)?
        .with_motion(WallMotion {
            angular_velocity: prop.omega_direction().map(|w| 2.0 * PI * n * w),
            ..Default::default()
        })
        .map_err(dem)?;
        let speed = release_speed(ice, v_a);
        let release = injectors(ice, prop, ice_mat, speed, run_in, disk_speed)?;
        Ok(Self {
            materials,
            config,
            surface,
            wall,
            release,
        })
    }

    /// The assembled DEM simulation at step `dt` and the propeller wall's index.
    fn build(&self, dt: f64) -> Result<(dem_hertz::Simulation, usize), BrashError> {
        let config = SimConfig { dt, ..self.config };
        let mut sim = dem_hertz::Simulation::new(config, self.materials.clone()).map_err(dem)?;
        let wall_id = sim.add_wall(self.wall.clone()).map_err(dem)?;
        for &release in &self.release {
            sim.add_injector(release).map_err(dem)?;
        }
        Ok((sim, wall_id))
    }

    /// dem-hertz's own time-step report (Rayleigh and Hertz times of the spheres,
    /// injectors and walls present, at its impact speed), read off the assembled scene.
    fn time_step_report(&self) -> Result<dem_hertz::TimeStepReport, BrashError> {
        Ok(self.build(1.0)?.0.time_step_report())
    }

    /// The ice's Hertz impact at dem-hertz's impact speed `speed` must stay within the
    /// DEM's overlap limit (`SimConfig::max_overlap_ratio`, overlap over the sphere's
    /// radius), on another sphere and on the blade. Softer ice would stop the DEM at its
    /// first fast contact, minutes into the run; here the error names `ice.youngs_modulus`
    /// and the modulus the limit needs (the overlap goes as E*^(-2/5)).
    fn check_ice_stiffness(
        &self,
        ice: &Ice,
        blade: &Material,
        speed: f64,
    ) -> Result<(), BrashError> {
        let r = 0.5 * ice.particle_diameter;
        let mass = ice.density * PI / 6.0 * ice.particle_diameter.powi(3);
        let limit = self.config.max_overlap_ratio;
        let ice_material =
            Material::new(ice.density, ice.youngs_modulus, ice.poisson).map_err(dem)?;
        let ice_compliance = ice_material.normal_compliance();
        let blade_compliance = blade.normal_compliance();
        // Hertz: 1/E* is the sum of the two compliances. Against another sphere the partner
        // is ice too (`None`), against the blade its compliance is fixed.
        let pairs = [
            ("another sphere", 0.5 * mass, 0.5 * r, None),
            ("the blade", mass, r, Some(blade_compliance)),
        ];
        for (partner, m_eff, r_eff, other) in pairs {
            let e_star = 1.0 / (ice_compliance + other.unwrap_or(ice_compliance));
            let overlap = dem_hertz::HertzImpact::new(m_eff, r_eff, e_star, speed).max_overlap;
            let ratio = overlap / r;
            if ratio.is_finite() && ratio <= limit {
                continue;
            }
            // The E* that brings the overlap to the limit, then the ice compliance giving it.
            let e_star_needed = e_star * (ratio / limit).powf(2.5);
            let compliance_needed = match other {
                None => 0.5 / e_star_needed,
                Some(c) => 1.0 / e_star_needed - c,
            };
            let needed = if compliance_needed > 0.0 {
                format!(
                    "at this speed ice.youngs_modulus must be at least {:.3e} Pa",
                    (1.0 - ice.poisson * ice.poisson) / compliance_needed
                )
            } else {
                "no ice modulus is enough with this material.youngs_modulus: lower \
                 operation.rps"
                    .to_string()
            };
            return Err(BrashError::stage(
                "ice flow",
                format!(
                    "ice.youngs_modulus = {} Pa is too soft: a Hertz impact on {partner} at \
                     {speed:.2} m/s (dem-hertz's impact speed for this rotor) would overlap \
                     by {ratio:.3} of the sphere's radius, beyond the DEM's limit {limit}; \
                     {needed}",
                    ice.youngs_modulus
                ),
            ));
        }
        Ok(())
    }
}

/// Fewest DEM steps per coupling step. The coupling step follows the flow's own stable
/// step where it is shorter than the tip rule (the bollard jet) in whole DEM steps, so a
/// DEM step as long as the coupling step would leave it no room to shorten; a quarter lets
/// it follow in quarters.
const MIN_SUBSTEPS: usize = 4;

/// How far the frozen actuator line's thrust may leave tier 1's before the flow counts as
/// unstable: ice changes the seed's thrust by a few per cent, so a factor of 3 is far
/// beyond any physical ice effect (the standard grid at J = 0.4 once swung to 25 times).
const THRUST_EXCURSION: f64 = 3.0;

/// After the run-in, a rotor thrust beyond [`THRUST_EXCURSION`] times tier 1's (or of the
/// wrong sign by as much) is a flow instability: the run stops and says so, and what it
/// wrote stays valid.
fn check_rotor_thrust(thrust: f64, tier1: f64, time: f64, run_in: f64) -> Result<(), BrashError> {
    let limit = THRUST_EXCURSION * tier1.abs().max(1e-3);
    if time > run_in && (thrust - tier1).abs() > limit {
        return Err(BrashError::stage(
            "ice flow",
            format!(
                "the flow became unstable at t = {time:.4} s: the actuator line's thrust \
                 {thrust:.1} N left tier 1's {tier1:.1} N by more than {THRUST_EXCURSION} \
                 times it"
            ),
        ));
    }
    Ok(())
}

fn check_advance(j: f64) -> Result<(), BrashError> {
    if !(j.is_finite() && j >= 0.0) {
        return Err(BrashError::stage(
            "ice flow",
            format!("J = {j} must be finite and >= 0 (0: bollard)"),
        ));
    }
    Ok(())
}

/// The sizes of the ice-flow scene at one J: what [`simulate`] runs and what the planner
/// estimates the cost from.
#[derive(Debug, Clone, Copy, serde::Serialize)]
pub struct SceneSizes {
    /// Fluid cells per axis.
    pub cells: [usize; 3],
    /// Coupling (fluid) step, s.
    pub coupling_dt: f64,
    /// DEM step, s: dem-hertz's critical step, at most a quarter of the tip rule's step
    /// ([`coupling_step`]).
    pub dem_dt: f64,
    /// DEM steps per coupling step.
    pub substeps: usize,
    /// Time the first released ice needs to reach the propeller, s.
    pub travel_s: f64,
    /// Simulated time: run-in, release window, travel and one more revolution, s.
    pub end_s: f64,
    /// Coupling steps.
    pub coupling_steps: usize,
    /// Particles the injector is asked to release.
    pub particles_requested: usize,
    /// Disk speed V_A + u_d of momentum theory, m/s: the ice's approach speed through the
    /// blades, and the speed of the stream layout at rest (bollard).
    pub disk_speed: f64,
    /// Distance of the farthest released ice upstream of the rotor plane, D: the release
    /// plane, or the back of the block released at rest.
    pub ice_upstream_d: f64,
}

impl SceneSizes {
    /// The sizes at `j` for a propeller whose thrust coefficient there is about `kt` (it
    /// sets the induced speed that carries the ice to the blades).
    pub fn new(
        scenario: &Scenario,
        resolution: &crate::plan::Resolution,
        prop: &Propeller,
        j: f64,
        kt: f64,
        release_delay: f64,
    ) -> Result<Self, BrashError> {
        let ice = scenario
            .active_ice()
            .ok_or_else(|| BrashError::stage("ice flow", "the scenario has no ice"))?;
        let (n, d) = (scenario.operation.rps, prop.diameter());
        let cpd = resolution.cells_per_diameter;
        let run_in = resolution.run_in_s;
        let v_a = j * n * d;
        let u_d = induced_speed(kt, scenario, d, v_a);
        let disk_speed = (v_a + u_d).max(MIN_APPROACH_SPEED);
        let speed = release_speed(ice, v_a);
        let ice_upstream_d =
            ice.injector.distance_diameters + block_depth(ice, prop, speed, disk_speed)? / d;
        let grid = flow_box(d, ice_upstream_d, cpd)?;
        let scene = DemScene::new(scenario, ice, prop, &grid, j, run_in, disk_speed)?;
        let report = scene.time_step_report()?;
        let m = &scenario.material;
        let blade = Material::new(m.density, m.youngs_modulus, m.poisson).map_err(dem)?;
        scene.check_ice_stiffness(ice, &blade, report.speed)?;
        // The coupling step is the tip rule's, which the flow solver is stable at. A DEM
        // step shorter than dem-hertz's critical step is stable too (only dearer), so soft
        // ice, whose critical step exceeds the coupling step, runs at a fraction of the
        // coupling step instead of stretching the fluid's step to its own.
        let tip_dt = coupling_step(n, cpd);
        let dem_dt = report.critical.min(tip_dt / MIN_SUBSTEPS as f64);
        let substeps = ((tip_dt / dem_dt) * (1.0 + 1e-12)).floor() as usize;
        let distance = ice.injector.distance_diameters * d;
        let travel_s = suction_travel_time(distance, v_a, u_d, 0.5 * d);
        let [t0, t1] = ice.injector.window_s;
        // A stream interacts while it is released; a block released at rest (bollard) is
        // given the same interaction time after its front arrives.
        let end_s = run_in + release_delay + travel_s + (t1 - t0) + 1.0 / n;
        let coupling_steps = (end_s / (substeps as f64 * dem_dt)).ceil() as usize;
        Ok(Self {
            cells: grid.cells(),
            coupling_dt: substeps as f64 * dem_dt,
            dem_dt,
            substeps,
            travel_s,
            end_s,
            coupling_steps,
            particles_requested: (ice.injector.rate_per_s * (t1 - t0)).round() as usize,
            disk_speed,
            ice_upstream_d,
        })
    }
}

/// Stage 3: builds and runs the coupled scene at `j` and writes its files into `folder`.
pub fn simulate(
    scenario: &Scenario,
    plan: &Plan,
    prop: &Propeller,
    tier1: &VlmResult,
    realisation: Realisation,
    folder: &RunFolder,
    progress: Option<&indicatif::MultiProgress>,
) -> Result<IceFlowOutcome, BrashError> {
    let wall_start = Instant::now();
    let j = realisation.j;
    let ice = scenario
        .active_ice()
        .ok_or_else(|| BrashError::stage("ice flow", "the scenario has no ice"))?;
    check_advance(j)?;
    let (n, d) = (scenario.operation.rps, prop.diameter());
    let v_a = j * n * d;
    let delay = realisation.release_delay(prop.blades(), n);
    let sizes = SceneSizes::new(scenario, &plan.resolution, prop, j, tier1.point.kt, delay)?;
    let run_in = plan.resolution.run_in_s;
    let tag = realisation.tag();

    // Fluid and rotor.
    let grid = flow_box(d, sizes.ice_upstream_d, plan.resolution.cells_per_diameter)?;
    let solver = flow_solver(scenario, grid, v_a, sizes.coupling_dt)?;
    let blade = scenario
        .hydro_blade(prop)
        .map_err(|e| BrashError::stage("ice flow", e.to_string()))?;
    let mut cond =
        Conditions::new(j, n).map_err(|e| BrashError::stage("ice flow", e.to_string()))?;
    cond.density = scenario.water.density;
    cond.viscosity = scenario.water.viscosity / scenario.water.density;
    let mut rotor = ActuatorLine::calibrated(&blade, ROTOR_STRIPS, [0.0; 3], tier1, &cond)
        .map_err(|e| BrashError::stage("ice flow (rotor)", e.to_string()))?;
    rotor.trim_target = scenario.fidelity.rotor_trim.target();
    rotor.rotation = prop.rotation();
    let flow = RotorFlow {
        inner: CfdFlow::new(solver).map_err(coupling)?,
        rotor,
        rps: n,
        time: 0.0,
        two_way: plan.two_way,
        reaction: Vec::new(),
        last: None,
        trim_until: run_in,
        trim_error: f64::NAN,
    };

    // Ice and blades.
    let release = run_in + delay;
    let scene = DemScene::new(scenario, ice, prop, &grid, j, release, sizes.disk_speed)?;
    let (dem_sim, wall_id) = scene.build(sizes.dem_dt)?;
    dem_sim.check_time_step().map_err(dem)?;
    let particles = DemParticles::new(dem_sim).map_err(coupling)?;
    // The tip rule sets the step; where the rotor's jet is faster (bollard), the flow's
    // own Courant limit shortens it, in whole DEM steps.
    let config = CouplingConfig {
        sub_cycling: SubCycling::FromCriticalSteps {
            max_dt: sizes.coupling_dt,
        },
        ..CouplingConfig::default()
    };
    let mut sim = Simulation::new(flow, particles, config).map_err(coupling)?;
    let surface = &scene.surface;
    // From the end of the run-in to the first ice's arrival.
    let travel = delay + sizes.travel_s;
    let steps = sizes.coupling_steps;
    let end = sizes.end_s;
    // Progress in milliseconds of simulated time: the step count adapts.
    let bar = progress_bar(progress, (end * 1e3).ceil() as u64, realisation);
    let mut history = Vec::with_capacity(steps);
    let mut strips_per_step: Vec<Vec<[f64; 3]>> = Vec::with_capacity(steps);
    let passage = 1.0 / (prop.blades() as f64 * n);
    let mut tracker = ContactTracker::new(surface, prop, passage, scenario.fem.critical_candidates);
    let tier1_thrust = tier1.point.kt * scenario.water.density * n * n * d.powi(4);
    let mut frames = FrameSeries::new(folder, &tag, scenario.output.frames, end)?;
    // The blades' impulses at the last frame, for each frame's mean contact force.
    let mut last_frame = (
        vec![[0.0; 3]; sim.particles().sim().walls()[wall_id].triangle_count()],
        0.0,
    );
    let mut time = 0.0;
    while time < end {
        let info = sim.step().map_err(coupling)?;
        time = info.time;
        if let Some(series) = frames.as_mut() {
            series.record(folder, time, |dir, name| {
                let files = write_scene_files(dir, &sim, wall_id, name, Some(&last_frame));
                let loads = sim.particles().sim().walls()[wall_id].loads();
                last_frame = (loads.triangle_impulse.clone(), time);
                files
            })?;
        }
        let rotor = sim.flow().rotor_forces().cloned();
        let loads = sim.particles().sim().walls()[wall_id].loads();
        let peak_before = tracker.peak_time();
        let (contact_thrust, contact_torque) = tracker.step(
            info.time,
            info.dt,
            &loads.triangle_impulse,
            info.time > run_in,
        );
        if tracker.peak_time() != peak_before {
            write_scene_files(folder, &sim, wall_id, &tag, None)?;
        }
        let (thrust, torque) = rotor.as_ref().map_or((0.0, 0.0), |r| (r.thrust, r.torque));
        if let Err(unstable) = check_rotor_thrust(thrust, tier1_thrust, info.time, run_in) {
            // What the run saw up to the instability stays in the folder for diagnosis.
            let name = format!("history_{tag}_unstable.csv");
            crate::figures::write_history_csv(folder, &history, &name)?;
            write_scene_files(folder, &sim, wall_id, &tag, None)?;
            return Err(unstable);
        }
        history.push(HistorySample {
            time: info.time,
            thrust: thrust + contact_thrust,
            torque: torque + contact_torque,
            contact_thrust,
            contact_torque,
            particles: sim.particles().len(),
        });
        let strips = rotor.map(|r| {
            r.strips
                .iter()
                .map(|s| [s.blade as f64, s.strip as f64, s.thrust])
                .collect()
        });
        strips_per_step.push(strips.unwrap_or_default());
        if let Some(b) = &bar {
            b.set_position((time * 1e3) as u64);
        }
    }
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    if tracker.peak_time().is_none() {
        write_scene_files(folder, &sim, wall_id, &tag, None)?;
    }
    let wall = &sim.particles().sim().walls()[wall_id];
    let impacts = wall
        .loads()
        .impacts
        .iter()
        .map(|i| {
            let t = i.triangle as usize;
            ImpactSample {
                time: i.time,
                tag: surface.tags[t],
                r_over_r: surface.params[t][0],
                chord_fraction: surface.params[t][1],
                normal_speed: i.normal_speed,
            }
        })
        .collect();
    let cost = sim.cost();
    let trim_error = sim.flow().trim_error();
    let outcome = summarise(&Summary {
        scenario,
        realisation,
        release_delay: delay,
        diameter: d,
        run_in,
        travel,
        particles_requested: sizes.particles_requested,
        blades: prop.blades(),
        history,
        strips_per_step,
        impacts,
        tracker,
        notes: format!(
            "{} coupling steps, {} particle steps; CFD {:.1} s, DEM {:.1} s, coupling {:.1} s; \
             actuator line trimmed to tier 1's {} within {:.1} % (circulation error)",
            cost.coupling_steps,
            cost.particle_steps,
            cost.cfd_s,
            cost.dem_s,
            cost.coupling_s,
            match scenario.fidelity.rotor_trim {
                crate::scenario::RotorTrim::Force => "strip forces",
                crate::scenario::RotorTrim::Circulation => "circulation",
            },
            100.0 * trim_error,
        ),
        ice_at_end: ice_state_text(sim.particles().sim().particles(), prop.radius()),
        wall_time_s: wall_start.elapsed().as_secs_f64(),
    });
    crate::figures::write_ice_point(folder, &outcome)?;
    Ok(outcome)
}

/// Where the ice is at the end of the run: how many spheres, their mean axial velocity, mean
/// r/R and how close the nearest came to the rotor plane (upstream is negative x).
fn ice_state_text(particles: &dem_hertz::Particles, radius: f64) -> String {
    let (x, v) = (particles.positions(), particles.velocities());
    if x.is_empty() {
        return "no ice left in the box at the end".into();
    }
    let n = x.len() as f64;
    let axial = v.iter().map(|v| v[0]).sum::<f64>() / n;
    let r = x.iter().map(|p| p[1].hypot(p[2])).sum::<f64>() / n / radius;
    let upstream = x.iter().filter(|p| p[0] < 0.0).count();
    let nearest = x
        .iter()
        .map(|p| p[0])
        .filter(|&px| px < 0.0)
        .fold(f64::NEG_INFINITY, f64::max);
    format!(
        "ice at the end: {} spheres, mean axial velocity {axial:.3} m/s, mean r/R {r:.2}, \
         {upstream} still upstream (nearest {:.2} R ahead of the rotor plane)",
        x.len(),
        if upstream > 0 { -nearest / radius } else { 0.0 }
    )
}

/// Contact loads per coupling step from the wall's accumulated per-triangle impulses, and
/// the contact pressure on the most loaded blade at the run's most loaded instants.
struct ContactTracker<'a> {
    surface: &'a propeller_geom::SurfaceMesh,
    blades: usize,
    previous: Vec<[f64; 3]>,
    normals: Vec<[f64; 3]>,
    areas: Vec<f64>,
    centroids: Vec<[f64; 3]>,
    /// Centroids turned onto blade 0.
    blade0_centroids: Vec<[f64; 3]>,
    /// The shaft's unit angular velocity along x: -1 right-handed, +1 left-handed.
    omega_x: f64,
    /// The most loaded instants after the run-in.
    candidates: LoadedInstants,
}

/// An instant of large contact load: the blade and the pressure on every triangle.
struct LoadedInstant {
    time: f64,
    blade: usize,
    load: f64,
    pressure: Vec<f64>,
}

/// The `capacity` most loaded instants of a run (`fem.critical_candidates`), one per impact
/// event, most loaded first.
struct LoadedInstants {
    /// Instants closer than this (one blade passage, s) belong to one impact event.
    event_gap: f64,
    capacity: usize,
    kept: Vec<LoadedInstant>,
}

impl LoadedInstants {
    fn new(event_gap: f64, capacity: usize) -> Self {
        Self {
            event_gap,
            capacity: capacity.max(1),
            kept: Vec::with_capacity(capacity.max(1) + 1),
        }
    }

    /// Time of the most loaded instant so far.
    fn peak_time(&self) -> Option<f64> {
        self.kept.first().map(|c| c.time)
    }

    /// Keeps `instant` if it is among the most loaded events so far: within an event (an
    /// instant closer than `event_gap` to a kept one) only its largest load stays.
    fn offer(&mut self, instant: LoadedInstant) {
        let same_event = self
            .kept
            .iter()
            .position(|c| (c.time - instant.time).abs() < self.event_gap);
        match same_event {
            Some(i) if instant.load > self.kept[i].load => self.kept[i] = instant,
            Some(_) => return,
            None => self.kept.push(instant),
        }
        self.kept.sort_by(|a, b| b.load.total_cmp(&a.load));
        self.kept.truncate(self.capacity);
    }
}

impl<'a> ContactTracker<'a> {
    fn new(
        surface: &'a propeller_geom::SurfaceMesh,
        prop: &Propeller,
        event_gap: f64,
        candidates: usize,
    ) -> Self {
        let n = surface.triangles.len();
        let blades = prop.blades();
        let centroids: Vec<[f64; 3]> = (0..n).map(|i| centroid(surface, i)).collect();
        // Blade k is blade 0 turned by its blade angle; turning on to a full turn brings it home.
        let blade0_centroids = centroids
            .iter()
            .zip(&surface.blade)
            .map(|(&c, &k)| prop.to_blade((blades - k as usize % blades) % blades, c))
            .collect();
        Self {
            surface,
            blades,
            previous: vec![[0.0; 3]; n],
            normals: (0..n).map(|i| surface.triangle_normal(i)).collect(),
            areas: (0..n).map(|i| surface.triangle_area(i)).collect(),
            centroids,
            blade0_centroids,
            omega_x: prop.rotation().omega_sign(),
            candidates: LoadedInstants::new(event_gap, candidates),
        }
    }

    /// Time of the most loaded instant so far.
    fn peak_time(&self) -> Option<f64> {
        self.candidates.peak_time()
    }

    /// Contact thrust (N, positive ahead: the ice pushing the blades downstream lowers it)
    /// and absorbed torque (N m) of one coupling step. The wall's x axis is the shaft, so
    /// the x components are the same in the body and world frames.
    fn step(&mut self, time: f64, dt: f64, impulse: &[[f64; 3]], track: bool) -> (f64, f64) {
        let (mut fx, mut mx) = (0.0, 0.0);
        let mut blade_load = vec![0.0; self.blades + 1];
        let mut pressure = vec![0.0; impulse.len()];
        for (t, (now, prev)) in impulse.iter().zip(&mut self.previous).enumerate() {
            let f = [0, 1, 2].map(|k| (now[k] - prev[k]) / dt);
            *prev = *now;
            if f == [0.0; 3] {
                continue;
            }
            let c = self.centroids[t];
            fx += f[0];
            mx += c[1] * f[2] - c[2] * f[1];
            let normal_push = -(f[0] * self.normals[t][0]
                + f[1] * self.normals[t][1]
                + f[2] * self.normals[t][2]);
            pressure[t] = normal_push / self.areas[t];
            blade_load[self.surface.blade[t] as usize] += normal_push.abs();
        }
        if track {
            let (blade, &load) = blade_load[..self.blades]
                .iter()
                .enumerate()
                .max_by(|a, b| a.1.total_cmp(b.1))
                .unwrap_or((0, &0.0));
            if load > 0.0 {
                self.candidates.offer(LoadedInstant {
                    time,
                    blade,
                    load,
                    pressure,
                });
            }
        }
        // Torque resisting the rotation points against omega (+x for right-handed).
        (-fx, -self.omega_x * mx)
    }

    /// The contact samples of `instant`, on its blade, in blade coordinates.
    fn samples(&self, instant: &LoadedInstant) -> Vec<ContactSample> {
        instant
            .pressure
            .iter()
            .enumerate()
            .filter(|&(t, &p)| p != 0.0 && self.surface.blade[t] as usize == instant.blade)
            .map(|(t, &p)| ContactSample {
                tag: self.surface.tags[t],
                r_over_r: self.surface.params[t][0],
                chord_fraction: self.surface.params[t][1],
                pressure: p,
                force: p * self.areas[t],
                position: self.blade0_centroids[t],
            })
            .collect()
    }
}

fn centroid(surface: &propeller_geom::SurfaceMesh, t: usize) -> [f64; 3] {
    let [a, b, c] = surface.triangles[t].map(|i| surface.vertices[i as usize]);
    [0, 1, 2].map(|k| (a[k] + b[k] + c[k]) / 3.0)
}

struct Summary<'a> {
    scenario: &'a Scenario,
    /// Which run of which point this is.
    realisation: Realisation,
    /// Its release delay against the point's first run, s.
    release_delay: f64,
    diameter: f64,
    run_in: f64,
    /// Time the first released ice needs to reach the propeller, s.
    travel: f64,
    particles_requested: usize,
    blades: usize,
    history: Vec<HistorySample>,
    /// Per step: (blade, strip, thrust) of every rotor strip.
    strips_per_step: Vec<Vec<[f64; 3]>>,
    impacts: Vec<ImpactSample>,
    tracker: ContactTracker<'a>,
    notes: String,
    ice_at_end: String,
    wall_time_s: f64,
}

/// A window mean of the history: the window, the mean and the quantity.
type WindowMean = ([f64; 2], f64, fn(&HistorySample) -> f64);

/// Standard error of `ratio`, a product and quotient of window means: to first order its
/// relative error is the root sum of squares of theirs (each by batch means,
/// [`crate::ice::window_mean_error`]). The eta drop's ratio eta_ice / eta_ow =
/// (T_ice Q_ow) / (T_ow Q_ice) takes four means (eta = J KT / (2 pi KQ)); a thrust change
/// two. NaN if a window is too short for batches.
fn ratio_error(history: &[HistorySample], means: &[WindowMean], ratio: f64) -> f64 {
    means
        .iter()
        .try_fold(0.0, |acc, &(w, mean, f)| {
            crate::ice::window_mean_error(history, w[0], w[1], f)
                .map(|e| acc + (e / mean.abs().max(1e-300)).powi(2))
        })
        .map_or(f64::NAN, |sum| ratio.abs() * sum.sqrt())
}

/// Table 7 row, strip ratios and impact statistics from the recorded run.
fn summarise(s: &Summary<'_>) -> IceFlowOutcome {
    let (rho, n, d) = (
        s.scenario.water.density,
        s.scenario.operation.rps,
        s.diameter,
    );
    let end = s.history.last().map_or(0.0, |h| h.time);
    let [t0, t1] = s.open_water_window();
    let ow = window_means(&s.history, t0, t1).unwrap_or((0.0, 0.0));
    let first_hit = s.impacts.first().map_or(t1, |i| i.time);
    // The ice window: from the first hit (or the run-in's end) to the end of the run.
    let ice_window = [first_hit.max(t1), end];
    let ice = window_means(&s.history, ice_window[0], ice_window[1]).unwrap_or(ow);
    let contact_mean = |f: fn(&HistorySample) -> f64, base: f64| {
        window_mean(&s.history, ice_window[0], ice_window[1], f).map_or(0.0, |c| c / base)
    };
    let kt_contact_change = contact_mean(|h| h.contact_thrust, ow.0);
    let kq_contact_change = contact_mean(|h| h.contact_torque, ow.1);
    let (kt_ow, kq_ow, eta_ow) = coefficients(ow.0, ow.1, s.realisation.j, rho, n, d);
    let (kt, kq, eta) = coefficients(ice.0, ice.1, s.realisation.j, rho, n, d);
    // Signed: a rise in ice is a negative drop. At bollard eta is 0 in both windows and
    // its drop undefined (NaN, `null` in JSON); the thrust and torque means answer there.
    let eta_drop = if eta_ow > 0.0 {
        (eta_ow - eta) / eta_ow
    } else {
        f64::NAN
    };
    let thrust = |h: &HistorySample| h.thrust;
    let torque = |h: &HistorySample| h.torque;
    let ow_window = [t0, t1];
    let eta_drop_error = ratio_error(
        &s.history,
        &[
            (ow_window, ow.0, thrust),
            (ow_window, ow.1, torque),
            (ice_window, ice.0, thrust),
            (ice_window, ice.1, torque),
        ],
        eta / eta_ow,
    );
    let thrust_change_error = ratio_error(
        &s.history,
        &[(ow_window, ow.0, thrust), (ice_window, ice.0, thrust)],
        ice.0 / ow.0,
    );
    let torque_change_error = ratio_error(
        &s.history,
        &[(ow_window, ow.1, torque), (ice_window, ice.1, torque)],
        ice.1 / ow.1,
    );
    let hits = s.impacts.len().max(1) as f64;
    let face = s
        .impacts
        .iter()
        .filter(|i| i.tag == BoundaryTag::Face)
        .count() as f64;
    let le = s
        .impacts
        .iter()
        .filter(|i| {
            i.tag == BoundaryTag::LeadingEdge || (i.chord_fraction >= 0.0 && i.chord_fraction < 0.3)
        })
        .count() as f64;
    let instants = critical_instants(s);
    let strip_r = (0..instants[0].strip_ratio.len())
        .map(|k| s.tracker_strip_radius(k, instants[0].strip_ratio.len()))
        .collect();
    IceFlowOutcome {
        point: IceFlowPoint {
            j: s.realisation.j,
            shaft: ShaftLoads {
                thrust_open_water_n: ow.0,
                thrust_n: ice.0,
                torque_open_water_nm: ow.1,
                torque_nm: ice.1,
                thrust_change_error,
                torque_change_error,
            },
            ice_at_end: s.ice_at_end.clone(),
            kt,
            kq,
            eta,
            kt_open_water: kt_ow,
            kq_open_water: kq_ow,
            eta_open_water: eta_ow,
            eta_drop,
            eta_drop_error,
            kt_contact_change,
            kq_contact_change,
            impacts: s.impacts.len(),
            face_share: face / hits,
            leading_edge_share: le / hits,
            blade_passing_hz: s.blades as f64 * n,
            thrust_peak_hz: spectral_peak(&s.history, s.open_water_window()[0], |h| h.thrust),
            contact_peak_hz: spectral_peak(&s.history, s.open_water_window()[0], |h| {
                h.contact_thrust
            }),
            thrust_blade_passing: blade_passing_line(s, |h| h.thrust),
            contact_blade_passing: blade_passing_line(s, |h| h.contact_thrust),
            particles_requested: s.particles_requested,
            particles_released: s.history.iter().map(|h| h.particles).max().unwrap_or(0),
        },
        realisation: s.realisation,
        release_delay_s: s.release_delay,
        strip_r_over_r: strip_r,
        instants,
        critical: 0,
        candidate_stresses_mpa: Vec::new(),
        candidate_strip_stresses_mpa: Vec::new(),
        impacts: s.impacts.clone(),
        history: s.history.clone(),
        strip_history: s
            .strips_per_step
            .iter()
            .map(|step| step.iter().filter(|x| x[0] == 0.0).map(|x| x[2]).collect())
            .collect(),
        open_water_window: s.open_water_window(),
        notes: s.notes.clone(),
        wall_time_s: s.wall_time_s,
    }
}

/// The mean step of a history (the coupling step adapts only in the bollard jet, so the
/// samples are close to uniform), s.
pub fn mean_step(history: &[&HistorySample]) -> Option<f64> {
    match history {
        [first, .., last] if history.len() > 2 => {
            Some((last.time - first.time) / (history.len() - 1) as f64)
        }
        _ => None,
    }
}

/// The spectrum of `signal` after `from`, with the length of its record (s).
fn spectrum_after(
    history: &[HistorySample],
    from: f64,
    signal: fn(&HistorySample) -> f64,
) -> Option<(cfd_core::rotor::Spectrum, f64)> {
    let after: Vec<&HistorySample> = history.iter().filter(|h| h.time >= from).collect();
    let dt = mean_step(&after)?;
    let samples: Vec<f64> = after.iter().map(|h| signal(h)).collect();
    let record = samples.len() as f64 * dt;
    Some((cfd_core::rotor::Spectrum::of(&samples, dt).ok()?, record))
}

/// The FFT peak of `signal` after `from`, Hz; `None` for a signal that does not vary.
fn spectral_peak(
    history: &[HistorySample],
    from: f64,
    signal: fn(&HistorySample) -> f64,
) -> Option<f64> {
    let (spectrum, record) = spectrum_after(history, from, signal)?;
    // Above the lowest resolved frequencies, where the slow drift of the mean sits.
    spectrum
        .dominant(2.0 / record)
        .filter(|&(_, amplitude)| amplitude > 0.0)
        .map(|(f, _)| f)
}

/// The line of `signal` at the blade-passing frequency Z n after the run-in.
fn blade_passing_line(
    s: &Summary<'_>,
    signal: fn(&HistorySample) -> f64,
) -> Option<cfd_core::rotor::SpectralLine> {
    let (spectrum, _) = spectrum_after(&s.history, s.open_water_window()[0], signal)?;
    let n = s.scenario.operation.rps;
    spectrum.line_at(s.blades as f64 * n, crate::results::BACKGROUND_BINS)
}

/// The candidate critical instants (see [`IceFlowOutcome::instants`]), each with its strip
/// ratios: per strip, the blade's load at the instant over its open-water mean (the mean
/// over blades and over the open-water window).
fn critical_instants(s: &Summary<'_>) -> Vec<CriticalInstant> {
    let strips = s
        .strips_per_step
        .iter()
        .flat_map(|v| v.iter().map(|x| x[1] as usize + 1))
        .max()
        .unwrap_or(0);
    let mut mean = vec![0.0; strips];
    let mut count = 0usize;
    let [t0, t1] = s.open_water_window();
    for (h, step) in s.history.iter().zip(&s.strips_per_step) {
        if h.time >= t0 && h.time <= t1 {
            for x in step {
                mean[x[1] as usize] += x[2] / s.blades as f64;
            }
            count += 1;
        }
    }
    let mean: Vec<f64> = mean.iter().map(|m| m / count.max(1) as f64).collect();
    let instant = |step: usize, blade: usize, load: f64, contact: Vec<ContactSample>| {
        let strip_ratio = (0..strips)
            .map(|k| {
                let now = s.strips_per_step[step]
                    .iter()
                    .find(|x| x[0] as usize == blade && x[1] as usize == k)
                    .map_or(mean[k], |x| x[2]);
                if mean[k].abs() > 1e-12 {
                    now / mean[k]
                } else {
                    1.0
                }
            })
            .collect();
        CriticalInstant {
            realisation: s.realisation.index,
            time: s.history.get(step).map_or(0.0, |h| h.time),
            blade,
            contact_load_n: load,
            strip_ratio,
            contact,
        }
    };
    if s.tracker.candidates.kept.is_empty() || s.strips_per_step.is_empty() {
        let (step, blade) = most_thrust_step(s);
        return vec![instant(step, blade, 0.0, Vec::new())];
    }
    s.tracker
        .candidates
        .kept
        .iter()
        .map(|c| {
            let step = s.history.iter().position(|h| h.time >= c.time).unwrap_or(0);
            instant(step, c.blade, c.load, s.tracker.samples(c))
        })
        .collect()
}

impl Summary<'_> {
    /// The open-water reference window: from the end of the run-in (the actuator line's
    /// trim frozen) until the first impact or the first ice's arrival, whichever is first.
    /// Shorter than two blade passages, it falls back to the run-in's second half.
    fn open_water_window(&self) -> [f64; 2] {
        let arrival = self.run_in + self.travel;
        let first_hit = self.impacts.first().map_or(arrival, |i| i.time);
        let end = arrival.min(first_hit);
        let passage = 1.0 / (self.blades as f64 * self.scenario.operation.rps);
        if end - self.run_in >= 2.0 * passage {
            [self.run_in, end]
        } else {
            [0.5 * self.run_in, self.run_in]
        }
    }

    fn tracker_strip_radius(&self, k: usize, strips: usize) -> f64 {
        let hub = self.scenario_hub_ratio();
        hub + (k as f64 + 0.5) * (1.0 - hub) / strips as f64
    }

    fn scenario_hub_ratio(&self) -> f64 {
        self.tracker
            .surface
            .params
            .iter()
            .zip(&self.tracker.surface.tags)
            .filter(|(_, t)| **t == BoundaryTag::Root)
            .map(|(p, _)| p[0])
            .fold(1.0, f64::min)
    }
}

/// Without contact: the step and blade of the largest blade thrust in ice.
fn most_thrust_step(s: &Summary<'_>) -> (usize, usize) {
    let mut best = (0, 0, f64::MIN);
    for (i, (h, step)) in s.history.iter().zip(&s.strips_per_step).enumerate() {
        if h.time <= s.open_water_window()[1] {
            continue;
        }
        for b in 0..s.blades {
            let thrust: f64 = step
                .iter()
                .filter(|x| x[0] as usize == b)
                .map(|x| x[2])
                .sum();
            if thrust > best.2 {
                best = (i, b, thrust);
            }
        }
    }
    (best.0, best.1)
}

/// ParaView files of the scene now, named after `name`: the ice spheres
/// (`particles_{name}.vtp`), the propeller at its pose with each triangle's impulse so far
/// (`propeller_{name}.vtp`), and the flow on the plane through the shaft and blade 0 (x-z)
/// and on the propeller plane (y-z) (`flow_{name}_xz.vtr`, `flow_{name}_yz.vtr`). Returns the
/// files' names in that order. The snapshot at the most loaded instant (the blades' largest
/// contact load so far, or the end without contact) and every frame of `output.frames`
/// write these; a frame passes `since`, the blades' impulses and the time of the frame
/// before, and its propeller carries each triangle's mean contact force since then
/// (`mean_force`, [`dem_hertz::write_wall_vtp_since`]).
fn write_scene_files(
    folder: &RunFolder,
    sim: &Simulation<RotorFlow, DemParticles>,
    wall_id: usize,
    name: &str,
    since: Option<&(Vec<[f64; 3]>, f64)>,
) -> Result<Vec<String>, BrashError> {
    let dem = sim.particles().sim();
    let particles = format!("particles_{name}.vtp");
    folder.write_via(&particles, |p| {
        dem_hertz::write_particles_vtp(dem.particles(), p)
    })?;
    let propeller = format!("propeller_{name}.vtp");
    let wall = &dem.walls()[wall_id];
    folder.write_via(&propeller, |p| match since {
        Some((impulses, t0)) if sim.time() > *t0 => {
            dem_hertz::write_wall_vtp_since(wall, impulses, sim.time() - t0, p)
        }
        _ => dem_hertz::write_wall_vtp(wall, p),
    })?;
    let mut files = vec![particles, propeller];
    let solver = sim.flow().solver();
    let grid = solver.grid();
    let plane = |axis: usize| {
        let x = grid.origin()[axis];
        let index = ((0.0 - x) / grid.spacing()[axis]).floor().max(0.0) as usize;
        index.min(grid.cells()[axis] - 1)
    };
    for (plane_name, axis) in [("xz", 1), ("yz", 0)] {
        let file = format!("flow_{name}_{plane_name}.vtr");
        folder.write_via(&file, |p| {
            cfd_core::fv::output::write_vtk_plane(solver, axis, plane(axis), p)
        })?;
        files.push(file);
    }
    Ok(files)
}

/// Axial speed u_d induced at the disc by the thrust of `kt` at advance speed `v_a`, m/s:
/// actuator-disk momentum theory, T = 2 rho A u_d (V_A + u_d) (Glauert 1935).
fn induced_speed(kt: f64, scenario: &Scenario, d: f64, v_a: f64) -> f64 {
    let n = scenario.operation.rps;
    let rho = scenario.water.density;
    let thrust = (kt * rho * n * n * d.powi(4)).max(0.0);
    let area = PI * d * d / 4.0;
    0.5 * ((v_a * v_a + 2.0 * thrust / (rho * area)).sqrt() - v_a)
}

/// The slowest disk speed V_A + u_d the ice's travel and layout assume, m/s (a rotor that
/// barely loads still turns the ice towards it with the flow the box starts with).
const MIN_APPROACH_SPEED: f64 = 0.2;

/// Time for water to reach the disk from `distance` upstream on the axis, s: the axial
/// velocity of a uniformly loaded actuator disk of radius R upstream of it,
/// u(x) = V_A + u_d (1 + x / sqrt(x^2 + R^2)) for x < 0 (the potential of a uniform source
/// sheet on the disk; Conway 1995, J. Fluid Mech. 297, on the axis), integrated as
/// dt = dx / u by Simpson's rule. At bollard (V_A = 0) it has the closed form
/// (R / u_d) (a + a^3 / 3 + ((1 + a^2)^1.5 - 1) / 3), a = distance / R.
fn suction_travel_time(distance: f64, v_a: f64, u_d: f64, radius: f64) -> f64 {
    const INTERVALS: usize = 256;
    let h = distance / INTERVALS as f64;
    let slowness = |x: f64| {
        let u = v_a + u_d * (1.0 + x / x.hypot(radius));
        1.0 / u.max(1e-3 * MIN_APPROACH_SPEED)
    };
    let mut sum = slowness(-distance) + slowness(0.0);
    for k in 1..INTERVALS {
        let x = -distance + k as f64 * h;
        sum += if k % 2 == 1 { 4.0 } else { 2.0 } * slowness(x);
    }
    sum * h / 3.0
}

fn progress_bar(
    progress: Option<&indicatif::MultiProgress>,
    steps: u64,
    realisation: Realisation,
) -> Option<indicatif::ProgressBar> {
    progress.map(|multi| {
        let bar = multi.add(indicatif::ProgressBar::new(steps));
        if let Ok(style) = indicatif::ProgressStyle::with_template(
            "ice flow J={msg} [{bar:40}] {pos}/{len} ms simulated, {elapsed} elapsed, eta {eta}",
        ) {
            bar.set_style(style);
        }
        let j = realisation.j;
        bar.set_message(match realisation.count {
            1 => format!("{j}"),
            n => format!("{j} run {}/{n}", realisation.index + 1),
        });
        bar
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One instant per impact event, the largest of each, the most loaded events first and
    /// no more than the capacity.
    #[test]
    fn the_kept_instants_are_the_largest_of_distinct_events() {
        let mut kept = LoadedInstants::new(0.01, 6);
        let at = |time: f64, load: f64| LoadedInstant {
            time,
            blade: 0,
            load,
            pressure: Vec::new(),
        };
        // An event at 0.100-0.104 s whose load peaks at 0.102 s.
        for (t, load) in [(0.100, 1.0), (0.102, 3.0), (0.104, 2.0)] {
            kept.offer(at(t, load));
        }
        assert_eq!(kept.kept.len(), 1);
        assert_eq!((kept.kept[0].time, kept.kept[0].load), (0.102, 3.0));
        assert_eq!(kept.peak_time(), Some(0.102));
        // Ten more events, loads 0.5 to 5.0: the six largest events stay.
        for k in 1..=10 {
            kept.offer(at(0.1 + 0.05 * k as f64, 0.5 * k as f64));
        }
        let loads: Vec<f64> = kept.kept.iter().map(|c| c.load).collect();
        assert_eq!(loads, [5.0, 4.5, 4.0, 3.5, 3.0, 3.0]);
        assert_eq!(kept.peak_time(), Some(0.1 + 0.05 * 10.0));
        // Capacity 1: the most loaded instant alone.
        let mut one = LoadedInstants::new(0.01, 1);
        for k in [3.0, 5.0, 4.0] {
            one.offer(at(k, k));
        }
        assert_eq!(one.kept.len(), 1);
        assert_eq!(one.peak_time(), Some(5.0));
    }

    #[test]
    fn a_contact_thrust_that_never_varies_has_no_spectral_peak() {
        // All-zero contact (no ice on the blades) has no peak, not one at the top bin.
        let history: Vec<HistorySample> = (0..400)
            .map(|k| {
                let t = k as f64 * 1e-3;
                HistorySample {
                    time: t,
                    thrust: 80.0 + (2.0 * std::f64::consts::PI * 40.0 * t).sin(),
                    torque: 1.0,
                    contact_thrust: 0.0,
                    contact_torque: 0.0,
                    particles: 0,
                }
            })
            .collect();
        assert_eq!(spectral_peak(&history, 0.0, |h| h.contact_thrust), None);
        let f = spectral_peak(&history, 0.0, |h| h.thrust).unwrap();
        assert!((f - 40.0).abs() < 2.6, "thrust peak {f} Hz");
    }

    fn seed() -> (Scenario, Propeller) {
        let scenario = Scenario::seed_default();
        let prop = crate::workflow::resolve_propeller(&scenario.propeller.spec).unwrap();
        (scenario, prop)
    }

    #[test]
    fn stream_layout_carries_the_rate_at_the_concentration_without_overlap() {
        let (scenario, prop) = seed();
        let mut ice = scenario.ice.clone().unwrap();
        ice.injector.concentration = Some(0.2);
        let speed = 0.4 * 10.0 * prop.diameter();
        let set = stream_injectors(&ice, &prop, 0, speed, 0.3, 0.2).unwrap();
        let rate: f64 = set.iter().map(|i| i.rate).sum();
        approx::assert_relative_eq!(rate, ice.injector.rate_per_s, max_relative = 1e-12);
        let points: Vec<[f64; 3]> = set.iter().flat_map(|i| i.points()).collect();
        let d = ice.particle_diameter;
        // One wave leaves every N / rate seconds and travels U N / rate between waves.
        let n = points.len() as f64;
        let spacing = speed * n / rate;
        assert!(spacing >= d, "waves {spacing} m apart, diameter {d} m");
        // Volume fraction of the stream: N spheres per wave in the area N pitch^2, one wave
        // per axial spacing.
        let pitch = STREAM_PITCH * d;
        let c = PI * d.powi(3) / 6.0 / (pitch * pitch * spacing);
        // The column count is rounded up, so the fraction is at most 0.2 and within a column.
        assert!(
            c <= 0.2 + 1e-12 && c > 0.2 * (1.0 - 2.0 / n),
            "concentration {c}"
        );
        for (a, p) in points.iter().enumerate() {
            let r = p[1].hypot(p[2]) / prop.radius();
            assert!((0.9..=1.0).contains(&r), "point at r/R {r}");
            for q in &points[a + 1..] {
                let gap = (0..3).map(|k| (p[k] - q[k]).powi(2)).sum::<f64>().sqrt();
                assert!(gap > d, "two release points {gap} m apart");
            }
        }
    }

    #[test]
    fn whole_waves_release_the_requested_ice_to_half_a_wave() {
        let (scenario, prop) = seed();
        let mut ice = scenario.ice.clone().unwrap();
        for window in [0.05, 0.12, 0.2, 0.37] {
            ice.injector.window_s = [0.3, 0.3 + window];
            let requested = ice.injector.rate_per_s * window;
            let set = stream_injectors(&ice, &prop, 0, 0.88, 0.3, 0.2).unwrap();
            let wave: usize = set.iter().map(|i| i.count_u * i.count_v).sum();
            // Waves leave at start + k interval while before end.
            let released: f64 = set
                .iter()
                .map(|i| ((i.end - i.start) / i.interval()).ceil() * (i.count_u * i.count_v) as f64)
                .sum();
            assert!(
                (released - requested).abs() <= 0.5 * wave as f64 + 1e-9,
                "window {window} s: {released} released for {requested} requested, waves of {wave}"
            );
        }
    }

    #[test]
    fn suction_travel_matches_the_closed_form_at_bollard_and_uniform_flow_without_thrust() {
        // V_A = 0: (R / u_d) (a + a^3 / 3 + ((1 + a^2)^1.5 - 1) / 3), a = 2.
        let closed = 2.0 + 8.0 / 3.0 + (5.0f64.powf(1.5) - 1.0) / 3.0;
        approx::assert_relative_eq!(
            suction_travel_time(2.0, 0.0, 1.0, 1.0),
            closed,
            max_relative = 1e-6
        );
        approx::assert_relative_eq!(
            suction_travel_time(0.22, 0.88, 0.0, 0.11),
            0.25,
            max_relative = 1e-12
        );
    }

    #[test]
    fn ice_at_rest_stands_as_a_block_of_whole_waves_released_at_once() {
        let (scenario, prop) = seed();
        let ice = scenario.ice.clone().unwrap();
        let disk = 1.0;
        let block = injectors(&ice, &prop, 0, 0.0, 0.2, disk).unwrap();
        let stream = stream_injectors(&ice, &prop, 0, disk, 0.2, 0.2).unwrap();
        let per_wave: usize = stream.iter().map(|i| i.count_u * i.count_v).sum();
        let waves = wave_count(&ice, per_wave);
        assert_eq!(block.len(), waves * stream.len());
        for i in &block {
            assert_eq!(i.velocity, [0.0; 3]);
            // Exactly one wave, at the start.
            assert!(i.end > i.start && i.end < i.start + i.interval());
        }
        // Layers one stream spacing apart, the front on the release plane.
        let xs: Vec<f64> = block
            .iter()
            .step_by(stream.len())
            .map(|i| i.origin[0])
            .collect();
        let spacing = disk * per_wave as f64 / ice.injector.rate_per_s;
        approx::assert_relative_eq!(xs[0], stream[0].origin[0]);
        for w in xs.windows(2) {
            approx::assert_relative_eq!(w[0] - w[1], spacing, max_relative = 1e-12);
        }
        assert!(spacing > ice.particle_diameter);
        let patch = Ice {
            injector: crate::scenario::Injector {
                concentration: None,
                ..ice.injector.clone()
            },
            ..ice.clone()
        };
        let err = injectors(&patch, &prop, 0, 0.0, 0.2, disk).unwrap_err();
        assert!(err.to_string().contains("concentration"), "{err}");
    }

    fn sizes(scenario: &Scenario, prop: &Propeller, j: f64) -> Result<SceneSizes, BrashError> {
        let res = crate::plan::Resolution::of(crate::scenario::Fidelity::Quick);
        SceneSizes::new(scenario, &res, prop, j, 0.2, 0.0)
    }

    #[test]
    fn soft_ice_is_refused_by_its_modulus_with_the_modulus_it_needs() {
        // Ice this soft overlaps by more than the DEM allows at the first fast impact: the
        // error must name ice.youngs_modulus, and the modulus it names must be the one at
        // which the Hertz overlap reaches the DEM's limit.
        let (mut scenario, prop) = seed();
        scenario.ice.as_mut().unwrap().youngs_modulus = 1.0;
        let err = sizes(&scenario, &prop, 0.4).unwrap_err().to_string();
        assert!(err.contains("ice.youngs_modulus = 1 Pa"), "{err}");
        let needed: f64 = err
            .split("at least ")
            .nth(1)
            .and_then(|t| t.split(' ').next())
            .and_then(|t| t.parse().ok())
            .unwrap_or_else(|| panic!("no modulus in: {err}"));
        scenario.ice.as_mut().unwrap().youngs_modulus = 1.001 * needed;
        assert!(sizes(&scenario, &prop, 0.4).is_ok());
        scenario.ice.as_mut().unwrap().youngs_modulus = 0.999 * needed;
        assert!(sizes(&scenario, &prop, 0.4).is_err());
    }

    #[test]
    fn the_coupling_step_stays_within_the_tip_rule_and_carries_whole_dem_steps() {
        // The flow solver is stable at the tip rule's step; the coupling step the scene
        // chooses must not exceed it, in at least MIN_SUBSTEPS DEM steps of at most
        // dem-hertz's critical step.
        let (scenario, prop) = seed();
        let tip = coupling_step(10.0, 18);
        for j in [0.4, 0.0] {
            let s = sizes(&scenario, &prop, j).unwrap();
            assert!(s.coupling_dt <= tip * (1.0 + 1e-12), "J {j}: {s:?}");
            assert!(s.substeps >= MIN_SUBSTEPS, "J {j}: {s:?}");
            approx::assert_relative_eq!(
                s.coupling_dt,
                s.substeps as f64 * s.dem_dt,
                max_relative = 1e-12
            );
        }
    }

    #[test]
    fn stream_layout_refuses_rest_and_more_than_a_turn() {
        let (scenario, prop) = seed();
        let ice = scenario.ice.clone().unwrap();
        let at_rest = stream_injectors(&ice, &prop, 0, 0.0, 0.3, 0.2).unwrap_err();
        assert!(at_rest.to_string().contains("release speed"), "{at_rest}");
        let thin = stream_injectors(&ice, &prop, 0, 0.05, 0.3, 0.2).unwrap_err();
        assert!(thin.to_string().contains("full turn"), "{thin}");
    }
}

//! The generator's shared state: the COMMON blocks of `common.gen2D`
//! (SPHYSICSgen_2D) in eight parts, zero-initialised as COMMON storage is.
//!
//! Names are the Fortran names so the port reads side by side with the
//! original. Implicit typing applies (i..n INTEGER(4), else REAL(4)); the
//! generator always holds positions in double precision (`xp`, `zp` are f64).
//! Particle arrays are 1-based: index 0 is an unused slot, and
//! [`Common::ensure_particle`] grows them, so there is no `npar` limit.
#![allow(non_snake_case)]

/// Limits of the original, kept only where behaviour depends on them.
pub const NUM_FB_MAX: usize = 40;

/// The particle arrays: `/ccloc/` (9 variables).
#[derive(Debug, Default, Clone)]
pub struct Particles {
    // /ccloc/, /ccloc2/ : particle arrays, 1-based
    pub xp: Vec<f64>,
    pub zp: Vec<f64>,
    pub up: Vec<f32>,
    pub wp: Vec<f32>,
    pub rhop: Vec<f32>,
    pub p: Vec<f32>,
    pub pm: Vec<f32>,
    pub cs: Vec<f32>,
    pub TEp: Vec<f32>,
}

/// The times of the run the case file asks for, and the restart choice:
/// `/cctime/`, `/restartruns/` (8 variables).
#[derive(Debug, Default, Clone)]
pub struct Clock {
    // /cctime/
    pub time: f32,
    pub dt: f32,
    pub dt2: f32,
    pub tmax: f32,
    pub out: f32,
    pub trec_ini: f32,
    pub CFL_number: f32,
    // /restartruns/
    pub i_restartRun: i32,
}

/// The particle counts, the repulsive force, the box and its geometry, the
/// periodic walls and the obstacles: `/bcs/`, `/geometry/`, `/periodicBCs/`,
/// `/obstacles/` (28 variables).
#[derive(Debug, Default, Clone)]
pub struct Domain {
    // /bcs/
    pub D: f32,
    pub r0: f32,
    pub ip1: i32,
    pub ip2: i32,
    pub nb: i32,
    pub nbp1: i32,
    pub np: i32,
    // /geometry/
    pub i_geometry: i32,
    pub vlx1: f32,
    pub vlx2: f32,
    pub vlx: f32,
    pub vly: f32,
    pub vlz: f32,
    pub dpx: f32,
    pub dpy: f32,
    pub dpz: f32,
    pub xb_min: f32,
    pub xb_max: f32,
    pub yb_min: f32,
    pub yb_max: f32,
    pub zb_min: f32,
    pub zb_max: f32,
    pub h_SWL: f32,
    // /periodicBCs/ : 1-based, index 0 unused
    pub i_periodicOBs: [i32; 4],
    // /obstacles/ : x_trapezoid(k, 1..=4), k 1-based
    pub i_obstacleShape: i32,
    pub n_trapezoid: i32,
    pub x_trapezoid: Vec<[f32; 5]>,
    pub z_trapezoid: Vec<[f32; 5]>,
}

/// The kernel, viscosity, equation of state, damping and fluid-lattice
/// constants, and the compiled options: `/kern/`, `/cvis/`, `/state/`,
/// `/damp/`, `/fluidgrid/`, `/compiling_options/`, `/density_filter/`,
/// `/Riemann/` (22 variables).
#[derive(Debug, Default, Clone)]
pub struct Physics {
    // /kern/
    pub pi: f32,
    pub cs0: f32,
    pub h: f32,
    // /cvis/
    pub viscos_val: f32,
    pub eta: f32,
    pub eta2: f32,
    // /state/
    pub B: f32,
    pub gamma: f32,
    pub rho0: f32,
    pub i_EoS: i32,
    // /damp/
    pub gg: f32,
    pub damp: f32,
    // /fluidgrid/
    pub lattice: i32,
    pub vnorm_mass: f32,
    // /compiling_options/
    pub i_viscos: i32,
    pub i_kernel: i32,
    pub i_algorithm: i32,
    pub i_kernelcorrection: i32,
    // /density_filter/
    pub i_DensityFilter: i32,
    // /Riemann/
    pub i_ConservativeFormulation: i32,
    pub iRiemannSolver: i32,
    pub iTVD: i32,
}

/// The repulsive-force walls' normals and the particles' pointers to their wall
/// pieces: `/Normals/`, `/BP_normalInfo/` (6 variables).
#[derive(Debug, Default, Clone)]
pub struct Normals {
    // /Normals/ (1-based over boundary particles)
    pub iBC: i32,
    pub nNormal: i32,
    pub xnb: Vec<f32>,
    pub znb: Vec<f32>,
    // /BP_normalInfo/ : iBP_Pointer_Info(i, 1..=4), BP_xz_Data(i, 1..=2), 1-based in i
    pub iBP_Pointer_Info: Vec<[i32; 5]>,
    pub BP_xz_Data: Vec<[f32; 3]>,
}

/// The moving walls: moving-object counts, gate, wavemaker and wedge:
/// `/mobilparticles/`, `/mobilgate/`, `/Wavemaker_var/`, `/RaichlenWedge_Vars/`
/// (35 variables).
#[derive(Debug, Default, Clone)]
pub struct Moving {
    // /mobilparticles/
    pub nbf: i32,
    pub nbfp1: i32,
    pub nbfm: i32,
    // /mobilgate/
    pub iopt_gate: i32,
    pub ngate_ini: i32,
    pub ngate_end: i32,
    pub VXgate: f32,
    pub VYgate: f32,
    pub VZgate: f32,
    pub tgate: f32,
    // /Wavemaker_var/ : frequency arrays 1-based (1..=100 in the original)
    pub iopt_wavemaker: i32,
    pub i_paddleType: i32,
    pub nwavemaker_ini: i32,
    pub X_PaddleCentre: f32,
    pub nwavemaker_end: i32,
    pub Nfreq: i32,
    pub Period: Vec<f32>,
    pub A_wavemaker: Vec<f32>,
    pub Phase: Vec<f32>,
    pub twinitial: Vec<f32>,
    pub flap_length: f32,
    pub paddle_SWL: f32,
    pub stroke: f32,
    pub X_PaddleStart_3: f32,
    // /RaichlenWedge_Vars/
    pub iopt_RaichlenWedge: i32,
    pub block_length: f32,
    pub block_height: f32,
    pub block_width: f32,
    pub block_top: f32,
    pub block_xstart_point: f32,
    pub block_xfinish_point: f32,
    pub block_ystart_point: f32,
    pub block_yfinish_point: f32,
    pub bslope: f32,
    pub x_beach_start: f32,
}

/// The floating bodies: `/rigidbody/` (27 variables).
#[derive(Debug, Default, Clone)]
pub struct RigidBodies {
    // /rigidbody/ : per-body arrays 1-based (1..=NUM_FB_MAX)
    pub iopt_FloatingBodies: i32,
    pub num_FB: i32,
    pub nb_FB: Vec<i32>,
    pub x_cyl_min: Vec<f32>,
    pub x_cyl_max: Vec<f32>,
    pub z_cyl_min: Vec<f32>,
    pub z_cyl_max: Vec<f32>,
    pub XcylinderDimension: Vec<f32>,
    pub ZcylinderDimension: Vec<f32>,
    pub bigMass: Vec<f32>,
    pub bigInertiaYY: Vec<f32>,
    pub cylinderDensity: Vec<f32>,
    pub FB_SpecificWeight: Vec<f32>,
    pub bigU: Vec<f32>,
    pub bigW: Vec<f32>,
    pub bigOmega: Vec<f32>,
    pub Box_XC: Vec<f32>,
    pub Box_ZC: Vec<f32>,
    pub body_Angle: Vec<f32>,
    pub friction_coeff: Vec<f32>,
    pub iopt_FloatingObject_type: Vec<i32>,
    pub antiferBottom: Vec<f32>,
    pub antiferTop: Vec<f32>,
    pub Antifer_XRatio: Vec<f32>,
    pub antiferHeight: Vec<f32>,
    pub Antifer_HeightRatio: Vec<f32>,
    pub Antifer_CoG_Z_ratio: Vec<f32>,
}

/// The cell grid of the particles' position check: `/posCheck/` (20 variables).
#[derive(Debug, Default, Clone)]
pub struct PosCheck {
    // /posCheck/ : nc(cell) and ibox(cell, k) are 1-based; grown as needed
    pub ncall1: i32,
    pub ncall2: i32,
    pub ncall3: i32,
    pub ncall4: i32,
    pub ncall5: i32,
    pub ncall6: i32,
    pub ncall7: i32,
    pub ncall8: i32,
    pub ncall9: i32,
    pub ncall10: i32,
    pub four_h: f32,
    pub ncx: i32,
    pub ncy: i32,
    pub ncz: i32,
    pub nsheet: i32,
    pub nc: Vec<i32>,
    pub one_over_2h: f32,
    pub ibox: Vec<Vec<i32>>,
    pub xGC_min: f32,
    pub zGC_min: f32,
}

/// COMMON blocks of `common.gen2D`, in eight parts (each part's doc names its
/// blocks; inside a part every variable keeps its Fortran name).
#[derive(Debug, Default, Clone)]
pub struct Common {
    pub part: Particles,
    pub clock: Clock,
    pub domain: Domain,
    pub phys: Physics,
    pub normals: Normals,
    pub moving: Moving,
    pub rigid: RigidBodies,
    pub check: PosCheck,
}

impl Common {
    /// Zero-initialised state with the fixed-size tables allocated.
    pub fn new() -> Self {
        Common {
            domain: Domain::new(),
            moving: Moving::new(),
            rigid: RigidBodies::new(),
            ..Default::default()
        }
    }

    /// Make particle index `n` (1-based) valid in every particle array.
    pub fn ensure_particle(&mut self, n: usize) {
        self.part.ensure(n);
    }

    /// Make boundary index `n` (1-based) valid in the normals arrays.
    pub fn ensure_boundary(&mut self, n: usize) {
        self.normals.ensure(n);
    }
}

impl Domain {
    /// The trapezoids' corner tables (1-based, up to two trapezoids).
    fn new() -> Self {
        Domain {
            x_trapezoid: vec![[0.0; 5]; 3],
            z_trapezoid: vec![[0.0; 5]; 3],
            ..Default::default()
        }
    }
}

impl Moving {
    /// The wavemaker's frequency tables (1-based, 100 frequencies as in the
    /// original).
    fn new() -> Self {
        Moving {
            Period: vec![0.0; 101],
            A_wavemaker: vec![0.0; 101],
            Phase: vec![0.0; 101],
            twinitial: vec![0.0; 101],
            ..Default::default()
        }
    }
}

impl RigidBodies {
    /// The per-body arrays, 1-based up to the original's fixed count.
    fn new() -> Self {
        let fb = NUM_FB_MAX + 1;
        RigidBodies {
            nb_FB: vec![0; fb],
            x_cyl_min: vec![0.0; fb],
            x_cyl_max: vec![0.0; fb],
            z_cyl_min: vec![0.0; fb],
            z_cyl_max: vec![0.0; fb],
            XcylinderDimension: vec![0.0; fb],
            ZcylinderDimension: vec![0.0; fb],
            bigMass: vec![0.0; fb],
            bigInertiaYY: vec![0.0; fb],
            cylinderDensity: vec![0.0; fb],
            FB_SpecificWeight: vec![0.0; fb],
            bigU: vec![0.0; fb],
            bigW: vec![0.0; fb],
            bigOmega: vec![0.0; fb],
            Box_XC: vec![0.0; fb],
            Box_ZC: vec![0.0; fb],
            body_Angle: vec![0.0; fb],
            friction_coeff: vec![0.0; fb],
            iopt_FloatingObject_type: vec![0; fb],
            antiferBottom: vec![0.0; fb],
            antiferTop: vec![0.0; fb],
            Antifer_XRatio: vec![0.0; fb],
            antiferHeight: vec![0.0; fb],
            Antifer_HeightRatio: vec![0.0; fb],
            Antifer_CoG_Z_ratio: vec![0.0; fb],
            ..Default::default()
        }
    }
}

impl Particles {
    /// Make particle index `n` (1-based) valid in every particle array.
    fn ensure(&mut self, n: usize) {
        if self.xp.len() <= n {
            let len = (n + 1).max(self.xp.len() * 2);
            self.xp.resize(len, 0.0);
            self.zp.resize(len, 0.0);
            self.up.resize(len, 0.0);
            self.wp.resize(len, 0.0);
            self.rhop.resize(len, 0.0);
            self.p.resize(len, 0.0);
            self.pm.resize(len, 0.0);
            self.cs.resize(len, 0.0);
            self.TEp.resize(len, 0.0);
        }
    }
}

impl Normals {
    /// Make boundary index `n` (1-based) valid in the normals arrays.
    fn ensure(&mut self, n: usize) {
        if self.xnb.len() <= n {
            let len = (n + 1).max(self.xnb.len() * 2);
            self.xnb.resize(len, 0.0);
            self.znb.resize(len, 0.0);
            self.iBP_Pointer_Info.resize(len, [0; 5]);
            self.BP_xz_Data.resize(len, [0.0; 3]);
        }
    }
}

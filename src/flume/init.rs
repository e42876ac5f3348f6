//! The commented description `sphysics flume init` writes: every key with its default and what it
//! means.

use super::*;

/// The flume description file with every default and what it means.
pub fn init_text() -> String {
    let d = Flume::default();
    let p = &d.paddle;
    let s = &d.structure;
    let r = Regular::default();
    let mut t = format!(
        r#"# The AAU wave flume (Appendix C of the seed thesis), for `sphysics flume build`.
# Every key is optional: a missing key takes the value written here.
# Lengths in metres, times in seconds. x runs along the flume from the left end
# of the domain (behind the paddle) toward the structure, z up from the bed.
# Values marked "inferred" are not given by the thesis and were chosen here.

dx = {dx:?}            # particle spacing (dx = dz); the thesis used 0.01
depth = {depth:?}         # still-water depth (inferred; the platform at 0.45 is above it)
tmax = {tmax:?}          # simulated time
out = {out:?}            # interval between output frames
dt = {dt:?}           # initial time step (the step is variable)
cfl = {cfl:?}            # CFL number
h_coefficient = {hc:?}  # h = h_coefficient * sqrt(dx^2 + dz^2)
sound_coefficient = {sc:?}  # coefficient of the speed of sound
probe_rate = {pr:?}   # samples per second of the gauges and transducers

[paddle]
# The paddle motion: a position series (displacements from x, in m), or
# regular waves designed with Biesel's transfer function.
# Give one of the two; with neither, the regular waves shown are made.
# series = "paddle.txt"   # one column at `rate`, or two columns: time, x
# regular = {{ height = {rh:?}, period = {rp:?}, ramp = {rr:?} }}   # inferred wave
rate = {rate:?}     # samples per second of a one-column series (and of the designed one)
x = {px:?}           # rest position of the paddle from the left end (inferred)
distance = {pd:?}   # paddle to wall ("approximately 17 m")
top = {pt:?}         # height of the paddle: no water spills behind it (inferred)

[structure]
kind = "{kind}"           # "aau": the thesis's toe, wall and platform; "wall": a plain vertical
                       # wall from the bed to platform_level (toe and platform lengths 0)
toe_length = {tl:?}       # the toe of pebbles (stones about 20 mm)
toe_height = {th:?}       # inferred
toe_crest = {tc:?}        # flat top of the toe in front of the wall (inferred)
platform_level = {pl:?}   # underside of the platform above the bed
platform_length = {plen:?}  # how far the platform reaches out from the wall (inferred)
thickness = {thk:?}       # wall and platform (20 mm plywood)

[numerics]
# What the case runs with. The mode and density diffusion go to the case's
# NUMERICS file, which sphysics2d reads (--fast / --faithful choose the mode
# over it); the viscosity and the walls go to the generator (INDAT). The
# defaults come from a measured wave-height study (docs/flume.md); the
# seed's numerics: boundary = "repulsive", viscosity = "laminar_sps".
mode = "{mode}"         # "fast" or "faithful" (the original's numerics, byte for byte)
density_diffusion = {dd:?}  # delta of Molteni & Colagrossi (2009), 0 to 1; 0: off; fast mode only
                          # (left out: 0.1 with the dynamic boundary in fast mode, else 0)
density_diffusion_hydrostatic = {ddh}  # the hydrostatic-corrected form (Fourtakas et al. 2019)
wall_pressure = "{wp}"  # the dynamic boundary's pressure: "continuity" (Dalrymple & Knio 2001)
                       # or "extrapolated" from the fluid (Adami et al. 2012); fast mode only
density_filter_hydrostatic = {dfh}  # the Shepard filter of the density's departure from the
                       # hydrostatic profile (docs/flume.md); fast mode only
boundary_viscosity_factor = {bvf:?}  # the viscosity between water and the dynamic boundary, times
                       # this (0: no friction at the bed and walls); fast mode only
                       # (left out: 0 with the dynamic boundary in fast mode, else 1)
settle_time = {st:?}  # s of a damped start: the water settles at rest, then the paddle
                       # starts; fast mode only (left out: 0.3 with the dynamic boundary in
                       # fast mode, else 0)
viscosity = "{visc}"  # "laminar_sps" (the seed's), "laminar" or "artificial"
alpha = {alpha:?}        # alpha of the artificial viscosity (Monaghan 1992)
nu = {nu:?}          # nu of the laminar viscosities, m^2/s
wall_viscosity = {wv:?}  # friction of the repulsive-force walls (Monaghan & Kos 1999)
boundary = "{bc}"  # "repulsive" (Monaghan & Kos 1999, the seed's) or "dynamic" (Dalrymple & Knio 2001)
kernel = "{kernel}"   # "cubic" (Monaghan & Lattanzio 1985, the seed's), "wendland" (Wendland 1995), "quadratic", "gaussian"

# Wave gauges of Table C.3; position = distance from the wall toward the paddle.
"#,
        mode = if d.numerics.mode == numerics::Mode::Fast {
            "fast"
        } else {
            "faithful"
        },
        dd = d.numerics.density_diffusion,
        ddh = d.numerics.density_diffusion_hydrostatic,
        wp = d.numerics.wall_pressure.name(),
        dfh = d.numerics.density_filter_hydrostatic,
        bvf = d.numerics.boundary_viscosity_factor,
        st = d.numerics.settle_time,
        visc = match d.numerics.viscosity {
            Viscosity::Artificial => "artificial",
            Viscosity::Laminar => "laminar",
            Viscosity::LaminarSps => "laminar_sps",
        },
        alpha = d.numerics.alpha,
        nu = d.numerics.nu,
        wv = d.numerics.wall_viscosity,
        bc = match d.numerics.boundary {
            Boundary::Repulsive => "repulsive",
            Boundary::Dynamic => "dynamic",
        },
        kernel = match d.numerics.kernel {
            KernelKind::Gaussian => "gaussian",
            KernelKind::Quadratic => "quadratic",
            KernelKind::Cubic => "cubic",
            KernelKind::Wendland => "wendland",
        },
        dx = d.dx,
        depth = d.depth,
        tmax = d.tmax,
        out = d.out,
        dt = d.dt,
        cfl = d.cfl,
        hc = d.h_coefficient,
        sc = d.sound_coefficient,
        pr = d.probe_rate,
        rh = r.height,
        rp = r.period,
        rr = r.ramp,
        rate = p.rate,
        px = p.x,
        pd = p.distance,
        pt = p.top,
        kind = s.kind,
        tl = s.toe_length,
        th = s.toe_height,
        tc = s.toe_crest,
        pl = s.platform_level,
        plen = s.platform_length,
        thk = s.thickness,
    );
    for g in &d.gauge {
        t.push_str(&format!(
            "[[gauge]]\nname = \"{}\"\nposition = {:?}\n\n",
            g.name, g.position
        ));
    }
    t.push_str(
        "# Pressure transducers of Table C.2: row AA (diameter 19 mm) and row BB (8 mm).\n\
         # On the wall: level above the bed. Under the platform: distance from the wall\n\
         # (inferred; the thesis gives only their order, nearest the wall first).\n",
    );
    for x in &d.transducer {
        if x.on == "wall" {
            t.push_str(&format!(
                "[[transducer]]\nname = \"{}\"\non = \"wall\"\nlevel = {:?}\ndiameter = {:?}\n\n",
                x.name, x.level, x.diameter
            ));
        } else {
            t.push_str(&format!(
                "[[transducer]]\nname = \"{}\"\non = \"platform\"\ndistance = {:?}\ndiameter = {:?}\n\n",
                x.name, x.distance, x.diameter
            ));
        }
    }
    t
}

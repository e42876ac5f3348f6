//! getdata's kernel constants: pi, the multiples of h and each kernel's constants.

use super::*;

/// getdata's constants of the Gaussian kernel (kernel_gaussian_2D), the
/// filter's kernel value at 0 (`adh`) and, where the original logs it, 1/W(dx).
pub(super) fn gaussian_constants(
    kern: &mut Kern,
    adh: &mut f32,
    pi: f32,
    io: &mut Io,
) -> Result<()> {
    let gauss = 1.0f32;
    let gauss2 = gauss * gauss;
    kern.a1 = 1.0 / pi;
    kern.a2 = kern.a1 / (kern.h * kern.h);
    kern.aa = kern.a1 / (kern.h * kern.h * kern.h);
    *adh = kern.a2;
    kern.f1 = -2.0 * kern.aa / gauss2;
    io.log(&[Item::S("Gaussian kernel")])?;
    io.log(&[Item::R4(kern.a2), Item::R4(kern.f1)])?;
    let deltap2 = 0.5f32;
    let Wdeltap = kern.a2 * (-deltap2 / gauss2).exp();
    kern.od_Wdeltap = 1.0 / Wdeltap;
    io.log(&[Item::R4(kern.od_Wdeltap)])?;
    Ok(())
}

/// getdata's constants of the quadratic kernel, the filter's kernel value at 0
/// (`adh`) and, where the original logs it, 1/W(dx).
pub(super) fn quadratic_constants(
    kern: &mut Kern,
    adh: &mut f32,
    pi: f32,
    io: &mut Io,
) -> Result<()> {
    kern.a1 = 10.0 / (pi * 7.0);
    kern.a2 = kern.a1 / kern.h2;
    kern.aa = kern.a1 / (kern.h2 * kern.h);
    kern.b1 = 21.0 * kern.a2 / 20.0;
    kern.e1 = 21.0 * kern.aa / 20.0;
    *adh = kern.b1;
    io.log(&[Item::S("Quadratic Kernel"), Item::R4(kern.aa)])?;
    io.log(&[Item::S("b1,e1 "), Item::R4(kern.b1), Item::R4(kern.e1)])?;
    Ok(())
}

/// getdata's constants of the cubic spline, the filter's kernel value at 0
/// (`adh`) and, where the original logs it, 1/W(dx).
pub(super) fn cubic_constants(kern: &mut Kern, adh: &mut f32, pi: f32, io: &mut Io) -> Result<()> {
    kern.a1 = 10.0 / (pi * 7.0);
    kern.a2 = kern.a1 / kern.h2;
    kern.aa = kern.a1 / (kern.h2 * kern.h);
    *adh = kern.a2;
    kern.a24 = 0.25 * kern.a2;
    kern.c1 = -3.0 * kern.aa;
    kern.d1 = 9.0 * kern.aa / 4.0;
    kern.c2 = -3.0 * kern.aa / 4.0;
    io.log(&[
        Item::S("cubic spline"),
        Item::R4(kern.aa),
        Item::R4(kern.a24),
    ])?;
    io.log(&[Item::R4(kern.c1), Item::R4(kern.a2), Item::R4(kern.d1)])?;
    let deltap = 1.0f32 / 1.5;
    let Wdeltap = kern.a2 * (1.0 - 1.5 * deltap * deltap + 0.75 * deltap * deltap * deltap);
    kern.od_Wdeltap = 1.0 / Wdeltap;
    io.log(&[Item::R4(kern.od_Wdeltap)])?;
    Ok(())
}

/// getdata's constants of the Wendland kernel, the filter's kernel value at 0
/// (`adh`) and, where the original logs it, 1/W(dx).
pub(super) fn wendland_constants(kern: &mut Kern, adh: &mut f32, io: &mut Io) -> Result<()> {
    kern.Awen = 0.557 / kern.h2;
    kern.Bwen = -2.7852 / (kern.h2 * kern.h);
    *adh = kern.Awen;
    io.log(&[Item::S("Wendland kernel")])?;
    io.log(&[Item::R4(kern.Awen), Item::R4(kern.Bwen)])?;
    let deltap = 0.5f32;
    // (1-deltap*0.5)**4.0 is a real exponent: powf.
    let Wdeltap = kern.Awen
        * crate::fortran::intrinsics::powr32(1.0 - deltap * 0.5, 4.0)
        * (2.0 * deltap + 1.0);
    kern.od_Wdeltap = 1.0 / Wdeltap;
    io.log(&[Item::R4(kern.od_Wdeltap)])?;
    Ok(())
}

/// pi, the multiples of h and the constants of the chosen kernel.
pub(super) fn kernel_constants(
    kern: &mut Kern,
    filter: &mut Filters,
    phys: &mut Physics,
    io: &mut Io,
) -> Result<()> {
    // pi = 4.d0*datan(1.d0), stored in a REAL(4).
    kern.pi = (4.0f64 * 1.0f64.atan()) as f32;
    kern.twopi = 2.0 * kern.pi;

    io.log(&[Item::S(" ")])?;
    io.log(&[Item::S(" -- Kernel Information --")])?;
    io.log(&[Item::S("Kernel Choice = "), Item::I(phys.i_kernel)])?;
    io.log(&[Item::S(" ")])?;

    kern.two_h = 2.0 * kern.h;
    kern.four_h = 4.0 * kern.h;
    kern.six_h = 6.0 * kern.h;
    kern.h_over_100 = 0.01 * kern.h;
    kern.h_over_1000 = 0.001 * kern.h;

    kern.h2 = kern.h * kern.h;
    kern.fourh2 = 4.0 * kern.h2;

    let (pi, adh) = (kern.pi, &mut filter.adh);
    match phys.i_kernel {
        1 => gaussian_constants(kern, adh, pi, io)?,
        2 => quadratic_constants(kern, adh, pi, io)?,
        3 => cubic_constants(kern, adh, pi, io)?,
        5 => wendland_constants(kern, adh, io)?,
        _ => unreachable!("kernel validated by Options::select"),
    }

    phys.eta = 0.1 * kern.h;
    phys.eta2 = phys.eta * phys.eta;
    Ok(())
}

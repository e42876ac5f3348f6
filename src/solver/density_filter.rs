//! Density re-initialisation: densityFilter_Shepard_2D (with ac_Shepard_2D,
//! pre_self/pre_celij_Shepard_2D), densityFilter_MLS_2D (with ac_MLS_2D,
//! pre_self/pre_celij_MLS_2D, LU_decomposition_2D), densityFilter_NONE_2D.

use super::calculations::equation_of_state;
use super::common::{Common, Filters, Kern, Particles, Physics};
use super::kernels::Kernel;
use super::output::Io;
use super::parameters::DensityFilter;
use super::real::Real;
use super::sweep::{terms, Col, Kinds, Pair, PairKey, PairTerms};
use super::Sph;
use crate::accumulators;
use crate::error::{Error, Result};
use crate::fortran::listwrite::Item;

/// What a density-filter pair adds for particles i and j, from W(r): its
/// terms (read from the state) and how each side adds them.
pub(crate) trait FilterPair: Send + Sync + Sized {
    /// The terms of one pair.
    type T<X: Real>: Copy + Send + Sync + 'static;
    /// The arrays the filter's sweep adds to.
    type Acc: Sync;
    /// The Shepard filter's sums (fast mode can take them hydrostatic-corrected:
    /// NUMERICS' `density_filter_hydrostatic`).
    const SHEPARD: bool = false;
    /// The first particle taking part (nstart_MLS / nstart_Shepard).
    fn nstart<X: Real>(c: &Common<X>) -> usize;
    fn take<X: Real>(c: &mut Common<X>) -> Self::Acc;
    fn restore<X: Real>(c: &mut Common<X>, acc: Self::Acc);
    fn terms<X: Real>(c: &Common<X>, i: usize, j: usize, drx: X, drz: X, Wab: f32) -> Self::T<X>;
    /// Add side `side` (0: i, 1: j) of the terms to particle k.
    ///
    /// # Safety
    /// The caller owns index k.
    unsafe fn apply<X: Real>(acc: &Self::Acc, k: usize, side: usize, t: &Self::T<X>);
}

accumulators!(
    /// The Shepard sums.
    ShepardAcc { kern.sum_wab, kern.rhop_sum }
);

/// Port of the pair body of pre_self_Shepard_2D / pre_celij_Shepard_2D.
struct ShepardPair;
impl FilterPair for ShepardPair {
    /// (sum_wab, rhop_sum) terms of i and of j, where the partner counts.
    type T<X: Real> = [Option<(f32, f32)>; 2];
    type Acc = ShepardAcc;
    const SHEPARD: bool = true;
    #[inline(always)]
    fn nstart<X: Real>(c: &Common<X>) -> usize {
        c.filter.nstart_Shepard.max(0) as usize
    }
    fn take<X: Real>(c: &mut Common<X>) -> ShepardAcc {
        ShepardAcc::take(c)
    }
    fn restore<X: Real>(c: &mut Common<X>, acc: ShepardAcc) {
        acc.restore(c)
    }
    #[inline(always)]
    fn terms<X: Real>(c: &Common<X>, i: usize, j: usize, _drx: X, _drz: X, Wab: f32) -> Self::T<X> {
        let ns = c.filter.nstart_Shepard.max(0) as usize;
        let side = |k: usize| {
            if k >= ns {
                Some((Wab * c.filter.pVol[k], c.part.pm[k] * Wab))
            } else {
                None
            }
        };
        [side(j), side(i)]
    }
    #[inline(always)]
    unsafe fn apply<X: Real>(a: &ShepardAcc, k: usize, side: usize, t: &Self::T<X>) {
        if let Some((w, r)) = t[side] {
            *a.sum_wab.at(k) += w;
            *a.rhop_sum.at(k) += r;
        }
    }
}

/// Port of the first sweep of pre_self_MLS_2D / pre_celij_MLS_2D
/// (i_MLS_part = 1): the MLS moment matrices.
struct MlsMatrixPair;

/// One side's moment-matrix terms: A(1,1) in REAL(4), then A(1,2), A(1,3),
/// A(2,2), A(2,3), A(3,3) in REAL(kind_XZ) (the sums rounded back to
/// REAL(4)).
#[derive(Clone, Copy)]
struct MlsSide<X> {
    a00: f32,
    x: [X; 5],
}

impl FilterPair for MlsMatrixPair {
    type T<X: Real> = [MlsSide<X>; 2];
    type Acc = Col<[f32; 6]>;
    #[inline(always)]
    fn nstart<X: Real>(c: &Common<X>) -> usize {
        c.filter.nstart_MLS.max(0) as usize
    }
    fn take<X: Real>(c: &mut Common<X>) -> Self::Acc {
        Col::take(&mut c.filter.A_MLS)
    }
    fn restore<X: Real>(c: &mut Common<X>, acc: Self::Acc) {
        c.filter.A_MLS = acc.into_inner();
    }
    #[inline(always)]
    fn terms<X: Real>(c: &Common<X>, i: usize, j: usize, drx: X, drz: X, Wab: f32) -> Self::T<X> {
        let wab = X::w(Wab);
        let side = |V: f32| {
            let v = X::w(V);
            MlsSide {
                a00: Wab * V,
                x: [
                    drx * wab * v,
                    drz * wab * v,
                    drx * drx * wab * v,
                    drx * drz * wab * v,
                    drz * drz * wab * v,
                ],
            }
        };
        [side(c.filter.pVol[j]), side(c.filter.pVol[i])]
    }
    #[inline(always)]
    unsafe fn apply<X: Real>(acc: &Self::Acc, k: usize, side: usize, t: &Self::T<X>) {
        // The upper triangle: A(1,1), A(1,2), A(1,3), A(2,2), A(2,3),
        // A(3,3) (see `Filters::A_MLS`).
        let a = acc.at(k);
        let t = &t[side];
        a[0] += t.a00;
        // The first moments point from j to i: j's enter with a minus.
        if side == 0 {
            a[1] = (X::w(a[1]) + t.x[0]).r4();
            a[2] = (X::w(a[2]) + t.x[1]).r4();
        } else {
            a[1] = (X::w(a[1]) - t.x[0]).r4();
            a[2] = (X::w(a[2]) - t.x[1]).r4();
        }
        a[3] = (X::w(a[3]) + t.x[2]).r4();
        a[4] = (X::w(a[4]) + t.x[3]).r4();
        a[5] = (X::w(a[5]) + t.x[4]).r4();
    }
}

accumulators!(
    /// The MLS density sums.
    MlsDensityAcc { filter.rhop_sum_MLS }
);

/// Port of the second sweep of pre_self_MLS_2D / pre_celij_MLS_2D
/// (i_MLS_part = 2): the corrected density sums.
struct MlsDensityPair;
impl FilterPair for MlsDensityPair {
    type T<X: Real> = [f32; 2];
    type Acc = MlsDensityAcc;
    #[inline(always)]
    fn nstart<X: Real>(c: &Common<X>) -> usize {
        c.filter.nstart_MLS.max(0) as usize
    }
    fn take<X: Real>(c: &mut Common<X>) -> MlsDensityAcc {
        MlsDensityAcc::take(c)
    }
    fn restore<X: Real>(c: &mut Common<X>, acc: MlsDensityAcc) {
        acc.restore(c)
    }
    #[inline(always)]
    fn terms<X: Real>(c: &Common<X>, i: usize, j: usize, drx: X, drz: X, Wab: f32) -> [f32; 2] {
        let Wab_MLSi = ((X::w(c.filter.beta0_MLS[i])
            + X::w(c.filter.beta1x_MLS[i]) * drx
            + X::w(c.filter.beta1z_MLS[i]) * drz)
            * X::w(Wab))
        .r4();
        let Wab_MLSj = ((X::w(c.filter.beta0_MLS[j])
            - X::w(c.filter.beta1x_MLS[j]) * drx
            - X::w(c.filter.beta1z_MLS[j]) * drz)
            * X::w(Wab))
        .r4();
        [c.part.pm[j] * Wab_MLSi, c.part.pm[i] * Wab_MLSj]
    }
    #[inline(always)]
    unsafe fn apply<X: Real>(a: &MlsDensityAcc, k: usize, side: usize, t: &[f32; 2]) {
        *a.rhop_sum_MLS.at(k) += t[side];
    }
}

/// pre_self_* / pre_celij_* of one filter in the two-phase sweep: the pairs
/// of particles from the filter's first one on.
struct FilterTerms<K, F> {
    ns: usize,
    _t: std::marker::PhantomData<(K, F)>,
}

impl<X: Real, K: Kernel, F: FilterPair> PairTerms<X> for FilterTerms<K, F> {
    type T = Option<F::T<X>>;
    type Acc = F::Acc;
    type G = ();
    fn take(&self, c: &mut Common<X>) -> F::Acc {
        F::take(c)
    }
    fn restore(&self, c: &mut Common<X>, acc: F::Acc) {
        F::restore(c, acc)
    }
    fn new_global(&self) {}
    #[inline(always)]
    fn compute(&self, c: &Common<X>, p: &Pair<X>) -> Option<F::T<X>> {
        let (i, j) = (p.i as usize, p.j as usize);
        if i >= self.ns && j >= self.ns {
            let (Wab, _, _) = K::kernel(c, p.drx, p.drz, p.rr2);
            Some(F::terms(c, i, j, p.drx, p.drz, Wab))
        } else {
            None
        }
    }
    #[inline(always)]
    unsafe fn apply_i(&self, a: &F::Acc, p: &Pair<X>, t: &Option<F::T<X>>) {
        if let Some(t) = t {
            F::apply(a, p.i as usize, 0, t);
        }
    }
    #[inline(always)]
    unsafe fn apply_j(&self, a: &F::Acc, p: &Pair<X>, t: &Option<F::T<X>>) {
        if let Some(t) = t {
            F::apply(a, p.j as usize, 1, t);
        }
    }
    fn global(&self, _g: &mut (), _k: PairKey, _p: &Pair<X>, _t: &Option<F::T<X>>) {}
    fn finish(&self, _c: &mut Common<X>, _gs: Vec<()>) {}
}

impl<X: Real> Sph<X> {
    /// `call densityFilter` (densityFilter_NONE_2D does nothing).
    pub fn density_filter(&mut self) -> Result<()> {
        match self.opt.filter {
            DensityFilter::None => Ok(()),
            DensityFilter::Shepard => self.densityFilter_Shepard(),
            DensityFilter::Mls => self.densityFilter_MLS(),
        }
    }

    /// The sweep of pre_self_* / pre_celij_* of one filter: the pairs of
    /// particles from the filter's first one on.
    ///
    /// In fast mode without a periodic boundary the pairs come from the
    /// Verlet list instead ([`Sph::filter_pairs`]).
    fn filter_sweep<F: FilterPair>(&mut self) {
        let ns = F::nstart(&self.c);
        if self.filter_pairs::<F>(ns) {
            return;
        }
        crate::with_kernel!(self.opt.kernel, K => {
            let p = FilterTerms::<K, F> { ns, _t: std::marker::PhantomData };
            terms(&mut self.c, Kinds::default(), &p, &self.par);
        });
    }

    /// Port of ac_Shepard_2D.
    pub fn ac_Shepard(&mut self) {
        let c = &mut self.c;
        for i in c.bp.nstart.max(1) as usize..=c.phys.np as usize {
            c.kern.sum_wab[i] = 0.0;
            c.kern.rhop_sum[i] = 0.0;
        }
        self.filter_sweep::<ShepardPair>();
    }

    /// Port of densityFilter_Shepard_2D: zeroth-order (Shepard) density
    /// re-initialisation of the fluid.
    pub fn densityFilter_Shepard(&mut self) -> Result<()> {
        self.c.filter.nstart_Shepard = self.c.phys.nbp1;
        self.ac_Shepard();
        let eos = self.opt.eos;
        let c = &mut self.c;
        for i in c.filter.nstart_Shepard.max(1) as usize..=c.phys.np as usize {
            c.kern.sum_wab[i] += c.filter.adh * c.part.pm[i] / c.part.rhop[i];
            c.kern.rhop_sum[i] += c.filter.adh * c.part.pm[i];
            c.part.rhop[i] = c.kern.rhop_sum[i] / c.kern.sum_wab[i];
            c.filter.pVol[i] = c.part.pm[i] / c.part.rhop[i];
            let (p, cs) = equation_of_state(c, eos, c.part.rhop[i], c.part.TEp[i]);
            c.part.p[i] = p;
            c.part.cs[i] = cs;
        }
        Ok(())
    }

    /// Port of ac_MLS_2D (the sweep of part `i_MLS_part`).
    pub fn ac_MLS(&mut self) {
        if self.c.filter.i_MLS_part == 1 {
            self.filter_sweep::<MlsMatrixPair>();
        } else {
            self.filter_sweep::<MlsDensityPair>();
        }
    }

    /// Port of densityFilter_MLS_2D: first-order moving-least-squares
    /// density re-initialisation of the fluid (Colagrossi & Landrini 2003).
    pub fn densityFilter_MLS(&mut self) -> Result<()> {
        let c = &mut self.c;
        // The MLS arrays exist only while the filter runs (see
        // `Filters::alloc_mls`).
        c.filter.alloc_mls(c.phys.np.max(0) as usize + 1);
        mls_clear(&mut c.filter, &mut c.kern, &c.part, &c.phys);
        self.ac_MLS();

        let nstart = self.c.filter.nstart_MLS.max(1) as usize;
        let c = &mut self.c;
        mls_coefficients(&mut c.filter, &c.part, &c.phys, c.clock.itime, &mut self.io)?;

        let c = &mut self.c;
        // The Shepard sums, which the MLS filter clears but never reads:
        // cleared without writing the zeros already there.
        crate::memory::zero_f32(&mut c.kern.sum_wab);
        crate::memory::zero_f32(&mut c.kern.rhop_sum);
        c.filter.i_MLS_part = 2;
        self.ac_MLS();

        let eos = self.opt.eos;
        let c = &mut self.c;
        for i in nstart..=c.phys.np as usize {
            c.filter.rhop_sum_MLS[i] += c.filter.beta0_MLS[i] * c.filter.adh * c.part.pm[i];
            c.part.rhop[i] = c.filter.rhop_sum_MLS[i];
            let (p, cs) = equation_of_state(c, eos, c.part.rhop[i], c.part.TEp[i]);
            c.part.p[i] = p;
            c.part.cs[i] = cs;
        }
        c.filter.free_mls();
        Ok(())
    }
}

/// densityFilter_MLS_2D's correction coefficients (beta0, beta1x, beta1z)
/// of every fluid particle from its moment matrix: the inverse's first
/// column, or for a singular matrix the Shepard weight alone; an empty
/// matrix stops the run (the original's A_MLS_11.eq.0.0). The
/// LU_decomposition locals are kept from particle to particle, as in the
/// original.
fn mls_coefficients<X: Real>(
    filter: &mut Filters,
    part: &Particles<X>,
    phys: &Physics,
    itime: i32,
    io: &mut Io,
) -> Result<()> {
    let mut i_singularMatrix_count = 0;
    let length = 3usize;
    // Locals of densityFilter that LU_decomposition fills in its first
    // call and reads in the second.
    let mut A_LU_equivalent_matrix = [[0f32; 3]; 3];
    let mut b_input_vector = [0f32; 3];
    let mut x_solution = [0f32; 3];
    let mut A_MLS_inverse = [[0f32; 3]; 3];
    let nstart = filter.nstart_MLS.max(1) as usize;
    for i in nstart..=phys.np as usize {
        filter.A_MLS[i][0] += filter.adh * part.pm[i] / part.rhop[i];
        let a = filter.A_MLS[i];
        let A_MLS_11 = a[0];
        // The lower triangle mirrors the upper, as the original copies
        // A(1,2) to A(2,1), A(1,3) to A(3,1) and A(2,3) to A(3,2).
        let A_input_matrix = [[a[0], a[1], a[2]], [a[1], a[3], a[4]], [a[2], a[4], a[5]]];
        let mut i_Singular = 0;
        LU_decomposition(
            &A_input_matrix,
            &b_input_vector,
            length,
            &mut A_LU_equivalent_matrix,
            1,
            &mut i_Singular,
            &mut x_solution,
        );
        if i_Singular > 0 {
            if A_MLS_11 == 0.0 {
                io.log(&[Item::S("A_MLS_11.eq.0.0")])?;
                return Err(Error::file(
                    "sph.out",
                    format!(
                        "MLS density filter: empty moment matrix for particle {} at step {}",
                        i, itime
                    ),
                ));
            }
            i_singularMatrix_count += 1;
            filter.beta0_MLS[i] = 1.0 / A_MLS_11;
            filter.beta1x_MLS[i] = 0.0;
            filter.beta1z_MLS[i] = 0.0;
        } else {
            invert_by_columns(
                &A_input_matrix,
                &mut A_LU_equivalent_matrix,
                &mut b_input_vector,
                &mut x_solution,
                &mut A_MLS_inverse,
            );
            filter.beta0_MLS[i] = A_MLS_inverse[0][0];
            filter.beta1x_MLS[i] = A_MLS_inverse[1][0];
            filter.beta1z_MLS[i] = A_MLS_inverse[2][0];
        }
    }
    let _ = i_singularMatrix_count;
    Ok(())
}

/// densityFilter_MLS_2D's start: the fluid's volumes, its sums and moment
/// matrices cleared, and the MLS sweep set to its first part.
fn mls_clear<X: Real>(filter: &mut Filters, kern: &mut Kern, part: &Particles<X>, phys: &Physics) {
    filter.nstart_MLS = phys.nbp1;
    let lo = filter.nstart_MLS.max(1) as usize;
    let fluid = lo..(phys.np.max(0) as usize + 1).max(lo);
    // The Shepard sums are cleared as the original does, without writing
    // the zeros already there (the MLS filter never reads them).
    crate::memory::zero_f32(&mut (*kern.sum_wab)[fluid.clone()]);
    crate::memory::zero_f32(&mut (*kern.rhop_sum)[fluid.clone()]);
    for i in fluid {
        filter.pVol[i] = part.pm[i] / part.rhop[i];
        filter.rhop_sum_MLS[i] = 0.0;
        filter.A_MLS[i] = [0.0; 6];
    }
    filter.i_MLS_part = 1;
}

/// densityFilter_MLS_2D: the inverse of a particle's moment matrix, column
/// by column from its LU factors (LU_decomposition's second step with each
/// unit vector); the factors, the right-hand side and the solution are the
/// routine's locals, kept from particle to particle as in the original.
fn invert_by_columns(
    A_input_matrix: &[[f32; 3]; 3],
    A_LU_equivalent_matrix: &mut [[f32; 3]; 3],
    b_input_vector: &mut [f32; 3],
    x_solution: &mut [f32; 3],
    A_MLS_inverse: &mut [[f32; 3]; 3],
) {
    let mut i_Singular = 0;
    for jj in 0..3 {
        *b_input_vector = [0.0; 3];
        b_input_vector[jj] = 1.0;
        LU_decomposition(
            A_input_matrix,
            b_input_vector,
            3,
            A_LU_equivalent_matrix,
            2,
            &mut i_Singular,
            x_solution,
        );
        for ii in 0..3 {
            A_MLS_inverse[ii][jj] = x_solution[ii];
        }
    }
}

/// Port of LU_decomposition_2D: step 1 builds the LU form of A (or flags it
/// singular), step 2 solves A x = b with it. Matrices are `[row][col]`.
pub fn LU_decomposition(
    A_input_matrix: &[[f32; 3]; 3],
    b_input_vector: &[f32; 3],
    length: usize,
    A_LU_equivalent_matrix: &mut [[f32; 3]; 3],
    i_MLS_step: i32,
    i_Singular: &mut i32,
    x_solution: &mut [f32; 3],
) {
    if i_MLS_step == 1 {
        *i_Singular = i32::from(badly_scaled(A_input_matrix, length));
        if *i_Singular < 1 {
            let (L_matrix, U_matrix) = crout(A_input_matrix, length);
            let mut al_min = 1.0e8f32;
            let mut al_max = -1.0e8f32;
            for iii in 0..length {
                if L_matrix[iii][iii] > al_max {
                    al_max = L_matrix[iii][iii];
                }
                if L_matrix[iii][iii] < al_min {
                    al_min = L_matrix[iii][iii];
                }
            }
            if al_min.abs() < 1e-14f32 * al_max.abs() {
                *i_Singular = 1;
            }
            for iii in 0..length {
                for jjj in iii + 1..length {
                    A_LU_equivalent_matrix[iii][jjj] = U_matrix[iii][jjj];
                }
                for jjj in 0..=iii {
                    A_LU_equivalent_matrix[iii][jjj] = L_matrix[iii][jjj];
                }
            }
        }
    } else {
        lu_solve(A_LU_equivalent_matrix, b_input_vector, length, x_solution);
    }
}

/// LU_decomposition_2D's first test: A is singular when its largest
/// element or its smallest row sum (of magnitudes) is below the tolerance.
#[inline]
fn badly_scaled(A_input_matrix: &[[f32; 3]; 3], length: usize) -> bool {
    let TOL_REAL = 1.0e-8f32;
    let TOL_DBLE = 1.0e-16f32;
    let mut amax_Aij = 0f32;
    let mut row_sum_min = 10.0e8f32;
    for iii in 0..length {
        let mut row_sum = 0f32;
        for jjj in 0..length {
            let A_temp_ij_abs = A_input_matrix[iii][jjj].abs();
            row_sum += A_temp_ij_abs;
            if A_temp_ij_abs > amax_Aij {
                amax_Aij = A_temp_ij_abs;
            }
        }
        if row_sum < row_sum_min {
            row_sum_min = row_sum;
        }
    }
    amax_Aij < TOL_REAL || row_sum_min < TOL_DBLE
}

/// LU_decomposition_2D's factors by Crout's method: L lower triangular, U
/// upper with a unit diagonal.
#[inline]
fn crout(A_input_matrix: &[[f32; 3]; 3], length: usize) -> ([[f32; 3]; 3], [[f32; 3]; 3]) {
    let mut L_matrix = [[0f32; 3]; 3];
    let mut U_matrix = [[0f32; 3]; 3];
    for iii in 0..length {
        L_matrix[iii][0] = A_input_matrix[iii][0];
    }
    for jjj in 0..length {
        U_matrix[0][jjj] = A_input_matrix[0][jjj] / L_matrix[0][0];
    }
    for jjj in 1..length {
        for iii in jjj..length {
            let mut sum_temp = 0f32;
            for kkk in 0..jjj {
                sum_temp += L_matrix[iii][kkk] * U_matrix[kkk][jjj];
            }
            L_matrix[iii][jjj] = A_input_matrix[iii][jjj] - sum_temp;
        }
        U_matrix[jjj][jjj] = 1.0;
        for iii in jjj + 1..length {
            let mut sum_temp = 0f32;
            for kkk in 0..jjj {
                sum_temp += L_matrix[jjj][kkk] * U_matrix[kkk][iii];
            }
            U_matrix[jjj][iii] = (A_input_matrix[jjj][iii] - sum_temp) / L_matrix[jjj][jjj];
        }
    }
    (L_matrix, U_matrix)
}

/// LU_decomposition_2D's second step: A x = b solved with the stored
/// factors, forwards through L, then backwards through U.
#[inline]
fn lu_solve(
    A_LU_equivalent_matrix: &[[f32; 3]; 3],
    b_input_vector: &[f32; 3],
    length: usize,
    x_solution: &mut [f32; 3],
) {
    *x_solution = [0.0; 3];
    let mut y_solution = [0f32; 3];
    y_solution[0] = b_input_vector[0] / A_LU_equivalent_matrix[0][0];
    for iii in 1..length {
        let mut sum_Lijyj = 0f32;
        for jjj in 0..iii {
            sum_Lijyj += A_LU_equivalent_matrix[iii][jjj] * y_solution[jjj];
        }
        y_solution[iii] = (b_input_vector[iii] - sum_Lijyj) / A_LU_equivalent_matrix[iii][iii];
    }
    x_solution[length - 1] = y_solution[length - 1];
    for iii in (0..length - 1).rev() {
        let mut sum_Uijxj = 0f32;
        for jjj in iii + 1..length {
            sum_Uijxj += A_LU_equivalent_matrix[iii][jjj] * x_solution[jjj];
        }
        x_solution[iii] = y_solution[iii] - sum_Uijxj;
    }
}

//! Density re-initialisation: densityFilter_Shepard_2D (with ac_Shepard_2D,
//! pre_self/pre_celij_Shepard_2D), densityFilter_MLS_2D (with ac_MLS_2D,
//! pre_self/pre_celij_MLS_2D, LU_decomposition_2D), densityFilter_NONE_2D.
#![allow(non_snake_case)]

use super::calculations::equation_of_state;
use super::common::Common;
use super::kernels::Kernel;
use super::parameters::DensityFilter;
use super::real::Real;
use super::sweep::{pair_list, serial, Kinds};
use super::Sph;
use crate::error::{Error, Result};
use crate::fortran::listwrite::Item;

/// What a density-filter pair does with W(r) for particles i and j.
trait FilterPair {
    /// The first particle taking part (nstart_MLS / nstart_Shepard).
    fn nstart<X: Real>(c: &Common<X>) -> usize;
    fn pair<X: Real>(c: &mut Common<X>, i: usize, j: usize, drx: X, drz: X, Wab: f32);
}

/// Port of the pair body of pre_self_Shepard_2D / pre_celij_Shepard_2D.
struct ShepardPair;
impl FilterPair for ShepardPair {
    #[inline(always)]
    fn nstart<X: Real>(c: &Common<X>) -> usize {
        c.nstart_Shepard.max(0) as usize
    }
    #[inline(always)]
    fn pair<X: Real>(c: &mut Common<X>, i: usize, j: usize, _drx: X, _drz: X, Wab: f32) {
        let ns = c.nstart_Shepard.max(0) as usize;
        if j >= ns {
            let V_j = c.pVol[j];
            c.sum_wab[i] += Wab * V_j;
            c.rhop_sum[i] += c.pm[j] * Wab;
        }
        if i >= ns {
            let V_i = c.pVol[i];
            c.sum_wab[j] += Wab * V_i;
            c.rhop_sum[j] += c.pm[i] * Wab;
        }
    }
}

/// Port of the first sweep of pre_self_MLS_2D / pre_celij_MLS_2D
/// (i_MLS_part = 1): the MLS moment matrices.
struct MlsMatrixPair;
impl FilterPair for MlsMatrixPair {
    #[inline(always)]
    fn nstart<X: Real>(c: &Common<X>) -> usize {
        c.nstart_MLS.max(0) as usize
    }
    #[inline(always)]
    fn pair<X: Real>(c: &mut Common<X>, i: usize, j: usize, drx: X, drz: X, Wab: f32) {
        let V_j = c.pVol[j];
        let V_i = c.pVol[i];
        let wab = X::w(Wab);
        let (vj, vi) = (X::w(V_j), X::w(V_i));
        let a = &mut c.A_MLS[i];
        a[0][0] += Wab * V_j;
        a[0][1] = (X::w(a[0][1]) + drx * wab * vj).r4();
        a[0][2] = (X::w(a[0][2]) + drz * wab * vj).r4();
        a[1][1] = (X::w(a[1][1]) + drx * drx * wab * vj).r4();
        a[1][2] = (X::w(a[1][2]) + drx * drz * wab * vj).r4();
        a[2][2] = (X::w(a[2][2]) + drz * drz * wab * vj).r4();
        let a = &mut c.A_MLS[j];
        a[0][0] += Wab * V_i;
        a[0][1] = (X::w(a[0][1]) - drx * wab * vi).r4();
        a[0][2] = (X::w(a[0][2]) - drz * wab * vi).r4();
        a[1][1] = (X::w(a[1][1]) + drx * drx * wab * vi).r4();
        a[1][2] = (X::w(a[1][2]) + drx * drz * wab * vi).r4();
        a[2][2] = (X::w(a[2][2]) + drz * drz * wab * vi).r4();
    }
}

/// Port of the second sweep of pre_self_MLS_2D / pre_celij_MLS_2D
/// (i_MLS_part = 2): the corrected density sums.
struct MlsDensityPair;
impl FilterPair for MlsDensityPair {
    #[inline(always)]
    fn nstart<X: Real>(c: &Common<X>) -> usize {
        c.nstart_MLS.max(0) as usize
    }
    #[inline(always)]
    fn pair<X: Real>(c: &mut Common<X>, i: usize, j: usize, drx: X, drz: X, Wab: f32) {
        let Wab_MLSi =
            ((X::w(c.beta0_MLS[i]) + X::w(c.beta1x_MLS[i]) * drx + X::w(c.beta1z_MLS[i]) * drz)
                * X::w(Wab))
            .r4();
        let Wab_MLSj =
            ((X::w(c.beta0_MLS[j]) - X::w(c.beta1x_MLS[j]) * drx - X::w(c.beta1z_MLS[j]) * drz)
                * X::w(Wab))
            .r4();
        c.rhop_sum_MLS[i] += c.pm[j] * Wab_MLSi;
        c.rhop_sum_MLS[j] += c.pm[i] * Wab_MLSj;
    }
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
    fn filter_sweep<F: FilterPair>(&mut self) {
        let pairs = pair_list(&self.c, Kinds::default(), &self.par);
        let ns = F::nstart(&self.c);
        crate::with_kernel!(self.opt.kernel, K => {
            serial(&mut self.c, &pairs, |c, p| {
                let (i, j) = (p.i as usize, p.j as usize);
                if i >= ns && j >= ns {
                    let (Wab, _, _) = K::kernel(c, p.drx, p.drz, p.rr2);
                    F::pair(c, i, j, p.drx, p.drz, Wab);
                }
            });
        });
    }

    /// Port of ac_Shepard_2D.
    pub fn ac_Shepard(&mut self) {
        let c = &mut self.c;
        for i in c.nstart.max(1) as usize..=c.np as usize {
            c.sum_wab[i] = 0.0;
            c.rhop_sum[i] = 0.0;
        }
        self.filter_sweep::<ShepardPair>();
    }

    /// Port of densityFilter_Shepard_2D: zeroth-order (Shepard) density
    /// re-initialisation of the fluid.
    pub fn densityFilter_Shepard(&mut self) -> Result<()> {
        self.c.nstart_Shepard = self.c.nbp1;
        self.ac_Shepard();
        let eos = self.opt.eos;
        let c = &mut self.c;
        for i in c.nstart_Shepard.max(1) as usize..=c.np as usize {
            c.sum_wab[i] += c.adh * c.pm[i] / c.rhop[i];
            c.rhop_sum[i] += c.adh * c.pm[i];
            c.rhop[i] = c.rhop_sum[i] / c.sum_wab[i];
            c.pVol[i] = c.pm[i] / c.rhop[i];
            let (p, cs) = equation_of_state(c, eos, c.rhop[i], c.TEp[i]);
            c.p[i] = p;
            c.cs[i] = cs;
        }
        Ok(())
    }

    /// Port of ac_MLS_2D (the sweep of part `i_MLS_part`).
    pub fn ac_MLS(&mut self) {
        if self.c.i_MLS_part == 1 {
            self.filter_sweep::<MlsMatrixPair>();
        } else {
            self.filter_sweep::<MlsDensityPair>();
        }
    }

    /// Port of densityFilter_MLS_2D: first-order moving-least-squares
    /// density re-initialisation of the fluid (Colagrossi & Landrini 2003).
    pub fn densityFilter_MLS(&mut self) -> Result<()> {
        let c = &mut self.c;
        c.nstart_MLS = c.nbp1;
        for i in c.nstart_MLS.max(1) as usize..=c.np as usize {
            c.pVol[i] = c.pm[i] / c.rhop[i];
            c.sum_wab[i] = 0.0;
            c.rhop_sum[i] = 0.0;
            c.rhop_sum_MLS[i] = 0.0;
            c.A_MLS[i] = [[0.0; 3]; 3];
        }
        c.i_MLS_part = 1;
        self.ac_MLS();

        let mut i_singularMatrix_count = 0;
        let length = 3usize;
        // Locals of densityFilter that LU_decomposition fills in its first
        // call and reads in the second.
        let mut A_LU_equivalent_matrix = [[0f32; 3]; 3];
        let mut b_input_vector = [0f32; 3];
        let mut x_solution = [0f32; 3];
        let mut A_MLS_inverse = [[0f32; 3]; 3];
        let nstart = self.c.nstart_MLS.max(1) as usize;
        for i in nstart..=self.c.np as usize {
            let c = &mut self.c;
            c.A_MLS[i][0][0] += c.adh * c.pm[i] / c.rhop[i];
            let A_MLS_11 = c.A_MLS[i][0][0];
            c.A_MLS[i][1][0] = c.A_MLS[i][0][1];
            c.A_MLS[i][2][0] = c.A_MLS[i][0][2];
            c.A_MLS[i][2][1] = c.A_MLS[i][1][2];
            let A_input_matrix = c.A_MLS[i];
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
                    self.io.log(&[Item::S("A_MLS_11.eq.0.0")])?;
                    return Err(Error::file(
                        "sph.out",
                        format!(
                            "MLS density filter: empty moment matrix for particle {} at step {}",
                            i, self.c.itime
                        ),
                    ));
                }
                i_singularMatrix_count += 1;
                let c = &mut self.c;
                c.beta0_MLS[i] = 1.0 / A_MLS_11;
                c.beta1x_MLS[i] = 0.0;
                c.beta1z_MLS[i] = 0.0;
            } else {
                for jj in 0..3 {
                    b_input_vector = [0.0; 3];
                    b_input_vector[jj] = 1.0;
                    LU_decomposition(
                        &A_input_matrix,
                        &b_input_vector,
                        length,
                        &mut A_LU_equivalent_matrix,
                        2,
                        &mut i_Singular,
                        &mut x_solution,
                    );
                    for ii in 0..3 {
                        A_MLS_inverse[ii][jj] = x_solution[ii];
                    }
                }
                let c = &mut self.c;
                c.beta0_MLS[i] = A_MLS_inverse[0][0];
                c.beta1x_MLS[i] = A_MLS_inverse[1][0];
                c.beta1z_MLS[i] = A_MLS_inverse[2][0];
            }
        }
        let _ = i_singularMatrix_count;

        let c = &mut self.c;
        c.sum_wab.iter_mut().for_each(|v| *v = 0.0);
        c.rhop_sum.iter_mut().for_each(|v| *v = 0.0);
        c.i_MLS_part = 2;
        self.ac_MLS();

        let eos = self.opt.eos;
        let c = &mut self.c;
        for i in nstart..=c.np as usize {
            c.rhop_sum_MLS[i] += c.beta0_MLS[i] * c.adh * c.pm[i];
            c.rhop[i] = c.rhop_sum_MLS[i];
            let (p, cs) = equation_of_state(c, eos, c.rhop[i], c.TEp[i]);
            c.p[i] = p;
            c.cs[i] = cs;
        }
        Ok(())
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
    let TOL_REAL = 1.0e-8f32;
    let TOL_DBLE = 1.0e-16f32;
    if i_MLS_step == 1 {
        let mut amax_Aij = 0f32;
        let mut row_sum_min = 10.0e8f32;
        *i_Singular = 0;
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
        if amax_Aij < TOL_REAL {
            *i_Singular = 1;
        }
        if row_sum_min < TOL_DBLE {
            *i_Singular = 1;
        }
        if *i_Singular < 1 {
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
}

//! Small dense linear algebra on top of nalgebra: conditioning measures and the solve of
//! `A x = b` with a singular-value check.

use nalgebra::{DMatrix, DVector};

/// Singular values of `a`, largest first.
pub fn singular_values(a: &DMatrix<f64>) -> DVector<f64> {
    let mut s = a.clone().svd(false, false).singular_values;
    s.as_mut_slice().sort_by(|x, y| y.total_cmp(x));
    s
}

/// A singular value at or below `RANK_RTOL * sigma_max * max(rows, cols)` is zero: what is
/// left of an exact zero after rounding. Conditioning, rank, the ellipsoid and capacity all
/// use this one rule, so they agree on which configurations are singular.
pub const RANK_RTOL: f64 = 1e-12;

/// `sigma_max / sigma_min` over the `min(rows, cols)` singular values; infinite when the
/// smallest is zero by [`RANK_RTOL`].
pub fn condition_number(a: &DMatrix<f64>) -> f64 {
    let s = singular_values(a);
    let tol = RANK_RTOL * a.nrows().max(a.ncols()) as f64;
    match (s.iter().next(), s.iter().next_back()) {
        (Some(&max), Some(&min)) if min > tol * max => max / min,
        _ => f64::INFINITY,
    }
}

/// Yoshikawa's manipulability `sqrt(det(J J^T))`: the product of the singular values when
/// J has no more rows than columns, else 0 (J J^T is then rank deficient).
pub fn manipulability(j: &DMatrix<f64>) -> f64 {
    if j.nrows() > j.ncols() {
        return 0.0;
    }
    singular_values(j).iter().product()
}

/// Conditioning above which a square system is treated as singular: past it, double
/// precision carries no useful answer (torques known to 1e-8 relative, which is better than
/// any measurement, leave the wrench unknown to order one). A fixed rule, apart from the
/// warning threshold that users set.
pub const SINGULAR_CONDITION: f64 = 1e8;

/// Conditioning above which results are reported with a warning.
pub const WARN_CONDITION: f64 = 1e6;

/// How `A x = b` was solved.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SolveKind {
    /// A square, well-conditioned A: the unique solution.
    Exact,
    /// More equations than unknowns: the least-squares solution.
    LeastSquares,
    /// Fewer equations than unknowns (or a rank-deficient A): the minimum-norm solution.
    MinimumNorm,
}

/// The answer of [`solve`] and how it was obtained.
#[derive(Debug, Clone)]
pub struct Solution {
    /// The solution vector.
    pub x: DVector<f64>,
    /// Condition number of A.
    pub condition: f64,
    /// Exact, least squares or minimum norm.
    pub kind: SolveKind,
    /// `|A x - b|`, zero up to rounding for an exact solve.
    pub residual: f64,
}

/// How to invert a linear map that may not be square or well-conditioned.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Inversion {
    /// Only a square, well-conditioned matrix: the unique solution, else an error.
    #[default]
    Exact,
    /// The pseudo-inverse: least squares for more equations than unknowns, minimum norm
    /// for fewer (or for a rank-deficient matrix).
    PseudoInverse,
}

/// Solves `A x = b` via the SVD. [`Inversion::Exact`] needs A square with condition number
/// below [`SINGULAR_CONDITION`] (else `Err` with the condition number);
/// [`Inversion::PseudoInverse`] returns `A^+ b` for any shape.
pub fn solve(a: &DMatrix<f64>, b: &DVector<f64>, inversion: Inversion) -> Result<Solution, f64> {
    let pinv = inversion == Inversion::PseudoInverse;
    let condition = condition_number(a);
    let square = a.nrows() == a.ncols();
    // NaN compares false, so a NaN condition number counts as singular.
    let well_conditioned = condition < SINGULAR_CONDITION;
    if !pinv && (!square || !well_conditioned) {
        return Err(condition);
    }
    let svd = a.clone().svd(true, true);
    let smax = svd.singular_values.max();
    let eps = smax * 1e-12 * a.nrows().max(a.ncols()) as f64;
    let x = svd.solve(b, eps).map_err(|_| condition)?;
    let residual = (a * &x - b).norm();
    let kind = if square && well_conditioned {
        SolveKind::Exact
    } else if a.nrows() > a.ncols() && well_conditioned {
        SolveKind::LeastSquares
    } else {
        SolveKind::MinimumNorm
    };
    Ok(Solution {
        x,
        condition,
        kind,
        residual,
    })
}

/// Solves `A y = b` for a small symmetric positive definite `A` (m x m, row-major in a 6x6
/// array) by Cholesky, in place; false when A is not positive definite.
// Index loops mirror the textbook recurrences of the factorisation.
#[allow(clippy::needless_range_loop)]
pub(crate) fn cholesky_solve(a: &mut [[f64; 6]; 6], b: &mut [f64; 6], m: usize) -> bool {
    for j in 0..m {
        let mut d = a[j][j];
        for k in 0..j {
            d -= a[j][k] * a[j][k];
        }
        if d.is_nan() || d <= 0.0 {
            return false;
        }
        let d = d.sqrt();
        a[j][j] = d;
        for i in j + 1..m {
            let mut s = a[i][j];
            for k in 0..j {
                s -= a[i][k] * a[j][k];
            }
            a[i][j] = s / d;
        }
    }
    for i in 0..m {
        let mut s = b[i];
        for k in 0..i {
            s -= a[i][k] * b[k];
        }
        b[i] = s / a[i][i];
    }
    for i in (0..m).rev() {
        let mut s = b[i];
        for k in i + 1..m {
            s -= a[k][i] * b[k];
        }
        b[i] = s / a[i][i];
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn condition_of_diagonal_is_ratio() {
        let a = DMatrix::from_row_slice(2, 2, &[4.0, 0.0, 0.0, 0.5]);
        assert!((condition_number(&a) - 8.0).abs() < 1e-12);
        assert!((manipulability(&a) - 2.0).abs() < 1e-12);
        let s = DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 2.0, 4.0]);
        assert!(condition_number(&s) > 1e15);
    }

    #[test]
    fn exact_solve_and_refusals() {
        let a = DMatrix::from_row_slice(2, 2, &[2.0, 1.0, 1.0, 3.0]);
        let b = DVector::from_vec(vec![3.0, 5.0]);
        let s = solve(&a, &b, Inversion::Exact).unwrap();
        assert!((s.x[0] - 0.8).abs() < 1e-12 && (s.x[1] - 1.4).abs() < 1e-12);
        assert_eq!(s.kind, SolveKind::Exact);
        let singular = DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 2.0, 4.0]);
        assert!(solve(&singular, &b, Inversion::Exact).is_err());
        let wide = DMatrix::from_row_slice(1, 2, &[1.0, 1.0]);
        assert!(solve(&wide, &DVector::from_vec(vec![2.0]), Inversion::Exact).is_err());
    }

    #[test]
    fn pinv_gives_minimum_norm_and_least_squares() {
        let wide = DMatrix::from_row_slice(1, 2, &[1.0, 1.0]);
        let s = solve(&wide, &DVector::from_vec(vec![2.0]), Inversion::PseudoInverse).unwrap();
        assert_eq!(s.kind, SolveKind::MinimumNorm);
        assert!((s.x[0] - 1.0).abs() < 1e-12 && (s.x[1] - 1.0).abs() < 1e-12);
        let tall = DMatrix::from_row_slice(2, 1, &[1.0, 1.0]);
        let s = solve(
            &tall,
            &DVector::from_vec(vec![1.0, 3.0]),
            Inversion::PseudoInverse,
        )
        .unwrap();
        assert_eq!(s.kind, SolveKind::LeastSquares);
        assert!((s.x[0] - 2.0).abs() < 1e-12);
        assert!((s.residual - 2f64.sqrt()).abs() < 1e-12);
    }

    #[test]
    fn cholesky_solves_spd_systems() {
        let mut a = [[0.0; 6]; 6];
        a[0][0] = 4.0;
        a[0][1] = 2.0;
        a[1][0] = 2.0;
        a[1][1] = 3.0;
        let mut b = [2.0, 1.0, 0.0, 0.0, 0.0, 0.0];
        assert!(cholesky_solve(&mut a, &mut b, 2));
        // 4x + 2y = 2, 2x + 3y = 1 -> x = 0.5, y = 0.
        assert!((b[0] - 0.5).abs() < 1e-15 && b[1].abs() < 1e-15);
        let mut s = [[0.0; 6]; 6];
        s[0][0] = -1.0;
        assert!(!cholesky_solve(&mut s, &mut [1.0; 6], 1));
    }
}

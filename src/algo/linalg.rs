//! Small dense linear algebra on top of nalgebra: conditioning measures and the solve of
//! `A x = b` with a singular-value check.

use nalgebra::{DMatrix, DVector};

/// Singular values of `a`, largest first.
pub fn singular_values(a: &DMatrix<f64>) -> DVector<f64> {
    let mut s = a.clone().svd(false, false).singular_values;
    s.as_mut_slice().sort_by(|x, y| y.total_cmp(x));
    s
}

/// `sigma_max / sigma_min` over the `min(rows, cols)` singular values; infinite when the
/// smallest is zero.
pub fn condition_number(a: &DMatrix<f64>) -> f64 {
    let s = singular_values(a);
    match (s.iter().next(), s.iter().next_back()) {
        (Some(&max), Some(&min)) if min > 0.0 => max / min,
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

/// Conditioning above which a square system is treated as singular: past it, rounding in
/// the inputs is amplified beyond any useful precision.
pub const SINGULAR_CONDITION: f64 = 1e10;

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

#[derive(Debug, Clone)]
pub struct Solution {
    pub x: DVector<f64>,
    pub condition: f64,
    pub kind: SolveKind,
    /// `|A x - b|`, zero up to rounding for an exact solve.
    pub residual: f64,
}

/// Solves `A x = b` via the SVD. `pinv = false` needs A square with condition number below
/// [`SINGULAR_CONDITION`] (else `Err` with the condition number); `pinv = true` returns the
/// pseudo-inverse answer `A^+ b` for any shape.
pub fn solve(a: &DMatrix<f64>, b: &DVector<f64>, pinv: bool) -> Result<Solution, f64> {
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
        let s = solve(&a, &b, false).unwrap();
        assert!((s.x[0] - 0.8).abs() < 1e-12 && (s.x[1] - 1.4).abs() < 1e-12);
        assert_eq!(s.kind, SolveKind::Exact);
        let singular = DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 2.0, 4.0]);
        assert!(solve(&singular, &b, false).is_err());
        let wide = DMatrix::from_row_slice(1, 2, &[1.0, 1.0]);
        assert!(solve(&wide, &DVector::from_vec(vec![2.0]), false).is_err());
    }

    #[test]
    fn pinv_gives_minimum_norm_and_least_squares() {
        let wide = DMatrix::from_row_slice(1, 2, &[1.0, 1.0]);
        let s = solve(&wide, &DVector::from_vec(vec![2.0]), true).unwrap();
        assert_eq!(s.kind, SolveKind::MinimumNorm);
        assert!((s.x[0] - 1.0).abs() < 1e-12 && (s.x[1] - 1.0).abs() < 1e-12);
        let tall = DMatrix::from_row_slice(2, 1, &[1.0, 1.0]);
        let s = solve(&tall, &DVector::from_vec(vec![1.0, 3.0]), true).unwrap();
        assert_eq!(s.kind, SolveKind::LeastSquares);
        assert!((s.x[0] - 2.0).abs() < 1e-12);
        assert!((s.residual - 2f64.sqrt()).abs() < 1e-12);
    }
}

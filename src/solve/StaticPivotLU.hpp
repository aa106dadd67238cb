#pragma once
// Sparse LU with the pivots fixed on the diagonal, for matrices with a symmetric pattern
// (the step system: every element couples its nodes both ways). After a fill-reducing
// symmetric ordering (AMD), L and U^T share one pattern, known from the elimination tree
// before any number is seen; the factorization is "up-looking" (row k of L and column k
// of U from a sparse triangular solve each, as in T. Davis' LDL, with separate L and U
// values). No pivot search, no depth-first search per column: after a remesh this costs
// about what KLU's refactorization costs, a third of its first factorization.
//
// Without pivoting it is not safe for every matrix: factorize() refuses (returns false)
// when a pivot is tiny against its row and column or a multiplier grows large, and the
// caller then uses a pivoting solver. The step systems (lumped mass on the velocities,
// -tau times a Laplacian on the pressures) never needed an off-diagonal pivot in KLU.
#include <vector>

namespace pfem {

class StaticPivotLU {
 public:
  // Ordering and symbolic factorization of the n x n compressed-column pattern (Ap, Ai),
  // sorted row indices. std::invalid_argument if the pattern is not symmetric.
  void analyze(int n, const int* Ap, const int* Ai);
  // Numeric factorization of values Ax on the analysed pattern. False when a pivot is
  // below 1e-12 of the largest entry of its row and column, or a multiplier of L exceeds
  // 1e8 in magnitude (the factors would be inaccurate).
  bool factorize(const double* Ax);
  // x = A^-1 x in place, with the last successful factorization.
  void solve(double* x) const;

  int size() const { return n_; }
  long factorNonZeros() const { return static_cast<long>(Li_.size()); }  // strictly below L

 private:
  int n_ = 0;
  std::vector<int> order_;  // new index k -> original index order_[k]
  // The permuted matrix by columns: for new column k, entries start_[k]..start_[k+1]-1
  // with new row row_[p], value Ax[value_[p]] = A(row, k) and Ax[transposed_[p]] = A(k, row).
  std::vector<int> start_, row_, value_, transposed_;
  std::vector<int> parent_, Lp_, Li_;  // elimination tree; pattern of L (by columns)
  std::vector<double> Lx_, Ux_;        // L(Li[p], i) and U(i, Li[p]) for p in column i
  std::vector<double> diagonal_;       // U(k, k)
  // Workspace.
  std::vector<int> flag_, pattern_, count_;
  std::vector<double> upper_, lower_;
  mutable std::vector<double> permuted_;
};

}  // namespace pfem

#include "solve/StaticPivotLU.hpp"

#include <amd.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pfem {

void StaticPivotLU::analyze(int n, const int* Ap, const int* Ai) {
  n_ = n;
  order_.resize(n);
  for (int c = 0; c < n; ++c)  // sorted rows (the transpose sweep below relies on it)
    if (!std::is_sorted(Ai + Ap[c], Ai + Ap[c + 1]))
      throw std::invalid_argument("StaticPivotLU: rows not sorted in a column");
  std::vector<int> inverse(n);
  if (n > 0 && amd_order(n, Ap, Ai, order_.data(), nullptr, nullptr) < AMD_OK)
    throw std::runtime_error("StaticPivotLU: AMD ordering failed");
  for (int k = 0; k < n; ++k) inverse[order_[k]] = k;

  // Position of each entry's transpose in one sweep: going through the columns in order,
  // the entries (c, r) of column r are met with c increasing, as its sorted rows are.
  const int nonZeros = n > 0 ? Ap[n] : 0;
  std::vector<int> mirror(nonZeros), cursor(Ap, Ap + n);
  for (int c = 0; c < n; ++c)
    for (int p = Ap[c]; p < Ap[c + 1]; ++p) {
      const int r = Ai[p];
      const int q = cursor[r]++;
      if (q >= Ap[r + 1] || Ai[q] != c)
        throw std::invalid_argument("StaticPivotLU: the pattern is not symmetric");
      mirror[p] = q;
    }

  // The permuted columns.
  start_.assign(n + 1, 0);
  row_.resize(nonZeros);
  value_.resize(nonZeros);
  transposed_.resize(nonZeros);
  for (int k = 0; k < n; ++k) start_[k + 1] = start_[k] + (Ap[order_[k] + 1] - Ap[order_[k]]);
  for (int k = 0; k < n; ++k) {
    const int column = order_[k];
    for (int p = Ap[column], q = start_[k]; p < Ap[column + 1]; ++p, ++q) {
      row_[q] = inverse[Ai[p]];
      value_[q] = p;
      transposed_[q] = mirror[p];
    }
  }

  // Elimination tree and column counts of L (T. Davis, LDL: ldl_symbolic).
  parent_.assign(n, -1);
  flag_.assign(n, -1);
  count_.assign(n, 0);
  for (int k = 0; k < n; ++k) {
    flag_[k] = k;
    for (int p = start_[k]; p < start_[k + 1]; ++p)
      for (int i = row_[p]; i < k && flag_[i] != k; i = parent_[i]) {
        if (parent_[i] == -1) parent_[i] = k;
        ++count_[i];
        flag_[i] = k;
      }
  }
  Lp_.assign(n + 1, 0);
  for (int k = 0; k < n; ++k) Lp_[k + 1] = Lp_[k] + count_[k];
  Li_.resize(Lp_[n]);
  Lx_.resize(Lp_[n]);
  Ux_.resize(Lp_[n]);
  diagonal_.resize(n);
  pattern_.resize(n);
  upper_.assign(n, 0.0);
  lower_.assign(n, 0.0);
  permuted_.resize(n);
}

bool StaticPivotLU::factorize(const double* Ax) {
  const int n = n_;
  std::fill(flag_.begin(), flag_.end(), -1);
  std::fill(count_.begin(), count_.end(), 0);
  for (int k = 0; k < n; ++k) {
    // Scatter column k (A(i,k), i <= k) into upper_ and row k (A(k,i), i < k) into lower_,
    // and find the pattern of row k of L: the elimination-tree paths from those i.
    int top = n;
    flag_[k] = k;
    double largest = 0.0;
    for (int p = start_[k]; p < start_[k + 1]; ++p) {
      int i = row_[p];
      largest = std::max({largest, std::abs(Ax[value_[p]]), std::abs(Ax[transposed_[p]])});
      if (i > k) continue;
      upper_[i] += Ax[value_[p]];
      if (i == k) continue;
      lower_[i] += Ax[transposed_[p]];
      int length = 0;
      for (; flag_[i] != k; i = parent_[i]) {
        pattern_[length++] = i;
        flag_[i] = k;
      }
      while (length > 0) pattern_[--top] = pattern_[--length];
    }
    double pivot = upper_[k];
    upper_[k] = 0.0;
    for (; top < n; ++top) {
      const int i = pattern_[top];
      const double u = upper_[i];                 // U(i, k)
      const double l = lower_[i] / diagonal_[i];  // L(k, i)
      upper_[i] = lower_[i] = 0.0;
      const int end = Lp_[i] + count_[i];
      for (int p = Lp_[i]; p < end; ++p) {
        upper_[Li_[p]] -= Lx_[p] * u;  // column k of U: subtract L(r, i) U(i, k)
        lower_[Li_[p]] -= Ux_[p] * l;  // row k of L: subtract L(k, i) U(i, c)
      }
      pivot -= l * u;
      if (!(std::abs(l) <= 1e8)) return false;
      Li_[end] = k;
      Lx_[end] = l;
      Ux_[end] = u;
      ++count_[i];
    }
    if (!(std::abs(pivot) > 1e-12 * largest)) return false;
    diagonal_[k] = pivot;
  }
  return true;
}

void StaticPivotLU::solve(double* x) const {
  const int n = n_;
  double* b = permuted_.data();
  for (int k = 0; k < n; ++k) b[k] = x[order_[k]];
  for (int k = 0; k < n; ++k) {  // L b = b, L unit lower triangular, by columns
    const double v = b[k];
    for (int p = Lp_[k]; p < Lp_[k + 1]; ++p) b[Li_[p]] -= Lx_[p] * v;
  }
  for (int k = n - 1; k >= 0; --k) {  // U b = b, U by rows
    double v = b[k];
    for (int p = Lp_[k]; p < Lp_[k + 1]; ++p) v -= Ux_[p] * b[Li_[p]];
    b[k] = v / diagonal_[k];
  }
  for (int k = 0; k < n; ++k) x[order_[k]] = b[k];
}

}  // namespace pfem

#include "host/elastic/cholmod_solver.hpp"

#include <stdexcept>
#include <string>

namespace cohdem {
namespace {

// A read-only CHOLMOD view of an Eigen upper triangle (no copy).
cholmod_sparse view_upper(const Eigen::SparseMatrix<double>& a) {
  cholmod_sparse s{};
  s.nrow = a.rows();
  s.ncol = a.cols();
  s.nzmax = a.nonZeros();
  s.p = const_cast<int*>(a.outerIndexPtr());
  s.i = const_cast<int*>(a.innerIndexPtr());
  s.nz = a.isCompressed() ? nullptr : const_cast<int*>(a.innerNonZeroPtr());
  s.x = const_cast<double*>(a.valuePtr());
  s.stype = 1;
  s.itype = CHOLMOD_INT;
  s.xtype = CHOLMOD_REAL;
  s.dtype = CHOLMOD_DOUBLE;
  s.sorted = 1;
  s.packed = a.isCompressed() ? 1 : 0;
  return s;
}

// Diagonal of an LL^T factor (permuted order), supernodal or simplicial.
Eigen::VectorXd factor_diagonal(const cholmod_factor& f) {
  Eigen::VectorXd l(f.n);
  const double* x = static_cast<const double*>(f.x);
  if (f.is_super) {
    const int* super = static_cast<const int*>(f.super);
    const int* pi = static_cast<const int*>(f.pi);
    const int* px = static_cast<const int*>(f.px);
    for (std::size_t s = 0; s < f.nsuper; ++s) {
      const int rows = pi[s + 1] - pi[s];  // each supernode: a dense column-major block
      for (int k = super[s]; k < super[s + 1]; ++k) l(k) = x[px[s] + (k - super[s]) * (rows + 1)];
    }
  } else {
    const int* p = static_cast<const int*>(f.p);
    for (std::size_t k = 0; k < f.n; ++k) l(k) = x[p[k]];  // the diagonal leads each column
  }
  return l;
}

}  // namespace

CholmodSolver::CholmodSolver(double pivot_tolerance) : pivot_tolerance_(pivot_tolerance) {
  cholmod_start(&common_);
  common_.supernodal = CHOLMOD_SUPERNODAL;
  common_.final_ll = 1;  // LL^T, so that the pivots are the squared diagonal of L
  common_.print = 0;
}

CholmodSolver::~CholmodSolver() {
  if (factor_) cholmod_free_factor(&factor_, &common_);
  cholmod_finish(&common_);
}

Factorization CholmodSolver::factorize(const Eigen::SparseMatrix<double>& upper) {
  if (factor_) cholmod_free_factor(&factor_, &common_);
  cholmod_sparse a = view_upper(upper);
  factor_ = cholmod_analyze(&a, &common_);
  if (!factor_) throw std::runtime_error("CHOLMOD analysis failed (status " + std::to_string(common_.status) + ")");
  cholmod_factorize(&a, factor_, &common_);
  Factorization f;
  const int* perm = static_cast<const int*>(factor_->Perm);
  if (common_.status == CHOLMOD_NOT_POSDEF || factor_->minor < factor_->n) {
    f.failed_column = factor_->minor < factor_->n ? perm[factor_->minor] : -1;
    return f;
  }
  if (common_.status < CHOLMOD_OK)
    throw std::runtime_error("CHOLMOD factorization failed (status " + std::to_string(common_.status) + ")");
  // A zero mode may survive as a tiny positive pivot: compare each pivot with its diagonal.
  const Eigen::VectorXd diag = upper.diagonal();
  const Eigen::VectorXd l = factor_diagonal(*factor_);
  f.smallest_pivot_ratio = 1.0;
  for (std::size_t k = 0; k < factor_->n; ++k) {
    const double ratio = l(k) * l(k) / diag(perm[k]);
    if (ratio < f.smallest_pivot_ratio) {
      f.smallest_pivot_ratio = ratio;
      if (ratio < pivot_tolerance_) f.failed_column = perm[k];
    }
  }
  f.positive_definite = f.failed_column < 0;
  return f;
}

Eigen::MatrixXd CholmodSolver::solve(const Eigen::MatrixXd& rhs) {
  if (!factor_ || factor_->minor < factor_->n)
    throw std::logic_error("solve without a positive definite factorization");
  cholmod_dense b{};
  b.nrow = rhs.rows();
  b.ncol = rhs.cols();
  b.nzmax = rhs.size();
  b.d = rhs.rows();
  b.x = const_cast<double*>(rhs.data());
  b.xtype = CHOLMOD_REAL;
  b.dtype = CHOLMOD_DOUBLE;
  cholmod_dense* x = cholmod_solve(CHOLMOD_A, factor_, &b, &common_);
  if (!x) throw std::runtime_error("CHOLMOD solve failed (status " + std::to_string(common_.status) + ")");
  Eigen::MatrixXd out = Eigen::Map<const Eigen::MatrixXd>(static_cast<const double*>(x->x), rhs.rows(), rhs.cols());
  cholmod_free_dense(&x, &common_);
  return out;
}

}  // namespace cohdem

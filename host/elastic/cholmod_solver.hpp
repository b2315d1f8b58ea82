#pragma once
// Supernodal Cholesky factorization of a symmetric sparse matrix with SuiteSparse CHOLMOD, and
// solves with it. A matrix that is not positive definite is reported with the column where the
// factorization broke down, never turned into numbers.
#include <cholmod.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>

namespace cohdem {

struct Factorization {
  bool positive_definite = false;
  // When not: the column (original numbering) whose pivot was not positive, or fell below
  // pivot_tolerance times its diagonal entry (a zero mode, numerically).
  int failed_column = -1;
  double smallest_pivot_ratio = 0;  // min_j L_jj^2 / K_jj
};

class CholmodSolver {
 public:
  explicit CholmodSolver(double pivot_tolerance = 1e-12);
  ~CholmodSolver();
  CholmodSolver(const CholmodSolver&) = delete;
  CholmodSolver& operator=(const CholmodSolver&) = delete;

  // `upper`: the upper triangle, compressed by columns.
  Factorization factorize(const Eigen::SparseMatrix<double>& upper);
  // Requires a positive definite factorization.
  Eigen::MatrixXd solve(const Eigen::MatrixXd& rhs);
  // Peak memory CHOLMOD allocated so far, bytes.
  std::size_t peak_memory() const { return common_.memory_usage; }

 private:
  double pivot_tolerance_;
  cholmod_common common_;
  cholmod_factor* factor_ = nullptr;
};

}  // namespace cohdem

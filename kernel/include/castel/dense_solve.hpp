// A small dense linear solver for the kernel's own systems (degree reduction, fitting).
#pragma once

#include <vector>

namespace castel {

/// Solves A X = B by Gaussian elimination with partial pivoting. A is n x n (row-major,
/// rows of length n), B is n x m. Throws castel::Error when A is singular to working
/// precision (a pivot below 1e-300 or below n * eps times the largest entry).
std::vector<std::vector<double>> solve_dense(std::vector<std::vector<double>> a,
                                             std::vector<std::vector<double>> b);

}  // namespace castel

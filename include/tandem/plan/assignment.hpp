// SPDX-License-Identifier: MIT
#pragma once
/// \file Optimal assignment of rows (propositions) to distinct columns (agents): the Hungarian
/// algorithm on an Eigen cost matrix, and the bottleneck variant (least maximum, then least sum).
///
/// Entries equal to `+infinity` are forbidden pairs. Rows must not outnumber columns; every
/// row gets a distinct column. The Hungarian method here is the O(n^2 m) shortest augmenting
/// path form with row and column potentials (Kuhn 1955, Munkres 1957, Jonker-Volgenant).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include <tandem/config.hpp>

namespace tandem::plan {

/// `column[r]` is the column assigned to row `r`.
struct AssignmentResult {
  std::vector<std::size_t> column;
  double total = 0.0;  ///< sum of the chosen entries
};

/// Least-sum assignment of every row to a distinct column; nullopt when no assignment avoids
/// the infinite entries (or when there are more rows than columns).
std::optional<AssignmentResult> hungarian(const Eigen::MatrixXd& cost);

/// Least-maximum assignment under `primary`, ties broken by least sum of `secondary` (same
/// shape; infinite entries of `primary` are forbidden). nullopt when none exists.
std::optional<AssignmentResult> bottleneck_assignment(const Eigen::MatrixXd& primary,
                                                      const Eigen::MatrixXd& secondary);

// Implementation

inline std::optional<AssignmentResult> hungarian(const Eigen::MatrixXd& cost) {
  const auto n = static_cast<std::size_t>(cost.rows());
  const auto m = static_cast<std::size_t>(cost.cols());
  if (n == 0) return AssignmentResult{};
  if (n > m) return std::nullopt;
  constexpr double inf = std::numeric_limits<double>::infinity();
  // Forbidden entries become one large finite value: any assignment that uses one costs more
  // than every assignment that uses none.
  double largest = 0.0;
  for (Eigen::Index r = 0; r < cost.rows(); ++r)
    for (Eigen::Index c = 0; c < cost.cols(); ++c)
      if (std::isfinite(cost(r, c))) largest = std::max(largest, std::abs(cost(r, c)));
  const double big = (largest + 1.0) * static_cast<double>(n + 1) * 4.0;
  auto at = [&](std::size_t r, std::size_t c) {
    const double v = cost(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c));
    return std::isfinite(v) ? v : big;
  };
  // 1-based arrays; index 0 of `way`/`row_of` is the virtual start.
  std::vector<double> u(n + 1, 0.0), v(m + 1, 0.0);
  std::vector<std::size_t> row_of(m + 1, 0), way(m + 1, 0);
  for (std::size_t i = 1; i <= n; ++i) {
    row_of[0] = i;
    std::size_t j0 = 0;
    std::vector<double> minv(m + 1, inf);
    std::vector<char> used(m + 1, 0);
    do {
      used[j0] = 1;
      const std::size_t i0 = row_of[j0];
      double delta = inf;
      std::size_t j1 = 0;
      for (std::size_t j = 1; j <= m; ++j) {
        if (used[j]) continue;
        const double cur = at(i0 - 1, j - 1) - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (std::size_t j = 0; j <= m; ++j) {
        if (used[j]) {
          u[row_of[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (row_of[j0] != 0);
    do {
      const std::size_t j1 = way[j0];
      row_of[j0] = row_of[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  AssignmentResult result;
  result.column.assign(n, 0);
  for (std::size_t j = 1; j <= m; ++j)
    if (row_of[j] != 0) result.column[row_of[j] - 1] = j - 1;
  for (std::size_t r = 0; r < n; ++r) {
    const double e =
        cost(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(result.column[r]));
    if (!std::isfinite(e)) return std::nullopt;
    result.total += e;
  }
  return result;
}

inline std::optional<AssignmentResult> bottleneck_assignment(const Eigen::MatrixXd& primary,
                                                             const Eigen::MatrixXd& secondary) {
  TANDEM_ASSERT(primary.rows() == secondary.rows() && primary.cols() == secondary.cols());
  if (primary.rows() == 0) return AssignmentResult{};
  std::vector<double> values;
  for (Eigen::Index r = 0; r < primary.rows(); ++r)
    for (Eigen::Index c = 0; c < primary.cols(); ++c)
      if (std::isfinite(primary(r, c))) values.push_back(primary(r, c));
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  constexpr double inf = std::numeric_limits<double>::infinity();
  auto masked = [&](double threshold, bool zero) {
    Eigen::MatrixXd m(primary.rows(), primary.cols());
    for (Eigen::Index r = 0; r < primary.rows(); ++r)
      for (Eigen::Index c = 0; c < primary.cols(); ++c)
        m(r, c) = primary(r, c) <= threshold ? (zero ? 0.0 : secondary(r, c)) : inf;
    return m;
  };
  // Least threshold with a feasible assignment: binary search over the distinct values.
  std::size_t lo = 0, hi = values.size();
  while (lo < hi) {
    const std::size_t mid = (lo + hi) / 2;
    if (hungarian(masked(values[mid], true)))
      hi = mid;
    else
      lo = mid + 1;
  }
  if (lo == values.size()) return std::nullopt;
  return hungarian(masked(values[lo], false));  // total: the sum of `secondary`
}

}  // namespace tandem::plan

// SPDX-License-Identifier: Apache-2.0
#pragma once
// Step 4 (and the projection step of eq. 4.2): the potential whose gradient
// best fits a vector field, per region, and the surface from it.
//
// Discretisation: phi on pixels; its gradient on the links between
// 4-neighbours of one region, (phi_j - phi_i); a field m on pixels is
// brought to a link as the mean of its two ends. The least-squares fit
//     min_phi  sum over links (phi_j - phi_i - m_link)^2
// has the normal equations L phi = b, L the regions' Neumann Laplacian
// (multigrid.h) and b the negative divergence of m over the links: the
// compact 5-point Poisson problem, free of the checkerboard modes a centred
// gradient would leave. Its right-hand side sums to 0 over each region by
// construction (each link adds +g and -g), so the singular system is
// consistent; each region's constant is then fixed by the caller.
// The field of a potential on pixels is its centred difference where both
// links exist, one-sided where one does (region edges), 0 where none.
//
// Height = -phi * height_scale (vectors point where the surface falls),
// shifted per region so that its lowest pixel is 0.
// Normal = normalise(height_scale * p1, height_scale * p2, 1), p = grad phi.

#include <functional>
#include <vector>

#include "core/autoshade/grid.h"
#include "core/autoshade/multigrid.h"

namespace celfx::autoshade {

/// b = right-hand side of L phi = b for the field (m1, m2) on `labels`' regions.
void potential_rhs(std::vector<double>& b, GridShape s, const std::vector<int32_t>& labels,
                   const std::vector<double>& m1, const std::vector<double>& m2, int nthreads);

/// b = right-hand side of L phi = b for the field (n1 + u1, n2 + u2): the
/// phi-step of eq. 4.2 (inpaint.h) without forming the sum. Same bits as
/// potential_rhs of the summed field.
void potential_rhs_sum(std::vector<double>& b, GridShape s, const std::vector<int32_t>& labels,
                       const std::vector<double>& n1, const std::vector<double>& u1, const std::vector<double>& n2,
                       const std::vector<double>& u2, int nthreads);

/// The gradient of phi at pixel (x, y) = i of region labels[i] != kNoRegion
/// (the definition potential_gradient applies to every pixel).
inline void gradient_at(double& p1, double& p2, GridShape s, const std::vector<int32_t>& labels,
                        const std::vector<double>& phi, int x, int y, size_t i) {
  const size_t w = size_t(s.width);
  const int32_t r = labels[i];
  const bool e = x + 1 < s.width && labels[i + 1] == r, wl = x > 0 && labels[i - 1] == r;
  const bool n = y + 1 < s.height && labels[i + w] == r, sl = y > 0 && labels[i - w] == r;
  p1 = e && wl ? 0.5 * (phi[i + 1] - phi[i - 1]) : e ? phi[i + 1] - phi[i] : wl ? phi[i] - phi[i - 1] : 0.0;
  p2 = n && sl ? 0.5 * (phi[i + w] - phi[i - w]) : n ? phi[i + w] - phi[i] : sl ? phi[i] - phi[i - w] : 0.0;
}

/// (p1, p2) = gradient of phi on pixels within each region, as above.
void potential_gradient(std::vector<double>& p1, std::vector<double>& p2, GridShape s,
                        const std::vector<int32_t>& labels, const std::vector<double>& phi, int nthreads);

/// Fits phi to (m1, m2) with `laplacian` (a Multigrid of region_laplacian of
/// labels) from the guess in phi.
SolveReport fit_potential(std::vector<double>& phi, const Multigrid& laplacian, const std::vector<int32_t>& labels,
                          const std::vector<double>& m1, const std::vector<double>& m2, double tolerance,
                          int max_iterations, int nthreads, const std::function<bool()>& aborted = {});

/// Height and unit normals (3 floats per pixel) from phi; outside regions
/// height 0 and normal (0, 0, 1).
void surface_from_potential(std::vector<float>& height, std::vector<float>& normals, GridShape s,
                            const std::vector<int32_t>& labels, int nregions, const std::vector<double>& phi,
                            float height_scale, int nthreads);

}  // namespace celfx::autoshade

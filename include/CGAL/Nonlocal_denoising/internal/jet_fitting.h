// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Local quadratic jet fit: normal, mean curvature and a principal direction at a
// point, from its neighbors (the same model as CGAL's `Monge_via_jet_fitting`
// with degrees (2,2), but allocation-free and evaluated at the point itself).

#ifndef CGAL_NONLOCAL_DENOISING_INTERNAL_JET_FITTING_H
#define CGAL_NONLOCAL_DENOISING_INTERNAL_JET_FITTING_H

#include <CGAL/Nonlocal_denoising/internal/neighbor_graph.h>

#include <Eigen/Dense>

#include <cmath>

namespace CGAL {
namespace Nonlocal_denoising {
namespace internal {

struct Jet
{
  bool valid = false;
  Vec3 normal = Vec3::Zero();        // unit, on the side of the axis given to the fit
  double mean_curvature = 0;         // H, > 0 where the surface bends away from `normal` (sphere, outward normal: +1/R)
  Vec3 principal_direction = Vec3::Zero(); // unit tangent direction of the curvature of largest magnitude
  double radius = 0;                 // distance to the farthest neighbor used
  double residual = 0;               // RMS distance of the fitted points to the jet, along its axis
};

/// Smallest-eigenvalue eigenvector of the covariance of `p` and its neighbors; false if degenerate.
inline bool covariance_normal(const Vec3& p, const std::vector<Vec3>& pos, const Index* nb, std::size_t k,
                              Vec3& normal)
{
  Vec3 c = p;
  for(std::size_t j = 0; j < k; ++j) c += pos[nb[j]];
  c /= double(k + 1);
  Eigen::Matrix3d C = (p - c) * (p - c).transpose();
  for(std::size_t j = 0; j < k; ++j) { Vec3 d = pos[nb[j]] - c; C += d * d.transpose(); }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
  if(es.info() != Eigen::Success) return false;
  const Vec3 ev = es.eigenvalues();
  if(!(ev(1) > 1e-12 * ev(2)) || !(ev(2) > 0)) return false; // collinear or coincident
  normal = es.eigenvectors().col(0);
  return true;
}

/// A += m m' on and below the diagonal, the products of Eigen's `rankUpdate()` (m_c m_r
/// into A(r, c)), so the same bits, written out: Eigen's is a call per point of the fit.
template <int n>
inline void add_outer_lower(Eigen::Matrix<double, n, n>& A, const Eigen::Matrix<double, n, 1>& m)
{
  for(int c = 0; c < n; ++c)
    for(int r = c; r < n; ++r) A(r, c) += m(c) * m(r);
}

/// The largest distance from `p` to its k neighbors `nb`, as the square root of the largest
/// squared distance (the same number: the square root is monotonic and correctly rounded).
inline double farthest_distance(const Vec3& p, const std::vector<Vec3>& pos, const Index* nb, std::size_t k)
{
  double r2 = 0;
  for(std::size_t j = 0; j < k; ++j) r2 = (std::max)(r2, (pos[nb[j]] - p).squaredNorm());
  return std::sqrt(r2);
}

/// Fits z = f(x,y) of degree 2 in a frame whose z axis is `axis` (unit), through the
/// point `p` and its k neighbors, and evaluates the fit at p.
inline Jet fit_jet(const Vec3& p, const std::vector<Vec3>& pos, const Index* nb, std::size_t k, const Vec3& axis)
{
  Jet jet;
  const double r = farthest_distance(p, pos, nb, k);
  if(!(r > 0) || !std::isfinite(r) || k < 5) return jet;
  const Vec3 w = axis;
  const Vec3 u = w.unitOrthogonal();
  const Vec3 v = w.cross(u);

  // Normal equations of the least-squares fit, coordinates scaled by 1/r for conditioning.
  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
  double zz = 0;
  auto add = [&](const Vec3& d) {
    const double x = d.dot(u), y = d.dot(v), z = d.dot(w);
    Eigen::Matrix<double, 6, 1> m;
    m << 1., x, y, x * x, x * y, y * y;
    add_outer_lower(A, m);
    b += z * m;
    zz += z * z;
  };
  add(Vec3::Zero());
  for(std::size_t j = 0; j < k; ++j) add((pos[nb[j]] - p) / r);
  A.triangularView<Eigen::StrictlyUpper>() = A.transpose().triangularView<Eigen::StrictlyUpper>();

  Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(A);
  if(ldlt.info() != Eigen::Success) return jet;
  const auto D = ldlt.vectorD();
  if(!(D.minCoeff() > 1e-10 * D.maxCoeff())) return jet; // points do not span a surface patch
  const Eigen::Matrix<double, 6, 1> a = ldlt.solve(b);

  // Derivatives at (0,0) in unscaled coordinates.
  const double fx = a(1), fy = a(2);
  const double fxx = 2 * a(3) / r, fxy = a(4) / r, fyy = 2 * a(5) / r;
  const double g = 1 + fx * fx + fy * fy;
  Vec3 n = (w - fx * u - fy * v).normalized();
  // Mean curvature of the graph w.r.t. its upward normal n; the package's sign is the opposite.
  const double H_graph = ((1 + fy * fy) * fxx - 2 * fx * fy * fxy + (1 + fx * fx) * fyy) / (2 * g * std::sqrt(g));

  // Principal direction: eigenvector of the Hessian of largest |eigenvalue|, lifted to the tangent plane.
  Eigen::Matrix2d Hs;
  Hs << fxx, fxy, fxy, fyy;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(Hs);
  const int m = std::abs(es.eigenvalues()(1)) >= std::abs(es.eigenvalues()(0)) ? 1 : 0;
  const Eigen::Vector2d e = es.eigenvectors().col(m);
  Vec3 t = e(0) * u + e(1) * v;
  t = (t - t.dot(n) * n).normalized();

  if(!n.allFinite() || !std::isfinite(H_graph) || !t.allFinite()) return jet;
  jet.valid = true;
  jet.normal = n;
  jet.mean_curvature = -H_graph;
  jet.principal_direction = t;
  jet.radius = r;
  // Least squares: |z - M a|² = z'z - b'a.
  jet.residual = r * std::sqrt((std::max)(0., zz - b.dot(a)) / double(k + 1));
  return jet;
}

} // namespace internal
} // namespace Nonlocal_denoising
} // namespace CGAL

#endif

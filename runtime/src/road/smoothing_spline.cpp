#include "mpcgen/sim/road/smoothing_spline.h"

#include <gsl/gsl_bspline.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_vector.h>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mpcgen::sim {

namespace {
constexpr std::size_t kOrder = 4;  // cubic
}

// GSL's workspace and the buffers its evaluation fills (mutable: evaluation reuses them).
struct SmoothingSpline2D::Basis {
  gsl_bspline_workspace* workspace = nullptr;
  gsl_matrix* derivatives = nullptr;  // kOrder x 3: B, B', B'' of the nonzero basis functions
  std::size_t coefficients = 0;

  Basis(double t0, double t1, std::size_t intervals) {
    workspace = gsl_bspline_alloc(kOrder, intervals + 1);
    derivatives = gsl_matrix_alloc(kOrder, 3);
    if (!workspace || !derivatives) throw std::bad_alloc();
    gsl_bspline_knots_uniform(t0, t1, workspace);
    coefficients = gsl_bspline_ncoeffs(workspace);
  }
  ~Basis() {
    gsl_matrix_free(derivatives);
    gsl_bspline_free(workspace);
  }
  // Fills `derivatives` at t; returns the index of the first nonzero basis function.
  std::size_t evaluate(double t) const {
    std::size_t first = 0, last = 0;
    gsl_bspline_deriv_eval_nonzero(t, 2, derivatives, &first, &last, workspace);
    return first;
  }
  double d(std::size_t j, std::size_t order) const { return gsl_matrix_get(derivatives, j, order); }
};

SmoothingSpline2D::SmoothingSpline2D(const std::vector<double>& t, const std::vector<double>& x,
                                     const std::vector<double>& y, const std::vector<double>& weights,
                                     double smoothing_length, double knot_spacing) {
  const std::size_t n = t.size();
  if (n < 4 || x.size() != n || y.size() != n || (!weights.empty() && weights.size() != n))
    throw std::invalid_argument("smoothing spline: needs at least 4 points and equal sizes");
  if (!(knot_spacing > 0.0) || !(smoothing_length >= 0.0))
    throw std::invalid_argument("smoothing spline: knot spacing must be positive and the smoothing length >= 0");
  t0_ = t.front();
  t1_ = t.back();
  const std::size_t intervals =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil((t1_ - t0_) / knot_spacing)));
  basis_ = new Basis(t0_, t1_, intervals);
  const std::size_t m = basis_->coefficients;

  // Normal equations (B^T W B + mu G) c = B^T W p, all within a band of kOrder - 1.
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve((n + 2 * intervals) * kOrder * kOrder);
  Eigen::VectorXd bx = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m));
  Eigen::VectorXd by = bx;
  for (std::size_t i = 0; i < n; ++i) {
    const double w = weights.empty() ? 1.0 : weights[i];
    const std::size_t first = basis_->evaluate(t[i]);
    for (std::size_t a = 0; a < kOrder; ++a) {
      const double ba = basis_->d(a, 0);
      bx[static_cast<Eigen::Index>(first + a)] += w * ba * x[i];
      by[static_cast<Eigen::Index>(first + a)] += w * ba * y[i];
      for (std::size_t b = 0; b < kOrder; ++b)
        entries.emplace_back(static_cast<int>(first + a), static_cast<int>(first + b), w * ba * basis_->d(b, 0));
    }
  }
  // The roughness integral: B'' is linear on each knot interval, so two Gauss points are exact.
  const double mu = std::pow(smoothing_length / (2.0 * M_PI), 4);
  const double h = (t1_ - t0_) / static_cast<double>(intervals);
  const double gauss = 0.5 / std::sqrt(3.0);
  for (std::size_t k = 0; k < intervals && mu > 0.0; ++k)
    for (const double offset : {0.5 - gauss, 0.5 + gauss}) {
      const std::size_t first = basis_->evaluate(t0_ + (static_cast<double>(k) + offset) * h);
      for (std::size_t a = 0; a < kOrder; ++a)
        for (std::size_t b = 0; b < kOrder; ++b)
          entries.emplace_back(static_cast<int>(first + a), static_cast<int>(first + b),
                               mu * 0.5 * h * basis_->d(a, 2) * basis_->d(b, 2));
    }
  Eigen::SparseMatrix<double> normal(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(m));
  normal.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> cholesky(normal);
  if (cholesky.info() != Eigen::Success)
    throw std::invalid_argument("smoothing spline: too few points for the knots (reduce the knot spacing)");
  const Eigen::VectorXd cx = cholesky.solve(bx), cy = cholesky.solve(by);
  cx_.assign(cx.data(), cx.data() + m);
  cy_.assign(cy.data(), cy.data() + m);
  for (std::size_t j = 0; j < m; ++j)
    if (!std::isfinite(cx_[j]) || !std::isfinite(cy_[j]))
      throw std::invalid_argument("smoothing spline: the fit is singular (points too sparse for the knots)");
}

SmoothingSpline2D::~SmoothingSpline2D() { delete basis_; }

CurvePoint SmoothingSpline2D::eval(double t) const {
  t = std::min(t1_, std::max(t0_, t));
  const std::size_t first = basis_->evaluate(t);
  CurvePoint p{0, 0, 0, 0, 0, 0};
  for (std::size_t a = 0; a < kOrder; ++a) {
    const double cx = cx_[first + a], cy = cy_[first + a];
    p.x += cx * basis_->d(a, 0);
    p.y += cy * basis_->d(a, 0);
    p.dx += cx * basis_->d(a, 1);
    p.dy += cy * basis_->d(a, 1);
    p.ddx += cx * basis_->d(a, 2);
    p.ddy += cy * basis_->d(a, 2);
  }
  return p;
}

double curvature_of(const CurvePoint& p) {
  const double speed2 = p.dx * p.dx + p.dy * p.dy;
  return (p.dx * p.ddy - p.dy * p.ddx) / (speed2 * std::sqrt(speed2));
}

}  // namespace mpcgen::sim

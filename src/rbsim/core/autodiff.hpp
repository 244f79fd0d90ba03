#pragma once
// Forward-mode automatic differentiation for small, fixed numbers of derivatives (Eigen's AutoDiffScalar with a
// fixed-size derivative vector: no allocation). Used where a model's exact Jacobian is needed and its code is
// written once as a template over the scalar type (the quasi-static ball equilibrium and its stiffness matrix).
#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

namespace rbsim::numerics {

template <int N> using Dual = Eigen::AutoDiffScalar<Eigen::Matrix<double, N, 1>>;

inline double value_of(double x) { return x; }
template <class D> double value_of(const Eigen::AutoDiffScalar<D>& x) { return x.value(); }

/// A variable: value x, derivative 1 in slot k of N.
template <int N> Dual<N> variable(double x, int k) { return Dual<N>(x, N, k); }
/// A constant of the derivative type (derivatives zero).
template <int N> Dual<N> constant(double x) { return Dual<N>(x, Eigen::Matrix<double, N, 1>::Zero()); }

} // namespace rbsim::numerics

// Conversions between the packed algebra and Eigen / spatial.hpp (private to the library):
// for building a model's packed tree and for tests, never in a hot loop.
#pragma once

#include <Eigen/Core>

#include "packed.hpp"
#include "spatial.hpp"

namespace eldyn::packed {
inline namespace ELDYN_ISA {

inline Vec load(const Eigen::Vector3d& x) {
  return Vec{x.x(), x.y(), x.z(), 0.0};
}
inline Eigen::Vector3d to_eigen(const Vec& x) {
  return {x[0], x[1], x[2]};
}
inline Motion load(const spatial::Motion& m) {
  return {load(m.w), load(m.v)};
}
inline Force load(const spatial::Force& f) {
  return {load(f.n), load(f.f)};
}
inline spatial::Motion to_spatial(const Motion& m) {
  return {to_eigen(m.w), to_eigen(m.v)};
}
inline spatial::Force to_spatial(const Force& f) {
  return {to_eigen(f.n), to_eigen(f.f)};
}
inline Transform load(const spatial::Transform& X) {
  Transform P;
  for (int k = 0; k < 3; ++k) {
    P.col[k] = load(Eigen::Vector3d(X.E.col(k)));
    P.row[k] = load(Eigen::Vector3d(X.E.row(k).transpose()));
  }
  P.r = load(X.r);
  return P;
}
inline Inertia load(const spatial::Inertia& I) {
  Inertia P;
  for (int k = 0; k < 3; ++k) P.Ibar[k] = load(Eigen::Vector3d(I.Ibar.col(k)));
  P.h = load(I.h);
  P.m = I.m;
  return P;
}

}  // namespace ELDYN_ISA
}  // namespace eldyn::packed

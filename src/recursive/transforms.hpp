// Steps shared by the recursive kernels (private to src/recursive): the joint transforms, the
// root-frame transforms iX_0 and the external wrenches in body coordinates. In the namespace of
// the instruction set, like every kernel.
#pragma once

#include "kernels.hpp"

namespace eldyn::kernels {
inline namespace ELDYN_ISA {

/// w.Xup[i] = XJ(q_i) Xtree_i for every joint, the sines and cosines in one vectorized pass
/// (w.sin_q, w.cos_q).
void joint_transforms(const detail::Tree& t, detail::Workspace& w, const double* q);

/// w.X0[i] = iX_0 = Xup_i pX_0 for every body. @pre joint_transforms.
void root_transforms(const detail::Tree& t, detail::Workspace& w);

/// w.f_ext[i] = iX*_0 (sum of the wrenches on body i, about the root origin).
/// @pre joint_transforms; sets w.X0.
void external_body_forces(const detail::Tree& t, detail::Workspace& w, Wrenches wrenches);

/// f(k) for k = first, then each ancestor of it up to the root. On a single chain the ancestors
/// are counted down: a walk up t.parent makes every step wait for the load of the step before,
/// a chain of load latencies as long as the O(n^2) loop it drives.
template <class F>
inline __attribute__((always_inline)) void for_each_ancestor(const detail::Tree& t, int first,
                                                             F&& f) {
  if (t.single_chain) {
    for (int k = first; k >= 0; --k) f(k);
  } else {
    for (int k = first; k >= 0; k = t.parent[k]) f(k);
  }
}

}  // namespace ELDYN_ISA
}  // namespace eldyn::kernels

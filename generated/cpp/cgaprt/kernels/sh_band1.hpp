// generated from specs/sh_eval.cga by cgaprt-gen 0.1.0 — do not edit
// inputs-hash: sha256:a29bf9f70b49e138
// regenerate: cgaprt-gen specs/sh_eval.cga --out generated
// The paper's band-1 CGA-SH values (specs/sh_eval.cga).
#pragma once
#include <algorithm>
#include <cmath>

namespace cgaprt {
namespace kernels {

// Band-1 CGA-SH values (the paper's Section 3.1, specs/sh_eval.cga): y1m1, y10, y11 =
// Y_1^-1, Y_1^0, Y_1^1 at the unit direction s; no Condon-Shortley phase; z-up.
// Straight-line code: 3 operations.
template <class T>
inline void sh_band1(T s_x, T s_y, T s_z, T& y1m1, T& y10, T& y11) {
  const T t0 = T(0.4886025119029199);
  y1m1 = t0 * s_y;
  y10 = t0 * s_z;
  y11 = t0 * s_x;
}

}  // namespace kernels
}  // namespace cgaprt

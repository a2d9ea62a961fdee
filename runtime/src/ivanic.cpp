// File: runtime/src/ivanic.cpp
// Purpose: the Ivanic-Ruedenberg real-SH rotation recurrence (see ivanic.hpp), plainly in loops.
//
// Notation of the papers (1996, with the 1998 errata): R^l_{m,n} is block l, m the output (row) and
// n the input (column) index. For l >= 2
//   R^l_{mn} = u_{mn} U_{mn} + v_{mn} V_{mn} + w_{mn} W_{mn},
// with d = [m == 0], D = (l+n)(l-n) if |n| < l else (2l)(2l-1),
//   u = sqrt((l+m)(l-m)/D),
//   v = 1/2 sqrt((1+d)(l+|m|-1)(l+|m|)/D) (1-2d),
//   w = -1/2 sqrt((l-|m|-1)(l-|m|)/D) (1-d),
// and U, V, W built from P(i, a, b) = R^1_{i,0} R^{l-1}_{a,b}             for |b| < l,
//                                     R^1_{i,1} R^{l-1}_{a,l-1} - R^1_{i,-1} R^{l-1}_{a,1-l}  for b = l,
//                                     R^1_{i,1} R^{l-1}_{a,1-l} + R^1_{i,-1} R^{l-1}_{a,l-1}  for b = -l.
// The errata concern the m < 0 branches of V and W (signs and which factor gets sqrt(1 + delta)).
#include "cgaprt/rotation/ivanic.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace cgaprt {
namespace {

constexpr int kMaxBands = 64;

// View of one packed block, indices m, n in -l..l.
template <class T>
struct Block {
  T* p;
  int l;
  T& operator()(int m, int n) const { return p[(m + l) * (2 * l + 1) + (n + l)]; }
};

template <class T>
T P(int i, int l, int a, int b, const Block<T>& r1, const Block<T>& prev) {
  const T ri1 = r1(i, 1), rim1 = r1(i, -1), ri0 = r1(i, 0);
  if (b == l) return ri1 * prev(a, l - 1) - rim1 * prev(a, 1 - l);
  if (b == -l) return ri1 * prev(a, 1 - l) + rim1 * prev(a, l - 1);
  return ri0 * prev(a, b);
}

template <class T>
void band(int l, const Block<T>& r1, const Block<T>& prev, const Block<T>& out) {
  for (int m = -l; m <= l; ++m) {
    const int am = m < 0 ? -m : m;
    const T d = (m == 0) ? T(1) : T(0);
    for (int n = -l; n <= l; ++n) {
      const T denom = (n > -l && n < l) ? T((l + n) * (l - n)) : T((2 * l) * (2 * l - 1));
      T value = 0;
      if (am < l) {  // u = 0 at |m| = l (and U would read outside band l-1)
        const T u = std::sqrt(T((l + m) * (l - m)) / denom);
        value += u * P(0, l, m, n, r1, prev);
      }
      {
        const T v = T(0.5) * std::sqrt((1 + d) * T((l + am - 1) * (l + am)) / denom) * (1 - 2 * d);
        T V;
        if (m == 0) {
          V = P(1, l, 1, n, r1, prev) + P(-1, l, -1, n, r1, prev);
        } else if (m > 0) {
          const T d1 = (m == 1) ? T(1) : T(0);
          V = P(1, l, m - 1, n, r1, prev) * std::sqrt(1 + d1);
          if (m != 1) V -= P(-1, l, 1 - m, n, r1, prev);
        } else {
          const T d1 = (m == -1) ? T(1) : T(0);
          V = P(-1, l, -m - 1, n, r1, prev) * std::sqrt(1 + d1);
          if (m != -1) V += P(1, l, m + 1, n, r1, prev);
        }
        value += v * V;
      }
      if (m != 0 && am < l - 1) {  // w = 0 at m = 0 and |m| >= l-1 (W would read outside band l-1)
        const T w = T(-0.5) * std::sqrt(T((l - am - 1) * (l - am)) / denom);
        const T W = (m > 0) ? P(1, l, m + 1, n, r1, prev) + P(-1, l, -m - 1, n, r1, prev)
                            : P(1, l, m - 1, n, r1, prev) - P(-1, l, 1 - m, n, r1, prev);
        value += w * W;
      }
      out(m, n) = value;
    }
  }
}

}  // namespace

template <class T>
void ivanic_rotation_blocks(int bands, bool cs_phase, const T m[9], T* packed) {
  if (bands < 1 || bands > kMaxBands)
    throw std::invalid_argument("ivanic_rotation_blocks: bands must be in [1, " + std::to_string(kMaxBands) +
                                "], got " + std::to_string(bands));
  packed[0] = 1;
  if (bands == 1) return;
  // Band 1: c' = P M P^T c with P the permutation (x, y, z) -> (y, z, x), because real band-1 SH
  // without the CS phase are sqrt(3/4pi) (y, z, x) and g(s) = f(M^T s).
  const Block<T> r1{packed + sh_rotation_block_offset(1), 1};
  constexpr int axis_of[3] = {1, 2, 0};  // SH index m+1 -> Cartesian axis: m=-1 y, m=0 z, m=+1 x
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r1(i - 1, j - 1) = m[axis_of[i] * 3 + axis_of[j]];
  for (int l = 2; l < bands; ++l)
    band(l, r1, Block<T>{packed + sh_rotation_block_offset(l - 1), l - 1},
         Block<T>{packed + sh_rotation_block_offset(l), l});
  if (cs_phase) {  // C D C, C = diag((-1)^m): flip entries where exactly one of m', m is odd
    for (int l = 1; l < bands; ++l) {
      const Block<T> b{packed + sh_rotation_block_offset(l), l};
      for (int i = -l; i <= l; ++i)
        for (int j = -l; j <= l; ++j)
          if ((i + j) & 1) b(i, j) = -b(i, j);
    }
  }
}

template <class T>
void sh_rotate_ivanic(int bands, bool cs_phase, const T q[4], const T* in, T* out, int channels, T* workspace) {
  if (channels < 1)
    throw std::invalid_argument("sh_rotate_ivanic: channels must be >= 1, got " + std::to_string(channels));
  std::vector<T> own;
  if (!workspace) {
    own.resize(sh_rotation_packed_size(bands < 1 ? 1 : bands));
    workspace = own.data();
  }
  T m[9];
  Rotor<T>::from_array(q).matrix(m);
  ivanic_rotation_blocks(bands, cs_phase, m, workspace);
  apply_sh_rotation_matrix(bands, workspace, 1, in, out, channels, 1);
}

template void ivanic_rotation_blocks<float>(int, bool, const float*, float*);
template void ivanic_rotation_blocks<double>(int, bool, const double*, double*);
template void sh_rotate_ivanic<float>(int, bool, const float*, const float*, float*, int, float*);
template void sh_rotate_ivanic<double>(int, bool, const double*, const double*, double*, int, double*);

}  // namespace cgaprt

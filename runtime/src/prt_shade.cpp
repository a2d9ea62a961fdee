// File: runtime/src/prt_shade.cpp
// Purpose: batched PRT shading, rgb_v = sum_i T_v[i] * L[i] (prt.hpp). The albedo and the Lambert 1/pi
// are inside T (see the bake), so this is a plain (V x n^2) by (n^2 x 3) product.
#include <string>

#include "cgaprt/rotation/parallel.hpp"
#include "cgaprt/prt/prt.hpp"

namespace cgaprt {

template <class T>
void shade_transfer(const T* transfer, std::size_t vertex_count, int coeffs, const double* light, T* rgb, int threads) {
  if (coeffs < 1) throw std::invalid_argument("transfer: needs at least one coefficient per vertex");
  // The light in the transfer's precision: float transfer -> float math (the GPU does the same).
  std::vector<T> L(light, light + 3 * std::size_t(coeffs));
  constexpr std::size_t kMinChunk = 1 << 14;  // threads only pay off on large meshes
  const int t = vertex_count < 2 * kMinChunk ? 1 : threads;
  parallel_for(vertex_count, t, [&](std::size_t begin, std::size_t end, int) {
    for (std::size_t v = begin; v < end; ++v) {
      const T* tv = transfer + v * std::size_t(coeffs);
      T r = 0, g = 0, b = 0;
      for (int i = 0; i < coeffs; ++i) {
        r += tv[i] * L[3 * i];
        g += tv[i] * L[3 * i + 1];
        b += tv[i] * L[3 * i + 2];
      }
      rgb[3 * v] = r;
      rgb[3 * v + 1] = g;
      rgb[3 * v + 2] = b;
    }
  });
}

template void shade_transfer<float>(const float*, std::size_t, int, const double*, float*, int);
template void shade_transfer<double>(const double*, std::size_t, int, const double*, double*, int);

}  // namespace cgaprt

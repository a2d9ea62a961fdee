// Every generated header, every kernel family and shape called header-only (instantiated in this
// translation unit), so the warning flags of CMakeLists.txt see all of the generated code.
#include <cstring>
#include <type_traits>
#include <vector>

#include "cgaprt/cgaprt.hpp"

namespace k = cgaprt::kernels;

template <class T>
static double every_shape(int bands, bool cs) {
  const std::size_t n = 11, nc = std::size_t(bands) * std::size_t(bands);
  std::vector<T> q(4 * n), in(n * nc * 5, T(0.25)), out(in.size()), y(n * nc);
  for (std::size_t s = 0; s < n; ++s) q[4 * s] = T(1);
  double sum = 0;
  for (int channels = 1; channels <= 5; ++channels) {
    k::sh_rotate<T>(bands, cs, q.data(), in.data(), out.data(), channels);
    k::sh_rotate_many<T>(bands, cs, n, q.data(), in.data(), out.data(), channels);
    k::sh_rotate_one_rotor<T>(bands, cs, n, q.data(), in.data(), out.data(), channels);
    k::sh_rotate_paper<T>(bands, cs, q.data(), in.data(), out.data(), channels);
    k::sh_rotate_paper_many<T>(bands, cs, n, q.data(), in.data(), out.data(), channels);
    k::sh_rotate_paper_one_rotor<T>(bands, cs, n, q.data(), in.data(), out.data(), channels);
    sum += double(out[0]);
  }
  std::vector<T> qs(4 * n, T(0));
  for (std::size_t s = 0; s < n; ++s) qs[s] = T(1);
  for (int channels = 1; channels <= 5; ++channels) {
    std::vector<T> soa(n * nc * std::size_t(channels), T(0.5)), soa_out(soa.size());
    k::sh_rotate_soa<T>(bands, cs, n, n, qs.data(), soa.data(), soa_out.data(), channels);
    k::sh_rotate_paper_soa<T>(bands, cs, n, n, qs.data(), soa.data(), soa_out.data(), channels);
    sum += double(soa_out[0]);
  }
  const std::vector<T> x(n, T(0)), yy(n, T(0)), z(n, T(1));
  k::sh_eval<T>(bands, cs, T(0), T(0), T(1), y.data());
  k::sh_eval_batch<T>(bands, cs, n, x.data(), yy.data(), z.data(), y.data());
  return sum + double(y[0]);
}

// The probe sampler on a 2x2x2 grid of valid probes with constant radiance and flat depth moments
// (weighted and trilinear), and the probe relight of two probes.
template <class T>
static double every_probe_kernel(int bands) {
  const std::size_t probes = 8, nc = std::size_t(bands) * std::size_t(bands), dres = 2;
  std::vector<T> radiance(probes * nc * 3, T(0.5)), info(probes * 4, T(1)), depth(probes * dres * dres * 2, T(1));
  const k::ProbeGridView<T> grid{
      radiance.data(), info.data(), depth.data(), {T(0), T(0), T(0)}, {T(1), T(1), T(1)}, {2, 2, 2}, int(dres),
      bands,           T(0.25),     T(0.2)};
  const T x[3] = {T(1), T(1), T(1)}, n[3] = {T(0), T(0), T(1)};
  T rgb[3], tri[3];
  k::probe_irradiance(grid, x, n, true, rgb);
  k::probe_irradiance(grid, x, n, false, tri);
  double sum = double(rgb[0] + tri[0]);
  if (std::is_same<T, float>::value) {
    std::vector<float> m(2 * nc * nc, 0.25f), light(nc * 3, 1.0f), out(2 * nc * 3);
    k::probe_relight(bands, 2, m.data(), light.data(), out.data());
    sum += double(out[0]);
  }
  return sum;
}

// Sum of every kernel's output on trivial input (identity rotors, +z directions) and the GLSL lengths.
double every_kernel() {
  double sum = 0;
  for (int bands = 1; bands <= k::max_bands; ++bands)
    for (bool cs : {false, true}) sum += every_shape<float>(bands, cs) + every_shape<double>(bands, cs);
  for (int bands = 1; bands <= k::probe_max_bands; ++bands)
    sum += every_probe_kernel<float>(bands) + every_probe_kernel<double>(bands);
  float y11 = 0, y10 = 0, y1m1 = 0;
  k::sh_band1<float>(0.0f, 1.0f, 0.0f, y1m1, y10, y11);
  return sum + double(y1m1 + y10 + y11) +
         double(cgaprt::glsl::sh_eval().size() + cgaprt::glsl::sh_rotate().size() +
                cgaprt::glsl::sh_rotate_paper().size() + cgaprt::glsl::sh_band1().size() +
                std::strlen(cgaprt::glsl::sh_rotate_pieces[cgaprt::glsl::sh_rotate_piece_count - 1]));
}

// File: runtime/include/cgaprt/prt/irradiance.hpp
// Purpose: irradiance from SH radiance by cosine-lobe convolution (Funk-Hecke), with optional windowing.
//
// Units and factors, written out because engines differ here:
//   radiance  L(s) = sum_i L_i Y_i(s)                       (what project_envmap / project_function give)
//   irradiance E(n) = integral of L(s) max(0, n.s) ds = sum_{l,m} A_l L_lm Y_lm(n)
//     A_0 = pi, A_1 = 2 pi / 3, A_l = 0 for odd l > 1, and for even l >= 2
//     A_l = 2 pi (-1)^(l/2 - 1) / ((l + 2)(l - 1)) * l! / (2^l ((l/2)!)^2)   (A_2 = pi / 4).
//   No 1/pi and no albedo are included: a Lambertian surface of albedo rho leaves with radiance
//   B(n) = rho / pi * E(n). A constant radiance L gives E = pi L and B = rho L.
//   Ramamoorthi-Hanrahan's c1..c5 (0.429043, 0.511664, 0.743125, 0.886227, 0.247708) are these A_l
//   times the band-2 SH constants, folded into a quadratic form; the same numbers.
// Convolution scales whole bands, so it is the same with or without the Condon-Shortley phase.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace cgaprt {

// A_l above; l >= 0.
double cosine_lobe(int l);

// Per-band windows against ringing (Sloan, "Stupid Spherical Harmonics Tricks"), width w > 0:
//   hanning: (1 + cos(pi l / w)) / 2 for l < w, else 0
//   lanczos: sinc(l / w) = sin(pi l / w) / (pi l / w) for l < w (1 at l = 0), else 0
// w = bands is the usual choice (the first band not kept would be the first zero).
enum class SHWindow { none, hanning, lanczos };
SHWindow parse_window(const std::string& name);  // "none", "hanning" (alias "hann"), "lanczos"
std::vector<double> sh_window(SHWindow window, int bands, double width);

// out[i][c] = A_l * window_l * in[i][c] for coefficient rows i = l(l+1)+m; layout [bands^2][channels].
// in == out is allowed.
template <class T>
void irradiance_coeffs(int bands, int channels, const T* in, T* out, SHWindow window = SHWindow::none,
                       double width = 0.0);

// E(n) for n normals [n][3] (normalised here; a zero normal is an error) from RADIANCE coefficients
// [bands^2][channels] (convolved inside: A_l and the window are applied, do not pass irradiance_coeffs'
// output). out [n][channels]. cs_phase must match the coefficients' convention. width <= 0 -> bands.
template <class T>
void irradiance_at(int bands, bool cs_phase, std::size_t n, const T* normals, const T* radiance_coeffs, int channels,
                   T* out, SHWindow window = SHWindow::none, double width = 0.0, int threads = 0);

}  // namespace cgaprt

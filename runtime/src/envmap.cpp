// File: runtime/src/envmap.cpp
// Purpose: environment-map layouts, exact texel solid angles and SH projection of images (envmap.hpp).
// Work is split into fixed units (one texel row, or one face row of a cube); each unit's partial sums
// are stored and then added in unit order, so results do not depend on the thread count.
#include "cgaprt/io/envmap.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "cgaprt/kernels/sh_eval.hpp"
#include "cgaprt/rotation/parallel.hpp"
#include "cgaprt/prt/sphere_samples.hpp"

namespace cgaprt {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Integration nodes of one work unit, structure of arrays (what sh_eval_batch takes).
struct Nodes {
  std::vector<double> x, y, z, w;
  std::size_t size() const { return x.size(); }
  void clear() { x.clear(), y.clear(), z.clear(), w.clear(); }
  void push(double a, double b, double c, double weight) {
    x.push_back(a), y.push_back(b), z.push_back(c), w.push_back(weight);
  }
  void resize(std::size_t n) { x.resize(n), y.resize(n), z.resize(n), w.resize(n); }
};
struct TexelNodes {
  std::size_t pixel;       // texel index row * width + col in the image
  std::size_t begin, end;  // its nodes
};

std::string shape_text(std::size_t w, std::size_t h) { return std::to_string(w) + "x" + std::to_string(h); }

// OpenGL cube-map table (envmap.hpp), not normalised.
void cube_face_direction(int face, double sc, double tc, double d[3]) {
  switch (face) {
    case 0:
      d[0] = 1;
      d[1] = -tc;
      d[2] = -sc;
      break;
    case 1:
      d[0] = -1;
      d[1] = -tc;
      d[2] = sc;
      break;
    case 2:
      d[0] = sc;
      d[1] = 1;
      d[2] = tc;
      break;
    case 3:
      d[0] = sc;
      d[1] = -1;
      d[2] = -tc;
      break;
    case 4:
      d[0] = sc;
      d[1] = -tc;
      d[2] = 1;
      break;
    default:
      d[0] = -sc;
      d[1] = -tc;
      d[2] = -1;
      break;
  }
}

// Solid angle of the face-plane rectangle [0, a] x [0, b] (signed), the classic atan formula.
double cube_corner_area(double a, double b) { return std::atan2(a * b, std::sqrt(1.0 + a * a + b * b)); }

struct Geometry {
  EnvLayout layout = EnvLayout::latlong;
  std::size_t width = 0, height = 0, face = 0;  // face = S for cube layouts
  std::vector<double> gx, gw;                   // k-point Gauss-Legendre on [-1, 1]
  std::vector<double> px, pw;                   // 4-point rule for the probe's rim pieces
  std::vector<double> cphi, sphi, wphi;         // lat-long: cos, sin and weight of the k phi nodes of each column
};

Geometry make_geometry(EnvLayout layout, std::size_t width, std::size_t height, int subsamples, int bands) {
  if (subsamples == 0) subsamples = auto_subsamples(layout, width, height, bands);
  if (subsamples < 1 || subsamples > 8)
    throw std::invalid_argument("subsamples must be 1..8 Gauss-Legendre nodes per texel side (or 0 = automatic), got " +
                                std::to_string(subsamples));
  Geometry g;
  g.layout = layout, g.width = width, g.height = height;
  if (layout == EnvLayout::cube_faces) g.face = width;
  if (layout == EnvLayout::cube_cross_horizontal) g.face = width / 4;
  if (layout == EnvLayout::cube_cross_vertical) g.face = width / 3;
  gauss_legendre(std::size_t(subsamples), g.gx, g.gw);
  gauss_legendre(4, g.px, g.pw);
  if (layout == EnvLayout::latlong) {
    const std::size_t k = g.gx.size();
    for (std::size_t j = 0; j < width; ++j) {
      const double p0 = kPi - 2.0 * kPi * double(j + 1) / double(width),
                   p1 = kPi - 2.0 * kPi * double(j) / double(width);
      for (std::size_t b = 0; b < k; ++b) {
        const double p = 0.5 * (p0 + p1) + 0.5 * (p1 - p0) * g.gx[b];
        g.cphi.push_back(std::cos(p));
        g.sphi.push_back(std::sin(p));
        g.wphi.push_back(0.5 * (p1 - p0) * g.gw[b]);
      }
    }
  }
  return g;
}

std::size_t unit_count(const Geometry& g) {
  switch (g.layout) {
    case EnvLayout::latlong:
    case EnvLayout::angular_probe: return g.height;
    default: return 6 * g.face;
  }
}

// Image position of texel (i, j) of cube face f.
std::size_t cube_pixel(const Geometry& g, int f, std::size_t i, std::size_t j) {
  const std::size_t S = g.face;
  if (g.layout == EnvLayout::cube_faces) return (std::size_t(f) * S + i) * g.width + j;
  // block (column, row) of each face in the cross, order +x, -x, +y, -y, +z, -z
  static const int hcol[6] = {2, 0, 1, 1, 1, 3}, hrow[6] = {1, 1, 0, 2, 1, 1};
  static const int vcol[6] = {2, 0, 1, 1, 1, 1}, vrow[6] = {1, 1, 0, 2, 1, 3};
  const bool vertical = g.layout == EnvLayout::cube_cross_vertical;
  const std::size_t bc = std::size_t(vertical ? vcol[f] : hcol[f]), br = std::size_t(vertical ? vrow[f] : hrow[f]);
  if (vertical && f == 5) i = S - 1 - i, j = S - 1 - j;  // -z is stored rotated by 180 degrees
  return (br * S + i) * g.width + bc * S + j;
}

// Probe: direction of normalised image point (a, b), |(a, b)| <= 1.
void probe_direction(double a, double b, double d[3]) {
  const double r = std::hypot(a, b);
  const double s = r > 1e-12 ? std::sin(kPi * r) / r : kPi;  // sin(pi r) / r, limit pi
  d[0] = std::cos(kPi * r);
  d[1] = -s * a;
  d[2] = s * b;
}

// Probe texel [a0, a1] x [b0, b1] cut by the rim: integrate over texel-and-disc in polar coordinates
// (d omega = pi sin(pi r) dr d alpha), split in angle at the corners and at the rim's edge crossings
// so that both radial limits are smooth in alpha on every piece. The texel does not contain the origin.
void probe_rim_nodes(const Geometry& g, double a0, double a1, double b0, double b1, Nodes& nodes) {
  const double ac = std::atan2(0.5 * (b0 + b1), 0.5 * (a0 + a1));
  const double ca = std::cos(ac), sa = std::sin(ac);
  auto rel = [&](double a, double b) { return std::atan2(-sa * a + ca * b, ca * a + sa * b); };
  double breaks[12];
  int nb = 0;
  for (double a : {a0, a1})
    for (double b : {b0, b1}) breaks[nb++] = rel(a, b);
  const double lo = *std::min_element(breaks, breaks + nb), hi = *std::max_element(breaks, breaks + nb);
  for (double a : {a0, a1})
    if (std::abs(a) < 1.0) {
      const double s = std::sqrt(1.0 - a * a);
      for (double b : {s, -s})
        if (b > b0 && b < b1) breaks[nb++] = rel(a, b);
    }
  for (double b : {b0, b1})
    if (std::abs(b) < 1.0) {
      const double s = std::sqrt(1.0 - b * b);
      for (double a : {s, -s})
        if (a > a0 && a < a1) breaks[nb++] = rel(a, b);
    }
  std::sort(breaks, breaks + nb);
  for (int p = 0; p + 1 < nb; ++p) {
    const double d0 = std::max(lo, breaks[p]), d1 = std::min(hi, breaks[p + 1]);
    if (!(d1 - d0 > 1e-15)) continue;
    for (std::size_t q = 0; q < g.px.size(); ++q) {
      const double alpha = ac + 0.5 * (d0 + d1) + 0.5 * (d1 - d0) * g.px[q];
      const double wa = 0.5 * (d1 - d0) * g.pw[q];
      const double eu = std::cos(alpha), ev = std::sin(alpha);
      double tin = 0.0, tout = std::numeric_limits<double>::infinity();
      bool empty = false;
      for (int axis = 0; axis < 2; ++axis) {
        const double e = axis == 0 ? eu : ev, m0 = axis == 0 ? a0 : b0, m1 = axis == 0 ? a1 : b1;
        if (std::abs(e) > 1e-300) {
          double t0 = m0 / e, t1 = m1 / e;
          if (t0 > t1) std::swap(t0, t1);
          tin = std::max(tin, t0);
          tout = std::min(tout, t1);
        } else if (m0 > 0.0 || m1 < 0.0) {
          empty = true;
        }
      }
      const double r1 = std::min(tout, 1.0);
      if (empty || !(r1 > tin)) continue;
      for (std::size_t s = 0; s < g.px.size(); ++s) {
        const double r = 0.5 * (tin + r1) + 0.5 * (r1 - tin) * g.px[s];
        const double w = wa * 0.5 * (r1 - tin) * g.pw[s] * kPi * std::sin(kPi * r);
        const double sr = std::sin(kPi * r);
        nodes.push(std::cos(kPi * r), -sr * eu, sr * ev, w);
      }
    }
  }
}

// Fills the integration nodes of work unit `unit`, grouped by texel.
void unit_nodes(const Geometry& g, std::size_t unit, Nodes& nodes, std::vector<TexelNodes>& texels) {
  nodes.clear();
  texels.clear();
  const std::size_t k = g.gx.size();
  if (g.layout == EnvLayout::latlong) {
    // Gauss-Legendre in z = cos(theta), where d omega = dz dphi: the weights of a texel add up to its
    // band area (cos theta0 - cos theta1) dphi by construction, and zonal harmonics (polynomials in z)
    // are integrated exactly up to degree 2k - 1.
    const std::size_t i = unit, W = g.width, H = g.height;
    const double z0 = std::cos(kPi * double(i) / double(H)), z1 = std::cos(kPi * double(i + 1) / double(H));
    double st[8], ct[8], wt[8];
    for (std::size_t a = 0; a < k; ++a) {
      ct[a] = 0.5 * (z0 + z1) + 0.5 * (z0 - z1) * g.gx[a];
      st[a] = std::sqrt(std::max(0.0, 1.0 - ct[a] * ct[a]));
      wt[a] = 0.5 * (z0 - z1) * g.gw[a];
    }
    const std::size_t per = k * k;
    nodes.resize(W * per);
    texels.resize(W);
    double* x = nodes.x.data();
    double* y = nodes.y.data();
    double* z = nodes.z.data();
    double* w = nodes.w.data();
    for (std::size_t j = 0; j < W; ++j) {
      for (std::size_t b = 0; b < k; ++b) {
        const double cp = g.cphi[j * k + b], sp = g.sphi[j * k + b], wp = g.wphi[j * k + b];
        for (std::size_t a = 0; a < k; ++a) {
          const std::size_t n = j * per + b * k + a;
          x[n] = st[a] * cp, y[n] = st[a] * sp, z[n] = ct[a], w[n] = wt[a] * wp;
        }
      }
      texels[j] = {i * W + j, j * per, (j + 1) * per};
    }
    return;
  }
  if (g.layout == EnvLayout::angular_probe) {
    const std::size_t i = unit, W = g.width, H = g.height;
    const double b0 = 1.0 - 2.0 * double(i + 1) / double(H), b1 = 1.0 - 2.0 * double(i) / double(H);
    for (std::size_t j = 0; j < W; ++j) {
      const double a0 = -1.0 + 2.0 * double(j) / double(W), a1 = -1.0 + 2.0 * double(j + 1) / double(W);
      const double da = std::max({0.0, a0, -a1}), db = std::max({0.0, b0, -b1});
      if (std::hypot(da, db) >= 1.0) continue;  // wholly outside the disc
      const double rmax = std::hypot(std::max(std::abs(a0), std::abs(a1)), std::max(std::abs(b0), std::abs(b1)));
      const std::size_t begin = nodes.size();
      if (rmax <= 1.0) {
        for (std::size_t p = 0; p < k; ++p)
          for (std::size_t q = 0; q < k; ++q) {
            const double a = 0.5 * (a0 + a1) + 0.5 * (a1 - a0) * g.gx[q];
            const double b = 0.5 * (b0 + b1) + 0.5 * (b1 - b0) * g.gx[p];
            const double r = std::hypot(a, b);
            const double density = r > 1e-12 ? kPi * std::sin(kPi * r) / r : kPi * kPi;
            double d[3];
            probe_direction(a, b, d);
            nodes.push(d[0], d[1], d[2], 0.25 * (a1 - a0) * (b1 - b0) * g.gw[p] * g.gw[q] * density);
          }
      } else {
        probe_rim_nodes(g, a0, a1, b0, b1, nodes);
      }
      if (nodes.size() > begin) texels.push_back({i * W + j, begin, nodes.size()});
    }
    return;
  }
  // cube layouts: unit = face row
  const std::size_t S = g.face;
  const int f = int(unit / S);
  const std::size_t i = unit % S;
  const double b0 = -1.0 + 2.0 * double(i) / double(S), b1 = -1.0 + 2.0 * double(i + 1) / double(S);
  for (std::size_t j = 0; j < S; ++j) {
    const double a0 = -1.0 + 2.0 * double(j) / double(S), a1 = -1.0 + 2.0 * double(j + 1) / double(S);
    const double exact =
        cube_corner_area(a1, b1) - cube_corner_area(a0, b1) - cube_corner_area(a1, b0) + cube_corner_area(a0, b0);
    const std::size_t begin = nodes.size();
    double sum = 0.0;
    for (std::size_t p = 0; p < k; ++p)
      for (std::size_t q = 0; q < k; ++q) {
        const double a = 0.5 * (a0 + a1) + 0.5 * (a1 - a0) * g.gx[q];
        const double b = 0.5 * (b0 + b1) + 0.5 * (b1 - b0) * g.gx[p];
        const double len2 = 1.0 + a * a + b * b, inv = 1.0 / std::sqrt(len2);
        double d[3];
        cube_face_direction(f, a, b, d);
        const double w = 0.25 * (a1 - a0) * (b1 - b0) * g.gw[p] * g.gw[q] * inv / len2;
        nodes.push(d[0] * inv, d[1] * inv, d[2] * inv, w);
        sum += w;
      }
    for (std::size_t n = begin; n < nodes.size(); ++n) nodes.w[n] *= exact / sum;
    texels.push_back({cube_pixel(g, f, i, j), begin, nodes.size()});
  }
}

// out[c][ch] += L_t[ch] * sum over the texel's nodes of w Y_c, for every texel of a unit. N2 > 0 fixes
// the coefficient count at compile time (0: use n2).
template <std::size_t N2, class T>
void accumulate_texels(const std::vector<TexelNodes>& texels, const double* w, const double* y, const T* rgb,
                       std::size_t width, std::size_t n2, double* out) {
  if (N2 > 0) n2 = N2;
  double fixed[N2 > 0 ? N2 : 1];
  std::vector<double> dynamic(N2 > 0 ? 0 : n2);
  double* sum = N2 > 0 ? fixed : dynamic.data();
  for (const TexelNodes& t : texels) {
    const double r = double(rgb[3 * t.pixel]), g = double(rgb[3 * t.pixel + 1]), b = double(rgb[3 * t.pixel + 2]);
    if (!(std::isfinite(r) && std::isfinite(g) && std::isfinite(b)))
      throw std::invalid_argument("project_envmap: texel (row " + std::to_string(t.pixel / width) + ", column " +
                                  std::to_string(t.pixel % width) + ") is not finite (NaN or Inf)");
    if (r == 0.0 && g == 0.0 && b == 0.0) continue;
    for (std::size_t c = 0; c < n2; ++c) sum[c] = 0.0;
    for (std::size_t i = t.begin; i < t.end; ++i) {
      const double wi = w[i];
      const double* yi = y + i * n2;
      for (std::size_t c = 0; c < n2; ++c) sum[c] += wi * yi[c];
    }
    for (std::size_t c = 0; c < n2; ++c) {
      out[3 * c] += sum[c] * r;
      out[3 * c + 1] += sum[c] * g;
      out[3 * c + 2] += sum[c] * b;
    }
  }
}

void check_bands(int bands) {
  if (bands < 1 || bands > kernels::max_bands)
    throw std::invalid_argument("bands must be in [1, " + std::to_string(kernels::max_bands) + "], got " +
                                std::to_string(bands));
}

}  // namespace

int auto_subsamples(EnvLayout layout, std::size_t width, std::size_t height, int bands) {
  // Angular size of a texel where it is largest (lat-long: max(dtheta, dphi); probe: pi * 2/W at the
  // centre; cube: 2/S at a face centre). A k-point Gauss-Legendre rule misses terms of order
  // (l h)^(2k) / (2k)! of a texel's integral of a band-l harmonic; pick k so that this is <= 1e-6.
  double h = 0.0;
  switch (layout) {
    case EnvLayout::latlong: h = std::max(kPi / double(height), 2.0 * kPi / double(width)); break;
    case EnvLayout::angular_probe: h = 2.0 * kPi / double(width); break;
    case EnvLayout::cube_faces: h = 2.0 / double(width); break;
    case EnvLayout::cube_cross_horizontal: h = 2.0 / double(width / 4); break;
    case EnvLayout::cube_cross_vertical: h = 2.0 / double(width / 3); break;
  }
  const double lh = double(std::max(bands, 1)) * h;
  double term = lh * lh * lh * lh / 24.0;  // k = 2
  int k = 2;
  while (k < 8 && term > 1e-6) {
    ++k;
    term *= lh * lh / double((2 * k - 1) * (2 * k));
  }
  return k;
}

std::string layout_name(EnvLayout layout) {
  switch (layout) {
    case EnvLayout::latlong: return "latlong";
    case EnvLayout::angular_probe: return "angular_probe";
    case EnvLayout::cube_faces: return "cube_faces";
    case EnvLayout::cube_cross_horizontal: return "cube_cross_horizontal";
    case EnvLayout::cube_cross_vertical: return "cube_cross_vertical";
  }
  return "?";
}

EnvLayout parse_layout(const std::string& name) {
  if (name == "latlong" || name == "equirectangular") return EnvLayout::latlong;
  if (name == "angular_probe" || name == "probe" || name == "angular") return EnvLayout::angular_probe;
  if (name == "cube_faces" || name == "cube") return EnvLayout::cube_faces;
  if (name == "cube_cross_horizontal" || name == "hcross") return EnvLayout::cube_cross_horizontal;
  if (name == "cube_cross_vertical" || name == "vcross") return EnvLayout::cube_cross_vertical;
  throw std::invalid_argument("unknown environment-map layout '" + name +
                              "' (expected latlong, angular_probe, cube_faces, cube_cross_horizontal or "
                              "cube_cross_vertical; aliases equirectangular, probe, angular, cube, hcross, vcross)");
}

EnvLayout infer_layout(std::size_t width, std::size_t height, const std::string& what) {
  if (width == 2 * height) return EnvLayout::latlong;
  if (width == height) return EnvLayout::angular_probe;
  if (3 * width == 4 * height) return EnvLayout::cube_cross_horizontal;
  if (4 * width == 3 * height) return EnvLayout::cube_cross_vertical;
  throw std::invalid_argument(what + ": cannot infer the environment-map layout of a " + shape_text(width, height) +
                              " image (recognised: 2:1 latlong, 1:1 angular_probe, 4:3 cube_cross_horizontal, "
                              "3:4 cube_cross_vertical); pass layout= explicitly");
}

void check_layout_shape(EnvLayout layout, std::size_t width, std::size_t height, const std::string& what) {
  const std::string shape = shape_text(width, height);
  if (width == 0 || height == 0) throw std::invalid_argument(what + ": empty image (" + shape + ")");
  switch (layout) {
    case EnvLayout::latlong: return;
    case EnvLayout::angular_probe:
      if (width != height || width < 4)
        throw std::invalid_argument(what + ": an angular_probe image must be square and at least 4x4, got " + shape);
      return;
    case EnvLayout::cube_faces:
      if (height != 6 * width)
        throw std::invalid_argument(
            what + ": cube_faces needs 6 square faces (S x 6S, i.e. a (6, S, S, 3) array), got " + shape);
      return;
    case EnvLayout::cube_cross_horizontal:
      if (3 * width != 4 * height || width % 4 != 0)
        throw std::invalid_argument(what + ": cube_cross_horizontal needs a 4S x 3S image, got " + shape);
      return;
    case EnvLayout::cube_cross_vertical:
      if (4 * width != 3 * height || width % 3 != 0)
        throw std::invalid_argument(what + ": cube_cross_vertical needs a 3S x 4S image, got " + shape);
      return;
  }
}

void envmap_texel_geometry(EnvLayout layout, std::size_t width, std::size_t height, int subsamples,
                           std::vector<double>& directions, std::vector<double>& solid_angles) {
  check_layout_shape(layout, width, height, "envmap_texel_geometry");
  const Geometry g = make_geometry(layout, width, height, subsamples, kernels::max_bands);
  directions.assign(width * height * 3, 0.0);
  solid_angles.assign(width * height, 0.0);
  Nodes nodes;
  std::vector<TexelNodes> texels;
  const std::size_t units = unit_count(g);
  for (std::size_t u = 0; u < units; ++u) {
    unit_nodes(g, u, nodes, texels);
    for (const TexelNodes& t : texels) {
      double w = 0.0;
      for (std::size_t n = t.begin; n < t.end; ++n) w += nodes.w[n];
      solid_angles[t.pixel] = w;
    }
  }
  // texel-centre directions
  for (std::size_t row = 0; row < height; ++row)
    for (std::size_t col = 0; col < width; ++col) {
      const std::size_t p = row * width + col;
      if (solid_angles[p] == 0.0 && layout != EnvLayout::latlong) continue;
      double* d = &directions[3 * p];
      const double u = (double(col) + 0.5) / double(width), v = (double(row) + 0.5) / double(height);
      if (layout == EnvLayout::latlong) {
        const double theta = kPi * v, phi = kPi - 2.0 * kPi * u;
        d[0] = std::sin(theta) * std::cos(phi), d[1] = std::sin(theta) * std::sin(phi), d[2] = std::cos(theta);
      } else if (layout == EnvLayout::angular_probe) {
        double a = 2.0 * u - 1.0, b = 1.0 - 2.0 * v;
        const double r = std::hypot(a, b);
        if (r > 1.0) a /= r, b /= r;
        probe_direction(a, b, d);
      }
    }
  if (layout == EnvLayout::latlong || layout == EnvLayout::angular_probe) return;
  for (int f = 0; f < 6; ++f)
    for (std::size_t i = 0; i < g.face; ++i)
      for (std::size_t j = 0; j < g.face; ++j) {
        const double sc = 2.0 * (double(j) + 0.5) / double(g.face) - 1.0;
        const double tc = 2.0 * (double(i) + 0.5) / double(g.face) - 1.0;
        double* d = &directions[3 * cube_pixel(g, f, i, j)];
        cube_face_direction(f, sc, tc, d);
        const double inv = 1.0 / std::sqrt(1.0 + sc * sc + tc * tc);
        d[0] *= inv, d[1] *= inv, d[2] *= inv;
      }
}

template <class T>
std::vector<double> project_envmap(const T* rgb, std::size_t width, std::size_t height, EnvLayout layout, int bands,
                                   bool cs_phase, const EnvProjectOptions& options) {
  check_bands(bands);
  check_layout_shape(layout, width, height, "project_envmap");
  const Geometry g = make_geometry(layout, width, height, options.subsamples, bands);
  const std::size_t n2 = std::size_t(bands) * std::size_t(bands);
  const std::size_t units = unit_count(g);
  std::vector<double> partial(units * n2 * 3, 0.0);
  parallel_for(units, options.threads, [&](std::size_t begin, std::size_t end, int) {
    Nodes nodes;
    std::vector<TexelNodes> texels;
    std::vector<double> y;
    for (std::size_t u = begin; u < end; ++u) {
      unit_nodes(g, u, nodes, texels);
      const std::size_t n = nodes.size();
      y.resize(n * n2);
      kernels::sh_eval_batch<double>(bands, cs_phase, n, nodes.x.data(), nodes.y.data(), nodes.z.data(), y.data());
      double* out = &partial[u * n2 * 3];
      switch (bands) {  // fixed coefficient counts let the compiler unroll and vectorise the sums
        case 1: accumulate_texels<1>(texels, nodes.w.data(), y.data(), rgb, width, 1, out); break;
        case 2: accumulate_texels<4>(texels, nodes.w.data(), y.data(), rgb, width, 4, out); break;
        case 3: accumulate_texels<9>(texels, nodes.w.data(), y.data(), rgb, width, 9, out); break;
        case 4: accumulate_texels<16>(texels, nodes.w.data(), y.data(), rgb, width, 16, out); break;
        case 5: accumulate_texels<25>(texels, nodes.w.data(), y.data(), rgb, width, 25, out); break;
        case 6: accumulate_texels<36>(texels, nodes.w.data(), y.data(), rgb, width, 36, out); break;
        case 7: accumulate_texels<49>(texels, nodes.w.data(), y.data(), rgb, width, 49, out); break;
        case 8: accumulate_texels<64>(texels, nodes.w.data(), y.data(), rgb, width, 64, out); break;
        default: accumulate_texels<0>(texels, nodes.w.data(), y.data(), rgb, width, n2, out); break;
      }
    }
  });
  std::vector<double> result(n2 * 3, 0.0);
  for (std::size_t u = 0; u < units; ++u)
    for (std::size_t c = 0; c < n2 * 3; ++c) result[c] += partial[u * n2 * 3 + c];
  return result;
}

template std::vector<double> project_envmap<float>(const float*, std::size_t, std::size_t, EnvLayout, int, bool,
                                                   const EnvProjectOptions&);
template std::vector<double> project_envmap<double>(const double*, std::size_t, std::size_t, EnvLayout, int, bool,
                                                    const EnvProjectOptions&);

}  // namespace cgaprt

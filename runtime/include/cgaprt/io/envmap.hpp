// File: runtime/include/cgaprt/io/envmap.hpp
// Purpose: environment-map layouts (texel <-> direction, exact texel solid angles) and their projection
// onto real SH. All directions are in cgaprt's frame: z-up, theta from +z, phi from +x towards +y.
//
// What a projection computes. The image is read as piecewise constant over its texels (each texel's
// radiance holds over the texel's whole patch of sphere), and coefficient i is the integral of that
// function times Y_i:  c_i = sum_t L_t * integral over texel t of Y_i(s) ds.
// The texel integrals use a k x k Gauss-Legendre rule in the texel's own parameters (k = subsamples),
// weighted by the layout's solid-angle density so that each texel's weights add up to its EXACT solid
// angle:
//   lat-long : (cos theta0 - cos theta1) * dphi            (the band area; the rule runs in z = cos theta
//              and phi, where d omega = dz dphi, so zonal terms are exact up to degree 2k - 1)
//   cube     : F(a1,b1) - F(a0,b1) - F(a1,b0) + F(a0,b0),  F(a,b) = atan2(a b, sqrt(1 + a^2 + b^2))
//              (face coordinates a, b in [-1, 1] on the face plane at distance 1; the weights, density
//              (1 + a^2 + b^2)^(-3/2), are rescaled to this value)
//   probe    : density pi sin(pi r) / r over the unit disc in normalised image coordinates (derived
//              below); no elementary closed form, so texels wholly inside the disc use the k x k rule
//              and texels cut by the rim are integrated in polar coordinates piece by piece (Gauss-
//              Legendre in angle and radius between the rim and edge crossings), which is exact to
//              rounding for the smooth integrand.
// k = 0 (the default) picks k from the texel size and the band count (auto_subsamples), so that a
// constant map projects to its DC term and zeros to ~1e-9 or better at any resolution; k = 1 is the
// plain "centre direction times exact solid angle" rule (for lat-long the centre in z = cos theta,
// the row's equal-area middle, rather than in theta).
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace cgaprt {

// Texel (row, col) of a W x H image, row 0 at the top; u = (col + 1/2) / W and v = (row + 1/2) / H
// for texel centres (u, v in [0, 1], v growing downwards).
enum class EnvLayout {
  // Equirectangular, Blender/Cycles-compatible (z-up): theta = pi v (top row +z, bottom row -z),
  // phi = pi - 2 pi u: the left edge looks along -x, u = 1/4 along +y, the centre column along +x,
  // u = 3/4 along -y. d = (sin theta cos phi, sin theta sin phi, cos theta). Any W x H (2:1 typical).
  latlong,
  // Debevec's angular map ("light probe"), square. Normalised coordinates a = 2u - 1 (right),
  // b = 1 - 2v (up); r = sqrt(a^2 + b^2) <= 1; the angle from the view axis is pi r (centre = view
  // axis, rim = straight behind). In Debevec's own frame (y up, looking along -z, x right) this is
  // r = acos(-Dz) / (pi sqrt(Dx^2 + Dy^2)), (a, b) = r (Dx, Dy). cgaprt puts the view axis along +x and
  // image up along +z, so image right is -y (as in the lat-long map's centre):
  //   d = (cos(pi r), -sin(pi r) a / r, sin(pi r) b / r).
  // Solid angle: d(omega) = sin(pi r) d(pi r) d(alpha) = pi sin(pi r) dr d(alpha) = (pi sin(pi r) / r) da db
  // (alpha = polar angle in the image), zero outside the disc; it integrates to 4 pi.
  angular_probe,
  // Six square faces stacked top to bottom in OpenGL order +x, -x, +y, -y, +z, -z: a (6, S, S, 3) array,
  // or an S x 6S image. Each face uses the OpenGL cube-map table (GL spec "Cube Map Texture Selection")
  // with the face's row 0 at t = 0 and column 0 at s = 0; sc = 2s - 1, tc = 2t - 1:
  //   +x: (1, -tc, -sc)   -x: (-1, -tc, sc)   +y: (sc, 1, tc)
  //   -y: (sc, -1, -tc)   +z: (sc, -tc, 1)    -z: (-sc, -tc, -1)      (then normalised)
  // The table is applied to cgaprt's axes as they are (no y-up -> z-up swap): the face called +z is the
  // one seen looking up. A y-up cube map is an SH rotation away (rotate the coefficients).
  cube_faces,
  // 4:3 horizontal cross, faces S = W / 4 wide, every face as in cube_faces (not rotated):
  //         [+y]
  //   [-x]  [+z]  [+x]  [-z]
  //         [-y]
  // Adjacent faces share their edges with this table, so the cross is seamless.
  cube_cross_horizontal,
  // 3:4 vertical cross, S = W / 3; the same as the horizontal one with -z moved below -y and rotated
  // by 180 degrees (so it stays seamless with -y):
  //         [+y]
  //   [-x]  [+z]  [+x]
  //         [-y]
  //         [-z]  (rotated 180 degrees)
  cube_cross_vertical,
};

// "latlong", "angular_probe", "cube_faces", "cube_cross_horizontal", "cube_cross_vertical".
std::string layout_name(EnvLayout layout);
// Accepts the names above and the aliases "equirectangular", "probe", "angular", "cube", "hcross",
// "vcross"; throws std::invalid_argument listing them otherwise.
EnvLayout parse_layout(const std::string& name);
// The layout an image's shape implies where unambiguous: 2:1 lat-long, 1:1 angular probe, 4:3
// horizontal cross, 3:4 vertical cross. Throws std::invalid_argument (naming `what`) otherwise.
EnvLayout infer_layout(std::size_t width, std::size_t height, const std::string& what);
// Throws std::invalid_argument naming `what` if a width x height image cannot have `layout`
// (cube_faces: width = S, height = 6 S).
void check_layout_shape(EnvLayout layout, std::size_t width, std::size_t height, const std::string& what);

// Texel-centre directions and exact texel solid angles (same order as the image's texels, [h*w][3] and
// [h*w]); texels a layout does not use (outside the probe's disc, the cross's empty blocks) get
// direction (0, 0, 0) and solid angle 0. Probe texels cut by the rim get the direction of their centre
// pulled onto the disc. The solid angles sum to 4 pi.
// subsamples as in EnvProjectOptions (0: auto for the largest band count); it only matters for the probe.
void envmap_texel_geometry(EnvLayout layout, std::size_t width, std::size_t height, int subsamples,
                           std::vector<double>& directions, std::vector<double>& solid_angles);

// Gauss-Legendre nodes per texel side chosen when subsamples = 0: the smallest k in [2, 8] with
// (bands * h)^(2k) / (2k)! <= 1e-6, h the largest texel's angular size (2 for maps of 512 x 256 and
// larger at 3 bands).
int auto_subsamples(EnvLayout layout, std::size_t width, std::size_t height, int bands);

struct EnvProjectOptions {
  int subsamples = 0;  // Gauss-Legendre nodes per texel side: 0 = auto_subsamples, 1 = centre rule, up to 8
  int threads = 0;     // 0 = default_thread_count(); the result does not depend on it (fixed-order sums)
};

// Projects an RGB image (rgb[(row * width + col) * 3 + c], top row first; T = float or double) onto
// `bands` bands of real orthonormal SH (cs_phase as in the kernels: false = no Condon-Shortley phase).
// Returns [bands^2][3] doubles in l(l+1)+m order. The sums are kept in double. A non-finite texel that
// the layout uses is a std::invalid_argument naming its row and column.
template <class T>
std::vector<double> project_envmap(const T* rgb, std::size_t width, std::size_t height, EnvLayout layout, int bands,
                                   bool cs_phase, const EnvProjectOptions& options = {});

}  // namespace cgaprt

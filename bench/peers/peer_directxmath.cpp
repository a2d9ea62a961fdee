// File: bench/peers/peer_directxmath.cpp
// Purpose: DirectXMath's SHMath cases of bench_peers: the rotation matrix from the quaternion
// (XMMatrixRotationQuaternion) plus XMSHRotate, XMSHRotate alone on a prebuilt matrix, and
// XMSHEvalDirection; float, one array per channel (DirectXMath's layout: RGB is three calls).
// Conventions (checked by bench_peers against cgaprt on every set): DirectXMath's basis is cgaprt's
// with cs_phase = true, and XMMatrixRotationQuaternion of (x, y, z, w) makes XMSHRotate rotate the
// function as cgaprt's rotor (w, x, y, z) does.
// The standard headers come before DirectXMath's: DirectXMath's README warns that SAL macros may
// clash with libstdc++ otherwise.
#include <cstddef>
#include <memory>
#include <vector>

#include "peers.hpp"

#include <DirectXMath.h>
#include <DirectXSH.h>

namespace peers {

void add_directxmath_cases(const Inputs& in, std::vector<Case>& cases) {
  using namespace DirectX;
  struct Data {
    std::vector<XMFLOAT4> q;  // [set] (x, y, z, w)
    std::vector<XMMATRIX> m;  // [set] prebuilt, for the apply-only cases
    std::vector<float> coef;  // [set][channel][coef]
    std::vector<float> out;   // same layout
    std::vector<XMFLOAT3> dir;
    std::vector<float> eval;  // [direction][coef]
  };
  const std::size_t sets = in.sets, n2 = in.n2();
  const int n = in.bands;
  auto d = std::make_shared<Data>();
  for (std::size_t s = 0; s < sets; ++s) {
    const float* q = &in.q[4 * s];
    d->q.push_back(XMFLOAT4(q[1], q[2], q[3], q[0]));
    d->m.push_back(XMMatrixRotationQuaternion(XMLoadFloat4(&d->q.back())));
    d->dir.push_back(XMFLOAT3(float(in.dir[3 * s]), float(in.dir[3 * s + 1]), float(in.dir[3 * s + 2])));
  }
  d->eval.resize(sets * n2);
  for (int channels : {1, 3}) {
    // Each channel count its own arrays, the sets packed tight (as cgaprt's are).
    auto c = std::make_shared<Data>(*d);
    c->coef.resize(sets * channels * n2);
    c->out.resize(c->coef.size());
    for (std::size_t s = 0; s < sets; ++s)
      for (int ch = 0; ch < channels; ++ch)
        for (std::size_t k = 0; k < n2; ++k) c->coef[(s * channels + ch) * n2 + k] = in.input(s, ch, k);
    auto value = [c, channels, n2](std::size_t s, int ch, std::size_t k) {
      return double(c->out[(s * channels + ch) * n2 + k]);
    };
    cases.push_back({"directxmath", "build_apply", "float", n, channels, false,
                     [c, n, n2, sets, channels] {
                       for (std::size_t s = 0; s < sets; ++s) {
                         const XMMATRIX m = XMMatrixRotationQuaternion(XMLoadFloat4(&c->q[s]));
                         for (int ch = 0; ch < channels; ++ch) {
                           const std::size_t at = (s * channels + ch) * n2;
                           XMSHRotate(&c->out[at], n, m, &c->coef[at]);
                         }
                       }
                     },
                     value});
    cases.push_back({"directxmath", "apply", "float", n, channels, false,
                     [c, n, n2, sets, channels] {
                       for (std::size_t s = 0; s < sets; ++s)
                         for (int ch = 0; ch < channels; ++ch) {
                           const std::size_t at = (s * channels + ch) * n2;
                           XMSHRotate(&c->out[at], n, c->m[s], &c->coef[at]);
                         }
                     },
                     value});
  }
  cases.push_back({"directxmath", "eval", "float", n, 1, true,
                   [d, n, n2, sets] {
                     for (std::size_t i = 0; i < sets; ++i)
                       XMSHEvalDirection(&d->eval[i * n2], n, XMLoadFloat3(&d->dir[i]));
                   },
                   [d, n2](std::size_t i, int, std::size_t k) { return double(d->eval[i * n2 + k]); }});
}

}  // namespace peers

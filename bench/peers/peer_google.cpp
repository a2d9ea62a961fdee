// File: bench/peers/peer_google.cpp
// Purpose: google/spherical-harmonics cases of bench_peers: sh::Rotation::Create (its band matrices,
// built in double from an Eigen quaternion) plus Apply, Apply alone on a prebuilt Rotation, and one
// direction's n^2 values through sh::EvalSH(l, m, dir) (double only: the library has no float
// evaluation). Coefficients are float (Apply<float>; RGB through Apply<Eigen::Array3f>, the
// library's own three-channel path). Google's "order" is the highest degree: n bands are order n - 1.
// Conventions (checked by bench_peers against cgaprt on every set): google's basis is cgaprt's with
// cs_phase = true, and Eigen::Quaterniond(w, x, y, z) rotates the function as cgaprt's rotor does.
#include <cstddef>
#include <memory>
#include <vector>

#include "peers.hpp"
#include "sh/spherical_harmonics.h"

namespace peers {

void add_google_cases(const Inputs& in, std::vector<Case>& cases) {
  struct Data {
    std::vector<Eigen::Quaterniond> q;
    std::vector<std::unique_ptr<sh::Rotation>> rot;  // prebuilt, for the apply-only cases
    std::vector<std::vector<float>> in1, out1;
    std::vector<std::vector<Eigen::Array3f>> in3, out3;
    std::vector<Eigen::Vector3d> dir;
    std::vector<double> eval;  // [direction][coef]
  };
  const std::size_t sets = in.sets, n2 = in.n2();
  const int n = in.bands, order = n - 1;
  auto d = std::make_shared<Data>();
  for (std::size_t s = 0; s < sets; ++s) {
    const float* q = &in.q[4 * s];
    d->q.emplace_back(double(q[0]), double(q[1]), double(q[2]), double(q[3]));
    d->rot.push_back(sh::Rotation::Create(order, d->q.back()));
    d->dir.emplace_back(in.dir[3 * s], in.dir[3 * s + 1], in.dir[3 * s + 2]);
    std::vector<float> c1(n2);
    std::vector<Eigen::Array3f> c3(n2);
    for (std::size_t k = 0; k < n2; ++k) {
      c1[k] = in.input(s, 0, k);
      c3[k] = Eigen::Array3f(in.input(s, 0, k), in.input(s, 1, k), in.input(s, 2, k));
    }
    d->in1.push_back(c1);
    d->out1.push_back(c1);  // the right size: Apply then writes in place of reallocating
    d->in3.push_back(c3);
    d->out3.push_back(c3);
  }
  d->eval.resize(sets * n2);
  auto value1 = [d](std::size_t s, int, std::size_t k) { return double(d->out1[s][k]); };
  auto value3 = [d](std::size_t s, int ch, std::size_t k) { return double(d->out3[s][k](ch)); };
  cases.push_back({"google", "create_apply", "float", n, 1, false,
                   [d, order, sets] {
                     for (std::size_t s = 0; s < sets; ++s)
                       sh::Rotation::Create(order, d->q[s])->Apply(d->in1[s], &d->out1[s]);
                   },
                   value1});
  cases.push_back({"google", "create_apply", "float", n, 3, false,
                   [d, order, sets] {
                     for (std::size_t s = 0; s < sets; ++s)
                       sh::Rotation::Create(order, d->q[s])->Apply(d->in3[s], &d->out3[s]);
                   },
                   value3});
  cases.push_back({"google", "apply", "float", n, 1, false,
                   [d, sets] {
                     for (std::size_t s = 0; s < sets; ++s) d->rot[s]->Apply(d->in1[s], &d->out1[s]);
                   },
                   value1});
  cases.push_back({"google", "apply", "float", n, 3, false,
                   [d, sets] {
                     for (std::size_t s = 0; s < sets; ++s) d->rot[s]->Apply(d->in3[s], &d->out3[s]);
                   },
                   value3});
  cases.push_back({"google", "eval", "double", n, 1, true,
                   [d, n, n2, sets] {
                     for (std::size_t i = 0; i < sets; ++i) {
                       double* out = &d->eval[i * n2];
                       for (int l = 0; l < n; ++l)
                         for (int m = -l; m <= l; ++m) out[l * (l + 1) + m] = sh::EvalSH(l, m, d->dir[i]);
                     }
                   },
                   [d, n2](std::size_t i, int, std::size_t k) { return d->eval[i * n2 + k]; }});
}

}  // namespace peers

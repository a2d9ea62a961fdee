// File: bench/peers/bench_peers.cpp
// Purpose: cgaprt beside DirectXMath's SHMath and google/spherical-harmonics in one process, n = 3..6
// bands: rotation of one set per call (the peer's matrix from the quaternion plus its apply, and the
// apply alone on a prebuilt matrix; 1 and 3 channels), cgaprt's batched rotation, and one-direction
// evaluation. Every case runs once per round, the rounds alternating the cases (forwards, then
// backwards) so the shared host's slow phases hit all alike; each case keeps its minimum. A case's
// timed pass follows an untimed one, so that it is timed with its own data and code in cache, as in
// a loop over frames (docs/benchmarks.md: timed cold, right after other cases, the batched rows
// were 1.2-1.3x slower at 4..6 bands, the fastest kernels paying most for the refill). Before
// timing, every case's output on every set is checked against cgaprt in double (same convention:
// cs_phase = true, the peers' basis). JSON on stdout, with the CPU, ISA level, clock and load.
// Usage: bench_peers [--rounds N]   (built by bench/peers/run.sh, which names the peer sources)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "bench_clock.hpp"
#include "cgaprt/kernels/sh_eval.hpp"
#include "cgaprt/kernels/sh_rotate.hpp"
#include "cgaprt/rotation/sh_rotation_matrix.hpp"
#include "peers.hpp"

namespace {

using peers::Case;
using peers::Inputs;

constexpr std::size_t kSets = 1024;  // as bench_rotate and bench_sh_eval
constexpr bool kCs = true;           // the peers' convention
// Largest |peer - reference| allowed (values are O(1); float rounding and google's 6-digit
// constants stay below 1e-5 here).
constexpr double kTolerance = 1e-4;

// -1 where coefficient k = l(l+1)+m has odd m: the sign between the two conventions.
float odd_m_sign(std::size_t k) {
  const std::size_t l = static_cast<std::size_t>(std::sqrt(double(k)));
  return (k - l * (l + 1)) % 2 ? -1.0f : 1.0f;
}

Inputs make_inputs(int bands) {
  Inputs in;
  in.bands = bands;
  in.sets = kSets;
  std::mt19937_64 rng(7 + bands);
  std::normal_distribution<double> g;
  for (std::size_t s = 0; s < kSets; ++s) {
    double q[4], r = 0, d[3], rd = 0;
    for (double& v : q) r += (v = g(rng)) * v;
    for (double& v : d) rd += (v = g(rng)) * v;
    for (double v : q) in.q.push_back(float(v / std::sqrt(r)));
    for (double v : d) in.dir.push_back(v / std::sqrt(rd));
  }
  in.coef.resize(kSets * 3 * in.n2());
  for (float& v : in.coef) v = float(g(rng));
  return in;
}

// cgaprt's cases: the exact single set (the rotor straight in), the same without the CS phase (the
// convention of bench_rotate's rows, for comparison with them), path (a) batched, the packed matrix
// prebuilt per set and applied to one set per call (apply_sh_rotation_matrix is made for many sets
// sharing one matrix: this row shows what it costs per call), and sh_eval one direction per call.
void add_cgaprt_cases(const Inputs& in, std::vector<Case>& cases) {
  struct Data {
    std::vector<float> coef, out, packed, x, y, z, eval;
    std::vector<double> xd, yd, zd, evald;
  };
  const std::size_t sets = in.sets, n2 = in.n2(), psize = cgaprt::sh_rotation_packed_size(in.bands);
  const int n = in.bands;
  for (int ch : {1, 3}) {
    auto d = std::make_shared<Data>();
    d->coef.resize(sets * n2 * ch);
    for (std::size_t s = 0; s < sets; ++s)
      for (int c = 0; c < ch; ++c)
        for (std::size_t k = 0; k < n2; ++k) d->coef[(s * n2 + k) * ch + c] = in.input(s, c, k);
    d->out.resize(d->coef.size());
    d->packed.resize(sets * psize);
    for (std::size_t s = 0; s < sets; ++s)
      cgaprt::sh_rotation_matrix(cgaprt::RotationMethod::exact, n, kCs, &in.q[4 * s], &d->packed[s * psize]);
    const float* q = in.q.data();
    auto value = [d, n2, ch](std::size_t s, int c, std::size_t k) { return double(d->out[(s * n2 + k) * ch + c]); };
    const std::size_t per = n2 * ch;
    cases.push_back({"cgaprt", "exact_single", "float", n, ch, false,
                     [d, q, n, per, sets, ch] {
                       for (std::size_t s = 0; s < sets; ++s)
                         cgaprt::kernels::sh_rotate<float>(n, kCs, &q[4 * s], &d->coef[per * s], &d->out[per * s], ch);
                     },
                     value});
    if (ch == 1) {
      // Without the CS phase: its input is the same function's coefficients in that convention (odd m
      // negated), and value() negates odd m back, so it is checked against the same reference.
      auto u = std::make_shared<Data>();
      for (std::size_t s = 0; s < sets; ++s)
        for (std::size_t k = 0; k < n2; ++k) u->coef.push_back(odd_m_sign(k) * in.input(s, 0, k));
      u->out.resize(u->coef.size());
      cases.push_back({"cgaprt", "exact_single_no_cs", "float", n, ch, false,
                       [u, q, n, per, sets, ch] {
                         for (std::size_t s = 0; s < sets; ++s)
                           cgaprt::kernels::sh_rotate<float>(n, false, &q[4 * s], &u->coef[per * s], &u->out[per * s],
                                                             ch);
                       },
                       [u, n2](std::size_t s, int, std::size_t k) { return odd_m_sign(k) * u->out[s * n2 + k]; }});
    }
    cases.push_back({"cgaprt", "exact_batch_a", "float", n, ch, false,
                     [d, q, n, sets, ch] {
                       cgaprt::sh_rotate_batch(cgaprt::RotationMethod::exact, n, kCs, sets, q, d->coef.data(),
                                               d->out.data(), ch, 1);
                     },
                     value});
    cases.push_back({"cgaprt", "matrix_apply", "float", n, ch, false,
                     [d, n, per, psize, sets, ch] {
                       for (std::size_t s = 0; s < sets; ++s)
                         cgaprt::apply_sh_rotation_matrix(n, &d->packed[s * psize], 1, &d->coef[per * s],
                                                          &d->out[per * s], ch, 1);
                     },
                     value});
  }
  auto e = std::make_shared<Data>();
  for (std::size_t i = 0; i < sets; ++i) {
    e->xd.push_back(in.dir[3 * i]), e->yd.push_back(in.dir[3 * i + 1]), e->zd.push_back(in.dir[3 * i + 2]);
    e->x.push_back(float(e->xd.back())), e->y.push_back(float(e->yd.back())), e->z.push_back(float(e->zd.back()));
  }
  e->eval.resize(sets * n2);
  e->evald.resize(sets * n2);
  cases.push_back({"cgaprt", "sh_eval", "float", n, 1, true,
                   [e, n, n2, sets] {
                     for (std::size_t i = 0; i < sets; ++i)
                       cgaprt::kernels::sh_eval<float>(n, kCs, e->x[i], e->y[i], e->z[i], &e->eval[i * n2]);
                   },
                   [e, n2](std::size_t i, int, std::size_t k) { return double(e->eval[i * n2 + k]); }});
  cases.push_back({"cgaprt", "sh_eval", "double", n, 1, true,
                   [e, n, n2, sets] {
                     for (std::size_t i = 0; i < sets; ++i)
                       cgaprt::kernels::sh_eval<double>(n, kCs, e->xd[i], e->yd[i], e->zd[i], &e->evald[i * n2]);
                   },
                   [e, n2](std::size_t i, int, std::size_t k) { return e->evald[i * n2 + k]; }});
}

// The largest |case - reference| over every set, channel and coefficient: the reference is
// cgaprt's kernel in double, cs_phase = true (rotation of set s by rotor s; evaluation at direction i).
double check(const Inputs& in, const Case& c) {
  const std::size_t n2 = in.n2();
  std::vector<double> q(4), x(n2), ref(n2);
  double worst = 0;
  for (std::size_t s = 0; s < in.sets; ++s) {
    if (c.eval) {
      cgaprt::kernels::sh_eval<double>(in.bands, kCs, in.dir[3 * s], in.dir[3 * s + 1], in.dir[3 * s + 2], ref.data());
      for (std::size_t k = 0; k < n2; ++k) worst = std::max(worst, std::fabs(c.value(s, 0, k) - ref[k]));
      continue;
    }
    for (int j = 0; j < 4; ++j) q[j] = in.q[4 * s + j];
    for (int ch = 0; ch < c.channels; ++ch) {
      for (std::size_t k = 0; k < n2; ++k) x[k] = in.input(s, ch, k);
      cgaprt::kernels::sh_rotate<double>(in.bands, kCs, q.data(), x.data(), ref.data(), 1);
      for (std::size_t k = 0; k < n2; ++k) worst = std::max(worst, std::fabs(c.value(s, ch, k) - ref[k]));
    }
  }
  return worst;
}

double pass_ns(const Case& c) {
  c.pass();  // warm: the case's data and code back in cache after the other cases
  const auto t0 = std::chrono::steady_clock::now();
  c.pass();
  const auto t1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::nano>(t1 - t0).count() / double(kSets);
}

std::string loadavg() {
  std::FILE* f = std::fopen("/proc/loadavg", "r");
  double a[3] = {-1, -1, -1};
  if (f) {
    if (std::fscanf(f, "%lf %lf %lf", &a[0], &a[1], &a[2]) != 3) a[0] = a[1] = a[2] = -1;
    std::fclose(f);
  }
  char s[64];
  std::snprintf(s, sizeof s, "[%.2f, %.2f, %.2f]", a[0], a[1], a[2]);
  return s;
}

const Case* find(const std::vector<Case>& cases, const char* lib, const char* name, const char* type, int bands,
                 int channels) {
  for (const Case& c : cases)
    if (c.library == lib && c.name == name && c.type == type && c.bands == bands && c.channels == channels) return &c;
  return nullptr;
}

// A ratio the issue asks for: peer time over cgaprt time (above 1: cgaprt faster); target 0 = none.
struct Ratio {
  const char* what;
  const char* peer_lib;
  const char* peer_case;
  const char* cgaprt_case;
  const char* type;
  const char* cgaprt_type;
  int channels;
  double target;
};

constexpr Ratio kRatios[] = {
    {"single set, 1 channel: XMMatrixRotationQuaternion + XMSHRotate / cgaprt exact single", "directxmath",
     "build_apply", "exact_single", "float", "float", 1, 1.5},
    {"single set, RGB: XMMatrixRotationQuaternion + 3 XMSHRotate / cgaprt exact single RGB", "directxmath",
     "build_apply", "exact_single", "float", "float", 3, 2.0},
    {"batched, 1 channel: XMMatrixRotationQuaternion + XMSHRotate / cgaprt exact (a) batched, per set", "directxmath",
     "build_apply", "exact_batch_a", "float", "float", 1, 4.0},
    {"batched, RGB: XMMatrixRotationQuaternion + 3 XMSHRotate / cgaprt exact (a) batched, per set", "directxmath",
     "build_apply", "exact_batch_a", "float", "float", 3, 0},
    {"apply only, 1 channel: XMSHRotate on a prebuilt 3x3 matrix / cgaprt exact single (from the rotor)", "directxmath",
     "apply", "exact_single", "float", "float", 1, 0},
    {"apply only, RGB: 3 XMSHRotate on a prebuilt 3x3 matrix / cgaprt exact single RGB (from the rotor)", "directxmath",
     "apply", "exact_single", "float", "float", 3, 0},
    {"one direction: XMSHEvalDirection / cgaprt sh_eval", "directxmath", "eval", "sh_eval", "float", "float", 1, 1.4},
    {"single set, 1 channel: Rotation::Create + Apply / cgaprt exact single", "google", "create_apply", "exact_single",
     "float", "float", 1, 0},
    {"single set, RGB: Rotation::Create + Apply<Array3f> / cgaprt exact single RGB", "google", "create_apply",
     "exact_single", "float", "float", 3, 0},
    {"batched, 1 channel: Rotation::Create + Apply / cgaprt exact (a) batched, per set", "google", "create_apply",
     "exact_batch_a", "float", "float", 1, 0},
    {"apply only, 1 channel: Rotation::Apply on prebuilt band matrices / cgaprt exact single (from the rotor)",
     "google", "apply", "exact_single", "float", "float", 1, 0},
    {"apply only, RGB: Rotation::Apply<Array3f> on prebuilt band matrices / cgaprt exact single RGB (from the rotor)",
     "google", "apply", "exact_single", "float", "float", 3, 0},
    {"one direction, double: sh::EvalSH for every (l, m) / cgaprt sh_eval", "google", "eval", "sh_eval", "double",
     "double", 1, 0},
};

}  // namespace

int main(int argc, char** argv) {
  int rounds = 100;
  if (argc == 3 && std::strcmp(argv[1], "--rounds") == 0) rounds = std::atoi(argv[2]);
  if (!(argc == 1 || argc == 3) || rounds < 1 ||
      (argc == 3 && std::strspn(argv[2], "0123456789") != std::strlen(argv[2]))) {
    std::fprintf(stderr, "usage: bench_peers [--rounds N]  (N: a positive integer, default 100)\n");
    return 2;
  }
  std::vector<std::string> peers_in, skipped;
#ifdef PEERS_DIRECTXMATH
  peers_in.push_back("directxmath");
#else
  skipped.push_back("directxmath");
  std::fprintf(stderr, "bench_peers: DirectXMath rows skipped (built without --directxmath DIR)\n");
#endif
#ifdef PEERS_GOOGLE_SH
  peers_in.push_back("google");
#else
  skipped.push_back("google");
  std::fprintf(stderr, "bench_peers: google/spherical-harmonics rows skipped (built without --google-sh DIR)\n");
#endif
  const std::string load_start = loadavg();
  std::vector<Inputs> inputs;
  std::vector<Case> cases;
  std::vector<double> errors;
  for (int bands = 3; bands <= 6; ++bands) {
    inputs.push_back(make_inputs(bands));
    const std::size_t first = cases.size();
    add_cgaprt_cases(inputs.back(), cases);
#ifdef PEERS_DIRECTXMATH
    peers::add_directxmath_cases(inputs.back(), cases);
#endif
#ifdef PEERS_GOOGLE_SH
    peers::add_google_cases(inputs.back(), cases);
#endif
    for (std::size_t i = first; i < cases.size(); ++i) {
      Case& c = cases[i];
      c.pass();  // warm-up, and the output checked
      const double err = check(inputs.back(), c);
      if (!(err <= kTolerance)) {
        std::fprintf(stderr, "bench_peers: %s %s %s bands=%d channels=%d: max |difference| to cgaprt %.3g > %.0e\n",
                     c.library.c_str(), c.name.c_str(), c.type.c_str(), c.bands, c.channels, err, kTolerance);
        return 1;
      }
      errors.push_back(err);
    }
  }
  bench::Clock clock;
  clock.sample();
  for (int r = 0; r < rounds; ++r) {
    for (std::size_t j = 0; j < cases.size(); ++j) {
      Case& c = cases[r % 2 ? cases.size() - 1 - j : j];
      c.ns = std::min(c.ns, pass_ns(c));
    }
    if (r % 8 == 7) clock.sample();
  }
  clock.sample();
  const double ghz = clock.ghz;

  std::printf("{\n  \"benchmark\": \"peers\",\n");
  bench::print_machine(clock);
  std::printf("  \"compiler\": \"%s\",\n  \"flags\": \"%s\",\n", __VERSION__, PEERS_FLAGS);
  std::printf("  \"loadavg_start\": %s,\n  \"loadavg_end\": %s,\n", load_start.c_str(), loadavg().c_str());
  std::printf("  \"sets\": %zu,\n  \"rounds\": %d,\n  \"peers\": [", kSets, rounds);
  for (std::size_t i = 0; i < peers_in.size(); ++i) std::printf("%s\"%s\"", i ? ", " : "", peers_in[i].c_str());
  std::printf("],\n  \"skipped\": [");
  for (std::size_t i = 0; i < skipped.size(); ++i) std::printf("%s\"%s\"", i ? ", " : "", skipped[i].c_str());
  std::printf(
      "],\n  \"unit\": \"ns (and cycles = ns x ghz) per coefficient set of bands^2 x channels values, or per "
      "direction (eval cases); single thread; minimum over the rounds\",\n");
  std::printf(
      "  \"conventions\": \"cs_phase = true everywhere (DirectXMath's and google's basis) but exact_single_no_cs; "
      "cgaprt rotor (w, x, y, z) = XMMatrixRotationQuaternion(x, y, z, w) = Eigen::Quaterniond(w, x, y, z); all rotate "
      "the function; max_abs_diff: every set's output against cgaprt in double\",\n");
  std::printf("  \"results\": [\n");
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Case& c = cases[i];
    char err[32];
    std::snprintf(err, sizeof err, "%.2g", errors[i]);
    std::printf(
        "    {\"library\": \"%s\", \"case\": \"%s\", \"type\": \"%s\", \"bands\": %d, \"channels\": %d, \"ns\": %.3f, "
        "\"cycles\": %.1f, \"max_abs_diff\": %s}%s\n",
        c.library.c_str(), c.name.c_str(), c.type.c_str(), c.bands, c.channels, c.ns, c.ns * ghz, err,
        i + 1 < cases.size() ? "," : "");
  }
  std::printf("  ],\n  \"ratios\": [");
  bool first = true;
  for (const Ratio& r : kRatios)
    for (int bands = 3; bands <= 6; ++bands) {
      const Case* p = find(cases, r.peer_lib, r.peer_case, r.type, bands, r.channels);
      const Case* c = find(cases, "cgaprt", r.cgaprt_case, r.cgaprt_type, bands, r.channels);
      if (!p || !c) continue;
      const double ratio = p->ns / c->ns;
      char target[64] = "null, \"met\": null";
      if (r.target > 0)
        std::snprintf(target, sizeof target, "%.2f, \"met\": %s", r.target, ratio >= r.target ? "true" : "false");
      std::printf("%s\n    {\"peer\": \"%s\", \"what\": \"%s\", \"bands\": %d, \"ratio\": %.3f, \"target\": %s}",
                  first ? "" : ",", r.peer_lib, r.what, bands, ratio, target);
      first = false;
    }
  std::printf("\n  ]\n}\n");
  return 0;
}

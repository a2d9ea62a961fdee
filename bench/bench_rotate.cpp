// File: bench/bench_rotate.cpp
// Purpose: SH rotation cost, ns per rotation (and per channel), bands 3..8, float and double, single
// thread: exact kernel (single calls, batched path (a) one rotor per set, batched path (b) one rotor
// for many sets, by the one-rotor kernel and through the packed matrix; *_soa: path (a) on sets
// stored structure-of-arrays), the
// paper's method (single, batched, structure-of-arrays), and the Ivanic-Ruedenberg baseline.
// Prints JSON on stdout, with cycles per row from the clock of bench_clock.hpp, the CPU and the ISA level.
// Usage: bench_rotate [--quick]
//        bench_rotate --sets N [--quick]: only exact batched (a) and (b), float, 1 channel, n = 3..6, N sets
//        (what bench/bench_rotate_python.py sets beside the Python call on the same N)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "bench_clock.hpp"
#include "cgaprt/rotation/ivanic.hpp"
#include "cgaprt/kernels/sh_rotate.hpp"
#include "cgaprt/kernels/sh_rotate_paper.hpp"
#include "cgaprt/rotation/rotor.hpp"
#include "cgaprt/rotation/sh_rotation_matrix.hpp"

namespace {

double g_sink = 0;     // keeps results observable
bench::Clock g_clock;  // sampled between band counts; rows are minima, so the highest clock

// Minimum over `repeats` runs (the machine is shared; the minimum is the least disturbed run) of the time per item of
// fn(), each run at least `min_seconds` long.
double ns_per_item(const std::function<void()>& fn, std::size_t items_per_call, int repeats, double min_seconds) {
  using clock = std::chrono::steady_clock;
  fn();  // warm up
  std::size_t calls = 1;
  for (;;) {  // calibrate
    const auto t0 = clock::now();
    for (std::size_t i = 0; i < calls; ++i) fn();
    const double s = std::chrono::duration<double>(clock::now() - t0).count();
    if (s >= min_seconds / 4) {
      calls = std::max<std::size_t>(1, static_cast<std::size_t>(calls * (min_seconds / s)));
      break;
    }
    calls *= 4;
  }
  std::vector<double> runs;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = clock::now();
    for (std::size_t i = 0; i < calls; ++i) fn();
    const double s = std::chrono::duration<double>(clock::now() - t0).count();
    runs.push_back(s * 1e9 / (double(calls) * double(items_per_call)));
  }
  std::sort(runs.begin(), runs.end());
  return runs.front();
}

struct Row {
  std::string method, type;
  int bands, channels;
  double ns;
};

template <class T>
void run(const char* type, int bands, bool quick, std::vector<Row>& rows) {
  const int repeats = quick ? 3 : 9;
  const double min_s = quick ? 0.01 : 0.05;
  const std::size_t sets = 1024;
  std::mt19937_64 rng(42 + bands);
  std::normal_distribution<double> g;
  std::vector<T> q(4 * sets);
  for (std::size_t s = 0; s < sets; ++s) {
    const auto r = cgaprt::Rotor<T>::from_quaternion(T(g(rng)), T(g(rng)), T(g(rng)), T(g(rng)));
    r.to_array(&q[4 * s]);
  }
  const std::size_t n2 = static_cast<std::size_t>(bands) * bands;
  for (int channels : {1, 3}) {
    const std::size_t per = n2 * channels;
    std::vector<T> in(per * sets), out(per * sets);
    for (auto& v : in) v = T(g(rng));
    auto sink = [&] { g_sink += double(out[0]) + double(out[out.size() - 1]); };
    // A kernel that does not support this band count throws; the row is then reported as null.
    auto add = [&](const char* method, const std::function<double()>& measure) {
      double ns = std::nan("");
      try {
        ns = measure();
      } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_rotate: %s bands=%d %s: %s\n", method, bands, type, e.what());
      }
      rows.push_back({method, type, bands, channels, ns});
    };

    add("exact_single", [&] {
      return ns_per_item(
          [&] {
            for (std::size_t s = 0; s < sets; ++s)
              cgaprt::kernels::sh_rotate<T>(bands, false, &q[4 * s], &in[per * s], &out[per * s], channels);
            sink();
          },
          sets, repeats, min_s);
    });
    add("exact_batch_a", [&] {
      return ns_per_item(
          [&] {
            cgaprt::sh_rotate_batch(cgaprt::RotationMethod::exact, bands, false, sets, q.data(), in.data(), out.data(),
                                    channels, 1);
            sink();
          },
          sets, repeats, min_s);
    });
    // (b), one rotor for all sets: the generated one-rotor kernel (what sh_rotate_sets runs), and the
    // packed matrix built once per call (included) and applied to all sets.
    add("exact_batch_b", [&] {
      return ns_per_item(
          [&] {
            cgaprt::sh_rotate_sets(cgaprt::RotationMethod::exact, bands, false, 1, q.data(), sets, in.data(),
                                   out.data(), channels, 1);
            sink();
          },
          sets, repeats, min_s);
    });
    std::vector<T> packed(cgaprt::sh_rotation_packed_size(bands));
    add("exact_matrix_b", [&] {
      return ns_per_item(
          [&] {
            cgaprt::sh_rotation_matrix(cgaprt::RotationMethod::exact, bands, false, q.data(), packed.data());
            cgaprt::apply_sh_rotation_matrix(bands, packed.data(), sets, in.data(), out.data(), channels, 1);
            sink();
          },
          sets, repeats, min_s);
    });
    add("exact_matrix_b_apply_only", [&] {
      return ns_per_item(
          [&] {
            cgaprt::apply_sh_rotation_matrix(bands, packed.data(), sets, in.data(), out.data(), channels, 1);
            sink();
          },
          sets, repeats, min_s);
    });
    add("paper_single", [&] {
      return ns_per_item(
          [&] {
            for (std::size_t s = 0; s < sets; ++s)
              cgaprt::kernels::sh_rotate_paper<T>(bands, false, &q[4 * s], &in[per * s], &out[per * s], channels);
            sink();
          },
          sets, repeats, min_s);
    });
    add("paper_batch_a", [&] {
      return ns_per_item(
          [&] {
            cgaprt::sh_rotate_batch(cgaprt::RotationMethod::paper, bands, false, sets, q.data(), in.data(), out.data(),
                                    channels, 1);
            sink();
          },
          sets, repeats, min_s);
    });
    // (a) with the sets stored structure-of-arrays ([coef][channel][set], rotors [4][set]): no transposes.
    // The leading dimension is padded: with ld = 1024 sets every coefficient row starts at the same 4 KB
    // offset and the loads and stores of one set alias in L1, which doubles the time here.
    const std::size_t ld = sets + 16;
    std::vector<T> q_soa(4 * ld), in_soa(per * ld), out_soa(per * ld);
    for (std::size_t s = 0; s < sets; ++s) {
      for (int c = 0; c < 4; ++c) q_soa[c * ld + s] = q[4 * s + c];
      for (std::size_t e = 0; e < per; ++e) in_soa[e * ld + s] = in[per * s + e];
    }
    auto sink_soa = [&] { g_sink += double(out_soa[0]) + double(out_soa[out_soa.size() - 1]); };
    add("exact_batch_a_soa", [&] {
      return ns_per_item(
          [&] {
            cgaprt::kernels::sh_rotate_soa<T>(bands, false, sets, ld, q_soa.data(), in_soa.data(), out_soa.data(),
                                              channels);
            sink_soa();
          },
          sets, repeats, min_s);
    });
    add("paper_batch_a_soa", [&] {
      return ns_per_item(
          [&] {
            cgaprt::kernels::sh_rotate_paper_soa<T>(bands, false, sets, ld, q_soa.data(), in_soa.data(), out_soa.data(),
                                                    channels);
            sink_soa();
          },
          sets, repeats, min_s);
    });
    add("ivanic_single", [&] {
      return ns_per_item(
          [&] {
            for (std::size_t s = 0; s < sets; ++s)
              cgaprt::sh_rotate_ivanic<T>(bands, false, &q[4 * s], &in[per * s], &out[per * s], channels,
                                          packed.data());
            sink();
          },
          sets, repeats, min_s);
    });
    if (channels == 1) {  // building the matrix alone (what path (b) pays once)
      add("exact_matrix_build", [&] {
        return ns_per_item(
            [&] {
              cgaprt::sh_rotation_matrix(cgaprt::RotationMethod::exact, bands, false, q.data(), packed.data());
              g_sink += double(packed[packed.size() - 1]);
            },
            1, repeats, min_s);
      });
      add("ivanic_matrix_build", [&] {
        return ns_per_item(
            [&] {
              T m[9];
              cgaprt::Rotor<T>::from_array(q.data()).matrix(m);
              cgaprt::ivanic_rotation_blocks(bands, false, m, packed.data());
              g_sink += double(packed[packed.size() - 1]);
            },
            1, repeats, min_s);
      });
    }
  }
}

// Exact (a) and (b) on `sets` sets, float, one channel: the C++ side of bench/bench_rotate_python.py.
void run_sets(std::size_t sets, int bands, bool quick, std::vector<Row>& rows) {
  using T = float;
  std::mt19937_64 rng(42 + bands);
  std::normal_distribution<double> g;
  std::vector<T> q(4 * sets);
  for (std::size_t s = 0; s < sets; ++s)
    cgaprt::Rotor<T>::from_quaternion(T(g(rng)), T(g(rng)), T(g(rng)), T(g(rng))).to_array(&q[4 * s]);
  const std::size_t per = static_cast<std::size_t>(bands) * bands;
  std::vector<T> in(per * sets), out(per * sets);
  for (auto& v : in) v = T(g(rng));
  const int repeats = quick ? 3 : 9;
  const double min_s = quick ? 0.02 : 0.1;
  rows.push_back({"exact_batch_a", "float", bands, 1,
                  ns_per_item(
                      [&] {
                        cgaprt::sh_rotate_batch(cgaprt::RotationMethod::exact, bands, false, sets, q.data(), in.data(),
                                                out.data(), 1, 1);
                        g_sink += double(out[0]);
                      },
                      sets, repeats, min_s)});
  rows.push_back({"exact_batch_b", "float", bands, 1,
                  ns_per_item(
                      [&] {
                        cgaprt::sh_rotate_sets(cgaprt::RotationMethod::exact, bands, false, 1, q.data(), sets,
                                               in.data(), out.data(), 1, 1);
                        g_sink += double(out[0]);
                      },
                      sets, repeats, min_s)});
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  std::size_t sets = 0;  // 0: the full benchmark on 1024 sets
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) {
      quick = true;
    } else if (std::strcmp(argv[i], "--sets") == 0 && i + 1 < argc && std::atol(argv[i + 1]) > 0) {
      sets = static_cast<std::size_t>(std::atol(argv[++i]));
    } else {
      std::fprintf(stderr, "usage: bench_rotate [--quick] [--sets N]  (got '%s')\n", argv[i]);
      return 2;
    }
  }
  // The host is shared and slows down for seconds at a time: each row keeps its minimum over
  // passes a few minutes apart (one pass left single-set rows up to 1.4x apart between runs).
  const int passes = quick ? 1 : 2;
  std::vector<Row> rows;
  for (int p = 0; p < passes; ++p) {
    std::vector<Row> pass;
    if (sets) {
      for (int bands = 3; bands <= 6; ++bands) {
        g_clock.sample();
        run_sets(sets, bands, quick, pass);
      }
    } else {
      for (int bands = 3; bands <= 8; ++bands) {
        g_clock.sample();
        run<float>("float", bands, quick, pass);
        run<double>("double", bands, quick, pass);
      }
    }
    if (rows.empty()) rows = pass;
    for (std::size_t i = 0; i < rows.size(); ++i) rows[i].ns = std::fmin(rows[i].ns, pass[i].ns);
  }
  g_clock.sample();
  std::printf("{\n  \"benchmark\": \"sh_rotate\",\n  \"sets\": %zu,\n", sets ? sets : std::size_t{1024});
  bench::print_machine(g_clock);
  std::printf(
      "  \"unit\": \"ns per rotation (one coefficient set of bands^2 x channels values), single thread, minimum of %d runs in each of %d passes\",\n",
      quick ? 3 : 9, passes);
  std::printf(
      "  \"notes\": \"batch_a: one rotor per set, 1024 sets; batch_b: one rotor for 1024 sets (generated one-rotor kernel); matrix_b: the same through the packed matrix, build "
      "included; *_soa: sets stored [coef][channel][set], rotors [4][set], leading dimension 1024 + 16; *_matrix_build: one packed matrix; random unit rotors; cs_phase=false\",\n");
  std::printf(
      "  \"paper_table3_ns\": {\"rotation_matrices\": {\"3\": 9.7, \"4\": 16.1, \"5\": 31.2, \"6\": 49.8}, "
      "\"rotor_method\": {\"3\": 2.2, \"4\": 3.2, \"5\": 5.0, \"6\": 6.1}},\n");
  std::printf("  \"results\": [\n");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    char ns[32] = "null", per[32] = "null", cycles[32] = "null";
    if (std::isfinite(r.ns)) {
      std::snprintf(ns, sizeof ns, "%.3f", r.ns);
      std::snprintf(per, sizeof per, "%.3f", r.ns / r.channels);
      std::snprintf(cycles, sizeof cycles, "%.1f", r.ns * g_clock.ghz);
    }
    std::printf(
        "    {\"method\": \"%s\", \"type\": \"%s\", \"bands\": %d, \"channels\": %d, \"ns_per_rotation\": %s, "
        "\"ns_per_rotation_per_channel\": %s, \"cycles_per_rotation\": %s}%s\n",
        r.method.c_str(), r.type.c_str(), r.bands, r.channels, ns, per, cycles, i + 1 < rows.size() ? "," : "");
  }
  std::printf("  ],\n  \"checksum\": %.6g\n}\n", g_sink);
  return 0;
}

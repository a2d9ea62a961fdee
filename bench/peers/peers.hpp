// File: bench/peers/peers.hpp
// Purpose: what bench_peers.cpp shares with the peer translation units (peer_directxmath.cpp,
// peer_google.cpp): the inputs every library gets, one timed case, and each peer's entry point.
// Each peer's timed loops live in its own translation unit, so they call the peer's functions
// directly, as a consumer of that library would.
#pragma once
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace peers {

// The inputs of one band count, the same numbers for every library; each copies them into its own
// layout before timing (cgaprt: [set][coef][channel]; DirectXMath: one array per channel; google:
// std::vector<float> or std::vector<Eigen::Array3f> per set).
struct Inputs {
  int bands = 0;
  std::size_t sets = 0;     // coefficient sets, rotors and directions alike
  std::vector<float> q;     // [set][4] unit rotors (w, x, y, z)
  std::vector<float> coef;  // [set][channel][coef], 3 channels, Condon-Shortley phase
  std::vector<double> dir;  // [set][3] unit directions
  std::size_t n2() const { return std::size_t(bands) * std::size_t(bands); }
  float input(std::size_t set, int channel, std::size_t k) const { return coef[(set * 3 + channel) * n2() + k]; }
};

// One timed case: pass() rotates every set once (or evaluates every direction once); value(set,
// channel, k) reads what the last pass wrote, in cgaprt's order (index l(l+1)+m, cs_phase = true),
// so every case is checked against the same reference.
struct Case {
  std::string library, name, type;
  int bands = 0, channels = 1;
  bool eval = false;  // an evaluation (per direction) rather than a rotation (per set)
  std::function<void()> pass;
  std::function<double(std::size_t set, int channel, std::size_t k)> value;
  double ns = 1e300;  // minimum over the rounds, per set or direction
};

// The peers' cases for one band count (3..6), appended to `cases`.
void add_directxmath_cases(const Inputs& in, std::vector<Case>& cases);
void add_google_cases(const Inputs& in, std::vector<Case>& cases);

}  // namespace peers

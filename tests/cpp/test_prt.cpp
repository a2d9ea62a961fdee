// File: tests/cpp/test_prt.cpp
// Purpose: C++ tests of the PRT runtime: mesh validation, Embree visibility, bake invariants, shading.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "cgaprt/prt/mesh.hpp"
#include "cgaprt/prt/prt.hpp"

namespace {
constexpr double kPi = 3.14159265358979323846;

// An axis-aligned cube [-1, 1]^3, outward counter-clockwise faces.
void cube(std::vector<float>& v, std::vector<std::int64_t>& f) {
  v = {-1, -1, -1, 1, -1, -1, 1, 1, -1, -1, 1, -1, -1, -1, 1, 1, -1, 1, 1, 1, 1, -1, 1, 1};
  f = {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 3, 6, 2, 3, 7, 6, 0, 4, 7, 0, 7, 3, 1, 2, 6, 1, 6, 5};
}

// An octahedron: a closed convex mesh whose computed normals point outwards.
void octahedron(std::vector<float>& v, std::vector<std::int64_t>& f) {
  v = {1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1};
  f = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
}
}  // namespace

TEST(PrtMesh, RejectsBadInputWithNamedArgument) {
  std::vector<float> v = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  std::vector<std::int64_t> f = {0, 1, 3};
  EXPECT_THROW(cgaprt::prepare_mesh(v.data(), 0, f.data(), 1, nullptr), std::invalid_argument);
  EXPECT_THROW(cgaprt::prepare_mesh(v.data(), 3, f.data(), 0, nullptr), std::invalid_argument);
  try {
    cgaprt::prepare_mesh(v.data(), 3, f.data(), 1, nullptr);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("faces: face 0 has index 3"), std::string::npos);
  }
  f = {0, 1, 2};
  v[4] = std::nanf("");
  EXPECT_THROW(cgaprt::prepare_mesh(v.data(), 3, f.data(), 1, nullptr), std::invalid_argument);
}

TEST(PrtMesh, CountsDegenerateFacesAndComputesOutwardNormals) {
  std::vector<float> v;
  std::vector<std::int64_t> f;
  octahedron(v, f);
  f.insert(f.end(), {0, 0, 1, 0, 1, 0});  // two faces with repeated indices
  const auto m = cgaprt::prepare_mesh(v.data(), 6, f.data(), f.size() / 3, nullptr);
  EXPECT_EQ(m.degenerate_faces, 2u);
  EXPECT_EQ(m.triangle_count(), 8u);
  EXPECT_TRUE(m.normals_computed);
  for (int i = 0; i < 6; ++i)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(m.normals[3 * i + k], v[3 * i + k], 1e-6);  // vertex = normal here
}

TEST(PrtMesh, WeldedSeamCopiesShareANormalAndHardEdgesKeepTheirs) {
  // the octahedron with its top vertex 4 lowered to z = 0.3 (a smooth cap) and split: faces 0 and 1
  // use a copy (vertex 6), a seam
  std::vector<float> v;
  std::vector<std::int64_t> f;
  octahedron(v, f);
  v[3 * 4 + 2] = 0.3f;
  v.insert(v.end(), {0, 0, 0.3f});
  f[2] = 6;
  f[5] = 6;
  const std::vector<std::uint32_t> weld = {0, 1, 2, 3, 4, 5, 4};
  cgaprt::MeshHints hints;
  const auto split = cgaprt::prepare_mesh(v.data(), 7, f.data(), 8, nullptr, hints);
  EXPECT_LT(split.normals[3 * 6 + 2], 0.99f);  // one-sided: tilted towards its two faces
  hints.weld = weld.data();
  const auto welded = cgaprt::prepare_mesh(v.data(), 7, f.data(), 8, nullptr, hints);
  EXPECT_EQ(welded.welded_vertices, 2u);
  for (int i : {4, 6}) {
    EXPECT_NEAR(welded.normals[3 * i + 2], 1.0f, 1e-6);
    EXPECT_NEAR(welded.offset_normals[3 * i + 2], 1.0f, 1e-6);
  }
  // a flat-shaded cube corner: three faces at right angles on their own copies of the corner
  const std::vector<float> cv = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1, 1, 0, 0};
  const std::vector<std::int64_t> cf = {0, 2, 1, 3, 5, 4, 6, 8, 7};  // normals -z, -x, -y
  const std::vector<std::uint32_t> cw = {0, 1, 2, 0, 2, 5, 0, 5, 1};
  hints.weld = cw.data();
  const auto corner = cgaprt::prepare_mesh(cv.data(), 9, cf.data(), 3, nullptr, hints);
  EXPECT_NEAR(corner.normals[2], -1.0f, 1e-6);  // the hard edge stays: each copy keeps its face's normal
  EXPECT_NEAR(corner.normals[3 * 3], -1.0f, 1e-6);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(corner.offset_normals[k], -1.0f / std::sqrt(3.0f), 1e-6);  // between them
  std::vector<std::uint32_t> bad = {0, 1, 2, 3, 4, 5, 7};
  hints.weld = bad.data();
  EXPECT_THROW(cgaprt::prepare_mesh(v.data(), 7, f.data(), 8, nullptr, hints), std::invalid_argument);
}

TEST(PrtMesh, ZeroAndFlippedGivenNormalsAreRecomputedUnlessTold) {
  std::vector<float> v;
  std::vector<std::int64_t> f;
  octahedron(v, f);
  std::vector<float> n(v);
  n[0] = n[1] = n[2] = 0.0f;  // vertex 0: no normal
  n[3 * 4 + 2] = -1.0f;       // vertex 4 (top): points into the octahedron
  const auto repaired = cgaprt::prepare_mesh(v.data(), 6, f.data(), 8, n.data());
  EXPECT_EQ(repaired.normals_recomputed, 2u);
  EXPECT_EQ(repaired.vertices_without_normal, 0u);
  EXPECT_NEAR(repaired.normals[0], 1.0f, 1e-6);
  EXPECT_NEAR(repaired.normals[3 * 4 + 2], 1.0f, 1e-6);
  cgaprt::MeshHints as_given;
  as_given.repair_normals = false;
  const auto kept = cgaprt::prepare_mesh(v.data(), 6, f.data(), 8, n.data(), as_given);
  EXPECT_EQ(kept.normals_recomputed, 0u);
  EXPECT_EQ(kept.vertices_without_normal, 1u);
  EXPECT_NEAR(kept.normals[3 * 4 + 2], -1.0f, 1e-6);
}

TEST(PrtBake, ABackFaceShowsItsFrontsTransferOnlyWhenTwoSided) {
  // a floor quad, and above it a small quad facing up: the floor sees the small quad's back
  const std::vector<float> v = {-2, -2, 0, 2, -2, 0, 2, 2, 0, -2, 2, 0, -1, -1, 1, 1, -1, 1, 1, 1, 1, -1, 1, 1};
  const std::vector<std::int64_t> f = {0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7};
  cgaprt::BakeOptions o;
  o.mode = cgaprt::TransferMode::interreflected;
  o.bounces = 1;
  o.samples = 1024;
  std::vector<float> one(8 * 9), two(8 * 9), direct(8 * 9);
  const auto single = cgaprt::prepare_mesh(v.data(), 8, f.data(), 4, nullptr);
  cgaprt::bake_transfer(single, o, one.data());
  const std::vector<std::uint8_t> open = {1, 1, 1, 1};
  cgaprt::MeshHints hints;
  hints.two_sided = open.data();
  const auto both = cgaprt::prepare_mesh(v.data(), 8, f.data(), 4, nullptr, hints);
  cgaprt::bake_transfer(both, o, two.data());
  o.mode = cgaprt::TransferMode::shadowed;
  cgaprt::bake_transfer(single, o, direct.data());
  for (int i = 0; i < 9; ++i) EXPECT_EQ(one[i], direct[i]);  // one-sided: the back gives nothing
  EXPECT_GT(two[0], direct[0] + 0.003f);  // two-sided: the small quad's lit front comes back (+0.0055)
}

TEST(PrtScene, OcclusionOfACube) {
  std::vector<float> v;
  std::vector<std::int64_t> f;
  cube(v, f);
  const auto m = cgaprt::prepare_mesh(v.data(), 8, f.data(), 12, nullptr);
  cgaprt::RayScene scene(m);
  const std::vector<float> org = {0, 0, 5, 0, 0, 5, 0, 0, 0, 3, 3, 3};
  const std::vector<float> dir = {0, 0, -1, 0, 0, 1, 0.3f, 0.2f, 1, 1, 0, 0};
  for (auto q : {cgaprt::RayQuery::single, cgaprt::RayQuery::packet8, cgaprt::RayQuery::stream}) {
    std::vector<std::uint8_t> occ(4);
    scene.occluded(org.data(), dir.data(), 4, 0.0f, INFINITY, occ.data(), 1, q);
    EXPECT_EQ(occ, (std::vector<std::uint8_t>{1, 0, 1, 0})) << cgaprt::to_string(q);
  }
  std::vector<std::int64_t> prim(4);
  std::vector<float> t(4), u(4), w(4);
  scene.intersect(org.data(), dir.data(), 4, 0.0f, INFINITY, prim.data(), t.data(), u.data(), w.data(), 1);
  EXPECT_NEAR(t[0], 4.0f, 1e-5);
  EXPECT_EQ(prim[1], -1);
  EXPECT_NEAR(t[2], 1.0f, 1e-5);  // hits the top face z = 1
}

TEST(PrtBake, UnoccludedConvexMeshShadesToAlbedo) {
  std::vector<float> v;
  std::vector<std::int64_t> f;
  octahedron(v, f);
  const auto m = cgaprt::prepare_mesh(v.data(), 6, f.data(), 8, nullptr);
  cgaprt::BakeOptions o;
  o.mode = cgaprt::TransferMode::shadowed;
  o.albedo = 0.7f;
  o.samples = 4096;
  std::vector<float> T(6 * 9);
  const auto stats = cgaprt::bake_transfer(m, o, T.data());
  EXPECT_GT(stats.occlusion_rays, 6u * 1900u);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(T[9 * i] * std::sqrt(4 * kPi), 0.7, 0.7 * 0.005);
  // band 1 = (A_1 / pi) Y_1m(N) * albedo = (2/3) sqrt(3 / 4 pi) N * albedo; vertex 4 has N = +z
  EXPECT_NEAR(T[9 * 4 + 2], 0.7 * 2.0 / 3.0 * std::sqrt(3.0 / (4 * kPi)), 2e-3);
}

TEST(PrtBake, VertexInsideCubeIsBlack) {
  std::vector<float> v;
  std::vector<std::int64_t> f;
  cube(v, f);
  v.insert(v.end(), {-0.1f, -0.1f, 0.0f, 0.1f, -0.1f, 0.0f, 0.0f, 0.1f, 0.0f});
  f.insert(f.end(), {8, 9, 10});
  const auto m = cgaprt::prepare_mesh(v.data(), 11, f.data(), 13, nullptr);
  cgaprt::BakeOptions o;
  o.mode = cgaprt::TransferMode::interreflected;
  o.bounces = 2;
  o.albedo = 0.9f;
  o.samples = 256;
  std::vector<float> T(11 * 9);
  cgaprt::bake_transfer(m, o, T.data());
  for (int i = 8 * 9; i < 11 * 9; ++i) EXPECT_EQ(T[i], 0.0f);
  EXPECT_GT(T[0], 0.05f);
}

TEST(PrtBake, CancelThrowsAndThreadsDoNotChangeResults) {
  std::vector<float> v;
  std::vector<std::int64_t> f;
  cube(v, f);
  const auto m = cgaprt::prepare_mesh(v.data(), 8, f.data(), 12, nullptr);
  cgaprt::BakeOptions o;
  o.mode = cgaprt::TransferMode::shadowed;
  o.samples = 300;
  std::vector<float> a(8 * 9), b(8 * 9);
  o.threads = 1;
  cgaprt::bake_transfer(m, o, a.data());
  o.threads = 2;
  cgaprt::bake_transfer(m, o, b.data());
  EXPECT_EQ(a, b);
  o.progress = [](std::size_t, std::size_t) { return false; };
  o.progress_interval = 1;
  EXPECT_THROW(cgaprt::bake_transfer(m, o, b.data()), cgaprt::BakeCancelled);
  o.progress = nullptr;
  o.bands = 0;
  EXPECT_THROW(cgaprt::bake_transfer(m, o, b.data()), std::invalid_argument);
}

TEST(PrtBake, ContextPassesOverAnySplitGiveTheBakesRows) {
  // an octahedron floating above a floor quad: light bounces between the two
  std::vector<float> v = {-3, -3, 0, 3, -3, 0, 3, 3, 0, -3, 3, 0}, ov;
  std::vector<std::int64_t> f = {0, 1, 2, 0, 2, 3}, of;
  octahedron(ov, of);
  for (std::size_t i = 0; i < ov.size(); ++i) v.push_back(ov[i] + (i % 3 == 2 ? 1.5f : 0.0f));
  for (auto i : of) f.push_back(i + 4);
  const std::size_t nv = 10, n = nv * 9, split = 4;
  const auto m = cgaprt::prepare_mesh(v.data(), nv, f.data(), f.size() / 3, nullptr);
  cgaprt::BakeOptions o;
  o.mode = cgaprt::TransferMode::interreflected;
  o.bounces = 2;
  o.albedo = 0.8f;
  o.samples = 400;
  std::vector<float> expected(n);
  cgaprt::bake_transfer(m, o, expected.data());

  o.threads = 1;
  const cgaprt::BakeContext ctx(m, o);
  ASSERT_EQ(ctx.passes(), 3);
  std::vector<float> sum(n), prev(n), cur(n);
  ctx.direct(0, split, sum.data());
  ctx.direct(split, nv, sum.data() + split * 9);
  const std::vector<float> direct = sum;
  prev = sum;
  for (int b = 1; b < ctx.passes(); ++b) {
    ctx.bounce(split, nv, prev.data(), cur.data() + split * 9);  // ranges in any order
    ctx.bounce(0, split, prev.data(), cur.data());
    for (std::size_t i = 0; i < n; ++i) sum[i] += cur[i];
    prev = cur;
  }
  EXPECT_EQ(sum, expected);
  EXPECT_NE(sum, direct);  // the bounces did add light
  EXPECT_THROW(ctx.direct(5, 12, cur.data()), std::invalid_argument);
  o.mode = cgaprt::TransferMode::shadowed;
  const cgaprt::BakeContext shadowed(m, o);
  EXPECT_THROW(shadowed.bounce(0, 1, prev.data(), cur.data()), std::invalid_argument);
}

TEST(PrtShade, MatchesDotProducts) {
  const std::vector<double> T = {1, 2, 3, 4, 0.5, -1, 0, 2};  // 2 vertices x 4 coefficients
  const std::vector<double> L = {1, 0, 2, 0, 1, 0, 1, 1, 1, -1, 0, 0.5};
  std::vector<double> rgb(6);
  cgaprt::shade_transfer(T.data(), 2, 4, L.data(), rgb.data());
  EXPECT_DOUBLE_EQ(rgb[0], 1 + 3 - 4);
  EXPECT_DOUBLE_EQ(rgb[1], 2 + 3);
  EXPECT_DOUBLE_EQ(rgb[2], 2 + 3 + 2);
  EXPECT_DOUBLE_EQ(rgb[3], 0.5 + 0 - 2);
  EXPECT_DOUBLE_EQ(rgb[4], -1 + 0);
  EXPECT_DOUBLE_EQ(rgb[5], 1 + 0 + 1);
}

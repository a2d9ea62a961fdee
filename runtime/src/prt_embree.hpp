// File: runtime/src/prt_embree.hpp
// Purpose: private Embree 3 glue shared by prt_scene.cpp and prt_bake.cpp: the scene behind RayScene and
// batched occlusion / intersection of rays in the four submission styles of RayQuery.
#pragma once
#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

#include "cgaprt/prt/prt.hpp"

namespace cgaprt {

struct RayScene::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<std::uint32_t> triangles;  // copy of PreparedMesh::triangles (hit -> vertex ids)
};

namespace detail {

// Packet types by width (Embree's RTCRayN structs are SoA with fixed widths).
template <int W>
struct PacketTraits;
template <>
struct PacketTraits<4> {
  using ray = RTCRay4;
  using rayhit = RTCRayHit4;
  static void occluded(const int* valid, RTCScene s, RTCIntersectContext* c, ray* r) { rtcOccluded4(valid, s, c, r); }
  static void intersect(const int* valid, RTCScene s, RTCIntersectContext* c, rayhit* r) {
    rtcIntersect4(valid, s, c, r);
  }
};
template <>
struct PacketTraits<8> {
  using ray = RTCRay8;
  using rayhit = RTCRayHit8;
  static void occluded(const int* valid, RTCScene s, RTCIntersectContext* c, ray* r) { rtcOccluded8(valid, s, c, r); }
  static void intersect(const int* valid, RTCScene s, RTCIntersectContext* c, rayhit* r) {
    rtcIntersect8(valid, s, c, r);
  }
};
template <>
struct PacketTraits<16> {
  using ray = RTCRay16;
  using rayhit = RTCRayHit16;
  static void occluded(const int* valid, RTCScene s, RTCIntersectContext* c, ray* r) { rtcOccluded16(valid, s, c, r); }
  static void intersect(const int* valid, RTCScene s, RTCIntersectContext* c, rayhit* r) {
    rtcIntersect16(valid, s, c, r);
  }
};

template <class R>
inline void fill_ray(R& r, int lane, const float o[3], const float d[3], float tnear, float tfar) {
  r.org_x[lane] = o[0];
  r.org_y[lane] = o[1];
  r.org_z[lane] = o[2];
  r.tnear[lane] = tnear;
  r.dir_x[lane] = d[0];
  r.dir_y[lane] = d[1];
  r.dir_z[lane] = d[2];
  r.time[lane] = 0.0f;
  r.tfar[lane] = tfar;
  r.mask[lane] = 0xFFFFFFFFu;
  r.id[lane] = unsigned(lane);
  r.flags[lane] = 0;
}
inline void fill_ray1(RTCRay& r, const float o[3], const float d[3], float tnear, float tfar) {
  r.org_x = o[0];
  r.org_y = o[1];
  r.org_z = o[2];
  r.tnear = tnear;
  r.dir_x = d[0];
  r.dir_y = d[1];
  r.dir_z = d[2];
  r.time = 0.0f;
  r.tfar = tfar;
  r.mask = 0xFFFFFFFFu;
  r.id = 0;
  r.flags = 0;
}

// Per-thread buffer for the stream query (reused between calls).
struct RayScratch {
  std::vector<RTCRay> stream;
  std::vector<RTCRayHit> stream_hits;
};

// Occlusion of n rays; ray(k, o, d) writes ray k's origin and direction. occ[k] = 1 when blocked.
// Embree marks an occluded ray by setting tfar to -inf.
template <class RayFn>
void occluded_batch(RTCScene scene, std::size_t n, float tnear, float tfar, RayQuery query, RayFn&& ray,
                    std::uint8_t* occ, RayScratch& scratch) {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  float o[3], d[3];
  auto packets = [&](auto width_tag) {
    constexpr int W = decltype(width_tag)::value;
    using P = PacketTraits<W>;
    alignas(64) typename P::ray r;
    alignas(64) int valid[W];
    for (std::size_t base = 0; base < n; base += W) {
      const int lanes = int(std::min<std::size_t>(W, n - base));
      for (int l = 0; l < W; ++l) {
        valid[l] = l < lanes ? -1 : 0;
        if (l < lanes) {
          ray(base + l, o, d);
          fill_ray(r, l, o, d, tnear, tfar);
        }
      }
      P::occluded(valid, scene, &ctx, &r);
      for (int l = 0; l < lanes; ++l) occ[base + l] = r.tfar[l] < 0.0f ? 1 : 0;
    }
  };
  switch (query) {
    case RayQuery::single:
      for (std::size_t k = 0; k < n; ++k) {
        RTCRay r;
        ray(k, o, d);
        fill_ray1(r, o, d, tnear, tfar);
        rtcOccluded1(scene, &ctx, &r);
        occ[k] = r.tfar < 0.0f ? 1 : 0;
      }
      break;
    case RayQuery::packet4: packets(std::integral_constant<int, 4>{}); break;
    case RayQuery::packet8: packets(std::integral_constant<int, 8>{}); break;
    case RayQuery::packet16: packets(std::integral_constant<int, 16>{}); break;
    case RayQuery::stream: {
      scratch.stream.resize(n);
      for (std::size_t k = 0; k < n; ++k) {
        ray(k, o, d);
        fill_ray1(scratch.stream[k], o, d, tnear, tfar);
      }
      if (n) rtcOccluded1M(scene, &ctx, scratch.stream.data(), unsigned(n), sizeof(RTCRay));
      for (std::size_t k = 0; k < n; ++k) occ[k] = scratch.stream[k].tfar < 0.0f ? 1 : 0;
      break;
    }
  }
}

// Closest hits of n rays: prim[k] = primitive id or -1, with t, u, v. `query` picks the submission
// (stream: rtcIntersect1M; single: rtcIntersect1; any packet width: rtcIntersect16).
template <class RayFn>
void intersect_batch(RTCScene scene, std::size_t n, float tnear, float tfar, RayQuery query, RayFn&& ray,
                     std::int64_t* prim, float* t, float* u, float* v, std::vector<RTCRayHit>& stream) {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  float o[3], d[3];
  auto store = [&](std::size_t k, unsigned geom_id, unsigned prim_id, float tf, float hu, float hv) {
    const bool hit = geom_id != RTC_INVALID_GEOMETRY_ID;
    prim[k] = hit ? std::int64_t(prim_id) : -1;
    t[k] = hit ? tf : std::numeric_limits<float>::infinity();
    u[k] = hit ? hu : 0.0f;
    v[k] = hit ? hv : 0.0f;
  };
  if (query == RayQuery::stream || query == RayQuery::single) {
    stream.resize(query == RayQuery::stream ? n : 1);
    for (std::size_t k = 0; k < n; ++k) {
      RTCRayHit& rh = stream[query == RayQuery::stream ? k : 0];
      ray(k, o, d);
      fill_ray1(rh.ray, o, d, tnear, tfar);
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
      if (query == RayQuery::single) {
        rtcIntersect1(scene, &ctx, &rh);
        store(k, rh.hit.geomID, rh.hit.primID, rh.ray.tfar, rh.hit.u, rh.hit.v);
      }
    }
    if (query == RayQuery::stream) {
      if (n) rtcIntersect1M(scene, &ctx, stream.data(), unsigned(n), sizeof(RTCRayHit));
      for (std::size_t k = 0; k < n; ++k)
        store(k, stream[k].hit.geomID, stream[k].hit.primID, stream[k].ray.tfar, stream[k].hit.u, stream[k].hit.v);
    }
    return;
  }
  constexpr int W = 16;
  alignas(64) RTCRayHit16 rh;
  alignas(64) int valid[W];
  for (std::size_t base = 0; base < n; base += W) {
    const int lanes = int(std::min<std::size_t>(W, n - base));
    for (int l = 0; l < W; ++l) {
      valid[l] = l < lanes ? -1 : 0;
      if (l < lanes) {
        ray(base + l, o, d);
        fill_ray(rh.ray, l, o, d, tnear, tfar);
        rh.hit.geomID[l] = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0][l] = RTC_INVALID_GEOMETRY_ID;
      }
    }
    rtcIntersect16(valid, scene, &ctx, &rh);
    for (int l = 0; l < lanes; ++l)
      store(base + l, rh.hit.geomID[l], rh.hit.primID[l], rh.ray.tfar[l], rh.hit.u[l], rh.hit.v[l]);
  }
}

}  // namespace detail
}  // namespace cgaprt

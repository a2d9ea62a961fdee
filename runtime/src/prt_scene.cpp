// File: runtime/src/prt_scene.cpp
// Purpose: RayScene (a bare Embree 3 scene of a PreparedMesh) and the option-name helpers of prt.hpp.
#include <cstring>
#include <string>

#include "cgaprt/rotation/parallel.hpp"
#include "prt_embree.hpp"

namespace cgaprt {
namespace {

void throw_on_device_error(RTCDevice device, const char* what) {
  const RTCError err = rtcGetDeviceError(device);
  if (err != RTC_ERROR_NONE)
    throw std::runtime_error(std::string("Embree error ") + std::to_string(int(err)) + " during " + what);
}

}  // namespace

TransferMode transfer_mode_from_string(const std::string& name) {
  if (name == "unshadowed") return TransferMode::unshadowed;
  if (name == "shadowed") return TransferMode::shadowed;
  if (name == "interreflected") return TransferMode::interreflected;
  throw std::invalid_argument("mode: '" + name + "' is not one of 'unshadowed', 'shadowed', 'interreflected'");
}

const char* to_string(TransferMode mode) {
  switch (mode) {
    case TransferMode::unshadowed: return "unshadowed";
    case TransferMode::shadowed: return "shadowed";
    case TransferMode::interreflected: return "interreflected";
  }
  return "?";
}

RayQuery ray_query_from_string(const std::string& name) {
  if (name == "single") return RayQuery::single;
  if (name == "packet4") return RayQuery::packet4;
  if (name == "packet8") return RayQuery::packet8;
  if (name == "packet16") return RayQuery::packet16;
  if (name == "stream") return RayQuery::stream;
  throw std::invalid_argument("ray_query: '" + name +
                              "' is not one of 'single', 'packet4', 'packet8', 'packet16', 'stream'");
}

const char* to_string(RayQuery query) {
  switch (query) {
    case RayQuery::single: return "single";
    case RayQuery::packet4: return "packet4";
    case RayQuery::packet8: return "packet8";
    case RayQuery::packet16: return "packet16";
    case RayQuery::stream: return "stream";
  }
  return "?";
}

RayScene::RayScene(const PreparedMesh& mesh) : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.triangles = mesh.triangles;
  s.device = rtcNewDevice("verbose=0");
  if (!s.device)
    throw std::runtime_error("Embree: rtcNewDevice failed (error " + std::to_string(int(rtcGetDeviceError(nullptr))) +
                             ")");
  s.scene = rtcNewScene(s.device);
  // High build quality: the bake casts ~N/2 rays per vertex, so tracing dominates the build by far.
  rtcSetSceneBuildQuality(s.scene, RTC_BUILD_QUALITY_HIGH);
  RTCGeometry geom = rtcNewGeometry(s.device, RTC_GEOMETRY_TYPE_TRIANGLE);
  rtcSetGeometryBuildQuality(geom, RTC_BUILD_QUALITY_HIGH);
  // rtcSetNewGeometryBuffer allocates with the padding Embree needs for its SIMD vertex loads.
  auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                         3 * sizeof(float), mesh.vertex_count));
  auto* ib = static_cast<std::uint32_t*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                 3 * sizeof(std::uint32_t), mesh.triangle_count()));
  if (!vb || !ib) {
    rtcReleaseGeometry(geom);
    throw_on_device_error(s.device, "geometry buffer allocation");
    throw std::runtime_error("Embree: geometry buffer allocation failed");
  }
  std::memcpy(vb, mesh.positions.data(), mesh.positions.size() * sizeof(float));
  std::memcpy(ib, mesh.triangles.data(), mesh.triangles.size() * sizeof(std::uint32_t));
  rtcCommitGeometry(geom);
  rtcAttachGeometry(s.scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(s.scene);
  throw_on_device_error(s.device, "scene build");
}

RayScene::~RayScene() {
  if (impl_) {
    if (impl_->scene) rtcReleaseScene(impl_->scene);
    if (impl_->device) rtcReleaseDevice(impl_->device);
  }
}

void RayScene::occluded(const float* org, const float* dir, std::size_t n, float tnear, float tfar, std::uint8_t* out,
                        int threads, RayQuery query) const {
  RTCScene scene = impl_->scene;
  parallel_for(n, threads, [&](std::size_t begin, std::size_t end, int) {
    detail::RayScratch scratch;
    auto ray = [&](std::size_t k, float o[3], float d[3]) {
      const std::size_t i = begin + k;
      for (int c = 0; c < 3; ++c) {
        o[c] = org[3 * i + c];
        d[c] = dir[3 * i + c];
      }
    };
    // Chunks of 4096 keep the stream buffer small.
    for (std::size_t b = begin; b < end; b += 4096) {
      const std::size_t m = std::min<std::size_t>(4096, end - b);
      auto ray_b = [&](std::size_t k, float o[3], float d[3]) { ray(b - begin + k, o, d); };
      detail::occluded_batch(scene, m, tnear, tfar, query, ray_b, out + b, scratch);
    }
  });
}

void RayScene::intersect(const float* org, const float* dir, std::size_t n, float tnear, float tfar, std::int64_t* prim,
                         float* t, float* u, float* v, int threads, RayQuery query) const {
  RTCScene scene = impl_->scene;
  parallel_for(n, threads, [&](std::size_t begin, std::size_t end, int) {
    auto ray = [&](std::size_t k, float o[3], float d[3]) {
      const std::size_t i = begin + k;
      for (int c = 0; c < 3; ++c) {
        o[c] = org[3 * i + c];
        d[c] = dir[3 * i + c];
      }
    };
    std::vector<RTCRayHit> stream;
    detail::intersect_batch(scene, end - begin, tnear, tfar, query, ray, prim + begin, t + begin, u + begin, v + begin,
                            stream);
  });
}

}  // namespace cgaprt

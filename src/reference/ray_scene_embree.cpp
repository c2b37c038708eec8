// Ray queries by Embree: a BVH a mesh in its own space, shared by every instance of it, and
// kept between scenes while the mesh lives (the lab makes a reference a frame for its pixel).
#include <map>
#include <mutex>
#include <stdexcept>
#include <vector>

#include <embree3/rtcore.h>

#include "reference/ray_scene.h"
#include "util/out_of_memory.h"

namespace phonglab {

namespace {

// One Embree device for the process: it owns the worker threads that build the BVHs.
RTCDevice device() {
    static RTCDevice d = [] {
        RTCDevice made = rtcNewDevice(nullptr);
        if (made == nullptr) throw std::runtime_error("the ray tracing device could not start");
        return made;
    }();
    return d;
}

void checkDevice(const char* what) {
    switch (rtcGetDeviceError(device())) {
        case RTC_ERROR_NONE:
            return;
        case RTC_ERROR_OUT_OF_MEMORY:
            throw OutOfMemory(what);
        default:
            throw std::runtime_error(std::string("ray tracing failed while ") + what);
    }
}

// Back faces are not drawn by GL (culling), so they are not hits here either. The filter sees
// the ray and Ng in the mesh's own space, where a mirroring model matrix has not turned anything
// inside out: a front face is one whose outward (counter-clockwise) side faces the ray. Embree's
// Ng is that side's normal, so a front face meets the ray with Ng pointing back at it.
void cullBackFaces(const RTCFilterFunctionNArguments* args) {
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        const float facing =
            -(RTCRayN_dir_x(args->ray, args->N, i) * RTCHitN_Ng_x(args->hit, args->N, i) +
              RTCRayN_dir_y(args->ray, args->N, i) * RTCHitN_Ng_y(args->hit, args->N, i) +
              RTCRayN_dir_z(args->ray, args->N, i) * RTCHitN_Ng_z(args->hit, args->N, i));
        if (!(facing > 0.0f)) args->valid[i] = 0;
    }
}

// A mesh's BVH in its own space.
struct MeshScene {
    RTCScene scene = nullptr;
    MeshScene() = default;
    MeshScene(const MeshScene&) = delete;
    MeshScene& operator=(const MeshScene&) = delete;
    ~MeshScene() {
        if (scene != nullptr) rtcReleaseScene(scene);
    }
};

std::shared_ptr<MeshScene> buildMeshScene(const Mesh& m) {
    auto out = std::make_shared<MeshScene>();
    out->scene = rtcNewScene(device());
    rtcSetSceneBuildQuality(out->scene, RTC_BUILD_QUALITY_HIGH);
    RTCGeometry g = rtcNewGeometry(device(), RTC_GEOMETRY_TYPE_TRIANGLE);
    // The mesh's own arrays, not copies: positions are the first 3 floats of each 6-float
    // vertex, and Embree's 16-byte reads of the last position stay inside its normal.
    rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, m.vertices.data(),
                               0, sizeof(Vertex), m.vertices.size());
    rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, m.indices.data(), 0,
                               3 * sizeof(std::uint32_t), m.triangleCount());
    rtcSetGeometryIntersectFilterFunction(g, cullBackFaces);
    rtcCommitGeometry(g);
    rtcAttachGeometry(out->scene, g);
    rtcReleaseGeometry(g);
    rtcCommitScene(out->scene);
    checkDevice("building the reference's ray tracing structure");
    return out;
}

// The BVH of a mesh: the one already built while that mesh is still alive, else a new one.
std::shared_ptr<MeshScene> meshSceneOf(const std::shared_ptr<const Mesh>& mesh) {
    struct Entry {
        std::weak_ptr<const Mesh> mesh;
        std::shared_ptr<MeshScene> scene;
    };
    static std::mutex lock;
    static std::map<const Mesh*, Entry> built;
    std::lock_guard guard(lock);
    for (auto it = built.begin(); it != built.end();) {
        it = it->second.mesh.expired() ? built.erase(it) : std::next(it);
    }
    Entry& e = built[mesh.get()];
    if (!e.scene) e = {mesh, buildMeshScene(*mesh)};
    return e.scene;
}

class EmbreeRayScene final : public RayScene {
  public:
    EmbreeRayScene() : scene_(rtcNewScene(device())) {}
    ~EmbreeRayScene() override {
        if (scene_ != nullptr) rtcReleaseScene(scene_);
    }
    EmbreeRayScene(const EmbreeRayScene&) = delete;
    EmbreeRayScene& operator=(const EmbreeRayScene&) = delete;

    void add(std::shared_ptr<const Mesh> mesh, const glm::mat4& model) override {
        auto& slot = meshes_[mesh.get()];
        if (!slot) {
            slot = meshSceneOf(mesh);
            keep_.push_back(std::move(mesh));  // the BVH points into its arrays
        }
        RTCGeometry g = rtcNewGeometry(device(), RTC_GEOMETRY_TYPE_INSTANCE);
        rtcSetGeometryInstancedScene(g, slot->scene);
        rtcSetGeometryTransform(g, 0, RTC_FORMAT_FLOAT4X4_COLUMN_MAJOR, &model[0][0]);
        rtcCommitGeometry(g);
        const unsigned id = rtcAttachGeometry(scene_, g);
        rtcReleaseGeometry(g);
        if (id != count_++) throw std::logic_error("instance IDs are not in order");
    }

    void commit() override {
        rtcCommitScene(scene_);
        checkDevice("building the reference's scene");
    }

    std::optional<RayHit> nearest(const glm::vec3& origin,
                                  const glm::vec3& direction) const override {
        RTCIntersectContext ctx;
        rtcInitIntersectContext(&ctx);
        RTCRayHit rh{};
        rh.ray.org_x = origin.x;
        rh.ray.org_y = origin.y;
        rh.ray.org_z = origin.z;
        rh.ray.dir_x = direction.x;
        rh.ray.dir_y = direction.y;
        rh.ray.dir_z = direction.z;
        rh.ray.tnear = 0.0f;
        rh.ray.tfar = 1.0f;
        rh.ray.mask = 0xFFFFFFFFu;
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(scene_, &ctx, &rh);
        if (rh.hit.instID[0] == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
        return RayHit{rh.hit.instID[0], rh.hit.primID, rh.hit.u, rh.hit.v};
    }

  private:
    RTCScene scene_ = nullptr;
    std::map<const Mesh*, std::shared_ptr<MeshScene>> meshes_;
    std::vector<std::shared_ptr<const Mesh>> keep_;
    unsigned count_ = 0;
};

}  // namespace

std::unique_ptr<RayScene> makeEmbreeRayScene() {
    return std::make_unique<EmbreeRayScene>();
}

}  // namespace phonglab

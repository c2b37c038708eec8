// Embree, loaded when the CPU reference first needs it: the functions phonglab calls, each
// forwarding to libembree3 opened with dlopen. Linked directly, Embree and TBB cost every
// process about 5 ms of loading before main (docs/PERFORMANCE.md, start-up), and most runs of
// `phonglab render` never cast a ray.
#include <dlfcn.h>

#include <stdexcept>
#include <string>

#include <embree3/rtcore.h>

namespace {

void* embreeLibrary() {
    static void* const handle = [] {
        // Never closed: Embree's threads and the BVHs live until the process ends.
        void* h = dlopen("libembree3.so.3", RTLD_NOW | RTLD_LOCAL);
        if (h == nullptr) {
            throw std::runtime_error(
                std::string("the CPU reference needs Embree 3 (Debian's libembree3-3): ") +
                dlerror());
        }
        return h;
    }();
    return handle;
}

template <typename Function>
Function embreeFunction(const char* name) {
    void* f = dlsym(embreeLibrary(), name);
    if (f == nullptr) throw std::runtime_error(std::string("libembree3 has no ") + name);
    return reinterpret_cast<Function>(f);
}

}  // namespace

// Each forwarder looks its function up once, on its first call.
#define PHONGLAB_EMBREE_FORWARD(ret, name, params, args)                \
    ret name params {                                                   \
        static const auto f = embreeFunction<decltype(&::name)>(#name); \
        return f args;                                                  \
    }

extern "C" {
PHONGLAB_EMBREE_FORWARD(RTCDevice, rtcNewDevice, (const char* config), (config))
PHONGLAB_EMBREE_FORWARD(RTCError, rtcGetDeviceError, (RTCDevice device), (device))
PHONGLAB_EMBREE_FORWARD(RTCScene, rtcNewScene, (RTCDevice device), (device))
PHONGLAB_EMBREE_FORWARD(void, rtcReleaseScene, (RTCScene scene), (scene))
PHONGLAB_EMBREE_FORWARD(unsigned int, rtcAttachGeometry, (RTCScene scene, RTCGeometry geometry),
                        (scene, geometry))
PHONGLAB_EMBREE_FORWARD(void, rtcCommitScene, (RTCScene scene), (scene))
PHONGLAB_EMBREE_FORWARD(void, rtcSetSceneBuildQuality,
                        (RTCScene scene, enum RTCBuildQuality quality), (scene, quality))
PHONGLAB_EMBREE_FORWARD(void, rtcIntersect1,
                        (RTCScene scene, struct RTCIntersectContext* context,
                         struct RTCRayHit* rayhit),
                        (scene, context, rayhit))
PHONGLAB_EMBREE_FORWARD(RTCGeometry, rtcNewGeometry, (RTCDevice device, enum RTCGeometryType type),
                        (device, type))
PHONGLAB_EMBREE_FORWARD(void, rtcReleaseGeometry, (RTCGeometry geometry), (geometry))
PHONGLAB_EMBREE_FORWARD(void, rtcCommitGeometry, (RTCGeometry geometry), (geometry))
PHONGLAB_EMBREE_FORWARD(void, rtcSetSharedGeometryBuffer,
                        (RTCGeometry geometry, enum RTCBufferType type, unsigned int slot,
                         enum RTCFormat format, const void* ptr, size_t byteOffset,
                         size_t byteStride, size_t itemCount),
                        (geometry, type, slot, format, ptr, byteOffset, byteStride, itemCount))
PHONGLAB_EMBREE_FORWARD(void, rtcSetGeometryIntersectFilterFunction,
                        (RTCGeometry geometry, RTCFilterFunctionN filter), (geometry, filter))
PHONGLAB_EMBREE_FORWARD(void, rtcSetGeometryInstancedScene, (RTCGeometry geometry, RTCScene scene),
                        (geometry, scene))
PHONGLAB_EMBREE_FORWARD(void, rtcSetGeometryTransform,
                        (RTCGeometry geometry, unsigned int timeStep, enum RTCFormat format,
                         const void* xfm),
                        (geometry, timeStep, format, xfm))
}

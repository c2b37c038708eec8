// The sweep of a cache whose entries carry a `used` flag: what was not used since the last
// sweep is dropped, and what was is marked unused for the next. Both mesh caches (the library's
// meshes, the renderer's GL buffers) forget what a scene stopped naming this way.
#pragma once

namespace phonglab {

template <typename Map>
void dropUnusedEntries(Map& cache) {
    for (auto it = cache.begin(); it != cache.end();) {
        if (!it->second.used) {
            it = cache.erase(it);
        } else {
            it->second.used = false;
            ++it;
        }
    }
}

}  // namespace phonglab

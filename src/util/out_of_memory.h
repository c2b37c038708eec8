// OutOfMemory: running out of memory, said as such ("out of memory while reading bunny.obj"),
// not as std::bad_alloc or a GL status number.
#pragma once

#include <new>
#include <stdexcept>
#include <string>
#include <string_view>

namespace phonglab {

class OutOfMemory : public std::runtime_error {
  public:
    explicit OutOfMemory(std::string_view what)
        : std::runtime_error("out of memory while " + std::string(what)) {}
};

// Runs f; an allocation that fails inside it becomes OutOfMemory naming `what`.
template <typename F>
auto whileDoing(std::string_view what, F&& f) -> decltype(f()) {
    try {
        return f();
    } catch (const std::bad_alloc&) {
        throw OutOfMemory(what);
    }
}

}  // namespace phonglab

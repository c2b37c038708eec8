// fieldCount<T>(): how many members an aggregate has, so that a struct whose comparison lists
// its fields by hand (a tuple of them) fails to compile when a member is added and not listed.
#pragma once

#include <cstddef>

namespace phonglab {

namespace detail {
// Converts to any member type, so that T{AnyField{}, ...} initializes one member per argument.
struct AnyField {
    template <typename T>
    operator T() const;  // never defined: used in unevaluated contexts only
};

template <typename T, typename... Fields>
constexpr std::size_t fieldCount() {
    if constexpr (requires { T{Fields{}..., AnyField{}}; }) {
        return fieldCount<T, Fields..., AnyField>();
    } else {
        return sizeof...(Fields);
    }
}
}  // namespace detail

template <typename T>
constexpr std::size_t fieldCount() {
    return detail::fieldCount<T>();
}

}  // namespace phonglab

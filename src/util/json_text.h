// JSON as text that never throws for the bytes it holds: what phonglab prints and the page reads.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace phonglab {

// `j` dumped (indent as nlohmann's dump; -1 for one line). A string that is not UTF-8 (a file
// name's bytes, a URL's %FF) has each stray byte written as U+FFFD: JSON holds only UTF-8, and
// dump() would throw type_error 316 instead of answering. Where a changed name would mislead (a
// scene file), refuse it first (scene_json's check).
template <class Json>
std::string jsonText(const Json& j, int indent = -1) {
    return j.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace phonglab

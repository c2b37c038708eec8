// The check's figures as it prints them: three significant digits, 8-bit colours.
#pragma once

#include <string>

#include <glm/vec3.hpp>

namespace phonglab {

std::string figureText(float v);                                    // "0.1", "32", "0.00781"
std::string rgbText(const glm::vec3& c);                            // "(255, 130, 80)" from 0..1
std::string listText(const std::string* names, std::size_t count);  // "a", "a and b", "a, b and c"

}  // namespace phonglab

// WidgetLayout: each panel widget's name and rectangle, written to a file for the end-to-end
// tests, which find widgets by name rather than by pixel coordinates.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace phonglab {

struct WidgetRect {
    std::string name;      // "lights/0/position", "shading/evaluate/vertex", "button/copy command"
    float x0, y0, x1, y1;  // window pixels, top-left origin
    friend bool operator==(const WidgetRect&, const WidgetRect&) = default;
};

class WidgetLayout {
  public:
    // Records the last ImGui item under `name`.
    void recordLastItem(const std::string& name);
    void clear() { current_.clear(); }
    // Writes the layout (one "name x0 y0 x1 y1" line each) atomically when it changed.
    void writeIfChanged(const std::filesystem::path& file);

  private:
    std::vector<WidgetRect> current_;
    std::vector<WidgetRect> written_;
};

}  // namespace phonglab

// WidgetLayout: each panel widget's name and rectangle, and a few facts of the lab's state, written
// to a file for the end-to-end tests, which find widgets by name rather than by pixel coordinates
// and wait for conditions (a frame drawn, a widget hovered, the camera moved), not for time.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace phonglab {

struct WidgetRect {
    std::string name;      // "lights/0/position", "shading/evaluate/vertex", "button/copy command"
    float x0, y0, x1, y1;  // window pixels, top-left origin
    // The right edge of the clip rectangle it was drawn in (a panel's, a table cell's): an
    // item reaching past it is cut. None for a rect recorded by hand.
    float clipX1 = -1.0f;
    friend bool operator==(const WidgetRect&, const WidgetRect&) = default;
};

class WidgetLayout {
  public:
    // Records the last ImGui item under `name`, and whether it is hovered or active.
    void recordLastItem(const std::string& name);
    // Records a rectangle drawn outside the panel's items (an arrow's label over the view).
    void recordRect(const std::string& name, float x0, float y0, float x1, float y1);
    // A fact of this frame, written as "@key<TAB>value": "frame", "camera", "view", ...
    void setState(const std::string& key, std::string value);
    // Starts a frame: no widgets, nothing hovered or active.
    void clear();
    // Writes the state lines, then one "name<TAB>x0 y0 x1 y1" line a widget, atomically, when
    // anything changed since the last write.
    void writeIfChanged(const std::filesystem::path& file);

  private:
    std::string text() const;

    std::vector<WidgetRect> widgets_;
    std::vector<std::pair<std::string, std::string>> state_;
    std::string hovered_;
    std::string active_;
    std::string written_;
};

}  // namespace phonglab

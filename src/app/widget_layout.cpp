// Recording and writing the panel's layout.
#include "app/widget_layout.h"

#include <sstream>

#include <imgui.h>

#include "image/atomic_file.h"

namespace phonglab {

void WidgetLayout::recordLastItem(const std::string& name) {
    const ImVec2 a = ImGui::GetItemRectMin();
    const ImVec2 b = ImGui::GetItemRectMax();
    widgets_.push_back({name, a.x, a.y, b.x, b.y, ImGui::GetWindowDrawList()->GetClipRectMax().x});
    if (ImGui::IsItemHovered()) hovered_ = name;
    if (ImGui::IsItemActive()) active_ = name;
}

void WidgetLayout::recordRect(const std::string& name, float x0, float y0, float x1, float y1) {
    widgets_.push_back({name, x0, y0, x1, y1});
}

void WidgetLayout::setState(const std::string& key, std::string value) {
    for (auto& [k, v] : state_) {
        if (k == key) {
            v = std::move(value);
            return;
        }
    }
    state_.emplace_back(key, std::move(value));
}

void WidgetLayout::clear() {
    widgets_.clear();
    hovered_.clear();
    active_.clear();
}

std::string WidgetLayout::text() const {
    std::ostringstream out;
    for (const auto& [k, v] : state_) out << '@' << k << '\t' << v << '\n';
    // Empty when no widget is: a test waits for "@active<TAB>" to see a field given up.
    out << "@hovered\t" << hovered_ << '\n' << "@active\t" << active_ << '\n';
    for (const WidgetRect& r : widgets_) {
        out << r.name << '\t' << r.x0 << ' ' << r.y0 << ' ' << r.x1 << ' ' << r.y1;
        if (r.clipX1 >= 0.0f) out << ' ' << r.clipX1;
        out << '\n';
    }
    return out.str();
}

void WidgetLayout::writeIfChanged(const std::filesystem::path& file) {
    std::string now = text();
    if (now == written_) return;
    writeFileAtomically(file,
                        std::span(reinterpret_cast<const std::uint8_t*>(now.data()), now.size()));
    written_ = std::move(now);
}

}  // namespace phonglab

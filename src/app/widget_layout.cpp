// Recording and writing the panel's layout.
#include "app/widget_layout.h"

#include <sstream>

#include <imgui.h>

#include "image/atomic_file.h"

namespace phonglab {

void WidgetLayout::recordLastItem(const std::string& name) {
    const ImVec2 a = ImGui::GetItemRectMin();
    const ImVec2 b = ImGui::GetItemRectMax();
    current_.push_back({name, a.x, a.y, b.x, b.y});
}

void WidgetLayout::writeIfChanged(const std::filesystem::path& file) {
    if (current_ == written_) return;
    std::ostringstream out;
    for (const WidgetRect& r : current_) {
        out << r.name << '\t' << r.x0 << ' ' << r.y0 << ' ' << r.x1 << ' ' << r.y1 << '\n';
    }
    const std::string text = out.str();
    writeFileAtomically(file,
                        std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
    written_ = current_;
}

}  // namespace phonglab

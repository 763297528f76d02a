#pragma once
// Small ImGui helpers shared by the panels.
#include <imgui.h>

namespace stylevo::gui {

// A "(?)" after the last item that shows `text` as a tooltip.
void helpMarker(const char* text);
// Wrapped text in the disabled colour.
void disabledWrapped(const char* text);

inline const ImVec4 kBusyTextColor{1.0f, 0.75f, 0.3f, 1.0f};
inline const ImVec4 kErrorTextColor{1.0f, 0.45f, 0.4f, 1.0f};
inline const ImVec4 kOkTextColor{0.7f, 0.85f, 0.7f, 1.0f};

} // namespace stylevo::gui

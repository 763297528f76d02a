#include "app/gui/status_bar.h"

#include "app/gui/ui_widgets.h"

namespace stylevo::gui {

void drawStatusBar(const AppState& app, float left, float height) {
  ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(left, io.DisplaySize.y - height));
  ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x - left, height));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(10, 5));
  ImGui::Begin("status", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoTitleBar |
                   ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoSavedSettings);
  if (!app.status.text.empty())
    ImGui::TextColored(app.status.error ? kErrorTextColor : kOkTextColor, "%s", app.status.text.c_str());
  else
    ImGui::TextDisabled("Ready");
  ImGui::End();
  ImGui::PopStyleVar();
}

} // namespace stylevo::gui

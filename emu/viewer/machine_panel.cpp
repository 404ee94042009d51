#include "emu/viewer/machine_panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <string>

#include "emu/stop_description.hpp"

namespace fb76 {

namespace {

const char* state_name(RunState s) {
  switch (s) {
    case RunState::running: return "running";
    case RunState::paused: return "paused";
    case RunState::finished: return "finished";
    case RunState::stopped: return "stopped";
    case RunState::failed: return "failed";
  }
  return "?";
}

bool rendering(const RunControl::Snapshot& s) { return s.state == RunState::running || s.state == RunState::paused; }

}  // namespace

int next_pace_1976(int current) {
  switch (current) {
    case 0: return 1000;
    case 1000: return 100;
    case 100: return 10;
    case 10: return 1;
    default: return 0;
  }
}

void MachinePanel::draw(const RunControl::Snapshot& s, RunControl& control, const AddressMap& map) {
  draw_state(s, map);
  if (!rendering(s)) return;
  draw_steps(s, control);
  draw_pace(s, control);
  draw_time_break(s, control);
  draw_watches(s, control);
}

void MachinePanel::draw_state(const RunControl::Snapshot& s, const AddressMap& map) {
  if (rendering(s) && s.band < 0) {
    ImGui::Text("%s, before the first band", state_name(s.state));
  } else if (rendering(s) && s.patch < 0) {
    ImGui::Text("%s, band %d: clearing its planes", state_name(s.state), s.band);  // no patch yet
  } else if (rendering(s)) {
    ImGui::Text("%s, band %d, patch %lld", state_name(s.state), s.band, static_cast<long long>(s.patch));
  } else {
    ImGui::Text("%s", state_name(s.state));
  }
  ImGui::Text("%llu word writes", static_cast<unsigned long long>(s.writes));
  if (s.emulated_seconds) {
    ImGui::Text("1976 time %s", format_emulated_time(*s.emulated_seconds).c_str());
  } else {
    ImGui::TextDisabled("1976 time not known (no clock)");
  }
  if (s.state == RunState::paused && s.halted) ImGui::TextWrapped("stopped: %s", describe_stop(s.stop, map).c_str());
  if (!s.error.empty()) ImGui::TextWrapped("error: %s", s.error.c_str());
}

void MachinePanel::draw_steps(const RunControl::Snapshot& s, RunControl& control) {
  if (ImGui::Button(s.state == RunState::paused ? "resume (Space)" : "pause (Space)")) control.toggle_pause();
  ImGui::SameLine();
  if (ImGui::Button("patch (N)")) control.step_patch();
  if (ImGui::Button("writes (S)")) control.step_writes(static_cast<std::uint64_t>(step_writes_));
  ImGui::SameLine();
  ImGui::SetNextItemWidth(90);
  ImGui::InputInt("##n", &step_writes_, 0, 0);
  // Steps of a thousand writes are common and of one rare: the buttons go by tens.
  ImGui::SameLine();
  if (ImGui::SmallButton("/10")) step_writes_ /= 10;
  ImGui::SameLine();
  if (ImGui::SmallButton("x10")) step_writes_ = step_writes_ > 100000000 ? step_writes_ : step_writes_ * 10;
  step_writes_ = std::max(1, step_writes_);
}

void MachinePanel::draw_pace(const RunControl::Snapshot& s, RunControl& control) {
  float rate = static_cast<float>(s.writes_per_second);
  const char* shown = s.pace_1976 > 0 ? "1976 pace" : rate == 0 ? "unlimited" : "%.0f";
  if (ImGui::SliderFloat("writes/s", &rate, 0, 1e7f, shown, ImGuiSliderFlags_Logarithmic))
    control.set_writes_per_second(rate);
  // The 1976 pace: real time = emulated time / N.
  ImGui::BeginDisabled(!s.emulated_seconds);
  const std::string current = s.pace_1976 > 0 ? "x" + std::to_string(s.pace_1976) : "off";
  ImGui::SetNextItemWidth(90);
  if (ImGui::BeginCombo("1976 pace (T)", current.c_str())) {
    if (ImGui::Selectable("off", s.pace_1976 == 0)) control.set_pace_1976(0);
    for (const int times : RunControl::kPaces1976) {
      const std::string label = "x" + std::to_string(times);
      if (ImGui::Selectable(label.c_str(), s.pace_1976 == times)) control.set_pace_1976(times);
    }
    ImGui::EndCombo();
  }
  ImGui::EndDisabled();
}

void MachinePanel::draw_time_break(const RunControl::Snapshot& s, RunControl& control) {
  // The field shows the break the machine has (set by --break-at-time or here) when it changes.
  if (s.break_seconds && s.break_seconds != break_shown_) break_seconds_ = *s.break_seconds;
  break_shown_ = s.break_seconds;
  ImGui::BeginDisabled(!s.emulated_seconds);
  ImGui::SetNextItemWidth(90);
  ImGui::InputDouble("s##break", &break_seconds_, 0, 0, "%.3f");
  break_seconds_ = std::max(0.0, break_seconds_);
  ImGui::SameLine();
  if (ImGui::Button("break at")) control.break_at_time(break_seconds_);
  ImGui::EndDisabled();
  if (s.break_seconds) {
    ImGui::Text("break at %s", format_emulated_time(*s.break_seconds).c_str());
    ImGui::SameLine();
    if (ImGui::SmallButton("clear##break")) control.clear_time_break();
  }
}

void MachinePanel::draw_watches(const RunControl::Snapshot& s, RunControl& control) {
  if (s.watches.empty()) {
    ImGui::TextDisabled("no watchpoints (memory window: E)");
    return;
  }
  for (const Watch& w : s.watches) {
    ImGui::PushID(w.id);
    if (ImGui::SmallButton("clear")) control.clear_watch(w.id);
    ImGui::SameLine();
    if (w.kind == Watch::Kind::write) {
      ImGui::Text("writes to %s", octal(w.first).c_str());
    } else {
      ImGui::Text("changes in %s-%s", octal(w.first).c_str(), octal(w.last).c_str());
    }
    ImGui::PopID();
  }
}

}  // namespace fb76

// The "Machine" part of the viewer's panel (Dear ImGui): where the render is, the emulated
// 1976 time, why it stopped, and its controls: pause and steps, the pace (word writes a second
// or the 1976 pace times 1 to 1000), a break at an emulated time and the watchpoints.
#pragma once

#include <optional>

#include "emu/address_map.hpp"
#include "emu/run_control.hpp"

namespace fb76 {

class MachinePanel {
 public:
  int step_writes() const { return step_writes_; }
  // For a render: a memory image has no machine to show.
  void draw(const RunControl::Snapshot& s, RunControl& control, const AddressMap& map);

 private:
  void draw_state(const RunControl::Snapshot& s, const AddressMap& map);
  void draw_steps(const RunControl::Snapshot& s, RunControl& control);
  void draw_pace(const RunControl::Snapshot& s, RunControl& control);
  void draw_time_break(const RunControl::Snapshot& s, RunControl& control);
  void draw_watches(const RunControl::Snapshot& s, RunControl& control);

  int step_writes_ = 1000;
  double break_seconds_ = 60;
  std::optional<double> break_shown_;  // the machine's break the field last took (--break-at-time)
};

// The next 1976 pace for the T key: x1000, x100, x10, x1, then off.
int next_pace_1976(int current);

}  // namespace fb76

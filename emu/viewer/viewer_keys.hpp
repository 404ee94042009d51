// Every key of the viewer, in one table: the help overlay shows it, docs/viewer.md lists it.
#pragma once

namespace fb76 {

struct KeyHelp {
  const char* keys;
  const char* action;
};

inline constexpr KeyHelp kViewerKeys[] = {
    {"1 2 3 4", "view: display picture, intensity plane, depth plane, raw words"},
    {"F", "depth plane: false colour on/off"},
    {"A", "depth plane: black and white points from the codes in use"},
    {"R", "depth plane: reset black and white points (65535 black, 0 white)"},
    {"+ / -, scroll", "zoom in / out about the cursor: 1/4, 1/2, 1, 2 ... 32 (nearest neighbour)"},
    {"0", "zoom to fit and recentre"},
    {"drag", "pan"},
    {"--orbit: drag, scroll", "orbit the camera about the look-at point; dolly it"},
    {"right-drag, Shift-drag", "a rectangle for the statistics (right click clears it)"},
    {"click", "pin the inspector to a pixel (a yellow square marks it)"},
    {"arrows", "move the pinned pixel by one"},
    {"O", "values in octal / decimal (labels and statistics)"},
    {"V", "value labels on the pixels at zoom 16 and more on/off"},
    {"C", "with --reference: memory, reference, difference"},
    {"F5, L", "reload the scene (also when its files change)"},
    {"Esc", "close the help, else unpin, else clear the rectangle, else close"},
    {"Space", "pause / resume the render"},
    {"N", "single step: run to the start of the next patch"},
    {"S", "single step: run the number of word writes set in the panel"},
    {"[ / ]", "pace: halve / double the word writes per second"},
    {"T", "pace: 1976 time x1000, x100, x10, x1, off (needs the clock)"},
    {"U", "pace: unlimited (as fast as the host can)"},
    {"E", "memory window on/off"},
    {"G", "memory window: go to an address (octal; 0x hex, 0d decimal)"},
    {"I", "memory window: follow the inspector's pixel on/off"},
    {"W", "memory window: watch the writes to the selected word / clear it"},
    {"PgUp / PgDn", "memory window: a page of rows up / down"},
    {"M", "markers (band being rendered, last writes) on/off"},
    {"P", "screenshot of the window to fb76-screenshot-N.png"},
    {"Tab", "panel on/off"},
    {"D", "dock the panel left / right"},
    {"H, F1", "this help on/off"},
    {"Q", "close (stops a render cleanly)"},
};

}  // namespace fb76

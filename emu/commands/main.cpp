// fb76: the command-line program of the emulated 1976 frame-buffer pipeline.
// Exit status (docs/errors.md): 0 success; 1 bad input or failed I/O; 2 wrong usage; 3 an
// internal error; 128 + N interrupted by signal N while writing the outputs.
#include <CLI/CLI.hpp>

#include <exception>
#include <filesystem>
#include <iostream>
#include <string>

#include "emu/commands/accuracy_command.hpp"
#include "emu/commands/command_exit.hpp"
#include "emu/commands/console_commands.hpp"
#include "emu/commands/depth_study_command.hpp"
#include "emu/commands/fidelity_command.hpp"
#include "emu/commands/figures_command.hpp"
#include "emu/commands/generate_command.hpp"
#include "emu/commands/hierarchy_study_command.hpp"
#include "emu/commands/render_command.hpp"
#ifdef FB76_HAVE_VIEWER
#include "emu/commands/view_command.hpp"
#endif
#include "emu/host_memory.hpp"
#include "framebuffer/interruption.hpp"
#include "framebuffer/memory.hpp"
#include "framebuffer/output_file.hpp"
#include "renderer/input_error.hpp"

namespace fb76 {

// The first word names no command: say which there are (CLI11 would say a subcommand is required).
std::string unknown_command(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return {};
  std::string names;
  for (const CLI::App* command : app.get_subcommands({})) {
    if (command->get_name() == argv[1]) return {};
    names += (names.empty() ? "" : ", ") + command->get_name();
  }
  return "fb76: unknown command '" + std::string(argv[1]) + "': expected one of " + names + " (fb76 --help)";
}

}  // namespace fb76

int main(int argc, char** argv) {
  fb76::keep_freed_memory();  // pictures one after another reuse what the last one freed
  CLI::App app("fb76: the 1976 Blinn & Newell frame-buffer pipeline, emulated", "fb76");
  app.require_subcommand(1);
  fb76::add_render_command(app);
  fb76::add_generate_command(app);
  fb76::add_figures_command(app);
  fb76::add_console_commands(app);
  fb76::add_fidelity_command(app);
  fb76::add_accuracy_command(app);
  fb76::add_depth_study_command(app);
  fb76::add_hierarchy_study_command(app);
#ifdef FB76_HAVE_VIEWER
  fb76::add_view_command(app);
#endif
  if (const std::string unknown = fb76::unknown_command(app, argc, argv); !unknown.empty()) {
    std::cerr << unknown << '\n';
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;  // --help is a success; anything else CLI11 refuses is wrong usage
  } catch (const fb76::CommandExit& e) {
    if (*e.what()) std::cerr << e.what() << '\n';
    return e.status();
  } catch (const fb76::Interrupted& e) {
    std::cerr << "fb76: " << e.what() << '\n';
    return e.exit_status();
  } catch (const fb76::OutputRefused& e) {
    std::cerr << "fb76: " << e.what() << '\n';
    return 2;
  } catch (const fb76::InputError& e) {
    std::cerr << "fb76: " << e.what() << '\n';
    return 1;
  } catch (const fb76::FileError& e) {
    std::cerr << "fb76: " << e.what() << '\n';
    return 1;
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "fb76: " << e.what() << '\n';
    return 1;
  } catch (const fb76::MemoryTrap& e) {
    std::cerr << "fb76: emulated machine stopped: " << e.what() << '\n';
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "fb76: internal error: " << e.what() << " (please report it)\n";
    return 3;
  }
  return 0;
}

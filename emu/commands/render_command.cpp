#include "emu/commands/render_command.hpp"

#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "emu/band_scheduler.hpp"
#include "emu/commands/camera_orbit.hpp"
#include "emu/commands/command_exit.hpp"
#include "emu/commands/messages_to_stderr.hpp"
#include "emu/commands/render_outputs.hpp"
#include "emu/commands/threads_option.hpp"
#include "emu/dump_description.hpp"
#include "emu/host_memory.hpp"
#include "emu/layout_names.hpp"
#include "renderer/orbit_pose.hpp"
#include "renderer/scene_reader.hpp"
#include "renderer/scene_tree.hpp"
#include "renderer/surface_texture.hpp"

namespace fb76 {

namespace {

struct RenderOptions {
  std::string scene;
  std::string picture;
  std::string dump;
  std::string layout = "utah";
  std::optional<int> bits;
  std::optional<int> dump_band;
  std::string filter;
  std::string arith;  // empty: the scene's ([render] arith, double by default)
  std::string subdivision;  // empty: the scene's ([render] subdivision, pixel by default)
  bool stats = false;
  std::string lod = "on";    // a scene tree's level of detail (docs/hierarchy.md)
  std::string prune = "on";  // a scene tree's pruning (off: for comparison only)
  int orbit_frames = 0;      // render this many frames round the look-at point, reporting the working set
  std::optional<std::string> orbit_pose;  // the camera of the viewer's orbit (renderer/orbit_pose.hpp)
  unsigned threads = host_threads();
};

// The working set of each frame of an orbit, and how much of it the frame before held.
// Every texture of the scene read through `filter`: the flat objects' and a tree's patch
// models' (a copy of the tree: scenes share theirs).
void use_filter(Scene& scene, FilterKind filter) {
  for (SceneObject& object : scene.objects)
    if (object.texture) object.texture = with_filter(*object.texture, filter);
  if (!scene.tree) return;
  auto tree = std::make_shared<SceneTree>(*scene.tree);
  for (Model& model : tree->models)
    if (model.object && model.object->texture) model.object->texture = with_filter(*model.object->texture, filter);
  scene.tree = std::move(tree);
}

void run_orbit(const RenderOptions& o, const Scene& scene, const BandLayout& layout, RenderOutputs& outputs) {
  std::cout << "frame  models  (in previous)  patches  (in previous)  bytes  host ms  emulated s\n";
  WorkingSet previous;
  std::optional<JobResult> last;
  for (int frame = 0; frame < o.orbit_frames; ++frame) {
    Scene moved = scene;
    moved.camera = orbit_camera(scene.camera, frame, o.orbit_frames);
    Memory memory(layout.memory_words());
    last.emplace(run_job(moved, layout, memory));
    const JobResult& job = *last;
    const WorkingSet& now = job.working_set;
    const SharedCounts shared = shared_with(now, previous);
    std::cout << frame << "  " << now.models.size() << "  " << shared.models << "  " << now.patches.size() << "  "
              << shared.patches << "  " << now.bytes << "  " << std::fixed << std::setprecision(1)
              << job.stats.wall_seconds * 1000 << "  " << job.time.total().nominal << std::defaultfloat << '\n';
    previous = now;
  }
  outputs.set_picture(last->film, last->depth);
  outputs.commit();
  std::cout << "wrote " << o.picture << " (the last frame)\n";
}

// --orbit-pose, read before any work.
std::optional<OrbitPose> orbit_pose_of(const RenderOptions& o) {
  if (!o.orbit_pose) return std::nullopt;
  const std::optional<OrbitPose> pose = parse_orbit_pose(*o.orbit_pose);
  if (!pose) throw CommandExit(2, "fb76: --orbit-pose " + *o.orbit_pose + ": " + kOrbitPoseExpected);
  return pose;
}

void run_render(const RenderOptions& o) {
  const std::optional<OrbitPose> pose = orbit_pose_of(o);
  const BandLayout layout = *layout_named(o.layout);
  if (o.dump_band && *o.dump_band >= layout.band_count())
    throw CommandExit(2, "fb76: --dump-band " + std::to_string(*o.dump_band) + ": the layout has bands 0 to " +
                             std::to_string(layout.band_count() - 1));
  RenderOutputs outputs(o.scene, o.picture, o.bits, o.dump);
  Scene scene = read_scene(o.scene);
  outputs.add_scene_inputs();
  for (const std::string& w : scene.warnings) std::cerr << "fb76: " << w << '\n';
  if (!o.filter.empty()) use_filter(scene, *filter_named(o.filter));
  if (!o.arith.empty()) scene.arith = *arithmetic_named(o.arith);
  if (!o.subdivision.empty()) scene.subdivision = *subdivision_end_named(o.subdivision);
  scene.descent.lod = o.lod == "on";
  scene.descent.prune = o.prune == "on";
  if (pose) scene.camera = Orbit(scene).camera(*pose);  // as fb76 view --orbit carries it
  if (o.orbit_frames > 0) {
    if (!scene.tree) throw CommandExit(2, "fb76: --orbit-frames needs a scene tree ([models] or [[instance]])");
    return run_orbit(o, scene, layout, outputs);
  }
  Memory memory(layout.memory_words());
  JobHooks hooks;
  if (o.dump_band && outputs.has_dump())
    hooks.after_band = [&o, &outputs](int band, const Memory& m) {
      if (band == *o.dump_band) outputs.set_dump(m);
    };
  const JobResult job = run_job(scene, layout, memory, hooks, o.threads);
  for (const std::string& w : job.warnings) std::cerr << "fb76: warning: " << w << '\n';
  // An FP11 overflow is stored as zero, a fixed-point one saturated: the picture is wrong there,
  // so it is always said.
  if (const Fp11Errors& e = job.stats.arithmetic; e.errors() > 0) {
    std::cerr << "fb76: warning: " << arithmetic_name(scene.arith) << " arithmetic: " << e.overflows
              << " overflows, " << e.divisions_by_zero << " divisions by zero, " << e.bad_operands
              << " bad operands (each stored as 0; docs/accuracy.md)";
    if (e.fixed_overflows > 0)
      std::cerr << ", " << e.fixed_overflows << " fixed-point overflows (each saturated; a coordinate of the net beyond "
                << "+-32768: docs/fp11-arithmetic.md)";
    std::cerr << '\n';
  }
  outputs.set_picture(job.film, job.depth);
  if (outputs.has_dump()) {
    if (!o.dump_band) outputs.set_dump(memory);
    outputs.set_description({o.layout, o.dump_band ? MemoryContents::planes : MemoryContents::display,
                             o.dump_band.value_or(0), job.depth});
  }
  outputs.commit();
  const MessagesToStderr messages(outputs.writes_standard_output());
  if (o.stats) {
    const MemoryCounters bus = memory.counters();
    std::cout << "layout                    " << layout.describe() << '\n'
              << job.stats << "memory word reads         " << bus.word_reads << '\n'
              << "memory word writes        " << bus.word_writes << '\n'
              << std::fixed << std::setprecision(4) << "depth range (eye space)   " << job.depth.near
              << " .. " << job.depth.far << std::scientific << std::setprecision(2)
              << " (1 code = " << job.depth.lsb() << ")\n"
              << std::defaultfloat;
    std::cout << "unibus cycles at the frame buffer's registers\n";
    for (std::size_t u = 0; u < kBusUses; ++u) {
      const DeviceTransfers& t = job.transfers[u];
      std::cout << "  " << std::left << std::setw(24) << bus_use_name(static_cast<BusUse>(u)) << t.total()
                << " (" << t.status << " FBCS, " << t.address_loads << " FBWA, " << t.data_reads
                << " FBDB reads, " << t.data_writes << " FBDB writes)\n";
    }
    if (scene.tree)
      std::cout << "working set               " << job.working_set.models.size() << " models, "
                << job.working_set.patches.size() << " patches, " << job.working_set.bytes
                << " bytes (docs/hierarchy.md)\n";
    print_emulated_time(std::cout, job.time);
    if (scene.subdivision == SubdivisionEnd::scan)
      std::cout << "  (of the direct scan, --subdivision scan: not the 1976 program, which --subdivision pixel times)\n";
    std::cout << "host time                 " << std::fixed << std::setprecision(1) << job.stats.wall_seconds * 1000
              << " ms\n" << std::defaultfloat;
    if (const long peak = peak_resident_kib(); peak >= 0)
      std::cout << "host memory at its peak   " << std::fixed << std::setprecision(1) << static_cast<double>(peak) / 1024
                << " MiB resident\n" << std::defaultfloat;
  }
  std::cout << "wrote " << o.picture << (o.dump.empty() ? "" : " and " + o.dump) << '\n';
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand("render", "Render a scene through the frame buffer into a picture");
  cmd->add_option("scene", options->scene, "Scene file (TOML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", options->picture,
                  "Picture to write: .png (8-bit), .tif/.tiff (16-bit), .exr (float Y and Z)")
      ->required();
  cmd->add_option("--dump", options->dump,
                  "Also write the memory image (exactly its bytes): at the end, the display picture");
  cmd->add_option("--dump-band", options->dump_band,
                  "Dump the memory as it stands when band N is rendered (its depth and intensity planes)")
      ->needs("--dump")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--layout", options->layout, std::string("Band layout: ") + kLayoutNames)
      ->check(CLI::IsMember({"utah", "single-band"}))
      ->capture_default_str();
  cmd->add_option("--bits", options->bits, "Bits per pixel of a PNG or TIFF: 8 or 16")
      ->check(CLI::IsMember({8, 16}));
  cmd->add_option("--filter", options->filter, std::string("Read every texture through this filter: ") + kFilterNames)
      ->check(CLI::IsMember({"pyramid", "point", "catmull", "oiio-trilinear", "oiio-aniso"}));
  cmd->add_option("--arith", options->arith,
                  std::string("Arithmetic of the subdivision and shading (default: the scene's, else double): ") + kArithmeticNames)
      ->check(CLI::IsMember(arithmetic_names()));
  cmd->add_option("--subdivision", options->subdivision,
                  std::string("Where the splitting stops (default: the scene's, else pixel): ") + kSubdivisionEndNames +
                      " (docs/benchmarks.md)")
      ->check(CLI::IsMember(subdivision_end_names()));
  cmd->add_flag("--stats", options->stats, "Print what the render did");
  cmd->add_option("--lod", options->lod, "A scene tree's level of detail: on (a node under a pixel is one patch) or off")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  cmd->add_option("--prune", options->prune, "A scene tree's pruning of nodes outside the view or band: on or off")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  cmd->add_option("--orbit-frames", options->orbit_frames,
                  "Render N frames round the look-at point and print each frame's working set (a scene tree)")
      ->check(CLI::Range(1, 100000))
      ->excludes("--dump");
  cmd->add_option("--orbit-pose", options->orbit_pose,
                  "AZIMUTH,ELEVATION[,DISTANCE]: the scene's camera orbited about its look-at point as fb76 view "
                  "--orbit does (degrees, degrees, a multiple of the scene's distance)")
      ->excludes("--orbit-frames");
  add_threads_option(*cmd, options->threads);
  cmd->callback([options] { run_render(*options); });
}

}  // namespace fb76

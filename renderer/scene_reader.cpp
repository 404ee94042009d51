#include "renderer/scene_reader.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <set>
#include <string>

#include <toml++/toml.h>

#include "framebuffer/output_file.hpp"
#include "framebuffer/picture_import.hpp"
#include "renderer/input_error.hpp"
#include "renderer/newell_format.hpp"
#include "renderer/scene_tree.hpp"
#include "renderer/toml_file.hpp"

namespace fb76 {

namespace {

// Reads one TOML table of the scene, checking names, types and ranges as it goes.
class TableReader {
 public:
  TableReader(const std::filesystem::path& file, const toml::table& table, std::string context,
              std::set<std::string> allowed)
      : file_(file), table_(table), context_(std::move(context)) {
    for (auto&& [key, node] : table) {
      if (!allowed.count(std::string(key.str()))) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(node, "unknown key '" + std::string(key.str()) + "' in " + context_ +
                       ": expected one of " + list);
      }
    }
  }

  bool has(const char* key) const { return table_.contains(key); }

  Real number(const char* key, Real fallback, Real lo, Real hi) const {
    const toml::node* node = table_.get(key);
    if (!node) return fallback;
    return checked_number(*node, key, lo, hi);
  }

  Vec3 vector(const char* key, Vec3 fallback) const {
    const toml::node* node = table_.get(key);
    if (!node) return fallback;
    const toml::array* a = node->as_array();
    if (!a || a->size() != 3) fail(*node, where(key) + " must be an array of 3 numbers [x, y, z]");
    Vec3 v;
    for (int i = 0; i < 3; ++i) v[i] = checked_number(*a->get(static_cast<std::size_t>(i)), key, -1e30, 1e30);
    return v;
  }

  std::string string(const char* key, const std::string& fallback) const {
    const toml::node* node = table_.get(key);
    if (!node) return fallback;
    if (!node->is_string()) fail(*node, where(key) + " must be a string");
    return std::string(*node->value<std::string>());
  }

  [[noreturn]] void fail(const toml::node& node, const std::string& what) const {
    throw InputError(file_, static_cast<int>(node.source().begin.line), what);
  }
  [[noreturn]] void fail_at(const char* key, const std::string& what) const {
    fail(*table_.get(key), what);
  }
  std::string where(const char* key) const { return "'" + std::string(key) + "' in " + context_; }

 private:
  Real checked_number(const toml::node& node, const char* key, Real lo, Real hi) const {
    if (!node.is_number()) fail(node, where(key) + " must be a number");
    const Real x = *node.value<double>();
    if (!std::isfinite(x)) fail(node, where(key) + " must be finite");
    if (x < lo || x > hi)
      fail(node, where(key) + " must be from " + format(lo) + " to " + format(hi));
    return x;
  }
  // A limit as a reader writes it: 0.01, 179, 1e6, 1e-9, 1e30 (not 1000000000000000019884624838656).
  static std::string format(Real x) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", x);
    std::string s = text;
    const std::size_t e = s.find('e');
    if (e == std::string::npos) return s;
    std::string exponent = s.substr(e + 1);
    const bool negative = exponent[0] == '-';
    exponent.erase(0, exponent.find_first_not_of("+-0"));
    return s.substr(0, e) + "e" + (negative ? "-" : "") + exponent;
  }

  const std::filesystem::path& file_;
  const toml::table& table_;
  std::string context_;
};

const toml::table& subtable(const std::filesystem::path& file, const toml::table& root,
                            const char* key, bool required) {
  static const toml::table empty;
  const toml::node* node = root.get(key);
  if (!node) {
    if (required) throw InputError(file, 1, std::string("missing table [") + key + "]");
    return empty;
  }
  if (!node->is_table())
    throw InputError(file, static_cast<int>(node->source().begin.line),
                     std::string("'") + key + "' must be a table [" + key + "]");
  return *node->as_table();
}

Camera read_camera(const std::filesystem::path& file, const toml::table& t, Scene& scene) {
  TableReader r(file, t, "[camera]",
                {"eye", "look_at", "up", "fov", "projection", "height", "near", "far"});
  Camera c;
  c.eye = r.vector("eye", c.eye);
  c.look_at = r.vector("look_at", c.look_at);
  c.up = r.vector("up", c.up);
  c.fov_degrees = r.number("fov", c.fov_degrees, 0.01, 179);
  c.ortho_height = r.number("height", c.ortho_height, 1e-9, 1e30);
  const std::string projection = r.string("projection", "perspective");
  if (projection == "perspective") {
    c.projection = Projection::perspective;
  } else if (projection == "orthographic") {
    c.projection = Projection::orthographic;
  } else {
    r.fail_at("projection", "unknown projection '" + projection +
                                "': expected \"perspective\" or \"orthographic\"");
  }
  const Vec3 view = c.look_at - c.eye;
  if (glm::length(view) == 0) r.fail_at(r.has("look_at") ? "look_at" : "eye", "look_at must differ from eye");
  if (glm::length(glm::cross(view, c.up)) <= 1e-9 * glm::length(view) * glm::length(c.up))
    r.fail_at(r.has("up") ? "up" : "eye", "up must not be parallel to the view direction");
  if (r.has("near")) scene.near = r.number("near", 0, -1e30, 1e30);
  if (r.has("far")) scene.far = r.number("far", 0, -1e30, 1e30);
  if (scene.near && scene.far && *scene.far <= *scene.near)
    r.fail_at("far", "far must be greater than near");
  if (c.projection == Projection::perspective && scene.near && *scene.near <= 0)
    r.fail_at("near", "near must be positive for a perspective camera");
  return c;
}

Light read_light(const std::filesystem::path& file, const toml::table& t) {
  TableReader r(file, t, "[light]", {"direction", "ambient"});
  Light light;
  const Vec3 d = r.vector("direction", light.direction);
  if (glm::length(d) == 0) r.fail_at("direction", "light direction must not be zero");
  light.direction = glm::normalize(d);
  light.ambient = r.number("ambient", light.ambient, 0, 1);
  return light;
}

// [render]: how the renderer computes (docs/scene-format.md).
void read_render(const std::filesystem::path& file, const toml::table& t, Scene& scene) {
  TableReader r(file, t, "[render]", {"arith", "subdivision"});
  const std::string name = r.string("arith", "double");
  const auto arith = arithmetic_named(name);
  if (!arith) r.fail_at("arith", "unknown arithmetic '" + name + "': expected one of " + kArithmeticNames);
  scene.arith = *arith;
  const std::string end_name = r.string("subdivision", "pixel");
  const auto end = subdivision_end_named(end_name);
  if (!end) r.fail_at("subdivision", "unknown subdivision '" + end_name + "': expected one of " + kSubdivisionEndNames);
  scene.subdivision = *end;
}

// The picture a table's 'file' names; a file that cannot be read is an error at that line.
GreyPicture read_picture(const TableReader& r, const std::filesystem::path& path, const char* what) {
  try {
    return read_grey_picture(path);
  } catch (const FileError& e) {
    r.fail_at("file", std::string(what) + " " + e.what());
  }
}

Environment read_environment(const std::filesystem::path& file, const toml::table& t, Scene& scene) {
  TableReader r(file, t, "[environment]", {"file", "model", "view", "filter", "centre", "radius"});
  if (!r.has("file"))
    throw InputError(file, static_cast<int>(t.source().begin.line), "[environment] needs 'file', the lat-long map");
  Environment env;
  const std::string model = r.string("model", "infinite");
  if (model != "infinite" && model != "finite")
    r.fail_at("model", "unknown environment model '" + model + "': expected infinite or finite");
  env.model = model == "finite" ? EnvironmentModel::finite_sphere : EnvironmentModel::infinite_sphere;
  const std::string view = r.string("view", "per-pixel");
  if (view != "per-pixel" && view != "paper") r.fail_at("view", "unknown view '" + view + "': expected per-pixel or paper");
  env.view = view == "paper" ? ReflectionView::paper : ReflectionView::per_pixel;
  const std::string filter_text = r.string("filter", "pyramid");
  const auto filter = filter_named(filter_text);
  if (!filter || *filter == FilterKind::oiio_trilinear || *filter == FilterKind::oiio_aniso)
    r.fail_at("filter", "unknown environment filter '" + filter_text + "': expected one of pyramid, point, catmull");
  env.filter = *filter;
  env.centre = r.vector("centre", env.centre);
  env.radius = r.number("radius", env.radius, 1e-9, 1e30);
  const std::filesystem::path map_file = file.parent_path() / r.string("file", "");
  GreyPicture picture = read_picture(r, map_file, "environment");
  if (picture.width != 2 * picture.height)
    scene.warnings.push_back(file.string() + ":" + std::to_string(t.get("file")->source().begin.line) +
                             ": warning: the environment map " + map_file.string() + " is " +
                             std::to_string(picture.width) + "x" + std::to_string(picture.height) +
                             ", not 2:1; it is mapped all the same, its width to 360 degrees of azimuth and its "
                             "height to 180 degrees of polar angle, so its texels are not square in angle");
  env.map = std::make_shared<const Texture>(picture.width, picture.height, std::move(picture.pixels), WrapMode::repeat,
                                            WrapMode::clamp);
  return env;
}

// The patch file an object names; its errors say which scene line named it.
std::vector<BezierPatch> read_patches(const TableReader& r, const std::filesystem::path& path,
                                      const std::string& object_context) {
  try {
    return read_newell_patches(path);
  } catch (const InputError& e) {
    r.fail_at("patches", "the patch file of " + object_context + ": " + e.what());
  } catch (const FileError& e) {
    r.fail_at("patches", "the patch file of " + object_context + ": " + e.what());
  }
}

Mat4 object_transform(const TableReader& r) {
  const Vec3 translate = r.vector("translate", Vec3(0));
  const Vec3 rotate = r.vector("rotate", Vec3(0)) * (std::numbers::pi / 180);
  Vec3 scale(1);
  if (r.has("scale")) {
    scale = Vec3(r.number("scale", 1, -1e30, 1e30));  // a single number scales uniformly
  }
  auto rotation = [](int axis, Real angle) {
    Mat4 m(1);
    const int a = (axis + 1) % 3, b = (axis + 2) % 3;
    m[a][a] = std::cos(angle);
    m[a][b] = std::sin(angle);
    m[b][a] = -std::sin(angle);
    m[b][b] = std::cos(angle);
    return m;
  };
  Mat4 t(1);
  t[3] = Vec4(translate, 1);
  Mat4 s(1);
  s[0][0] = scale.x;
  s[1][1] = scale.y;
  s[2][2] = scale.z;
  return t * rotation(2, rotate.z) * rotation(1, rotate.y) * rotation(0, rotate.x) * s;
}

std::shared_ptr<const SurfaceTexture> read_texture(const std::filesystem::path& file, const toml::node& node,
                                                   const std::string& object_context) {
  const std::string context = "[object.texture] of " + object_context;
  if (!node.is_table())
    throw InputError(file, static_cast<int>(node.source().begin.line), "'texture' must be a table [object.texture]");
  const toml::table& t = *node.as_table();
  TableReader r(file, t, context, {"file", "wrap", "filter"});
  if (!r.has("file"))
    throw InputError(file, static_cast<int>(t.source().begin.line), context + " needs 'file', the pattern's picture");
  const std::string wrap = r.string("wrap", "repeat");
  if (wrap != "repeat" && wrap != "clamp")
    r.fail_at("wrap", "unknown wrap mode '" + wrap + "': expected repeat or clamp");
  const std::string filter_text = r.string("filter", "pyramid");
  const auto filter = filter_named(filter_text);
  if (!filter) r.fail_at("filter", "unknown filter '" + filter_text + "': expected one of " + kFilterNames);
  const std::filesystem::path picture_file = file.parent_path() / r.string("file", "");
  GreyPicture picture = read_picture(r, picture_file, "texture");
  Texture texture(picture.width, picture.height, std::move(picture.pixels),
                  wrap == "repeat" ? WrapMode::repeat : WrapMode::clamp);
  return std::make_shared<const SurfaceTexture>(std::move(texture), *filter, picture_file);
}

// The patches and material of an [[object]] or a patch model; `keys` are the ones its table may
// hold besides them.
SceneObject read_patch_object(const std::filesystem::path& file, const toml::table& t, const std::string& context,
                              std::set<std::string> keys) {
  keys.insert({"patches", "shade", "texture", "glossiness", "exponent", "reflectivity"});
  TableReader r(file, t, context, std::move(keys));
  if (!r.has("patches"))
    throw InputError(file, static_cast<int>(t.source().begin.line),
                     context + " needs 'patches', the patch file");
  const std::string name = r.string("patches", "");
  SceneObject object;
  object.name = name;
  object.shade = r.number("shade", 1, 0, 1);
  object.glossiness = r.number("glossiness", 0, 0, 1);
  object.exponent = r.number("exponent", 60, 0, 1e6);
  object.reflectivity = r.number("reflectivity", 0, 0, 1);
  object.patches = read_patches(r, file.parent_path() / name, context);
  if (const toml::node* texture = t.get("texture")) object.texture = read_texture(file, *texture, context);
  return object;
}

void check_scale(const TableReader& r) {
  if (r.has("scale") && r.number("scale", 1, -1e30, 1e30) == 0) r.fail_at("scale", "scale must not be zero");
}

SceneObject read_object(const std::filesystem::path& file, const toml::table& t, int number) {
  const std::string context = "[[object]] number " + std::to_string(number);
  const TableReader r(file, t, context,
                      {"patches", "shade", "translate", "rotate", "scale", "texture", "glossiness", "exponent",
                       "reflectivity"});
  if (!r.has("patches"))
    throw InputError(file, static_cast<int>(t.source().begin.line), context + " needs 'patches', the patch file");
  check_scale(r);
  SceneObject object = read_patch_object(file, t, context, {"translate", "rotate", "scale"});
  const Mat4 world_from_object = object_transform(r);
  for (BezierPatch& patch : object.patches)
    for (Vec3& p : patch.p) p = Vec3(world_from_object * Vec4(p, 1));
  return object;
}

// ---- Named models and their instances (renderer/scene_tree.hpp) ----

using ModelNames = std::map<std::string, std::uint32_t, std::less<>>;

std::string defined_names(const ModelNames& names) {
  std::string list;
  for (const auto& [name, index] : names) list += (list.empty() ? "" : ", ") + name;
  return list.empty() ? "none" : list;
}

Instance read_instance(const std::filesystem::path& file, const toml::node& node, const std::string& context,
                       const ModelNames& names) {
  if (!node.is_table())
    throw InputError(file, static_cast<int>(node.source().begin.line),
                     context + " must be a table { model = \"name\", translate = [...], ... }");
  const toml::table& t = *node.as_table();
  const TableReader r(file, t, context, {"model", "translate", "rotate", "scale"});
  if (!r.has("model"))
    throw InputError(file, static_cast<int>(t.source().begin.line), context + " needs 'model', the model's name");
  const std::string name = r.string("model", "");
  const auto found = names.find(name);
  if (found == names.end())
    r.fail_at("model", "undefined model '" + name + "' in " + context + ": the scene defines " + defined_names(names));
  check_scale(r);
  Instance instance;
  instance.model = found->second;
  instance.identity = !r.has("translate") && !r.has("rotate") && !r.has("scale");
  instance.transform = object_transform(r);
  instance.line = static_cast<int>(t.source().begin.line);
  return instance;
}

// An array of instance tables ([[instance]] or a group's 'instances').
void read_instances(const std::filesystem::path& file, const toml::node& node, const std::string& context,
                    const ModelNames& names, std::vector<Instance>& into) {
  const toml::array* list = node.as_array();
  if (!list)
    throw InputError(file, static_cast<int>(node.source().begin.line),
                     context + " must be an array of tables, one per instance");
  int number = 0;
  for (const toml::node& item : *list)
    into.push_back(read_instance(file, item, context + " number " + std::to_string(++number), names));
}

// [models.NAME] tables: each a patch model (patches = ...) or a group (instances = [...]).
void read_models(const std::filesystem::path& file, const toml::node& node, SceneTree& tree, ModelNames& names) {
  const toml::table* table = node.as_table();
  if (!table)
    throw InputError(file, static_cast<int>(node.source().begin.line), "'models' must be a table of [models.NAME]");
  for (auto&& [key, value] : *table) {
    names.emplace(std::string(key.str()), static_cast<std::uint32_t>(tree.models.size()));
    Model model;
    model.name = std::string(key.str());
    model.line = static_cast<int>(value.source().begin.line);
    tree.models.push_back(std::move(model));
  }
  for (auto&& [key, value] : *table) {
    Model& model = tree.models[names.find(key.str())->second];
    const std::string context = "[models." + model.name + "]";
    if (!value.is_table())
      throw InputError(file, model.line, context + " must be a table");
    const toml::table& t = *value.as_table();
    if (t.contains("instances") == t.contains("patches"))
      throw InputError(file, model.line, context + " needs either 'patches' (a patch model) or 'instances' (a group)");
    if (t.contains("patches")) {
      model.object = read_patch_object(file, t, context, {});
    } else {
      const TableReader r(file, t, context, {"instances"});
      read_instances(file, *t.get("instances"), "'instances' of " + context, names, model.instances);
    }
  }
}

// The tree of a scene that names models or instances: the root holds the [[object]]s (already in
// the world) and then the [[instance]]s.
std::shared_ptr<const SceneTree> read_tree(const std::filesystem::path& file, const toml::table& root,
                                           std::vector<SceneObject> objects, const std::vector<int>& object_lines) {
  auto tree = std::make_shared<SceneTree>();
  tree->file = file;
  ModelNames names;
  if (const toml::node* models = root.get("models")) read_models(file, *models, *tree, names);
  Model scene;
  scene.name = "the scene";
  scene.line = 1;
  for (std::size_t k = 0; k < objects.size(); ++k) {
    Model object;
    object.name = "[[object]] number " + std::to_string(k + 1);
    object.line = object_lines[k];
    object.object = std::move(objects[k]);
    scene.instances.push_back(Instance{static_cast<std::uint32_t>(tree->models.size()), true, Mat4(1), object_lines[k]});
    tree->models.push_back(std::move(object));
  }
  if (const toml::node* instances = root.get("instance"))
    read_instances(file, *instances, "[[instance]]", names, scene.instances);
  tree->root = static_cast<std::uint32_t>(tree->models.size());
  tree->models.push_back(std::move(scene));
  finish_tree(*tree);
  return tree;
}

}  // namespace

Scene read_scene(const std::filesystem::path& path) {
  const toml::table root = read_toml_file(path);
  TableReader top(path, root, "the scene",
                  {"camera", "light", "object", "environment", "render", "models", "instance"});

  Scene scene;
  scene.camera = read_camera(path, subtable(path, root, "camera", true), scene);
  scene.light = read_light(path, subtable(path, root, "light", false));
  read_render(path, subtable(path, root, "render", false), scene);
  if (root.contains("environment"))
    scene.environment = read_environment(path, subtable(path, root, "environment", true), scene);

  const toml::node* objects = root.get("object");
  const bool has_tree = root.contains("models") || root.contains("instance");
  if (!objects && !root.contains("instance"))
    throw InputError(path, 1, "no [[object]] or [[instance]]: a scene needs at least one object");
  std::vector<int> object_lines;
  if (objects) {
    const toml::array* list = objects->as_array();
    if (!list || !list->is_array_of_tables())
      top.fail(*objects, "'object' must be an array of tables [[object]]");
    int number = 0;
    for (const toml::node& node : *list) {
      scene.objects.push_back(read_object(path, *node.as_table(), ++number));
      object_lines.push_back(static_cast<int>(node.source().begin.line));
    }
  }
  if (has_tree) scene.tree = read_tree(path, root, std::move(scene.objects), object_lines), scene.objects.clear();
  return scene;
}

}  // namespace fb76

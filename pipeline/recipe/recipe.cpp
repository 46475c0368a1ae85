// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/recipe/recipe.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include "pipeline/recipe/toml_reader.h"

namespace ae::recipe {
namespace {

// "${AE_SHARED_DATA}/atlas/x.vtk" -> the environment's value, so a recipe can name data that
// lives outside the project without a machine-specific path.
Result<std::string> expand_environment(const std::string& text) {
  std::string out;
  std::size_t pos = 0;
  while (true) {
    const std::size_t start = text.find("${", pos);
    if (start == std::string::npos) break;
    const std::size_t end = text.find('}', start);
    if (end == std::string::npos) return fail(fmt::format("unterminated ${{...}} in \"{}\"", text));
    const std::string name = text.substr(start + 2, end - start - 2);
    const char* value = std::getenv(name.c_str());
    if (value == nullptr || *value == '\0')
      return fail(fmt::format("\"{}\" uses ${{{}}}, but that environment variable is not set", text, name));
    out += text.substr(pos, start - pos);
    out += value;
    pos = end + 1;
  }
  return out + text.substr(pos);
}

// Each section reader takes the optional sub-table, fills its part of the recipe and finally
// rejects keys it does not know.

Status read_decimate(TomlTableReader& t, std::optional<mesh::DecimateTarget>& out) {
  auto ratio = t.number("decimate_ratio");
  if (!ratio) return ratio.error();
  auto triangles = t.integer("decimate_triangles");
  if (!triangles) return triangles.error();
  if (!ratio->has_value() && !triangles->has_value()) return ok();
  mesh::DecimateTarget target;
  if (ratio->has_value()) {
    if (**ratio <= 0.0 || **ratio > 1.0) return t.error_at("decimate_ratio", "must be in (0, 1]");
    target.ratio = **ratio;
  }
  if (triangles->has_value()) {
    if (**triangles < 4) return t.error_at("decimate_triangles", "must be at least 4");
    target.triangles = std::size_t(**triangles);
  }
  out = target;
  return ok();
}

Status read_inv3(const toml::table& table, const std::string& source, const std::string& path,
                 const std::filesystem::path& base_dir, std::optional<Inv3Source>& out) {
  TomlTableReader t{table, source, path};
  Inv3Source inv3;
  auto file = t.string("inv3");
  if (!file) return file.error();
  if (!file->has_value()) return t.error_at("inv3", "missing: the InVesalius project file (.inv3)");
  auto expanded = expand_environment(**file);
  if (!expanded) return t.error_at("inv3", expanded.error().message());
  inv3.file = base_dir / *expanded;
  auto surface = t.integer("surface");
  if (!surface) return surface.error();
  if (surface->has_value()) {
    if (**surface < 0 || **surface > 1000000) return t.error_at("surface", "must be a stored surface's index (0, 1, ...)");
    inv3.surface = int(**surface);
  }
  // Numbers of the volume source: finite and within [lo, hi], refused here, not at load time.
  const auto number = [&t](const std::string& key, std::optional<double>& out, double lo, double hi) -> Status {
    auto value = t.number(key);
    if (!value) return value.error();
    if (!value->has_value()) return ok();
    if (!std::isfinite(**value) || **value < lo || **value > hi)
      return t.error_at(key, fmt::format("must be a finite number from {:g} to {:g}", lo, hi));
    out = **value;
    return ok();
  };
  // int16 CT values span -32768 .. 32767 HU.
  if (Status s = number("threshold_hu", inv3.threshold_hu, -32768.0, 32767.0); !s) return s;
  if (Status s = number("body_hu", inv3.body_hu, -32768.0, 32767.0); !s) return s;
  std::optional<double> min_volume;
  if (Status s = number("min_volume_mm3", min_volume, 0.0, 1e12); !s) return s;
  inv3.min_volume_mm3 = min_volume.value_or(0.0);
  auto extract = t.string("extract");
  if (!extract) return extract.error();
  if (extract->has_value()) {
    if (**extract != "airways") return t.error_at("extract", "unknown structure \"" + **extract + "\" (known: airways)");
    inv3.extract = **extract;
  }
  if (int(inv3.surface.has_value()) + int(inv3.threshold_hu.has_value()) + int(inv3.extract.has_value()) != 1)
    return t.error_at("inv3", "give exactly one of surface = N, threshold_hu = HU or extract = \"airways\"");
  auto keep = t.string("keep");
  if (!keep) return keep.error();
  if (keep->has_value()) {
    if (**keep != "largest" && **keep != "all") return t.error_at("keep", "unknown choice \"" + **keep + "\" (known: all, largest)");
    inv3.keep_largest = **keep == "largest";
  }
  auto border = t.boolean("drop_border");
  if (!border) return border.error();
  inv3.drop_border = border->value_or(false);
  AE_TRY(t.reject_unknown_keys(), "invalid layer source");
  out = inv3;
  return ok();
}

Status read_layer(const toml::table& table, const std::string& source, const std::string& path,
                  const std::filesystem::path& base_dir, LayerRecipe& layer) {
  TomlTableReader t{table, source, path};
  auto name = t.string("name");
  if (!name) return name.error();
  if (!name->has_value() || (*name)->empty()) return t.error_at("name", "missing: every layer needs a name");
  layer.name = **name;

  auto ink = t.string("ink");
  if (!ink) return ink.error();
  if (!ink->has_value()) return t.error_at("ink", "missing: cyan, magenta or yellow");
  const auto parsed = optics::parse_ink(**ink);
  if (!parsed) return t.error_at("ink", fmt::format("unknown ink \"{}\" (known: cyan, magenta, yellow; mixed: blue, red, green)", **ink));
  layer.ink = *parsed;

  auto files = t.strings("files");
  if (!files) return files.error();
  if (files->has_value()) {
    for (const std::string& pattern : **files) {
      auto expanded = expand_environment(pattern);
      if (!expanded) return t.error_at("files", expanded.error().message());
      layer.files.push_back(std::move(expanded).value());
    }
  }

  auto src = t.table("source");
  if (!src) return src.error();
  if (*src != nullptr) AE_TRY(read_inv3(**src, source, t.child_path("source"), base_dir, layer.inv3), "invalid layer");

  if (layer.files.empty() && !layer.inv3)
    return t.error_at("files", fmt::format("layer \"{}\" is empty: give files = [...] or a source", layer.name));
  if (!layer.files.empty() && layer.inv3)
    return t.error_at("files", "give either files or a source, not both");

  AE_TRY(read_decimate(t, layer.decimate), "invalid layer");
  return t.reject_unknown_keys();
}

Status read_camera(const toml::table& table, const std::string& source, camera::ViewSpec& view) {
  TomlTableReader t{table, source, "camera"};
  auto named = t.string("view");
  if (!named) return named.error();
  if (named->has_value()) {
    const auto v = camera::parse_named_view(**named);
    if (!v) return t.error_at("view", fmt::format("unknown view \"{}\" (known: anterior, posterior, left, right, superior, inferior)", **named));
    view.named = *v;
  }
  struct Angle { const char* key; double* field; };
  for (const Angle& a : {Angle{"azimuth", &view.azimuth_deg}, Angle{"elevation", &view.elevation_deg}, Angle{"roll", &view.roll_deg}}) {
    auto value = t.number(a.key);
    if (!value) return value.error();
    if (value->has_value()) *a.field = **value;
  }
  auto dir = t.vec3("view_direction");
  if (!dir) return dir.error();
  if (dir->has_value()) view.view_direction = **dir;
  auto up = t.vec3("up");
  if (!up) return up.error();
  if (up->has_value()) view.up = **up;
  auto projection = t.string("projection");
  if (!projection) return projection.error();
  if (projection->has_value()) {
    if (**projection == "orthographic") view.projection = camera::Projection::orthographic;
    else if (**projection == "perspective") view.projection = camera::Projection::perspective;
    else return t.error_at("projection", "expected \"orthographic\" or \"perspective\"");
  }
  auto margin = t.number("fit_margin");
  if (!margin) return margin.error();
  if (margin->has_value()) {
    if (**margin < 0.0 || **margin >= 0.5) return t.error_at("fit_margin", "must be in [0, 0.5)");
    view.fit_margin = **margin;
  }
  auto fov = t.number("fov");
  if (!fov) return fov.error();
  if (fov->has_value()) {
    if (**fov <= 1.0 || **fov >= 120.0) return t.error_at("fov", "must be between 1 and 120 degrees");
    view.fov_deg = **fov;
  }
  return t.reject_unknown_keys();
}

Status read_page(const toml::table& table, const std::string& source, print::PageSpec& page) {
  TomlTableReader t{table, source, "page"};
  auto size = t.string("size");
  if (!size) return size.error();
  if (size->has_value()) {
    const auto s = print::parse_paper_size(**size);
    if (!s) return t.error_at("size", fmt::format("unknown paper size \"{}\" (known: A4, A3, Letter)", **size));
    page.size = *s;
  }
  auto orientation = t.string("orientation");
  if (!orientation) return orientation.error();
  if (orientation->has_value()) {
    if (**orientation == "portrait") page.orientation = print::Orientation::portrait;
    else if (**orientation == "landscape") page.orientation = print::Orientation::landscape;
    else return t.error_at("orientation", "expected \"portrait\" or \"landscape\"");
  }
  auto margin = t.number("margin_mm");
  if (!margin) return margin.error();
  if (margin->has_value()) page.margin_mm = **margin;
  auto dpi = t.integer("dpi");
  if (!dpi) return dpi.error();
  if (dpi->has_value()) {
    if (**dpi < 72 || **dpi > 1200) return t.error_at("dpi", "must be between 72 and 1200");
    page.dpi = int(**dpi);
  }
  auto crop = t.boolean("crop_marks");
  if (!crop) return crop.error();
  if (crop->has_value()) page.crop_marks = **crop;
  auto legend = t.number("legend_height_mm");
  if (!legend) return legend.error();
  if (legend->has_value()) page.legend_height_mm = **legend;
  return t.reject_unknown_keys();
}

Status read_rendering(const toml::table& table, const std::string& source, Recipe& recipe) {
  TomlTableReader t{table, source, "rendering"};
  auto backend = t.string("backend");
  if (!backend) return backend.error();
  if (backend->has_value()) {
    if (**backend == "gl") recipe.render.backend = render::RenderOptions::Backend::gl;
    else if (**backend == "cpu") recipe.render.backend = render::RenderOptions::Backend::cpu;
    else return t.error_at("backend", "expected \"gl\" or \"cpu\"");
  }
  auto supersample = t.integer("supersample");
  if (!supersample) return supersample.error();
  if (supersample->has_value()) {
    if (**supersample < 1 || **supersample > 4) return t.error_at("supersample", "must be 1 to 4");
    recipe.render.supersample = int(**supersample);
  }
  struct Field { const char* key; double* value; double lo; double hi; };
  const Field fields[] = {
      {"opacity", &recipe.render.shading.opacity, 0.0, 1.0},
      {"edge_weight_min", &recipe.render.shading.edge_weight_min, 0.0, 1.0},
      {"edge_exponent", &recipe.render.shading.edge_exponent, 0.0, 16.0},
      {"brighten_floor", &recipe.brighten.floor, 0.0, 1.0},
      {"brighten_gamma", &recipe.brighten.gamma, 0.05, 10.0},
      {"normalise_percentile", &recipe.brighten.normalise_percentile, 0.5, 1.0},
  };
  for (const Field& f : fields) {
    auto value = t.number(f.key);
    if (!value) return value.error();
    if (!value->has_value()) continue;
    if (**value < f.lo || **value > f.hi)
      return t.error_at(f.key, fmt::format("must be between {} and {}", f.lo, f.hi));
    *f.value = **value;
  }
  AE_TRY(read_decimate(t, recipe.decimate), "invalid rendering section");
  return t.reject_unknown_keys();
}

Status read_verify(const toml::table& table, const std::string& source, VerifyRecipe& verify) {
  TomlTableReader t{table, source, "verify"};
  auto model = t.string("model");
  if (!model) return model.error();
  if (model->has_value()) {
    if (**model == "ideal") verify.model = optics::InkModelKind::ideal;
    else if (**model == "measured") verify.model = optics::InkModelKind::measured;
    else return t.error_at("model", "expected \"ideal\" or \"measured\"");
  }
  auto iou = t.number("min_iou");
  if (!iou) return iou.error();
  if (iou->has_value()) verify.min_iou = **iou;
  auto leak = t.number("max_leak");
  if (!leak) return leak.error();
  if (leak->has_value()) verify.max_leak = **leak;
  return t.reject_unknown_keys();
}

}  // namespace

Result<Recipe> parse_recipe(std::string_view text, const std::string& source_name,
                            const std::filesystem::path& base_dir) {
  toml::table root;
  try {
    root = toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    return fail(fmt::format("{}:{}:{}: {}", source_name, e.source().begin.line, e.source().begin.column,
                            e.description()));
  }
  Recipe recipe;
  recipe.base_dir = base_dir;
  TomlTableReader t{root, source_name, ""};

  auto title = t.string("title");
  if (!title) return title.error();
  if (title->has_value()) recipe.title = **title;
  auto attribution = t.string("attribution");
  if (!attribution) return attribution.error();
  if (attribution->has_value()) recipe.attribution = **attribution;

  auto layers = t.tables("layers");
  if (!layers) return layers.error();
  for (std::size_t i = 0; i < layers->size(); ++i) {
    LayerRecipe layer;
    AE_TRY(read_layer(*(*layers)[i], source_name, fmt::format("layers[{}]", i + 1), base_dir, layer),
           "invalid recipe");
    recipe.layers.push_back(std::move(layer));
  }

  struct Section { const char* key; Status (*read)(const toml::table&, const std::string&, Recipe&); };
  const Section sections[] = {
      {"camera", [](const toml::table& s, const std::string& n, Recipe& r) { return read_camera(s, n, r.view); }},
      {"page", [](const toml::table& s, const std::string& n, Recipe& r) { return read_page(s, n, r.page); }},
      {"rendering", [](const toml::table& s, const std::string& n, Recipe& r) { return read_rendering(s, n, r); }},
      {"verify", [](const toml::table& s, const std::string& n, Recipe& r) { return read_verify(s, n, r.verify); }},
  };
  for (const Section& section : sections) {
    auto sub = t.table(section.key);
    if (!sub) return sub.error();
    if (*sub != nullptr) AE_TRY(section.read(**sub, source_name, recipe), "invalid recipe");
  }
  AE_TRY(t.reject_unknown_keys(), "invalid recipe");
  AE_TRY(validate_recipe(recipe), "invalid recipe " + source_name);
  return recipe;
}

Result<Recipe> read_recipe(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return fail(fmt::format("failed to open recipe \"{}\": no such file or not readable", file.string()));
  std::ostringstream text;
  text << in.rdbuf();
  return parse_recipe(text.str(), file.string(), file.parent_path());
}

Status validate_recipe(Recipe& recipe) {
  if (recipe.layers.empty()) return fail("no layers: give at least one [[layers]] table (or --layer)");
  std::set<std::string> names;
  std::set<optics::Ink> inks;
  for (const LayerRecipe& layer : recipe.layers) {
    if (!names.insert(layer.name).second) return fail(fmt::format("layer name \"{}\" is used twice", layer.name));
    if (layer.name.find_first_of("/\\ ") != std::string::npos)
      return fail(fmt::format("layer name \"{}\" must not contain spaces or slashes (it names mask-NAME.png)", layer.name));
    if (optics::is_mixed(layer.ink))
      recipe.warnings.push_back(fmt::format(
          "layer \"{}\" uses the mixed ink {}: it needs two filters to read and is dark under both", layer.name,
          optics::name(layer.ink)));
    else if (!inks.insert(layer.ink).second)
      recipe.warnings.push_back(fmt::format(
          "layer \"{}\" shares the ink {} with another layer: one light reveals both together", layer.name,
          optics::name(layer.ink)));
  }
  return ok();
}

Result<LayerRecipe> parse_layer_flag(std::string_view flag) {
  const auto first = flag.find(':');
  const auto second = first == std::string_view::npos ? first : flag.find(':', first + 1);
  if (second == std::string_view::npos)
    return fail(fmt::format("--layer \"{}\": expected NAME:INK:FILE[,FILE...]", flag));
  LayerRecipe layer;
  layer.name = std::string(flag.substr(0, first));
  const std::string_view ink = flag.substr(first + 1, second - first - 1);
  const auto parsed = optics::parse_ink(ink);
  if (!parsed)
    return fail(fmt::format("--layer \"{}\": unknown ink \"{}\" (known: cyan, magenta, yellow; mixed: blue, red, green)", flag, ink));
  layer.ink = *parsed;
  std::string_view files = flag.substr(second + 1);
  while (!files.empty()) {
    const auto comma = files.find(',');
    const std::string_view file = files.substr(0, comma);
    if (!file.empty()) layer.files.emplace_back(file);
    if (comma == std::string_view::npos) break;
    files.remove_prefix(comma + 1);
  }
  if (layer.name.empty()) return fail(fmt::format("--layer \"{}\": the name is empty", flag));
  if (layer.files.empty()) return fail(fmt::format("--layer \"{}\": layer \"{}\" is empty: no files", flag, layer.name));
  return layer;
}

}  // namespace ae::recipe

// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/recipe/recipe.h"

#include <fmt/format.h>
#include <cstdlib>
#include <set>
#include <type_traits>

#include "common/config/config.h"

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

// Each section reader takes its table, fills its part of the recipe and finally rejects keys it
// does not know. Every number is checked against its range in `limits` as it is read.

using config::Table;

// Read an optional number into `field` (left at its default when absent).
Status read_number(Table& t, std::string_view key, config::Range range, double& field) {
  auto v = t.optional_number(key, range);
  if (!v) return v.error();
  if (v->has_value()) field = **v;
  return ok();
}

Status read_decimate(Table& t, std::optional<mesh::DecimateTarget>& out) {
  auto ratio = t.optional_number("decimate_ratio", limits::decimate_ratio);
  if (!ratio) return ratio.error();
  auto triangles = t.optional_integer("decimate_triangles", std::int64_t(limits::decimate_triangles.min),
                                      std::int64_t(limits::decimate_triangles.max));
  if (!triangles) return triangles.error();
  if (!ratio->has_value() && !triangles->has_value()) return ok();
  mesh::DecimateTarget target;
  if (ratio->has_value()) {
    if (**ratio <= 0.0) return t.error_at("decimate_ratio", "must be in (0, 1]");
    target.ratio = **ratio;
  }
  if (triangles->has_value()) target.triangles = std::size_t(**triangles);
  out = target;
  return ok();
}

Status read_inv3(Table t, const std::filesystem::path& base_dir, std::optional<Inv3Source>& out) {
  Inv3Source inv3;
  auto file = t.optional_string("inv3");
  if (!file) return file.error();
  if (!file->has_value()) return t.error_at("inv3", "missing: the InVesalius project file (.inv3)");
  auto expanded = expand_environment(**file);
  if (!expanded) return t.error_at("inv3", expanded.error().message());
  inv3.file = base_dir / *expanded;
  auto surface = t.optional_integer("surface", std::int64_t(limits::surface_index.min), std::int64_t(limits::surface_index.max));
  if (!surface) return surface.error();
  if (surface->has_value()) inv3.surface = int(**surface);
  // Numbers of the volume source: finite and in range, refused here, not at load time.
  auto threshold = t.optional_number("threshold_hu", limits::hounsfield);
  if (!threshold) return threshold.error();
  inv3.threshold_hu = *threshold;
  auto body = t.optional_number("body_hu", limits::hounsfield);
  if (!body) return body.error();
  inv3.body_hu = *body;
  auto min_volume = t.optional_number("min_volume_mm3", limits::min_volume_mm3);
  if (!min_volume) return min_volume.error();
  inv3.min_volume_mm3 = min_volume->value_or(0.0);
  auto extract = t.optional_string("extract");
  if (!extract) return extract.error();
  if (extract->has_value()) {
    if (**extract != "airways") return t.error_at("extract", "unknown structure \"" + **extract + "\" (known: airways)");
    inv3.extract = **extract;
  }
  if (int(inv3.surface.has_value()) + int(inv3.threshold_hu.has_value()) + int(inv3.extract.has_value()) != 1)
    return t.error_at("inv3", "give exactly one of surface = N, threshold_hu = HU or extract = \"airways\"");
  auto keep = t.optional_string("keep");
  if (!keep) return keep.error();
  if (keep->has_value()) {
    if (**keep != "largest" && **keep != "all") return t.error_at("keep", "unknown choice \"" + **keep + "\" (known: all, largest)");
    inv3.keep_largest = **keep == "largest";
  }
  auto border = t.boolean("drop_border", false);
  if (!border) return border.error();
  inv3.drop_border = *border;
  if (auto st = t.finish(); !st) return st;
  out = inv3;
  return ok();
}

Status read_layer(Table& t, const std::filesystem::path& base_dir, LayerRecipe& layer) {
  auto name = t.optional_string("name");
  if (!name) return name.error();
  if (!name->has_value() || (*name)->empty()) return t.error_at("name", "missing: every layer needs a name");
  layer.name = **name;

  auto ink = t.optional_string("ink");
  if (!ink) return ink.error();
  if (!ink->has_value()) return t.error_at("ink", "missing: cyan, magenta, yellow or auto");
  if (**ink == "auto") {
    layer.ink_auto = true;  // the ink stays a placeholder until print2d's chooser runs
  } else {
    const auto parsed = optics::parse_ink(**ink);
    if (!parsed)
      return t.error_at("ink", fmt::format("unknown ink \"{}\" (known: cyan, magenta, yellow, auto; mixed: blue, red, green)", **ink));
    layer.ink = *parsed;
  }

  auto files = t.optional_strings("files");
  if (!files) return files.error();
  if (files->has_value()) {
    for (const std::string& pattern : **files) {
      auto expanded = expand_environment(pattern);
      if (!expanded) return t.error_at("files", expanded.error().message());
      layer.files.push_back(std::move(expanded).value());
    }
  }

  auto src = t.optional_table("source");
  if (!src) return src.error();
  if (src->has_value()) {
    if (auto st = read_inv3(std::move(**src), base_dir, layer.inv3); !st) return st;
  }

  if (layer.files.empty() && !layer.inv3)
    return t.error_at("files", fmt::format("layer \"{}\" is empty: give files = [...] or a source", layer.name));
  if (!layer.files.empty() && layer.inv3)
    return t.error_at("files", "give either files or a source, not both");

  if (auto st = read_decimate(t, layer.decimate); !st) return st;
  return t.finish();
}

Status read_direction(Table& t, std::string_view key, std::optional<std::array<double, 3>>& out) {
  auto v = t.optional_vec3(key, limits::direction);
  if (!v) return v.error();
  if (!v->has_value()) return ok();
  const auto& d = **v;
  if (d[0] == 0 && d[1] == 0 && d[2] == 0) return t.error_at(key, "must not be the zero vector");
  out = **v;
  return ok();
}

Status read_camera(Table t, camera::ViewSpec& view) {
  auto named = t.optional_string("view");
  if (!named) return named.error();
  if (named->has_value()) {
    const auto v = camera::parse_named_view(**named);
    if (!v) return t.error_at("view", fmt::format("unknown view \"{}\" (known: anterior, posterior, left, right, superior, inferior)", **named));
    view.named = *v;
  }
  if (auto st = read_number(t, "azimuth", limits::angle_deg, view.azimuth_deg); !st) return st;
  if (auto st = read_number(t, "elevation", limits::angle_deg, view.elevation_deg); !st) return st;
  if (auto st = read_number(t, "roll", limits::angle_deg, view.roll_deg); !st) return st;
  if (auto st = read_direction(t, "view_direction", view.view_direction); !st) return st;
  if (auto st = read_direction(t, "up", view.up); !st) return st;
  auto projection = t.optional_string("projection");
  if (!projection) return projection.error();
  if (projection->has_value()) {
    if (**projection == "orthographic") view.projection = camera::Projection::orthographic;
    else if (**projection == "perspective") view.projection = camera::Projection::perspective;
    else return t.error_at("projection", "expected \"orthographic\" or \"perspective\"");
  }
  if (auto st = read_number(t, "fit_margin", limits::fit_margin, view.fit_margin); !st) return st;
  if (view.fit_margin >= 0.5) return t.error_at("fit_margin", "must be in [0, 0.5)");
  if (auto st = read_number(t, "fov", limits::fov_deg, view.fov_deg); !st) return st;
  return t.finish();
}

Status read_page(Table t, print::PageSpec& page) {
  auto size = t.optional_string("size");
  if (!size) return size.error();
  if (size->has_value()) {
    const auto s = print::parse_paper_size(**size);
    if (!s) return t.error_at("size", fmt::format("unknown paper size \"{}\" (known: A4, A3, Letter)", **size));
    page.size = *s;
  }
  auto orientation = t.optional_string("orientation");
  if (!orientation) return orientation.error();
  if (orientation->has_value()) {
    if (**orientation == "portrait") page.orientation = print::Orientation::portrait;
    else if (**orientation == "landscape") page.orientation = print::Orientation::landscape;
    else return t.error_at("orientation", "expected \"portrait\" or \"landscape\"");
  }
  if (auto st = read_number(t, "margin_mm", limits::margin_mm, page.margin_mm); !st) return st;
  auto dpi = t.optional_integer("dpi", std::int64_t(limits::dpi.min), std::int64_t(limits::dpi.max));
  if (!dpi) return dpi.error();
  if (dpi->has_value()) page.dpi = int(**dpi);
  auto crop = t.optional_boolean("crop_marks");
  if (!crop) return crop.error();
  if (crop->has_value()) page.crop_marks = **crop;
  if (auto st = read_number(t, "legend_height_mm", limits::legend_height_mm, page.legend_height_mm); !st) return st;
  return t.finish();
}

Status read_rendering(Table t, Recipe& recipe) {
  auto backend = t.optional_string("backend");
  if (!backend) return backend.error();
  if (backend->has_value()) {
    if (**backend == "gl") recipe.render.backend = render::RenderOptions::Backend::gl;
    else if (**backend == "cpu") recipe.render.backend = render::RenderOptions::Backend::cpu;
    else return t.error_at("backend", "expected \"gl\" or \"cpu\"");
  }
  auto supersample =
      t.optional_integer("supersample", std::int64_t(limits::supersample.min), std::int64_t(limits::supersample.max));
  if (!supersample) return supersample.error();
  if (supersample->has_value()) recipe.render.supersample = int(**supersample);
  struct Field { const char* key; double* value; config::Range range; };
  const Field fields[] = {
      {"opacity", &recipe.render.shading.opacity, limits::opacity},
      {"edge_weight_min", &recipe.render.shading.edge_weight_min, limits::edge_weight_min},
      {"edge_exponent", &recipe.render.shading.edge_exponent, limits::edge_exponent},
      {"brighten_floor", &recipe.brighten.floor, limits::brighten_floor},
      {"brighten_gamma", &recipe.brighten.gamma, limits::brighten_gamma},
      {"normalise_percentile", &recipe.brighten.normalise_percentile, limits::normalise_percentile},
  };
  for (const Field& f : fields) {
    if (auto st = read_number(t, f.key, f.range, *f.value); !st) return st;
  }
  if (auto st = read_decimate(t, recipe.decimate); !st) return st;
  return t.finish();
}

Status read_verify(Table t, VerifyRecipe& verify) {
  auto model = t.optional_string("model");
  if (!model) return model.error();
  if (model->has_value()) {
    if (**model == "ideal") verify.model = optics::InkModelKind::ideal;
    else if (**model == "measured") verify.model = optics::InkModelKind::measured;
    else return t.error_at("model", "expected \"ideal\" or \"measured\"");
  }
  if (auto st = read_number(t, "min_iou", limits::min_iou, verify.min_iou); !st) return st;
  if (auto st = read_number(t, "max_leak", limits::max_leak, verify.max_leak); !st) return st;
  return t.finish();
}

Status read_papercraft(Table t, PapercraftRecipe& paper) {
  const auto integer = [&t](std::string_view key, config::Range range, auto& field) -> Status {
    auto v = t.optional_integer(key, std::int64_t(range.min), std::int64_t(range.max));
    if (!v) return v.error();
    if (v->has_value()) field = static_cast<std::remove_reference_t<decltype(field)>>(**v);
    return ok();
  };
  if (auto st = integer("triangles", limits::paper_triangles, paper.triangles); !st) return st;
  if (auto st = read_number(t, "offset_mm", limits::paper_offset_mm, paper.offset_mm); !st) return st;
  auto page = t.optional_string("page");
  if (!page) return page.error();
  if (page->has_value()) {
    const auto s = print::parse_paper_size(**page);
    if (!s) return t.error_at("page", fmt::format("unknown paper size \"{}\" (known: A4, A3, Letter)", **page));
    paper.page = *s;
  }
  if (auto st = read_number(t, "margin_mm", limits::margin_mm, paper.margin_mm); !st) return st;
  if (auto st = read_number(t, "tab_mm", limits::tab_mm, paper.tab_mm); !st) return st;
  auto single = t.optional_boolean("single_piece");
  if (!single) return single.error();
  if (single->has_value()) paper.single_piece = **single;
  if (auto st = read_number(t, "time_budget_s", limits::time_budget_s, paper.time_budget_s); !st) return st;
  if (auto st = integer("seed", limits::seed, paper.seed); !st) return st;
  if (auto st = integer("dpi", limits::dpi, paper.dpi); !st) return st;
  if (auto st = read_number(t, "bleed_mm", limits::bleed_mm, paper.bleed_mm); !st) return st;
  if (auto st = integer("render_height", limits::render_height, paper.render_height); !st) return st;
  return t.finish();
}

Status read_separation(Table& t, SeparationRecipe& separation) {
  auto mode = t.optional_string("separation");
  if (!mode) return mode.error();
  if (mode->has_value()) {
    if (**mode == "compensated")
      separation.mode = SeparationMode::compensated;
    else if (**mode == "direct")
      separation.mode = SeparationMode::direct;
    else
      return t.error_at("separation", fmt::format("unknown mode \"{}\" (known: compensated, direct)", **mode));
  }
  if (auto st = read_number(t, "min_contrast", limits::min_contrast, separation.min_contrast); !st) return st;
  return read_number(t, "max_pedestal", limits::max_pedestal, separation.max_pedestal);
}

Result<Recipe> recipe_from(const config::Document& doc, const std::filesystem::path& base_dir) {
  Recipe recipe;
  recipe.base_dir = base_dir;
  Table t = Table::root(doc);

  auto title = t.optional_string("title");
  if (!title) return title.error();
  if (title->has_value()) recipe.title = **title;
  auto attribution = t.optional_string("attribution");
  if (!attribution) return attribution.error();
  if (attribution->has_value()) recipe.attribution = **attribution;
  if (auto st = read_separation(t, recipe.separation); !st) return st.error();
  auto lights = t.optional_string("lights");
  if (!lights) return lights.error();
  if (lights->has_value()) {
    if ((*lights)->empty())
      return t.error_at("lights",
                        "give the lights the print is made for (\"led\", \"gel\", a device family or a file)");
    recipe.lights = **lights;
  }

  auto layers = t.tables("layers");
  if (!layers) return layers.error();
  for (Table& table : *layers) {
    LayerRecipe layer;
    if (auto st = read_layer(table, base_dir, layer); !st) return st.error();
    recipe.layers.push_back(std::move(layer));
  }

  struct Section { const char* key; Status (*read)(Table, Recipe&); };
  const Section sections[] = {
      {"camera", [](Table s, Recipe& r) { return read_camera(std::move(s), r.view); }},
      {"page", [](Table s, Recipe& r) { return read_page(std::move(s), r.page); }},
      {"rendering", [](Table s, Recipe& r) { return read_rendering(std::move(s), r); }},
      {"verify", [](Table s, Recipe& r) { return read_verify(std::move(s), r.verify); }},
      {"papercraft", [](Table s, Recipe& r) { return read_papercraft(std::move(s), r.papercraft); }},
  };
  for (const Section& section : sections) {
    auto sub = t.optional_table(section.key);
    if (!sub) return sub.error();
    if (!sub->has_value()) continue;
    if (auto st = section.read(std::move(**sub), recipe); !st) return st.error();
  }
  if (auto st = t.finish(); !st) return st.error();
  AE_TRY(validate_recipe(recipe), "invalid recipe " + doc.source);
  return recipe;
}

}  // namespace

std::string_view name(SeparationMode mode) { return mode == SeparationMode::direct ? "direct" : "compensated"; }

Result<Recipe> parse_recipe(std::string_view text, const std::string& source_name,
                            const std::filesystem::path& base_dir) {
  auto doc = config::parse(text, source_name);
  if (!doc) return doc.error();
  return recipe_from(*doc, base_dir);
}

Result<Recipe> read_recipe(const std::filesystem::path& file) {
  auto doc = config::read_file(file);
  if (!doc) return doc.error().context("failed to read recipe");
  return recipe_from(*doc, file.parent_path());
}

Status validate_settings(const Recipe& r) {
  struct Setting { const char* key; double value; config::Range range; };
  const Setting settings[] = {
      {"camera.azimuth", r.view.azimuth_deg, limits::angle_deg},
      {"camera.elevation", r.view.elevation_deg, limits::angle_deg},
      {"camera.roll", r.view.roll_deg, limits::angle_deg},
      {"camera.fit_margin", r.view.fit_margin, limits::fit_margin},
      {"camera.fov", r.view.fov_deg, limits::fov_deg},
      {"page.margin_mm (--margin-mm)", r.page.margin_mm, limits::margin_mm},
      {"page.dpi (--dpi)", double(r.page.dpi), limits::dpi},
      {"page.legend_height_mm", r.page.legend_height_mm, limits::legend_height_mm},
      {"rendering.supersample", double(r.render.supersample), limits::supersample},
      {"rendering.opacity", r.render.shading.opacity, limits::opacity},
      {"rendering.edge_weight_min", r.render.shading.edge_weight_min, limits::edge_weight_min},
      {"rendering.edge_exponent", r.render.shading.edge_exponent, limits::edge_exponent},
      {"rendering.brighten_floor", r.brighten.floor, limits::brighten_floor},
      {"rendering.brighten_gamma", r.brighten.gamma, limits::brighten_gamma},
      {"rendering.normalise_percentile", r.brighten.normalise_percentile, limits::normalise_percentile},
      {"verify.min_iou", r.verify.min_iou, limits::min_iou},
      {"verify.max_leak", r.verify.max_leak, limits::max_leak},
      {"min_contrast", r.separation.min_contrast, limits::min_contrast},
      {"max_pedestal", r.separation.max_pedestal, limits::max_pedestal},
      {"papercraft.triangles (--triangles)", double(r.papercraft.triangles), limits::paper_triangles},
      {"papercraft.offset_mm (--offset)", r.papercraft.offset_mm, limits::paper_offset_mm},
      {"papercraft.margin_mm (--margin)", r.papercraft.margin_mm, limits::margin_mm},
      {"papercraft.tab_mm (--tab)", r.papercraft.tab_mm, limits::tab_mm},
      {"papercraft.time_budget_s (--time-budget)", r.papercraft.time_budget_s, limits::time_budget_s},
      {"papercraft.seed (--seed)", double(r.papercraft.seed), limits::seed},
      {"papercraft.dpi (--dpi)", double(r.papercraft.dpi), limits::dpi},
      {"papercraft.bleed_mm", r.papercraft.bleed_mm, limits::bleed_mm},
      {"papercraft.render_height", double(r.papercraft.render_height), limits::render_height},
  };
  const auto refuse = [](const std::string& key, const std::string& why) {
    return fail(ErrorKind::invalid_input, fmt::format("{}: {}", key, why));
  };
  for (const Setting& s : settings)
    if (auto problem = config::range_problem(s.value, s.range)) return refuse(s.key, *problem);
  if (r.view.fit_margin >= 0.5) return refuse("camera.fit_margin", "must be in [0, 0.5)");
  for (const auto& [key, dir] : {std::pair{"camera.view_direction", r.view.view_direction}, std::pair{"camera.up", r.view.up}}) {
    if (!dir) continue;
    for (double c : *dir)
      if (auto problem = config::range_problem(c, limits::direction)) return refuse(key, *problem);
    if ((*dir)[0] == 0 && (*dir)[1] == 0 && (*dir)[2] == 0) return refuse(key, "must not be the zero vector");
  }
  const auto check_decimate = [&](const std::string& where, const std::optional<mesh::DecimateTarget>& d) -> Status {
    if (!d) return ok();
    if (d->ratio) {
      if (auto problem = config::range_problem(*d->ratio, limits::decimate_ratio)) return refuse(where + ".decimate_ratio", *problem);
      if (*d->ratio <= 0) return refuse(where + ".decimate_ratio", "must be in (0, 1]");
    }
    if (d->triangles && (double(*d->triangles) < limits::decimate_triangles.min ||
                         double(*d->triangles) > limits::decimate_triangles.max))
      return refuse(where + ".decimate_triangles", fmt::format("{} is out of range: must be between {} and {}", *d->triangles,
                                                               limits::decimate_triangles.min, limits::decimate_triangles.max));
    return ok();
  };
  AE_TRY(check_decimate("rendering (--decimate)", r.decimate), "invalid settings");
  for (const LayerRecipe& layer : r.layers) AE_TRY(check_decimate("layer " + layer.name, layer.decimate), "invalid settings");
  return ok();
}

Status validate_recipe(Recipe& recipe) {
  AE_TRY(validate_settings(recipe), "invalid settings");
  if (recipe.layers.empty()) return fail(ErrorKind::invalid_input, "no layers: give at least one [[layers]] table (or --layer)");
  std::set<std::string> names;
  std::set<optics::Ink> inks;
  for (const LayerRecipe& layer : recipe.layers) {
    if (!names.insert(layer.name).second) return fail(ErrorKind::invalid_input, fmt::format("layer name \"{}\" is used twice", layer.name));
    if (layer.name.find_first_of("/\\ ") != std::string::npos)
      return fail(ErrorKind::invalid_input, fmt::format("layer name \"{}\" must not contain spaces or slashes (it names mask-NAME.png)", layer.name));
    if (layer.ink_auto) continue;  // its ink is chosen later, and the chooser keeps overlapping ones apart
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
    return fail(ErrorKind::invalid_input, fmt::format("--layer \"{}\": expected NAME:INK:FILE[,FILE...]", flag));
  LayerRecipe layer;
  layer.name = std::string(flag.substr(0, first));
  const std::string_view ink = flag.substr(first + 1, second - first - 1);
  const auto parsed = optics::parse_ink(ink);
  if (!parsed)
    return fail(ErrorKind::invalid_input, fmt::format("--layer \"{}\": unknown ink \"{}\" (known: cyan, magenta, yellow; mixed: blue, red, green)", flag, ink));
  layer.ink = *parsed;
  std::string_view files = flag.substr(second + 1);
  while (!files.empty()) {
    const auto comma = files.find(',');
    const std::string_view file = files.substr(0, comma);
    if (!file.empty()) layer.files.emplace_back(file);
    if (comma == std::string_view::npos) break;
    files.remove_prefix(comma + 1);
  }
  if (layer.name.empty()) return fail(ErrorKind::invalid_input, fmt::format("--layer \"{}\": the name is empty", flag));
  if (layer.files.empty()) return fail(ErrorKind::invalid_input, fmt::format("--layer \"{}\": layer \"{}\" is empty: no files", flag, layer.name));
  return layer;
}

optics::SeparationOptions separation_options(const SeparationRecipe& separation) {
  optics::SeparationOptions options;
  options.min_contrast.fill(separation.min_contrast);
  options.max_pedestal = separation.max_pedestal;
  return options;
}

}  // namespace ae::recipe

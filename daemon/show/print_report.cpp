// SPDX-License-Identifier: GPL-2.0-or-later
#include "daemon/show/print_report.h"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "common/files/read_file.h"

namespace ae::show {
namespace {

constexpr std::uintmax_t kMaxReportBytes = 16U << 20U;

/// The light under which an ink's layer appears dark (CMY absorb R, G, B).
const char* light_of_ink(std::string_view ink) {
  if (ink == "cyan") return "red";
  if (ink == "magenta") return "green";
  if (ink == "yellow") return "blue";
  return nullptr;
}

}  // namespace

Result<std::map<std::string, std::string>> parse_print_report(std::string_view json, const std::string& source) {
  const auto bad = [&](const std::string& what) {
    return fail(ErrorKind::invalid_input, fmt::format("{}: {}", source, what));
  };
  const nlohmann::json doc = nlohmann::json::parse(json, nullptr, false);
  if (doc.is_discarded()) return bad("not valid JSON");
  if (!doc.is_object() || !doc.contains("layers") || !doc["layers"].is_array())
    return bad("no \"layers\" array (is this a report.json of edutainer print2d?)");
  std::map<std::string, std::string> reveals;
  std::size_t index = 0;
  for (const auto& layer : doc["layers"]) {
    const std::string at = fmt::format("layers[{}]", index++);
    if (!layer.is_object() || !layer.contains("name") || !layer["name"].is_string() || !layer.contains("ink") ||
        !layer["ink"].is_string())
      return bad(at + ": a layer needs a string name and ink");
    const std::string ink = layer["ink"].get<std::string>();
    const char* light = light_of_ink(ink);
    if (light == nullptr) return bad(fmt::format("{}: unknown ink \"{}\" (cyan, magenta or yellow)", at, ink));
    const std::string name = layer["name"].get<std::string>();
    if (name.empty()) return bad(at + ": empty layer name");
    if (!reveals.emplace(light, name).second) return bad(fmt::format("{}: a second layer in {} ink", at, ink));
  }
  return reveals;
}

Result<std::map<std::string, std::string>> read_print_report(const std::filesystem::path& folder) {
  const std::filesystem::path file = folder / "report.json";
  auto text = files::read_file(file, kMaxReportBytes);
  if (!text) return text.error();
  return parse_print_report(*text, file.string());
}

}  // namespace ae::show

// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/volume/inv3.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <utility>

#include "common/files/read_file.h"
#include "pipeline/volume/gunzip.h"
#include "pipeline/volume/plist.h"
#include "pipeline/volume/ustar.h"

namespace ae::volume {

namespace {

std::string in_quotes(std::string_view s) { return "\"" + std::string(s) + "\""; }

// The archive's members, resolved relative to the folder holding main.plist.
class Archive {
 public:
  Archive(std::vector<TarEntry> entries, std::string folder)
      : entries_{std::move(entries)}, folder_{std::move(folder)} {}

  [[nodiscard]] std::string path_of(std::string_view member) const { return folder_ + std::string(member); }

  [[nodiscard]] Result<std::string_view> member(std::string_view name) const {
    const std::string full = path_of(name);
    const TarEntry* e = find_entry(entries_, full);
    if (e == nullptr) return fail("missing member " + in_quotes(full));
    return e->data;
  }

  [[nodiscard]] Result<PlistValue> plist(std::string_view name) const {
    auto bytes = member(name);
    if (!bytes.ok()) return bytes.error();
    auto value = parse_plist(*bytes);
    if (!value.ok()) return value.error().context("member " + in_quotes(path_of(name)));
    if (value->kind != PlistValue::Kind::dict) return fail("member " + in_quotes(path_of(name)) + ": expected a <dict>");
    return value;
  }

 private:
  std::vector<TarEntry> entries_;
  std::string folder_;
};

Result<Volume> read_matrix(const Archive& archive, const PlistValue& main) {
  const std::string where = "member " + in_quotes(archive.path_of("main.plist"));
  const PlistValue* matrix = main.find("matrix");
  if (matrix == nullptr || matrix->kind != PlistValue::Kind::dict) return fail(where + ": missing dict \"matrix\"");
  auto dtype = plist_string(*matrix, "dtype");
  if (!dtype.ok()) return dtype.error().context(where + ": matrix");
  if (*dtype != "int16") return fail(where + ": matrix: unsupported dtype " + in_quotes(*dtype) + " (expected int16)");
  auto filename = plist_string(*matrix, "filename");
  if (!filename.ok()) return filename.error().context(where + ": matrix");
  auto shape = plist_numbers(*matrix, "shape", 3);
  if (!shape.ok()) return shape.error().context(where + ": matrix");
  auto spacing = plist_numbers(main, "spacing", 3);
  if (!spacing.ok()) return spacing.error().context(where);

  Volume v;
  // shape is numpy (z, y, x); spacing is (x, y, z).
  for (int a = 0; a < 3; ++a) {
    const double n = (*shape)[static_cast<std::size_t>(2 - a)];
    if (n < 1 || n > 65536 || n != std::floor(n)) return fail(where + ": matrix: bad shape");
    v.dims[static_cast<std::size_t>(a)] = static_cast<int>(n);
    const double s = (*spacing)[static_cast<std::size_t>(a)];
    if (!(s > 0) || !std::isfinite(s)) return fail(where + ": bad spacing");
    v.spacing_mm[static_cast<std::size_t>(a)] = s;
  }

  auto data = archive.member(*filename);
  if (!data.ok()) return data.error();
  const std::size_t expected = v.count() * 2;
  if (data->size() != expected)
    return fail("member " + in_quotes(archive.path_of(*filename)) + ": expected " + std::to_string(expected) +
                " bytes for shape [" + std::to_string(v.dims[2]) + ", " + std::to_string(v.dims[1]) + ", " +
                std::to_string(v.dims[0]) + "] int16, found " + std::to_string(data->size()));
  v.voxels.resize(v.count());
  const std::string_view d = *data;
  for (std::size_t i = 0; i < v.voxels.size(); ++i) {
    const auto lo = static_cast<std::uint16_t>(static_cast<unsigned char>(d[2 * i]));
    const auto hi = static_cast<std::uint16_t>(static_cast<unsigned char>(d[2 * i + 1]));
    v.voxels[i] = static_cast<std::int16_t>(static_cast<std::uint16_t>(lo | (hi << 8)));
  }
  return v;
}

// Entries of an index dict {"0": "surface_0.plist", "1": ...} in numeric key order.
std::vector<std::pair<long, std::string>> indexed_files(const PlistValue& dict) {
  std::vector<std::pair<long, std::string>> out;
  for (const auto& [key, value] : dict.entries) {
    if (value.kind != PlistValue::Kind::string) continue;
    long n = 0;
    const auto [p, ec] = std::from_chars(key.data(), key.data() + key.size(), n);
    const bool numeric = !key.empty() && ec == std::errc{} && p == key.data() + key.size();
    out.emplace_back(numeric ? n : static_cast<long>(out.size()), value.text);
  }
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  return out;
}

Status read_surfaces(const Archive& archive, const PlistValue& main, Inv3Project& project) {
  const PlistValue* surfaces = main.find("surfaces");
  if (surfaces == nullptr) return ok();  // a project without surfaces is valid
  if (surfaces->kind != PlistValue::Kind::dict)
    return fail("member " + in_quotes(archive.path_of("main.plist")) + ": \"surfaces\" is not a dict");
  for (const auto& [index, plist_name] : indexed_files(*surfaces)) {
    auto plist = archive.plist(plist_name);
    if (!plist.ok()) return plist.error();
    const std::string where = "member " + in_quotes(archive.path_of(plist_name));
    auto name = plist_string(*plist, "name");
    if (!name.ok()) return name.error().context(where);
    auto polydata = plist_string(*plist, "polydata");
    if (!polydata.ok()) return polydata.error().context(where);
    std::array<double, 3> colour{1.0, 1.0, 1.0};
    if (auto c = plist_numbers(*plist, "colour", 3); c.ok()) std::copy(c->begin(), c->end(), colour.begin());
    auto vtp = archive.member(*polydata);
    if (!vtp.ok()) return vtp.error().context(where);
    project.surface_names.push_back(std::move(name).value());
    project.surface_colours.push_back(colour);
    project.surface_vtp.emplace_back(*vtp);
  }
  return ok();
}

}  // namespace

namespace {

Result<Inv3Project> parse_inv3(std::string_view gz, const std::string& label) {
  const std::string what = "failed to read " + label;
  auto tar = gunzip(gz);
  if (!tar.ok()) return tar.error().context(what);
  auto entries = read_tar(*tar);
  if (!entries.ok()) return entries.error().context(what);

  // main.plist sits in a temporary folder named by InVesalius ("tmpocjcea/main.plist").
  std::string folder;
  const TarEntry* main_entry = nullptr;
  for (const TarEntry& e : *entries) {
    const auto slash = e.name.rfind('/');
    const std::string base = slash == std::string::npos ? e.name : e.name.substr(slash + 1);
    if (base == "main.plist" && (main_entry == nullptr || e.name.size() < main_entry->name.size())) {
      main_entry = &e;
      folder = slash == std::string::npos ? "" : e.name.substr(0, slash + 1);
    }
  }
  if (main_entry == nullptr) return fail(what + ": missing member main.plist (not an InVesalius project)");

  Archive archive{std::move(entries).value(), folder};
  auto main = archive.plist("main.plist");
  if (!main.ok()) return main.error().context(what);

  Inv3Project project;
  if (auto n = plist_string(*main, "name"); n.ok()) project.name = std::move(n).value();
  if (auto m = plist_string(*main, "modality"); m.ok()) project.modality = std::move(m).value();
  auto ct = read_matrix(archive, *main);
  if (!ct.ok()) return ct.error().context(what);
  project.ct = std::move(ct).value();
  AE_TRY(read_surfaces(archive, *main, project), what);
  return project;
}

}  // namespace

Result<Inv3Project> read_inv3_buffer(std::string_view gz, const std::string& label) {
  auto project = parse_inv3(gz, label);
  if (!project) return files::content_error(project.error());
  return project;
}

Result<Inv3Project> read_inv3(const std::filesystem::path& file) {
  auto bytes = files::read_file(file);
  if (!bytes.ok()) return bytes.error();
  return read_inv3_buffer(*bytes, file.string());
}

}  // namespace ae::volume

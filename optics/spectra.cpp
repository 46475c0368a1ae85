// SPDX-License-Identifier: GPL-2.0-or-later
#include "optics/spectra.h"

#include <array>
#include <charconv>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "common/files/read_file.h"
#include "optics/cie_tables.h"

namespace ae::optics {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split_commas(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    out.push_back(trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

std::optional<double> parse_number(std::string_view s) {
  double v = 0.0;
  const auto* end = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(s.data(), end, v);
  if (ec != std::errc{} || ptr != end || s.empty() || !std::isfinite(v)) return std::nullopt;
  return v;
}

Result<SpectraTable> parse_lines(std::string_view text, const std::string& source) {
  SpectraTable table;
  table.source = source;
  int line_no = 0;
  bool have_header = false;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t nl = text.find('\n', pos);
    const std::string_view line = trim(text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos));
    pos = nl == std::string_view::npos ? text.size() + 1 : nl + 1;
    ++line_no;
    if (line.empty()) continue;
    const std::string where = fmt::format("line {}", line_no);
    if (line.front() == '#') {
      if (have_header) return fail(where + ": comment after the header");
      table.comment = std::string(trim(line.substr(1)));
      continue;
    }
    const auto fields = split_commas(line);
    if (!have_header) {
      if (fields.front() != "nm") return fail(where + ": header must start with \"nm\", got \"" + std::string(fields.front()) + "\"");
      if (fields.size() < 2) return fail(where + ": header has no data columns");
      for (std::size_t i = 1; i < fields.size(); ++i) {
        if (fields[i].empty()) return fail(fmt::format("{}: column {} has no name", where, i + 1));
        table.columns.emplace_back(fields[i]);
      }
      table.data.resize(table.columns.size());
      have_header = true;
      continue;
    }
    if (fields.size() != table.columns.size() + 1)
      return fail(fmt::format("{}: expected {} fields, got {}", where, table.columns.size() + 1, fields.size()));
    for (std::size_t i = 0; i < fields.size(); ++i) {
      const auto v = parse_number(fields[i]);
      if (!v) return fail(fmt::format("{}: field {} (\"{}\") is not a number", where, i + 1, fields[i]));
      if (i == 0) {
        if (!table.nm.empty() && *v <= table.nm.back())
          return fail(fmt::format("{}: wavelength {} nm does not increase", where, *v));
        table.nm.push_back(*v);
      } else {
        if (*v < 0.0) return fail(fmt::format("{}: negative value {} in column \"{}\"", where, *v, table.columns[i - 1]));
        table.data[i - 1].push_back(*v);
      }
    }
  }
  if (!have_header) return fail("no header line");
  if (table.nm.empty()) return fail("no data rows");
  return table;
}

}  // namespace

Result<Spectrum> SpectraTable::column(std::string_view name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return Spectrum{nm, data[i]};
  std::string known;
  for (const auto& c : columns) known += (known.empty() ? "" : ", ") + c;
  return fail(fmt::format("failed to find column \"{}\" in {} (columns: {})", name, source, known));
}

Result<SpectraTable> parse_spectra_csv(std::string_view text, const std::string& source) {
  return parse_lines(text, source).context("failed to parse " + source);
}

Result<SpectraTable> load_spectra_csv(const std::filesystem::path& path) {
  constexpr std::uintmax_t kMaxSpectraBytes = 16U << 20U;  // a measured table is a few kB
  auto text = files::read_file(path, kMaxSpectraBytes);
  if (!text) return text.error();
  return parse_spectra_csv(*text, path.string());
}

Result<InkSpectra> ink_spectra_from(const SpectraTable& table) {
  InkSpectra inks;
  inks.source = table.source;
  for (std::size_t i = 0; i < kPrimaryCount; ++i) {
    auto column = table.column(primary_name(static_cast<Primary>(i)));
    if (!column) return column.error().context("failed to read ink reflectances");
    inks.reflectance[i] = std::move(column).value();
  }
  return inks;
}

Result<SpectralData> load_spectral_data(const std::filesystem::path& folder) {
  auto inks_table = load_spectra_csv(folder / "synthetic_process_inks.csv");
  if (!inks_table) return inks_table.error().context("failed to load spectral data");
  auto inks = ink_spectra_from(*inks_table);
  if (!inks) return inks.error().context("failed to load spectral data");
  auto lee = load_spectra_csv(folder / "lee_filters_selected.csv");
  if (!lee) return lee.error().context("failed to load spectral data");
  auto wratten = load_spectra_csv(folder / "wratten_tricolor.csv");
  if (!wratten) return wratten.error().context("failed to load spectral data");
  return SpectralData{std::move(inks).value(), std::move(lee).value(), std::move(wratten).value()};
}

Result<Primaries> spectral_primaries(const InkSpectra& inks, const Spectrum& light) {
  if (auto s = validate(light); !s.ok()) return s.error().context("failed to integrate light");
  const Spectrum& paper = inks.reflectance[0];
  if (paper.nm.empty()) return fail("failed to integrate light: no paper reflectance");
  const auto grid = wavelength_grid(paper.nm.front(), paper.nm.back(), 5.0);
  const Spectrum& ybar = cie1931_y();
  std::vector<double> weight;  // S(λ)·ȳ(λ)
  weight.reserve(grid.size());
  for (double l : grid) weight.push_back(light.at(l) * ybar.at(l));
  const auto integrate = [&](const Spectrum& r) {
    double sum = 0.0;
    for (std::size_t k = 0; k < grid.size(); ++k) sum += r.at(grid[k]) * weight[k];
    return sum;
  };
  const double paper_y = integrate(paper);
  if (!(paper_y > 1e-12))
    return fail(fmt::format("failed to integrate light: no luminous power between {} and {} nm", grid.front(), grid.back()));
  Primaries out{};
  for (std::size_t i = 0; i < kPrimaryCount; ++i) out[i] = integrate(inks.reflectance[i]) / paper_y;
  return out;
}

}  // namespace ae::optics

// SPDX-License-Identifier: GPL-2.0-or-later
// Just enough PDF reading for the print tests: libharu writes plain-text object dictionaries
// (PDF 1.3, no object streams), so boxes and image dictionaries can be found by text search and
// stream bodies inflated with zlib. Written independently of the writer under test.
#pragma once

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <zlib.h>

#include "tests/support/process.h"

namespace ae::print::test {

inline std::string read_bytes(const std::filesystem::path& file) {
  std::string out;
  if (FILE* f = std::fopen(file.c_str(), "rb")) {
    std::array<char, 1 << 16> buf{};
    std::size_t n = 0;
    while ((n = std::fread(buf.data(), 1, buf.size(), f)) > 0) out.append(buf.data(), n);
    std::fclose(f);
  }
  return out;
}

/// The strings shown with "(...) Tj" in a content stream, unescaped (\ddd octal, \( \) \\), one
/// per line.
inline std::string shown_text(const std::string& content) {
  std::string out;
  for (auto at = content.find(") Tj"); at != std::string::npos; at = content.find(") Tj", at + 4)) {
    const auto open = content.rfind("\n(", at);
    if (open == std::string::npos) continue;
    std::string text;
    for (std::size_t i = open + 2; i < at; ++i) {
      if (content[i] != '\\') {
        text.push_back(content[i]);
        continue;
      }
      ++i;
      if (i + 2 < at + 1 && content[i] >= '0' && content[i] <= '7') {
        text.push_back(static_cast<char>(std::stoi(content.substr(i, 3), nullptr, 8)));
        i += 2;
      } else {
        text.push_back(content[i]);
      }
    }
    out += text + "\n";
  }
  return out;
}

/// The six numbers before the first " cm" whose matrix has no rotation: a b c d e f.
inline std::optional<std::array<double, 6>> first_cm(const std::string& content) {
  const auto at = content.find(" cm");
  if (at == std::string::npos) return std::nullopt;
  const auto line = content.rfind('\n', at);
  std::istringstream in(content.substr(line == std::string::npos ? 0 : line + 1, at));
  std::array<double, 6> m{};
  for (double& v : m) {
    if (!(in >> v)) return std::nullopt;
  }
  return m;
}

/// The four numbers after `key` ("/MediaBox", "/TrimBox"), e.g. [ 0 0 595.2756 841.8898 ].
inline std::optional<std::array<double, 4>> find_box(const std::string& pdf, const std::string& key) {
  const auto at = pdf.find(key + " [");
  if (at == std::string::npos) return std::nullopt;
  std::istringstream in(pdf.substr(at + key.size() + 2, 80));
  std::array<double, 4> box{};
  for (double& v : box) {
    if (!(in >> v)) return std::nullopt;
  }
  return box;
}

inline std::size_t count(const std::string& haystack, const std::string& needle) {
  std::size_t n = 0;
  for (auto at = haystack.find(needle); at != std::string::npos; at = haystack.find(needle, at + needle.size())) ++n;
  return n;
}

/// Inflate a zlib stream starting at `data`; stops at the end of the zlib stream.
inline std::optional<std::string> inflate_at(const char* data, std::size_t available) {
  z_stream z{};
  if (inflateInit(&z) != Z_OK) return std::nullopt;
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data));
  z.avail_in = static_cast<uInt>(available);
  std::string out;
  std::array<char, 1 << 16> chunk{};
  int rc = Z_OK;
  while (rc == Z_OK) {
    z.next_out = reinterpret_cast<Bytef*>(chunk.data());
    z.avail_out = static_cast<uInt>(chunk.size());
    rc = inflate(&z, Z_NO_FLUSH);
    out.append(chunk.data(), chunk.size() - z.avail_out);
  }
  inflateEnd(&z);
  if (rc != Z_STREAM_END) return std::nullopt;
  return out;
}

struct PdfStream {
  std::string dict;  // the dictionary text before "stream"
  std::string data;  // inflated body (or raw if not Flate)
};

/// Every stream object of the file, in file order.
inline std::vector<PdfStream> streams(const std::string& pdf) {
  std::vector<PdfStream> out;
  std::size_t from = 0;
  while (true) {
    const auto kw = pdf.find(">>\nstream", from);
    if (kw == std::string::npos) break;
    const auto obj = pdf.rfind(" obj", kw);
    std::size_t body = kw + 9;
    if (pdf.compare(body, 2, "\r\n") == 0) {
      body += 2;
    } else if (pdf[body] == '\n') {
      body += 1;
    }
    const auto end = pdf.find("endstream", body);
    PdfStream s;
    s.dict = pdf.substr(obj == std::string::npos ? 0 : obj, kw + 2 - (obj == std::string::npos ? 0 : obj));
    if (s.dict.find("/FlateDecode") != std::string::npos) {
      s.data = inflate_at(pdf.data() + body, pdf.size() - body).value_or("");
    } else {
      s.data = pdf.substr(body, end - body);
    }
    out.push_back(std::move(s));
    from = end == std::string::npos ? pdf.size() : end;
  }
  return out;
}

/// The path of a command-line tool, if installed.
inline std::optional<std::filesystem::path> find_tool(const std::string& name) { return ae::test::find_program(name); }

/// Run a shell command and return its standard output.
inline std::string run(const std::string& command) {
  return ae::test::run_command(command, ae::test::Stderr::discard).output;
}

}  // namespace ae::print::test

// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/papercraft/read_net_obj.h"

#include <fmt/format.h>
#include <pugixml.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <optional>

#include "common/files/read_file.h"

namespace ae::papercraft {
namespace {

constexpr std::uint32_t kNone = 0xFFFFFFFFU;
constexpr std::uintmax_t kMaxObjBytes = std::uintmax_t{1} << 30;
constexpr std::uintmax_t kMaxSvgBytes = std::uintmax_t{1} << 30;

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

std::optional<double> number(std::string_view w) {
  double v = 0;
  const char* end = w.data() + w.size();
  auto [p, ec] = std::from_chars(w.data(), end, v);
  if (ec != std::errc() || p != end) return std::nullopt;
  return v;
}

// Both OBJ files: vertices (x, y, z) and triangles with their `g` group and the line they were on.
struct Obj {
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::array<std::uint32_t, 3>> faces;
  std::vector<std::string> face_group;
  std::vector<int> face_line;
};

Result<Obj> parse_obj(std::string_view text, const std::string& file) {
  Obj obj;
  std::string group;
  int line_no = 0;
  const auto bad = [&](const std::string& why) {
    return fail(ErrorKind::invalid_input, fmt::format("{}:{}: {}", file, line_no, why));
  };
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    const std::string_view line = trim(text.substr(pos, nl == std::string_view::npos ? text.npos : nl - pos));
    pos = nl == std::string_view::npos ? text.size() : nl + 1;
    ++line_no;
    if (line.empty() || line.front() == '#') continue;
    if (line.find('\0') != std::string_view::npos) return bad("a NUL byte (not a text OBJ file)");
    const auto w = words(line);
    const std::string_view key = w[0];
    if (key == "v") {
      if (w.size() < 4 || w.size() > 5)
        return bad(fmt::format("a vertex needs 3 coordinates, this one has {}", w.size() - 1));
      std::array<double, 3> v{};
      for (int i = 0; i < 3; ++i) {
        const auto x = number(w[i + 1]);
        if (!x) return bad(fmt::format("\"{}\" is not a number", w[i + 1]));
        if (!std::isfinite(*x)) return bad(fmt::format("vertex coordinate \"{}\" is not a finite number", w[i + 1]));
        v[i] = *x;
      }
      obj.vertices.push_back(v);
    } else if (key == "f") {
      if (w.size() != 4)
        return bad(fmt::format("a face needs 3 vertices (triangles only), this one has {}", w.size() - 1));
      std::array<std::uint32_t, 3> f{};
      for (int i = 0; i < 3; ++i) {
        const std::string_view ref = w[i + 1].substr(0, w[i + 1].find('/'));
        long long idx = 0;
        auto [p, ec] = std::from_chars(ref.data(), ref.data() + ref.size(), idx);
        if (ec != std::errc() || p != ref.data() + ref.size() || idx == 0)
          return bad(fmt::format("\"{}\" is not a vertex reference", w[i + 1]));
        const long long n = static_cast<long long>(obj.vertices.size());
        const long long zero_based = idx > 0 ? idx - 1 : n + idx;
        if (zero_based < 0 || zero_based >= n)
          return bad(fmt::format("face refers to vertex {}, but only {} vertices come before it", idx, n));
        f[i] = static_cast<std::uint32_t>(zero_based);
      }
      if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) return bad("a face uses one vertex twice");
      obj.faces.push_back(f);
      obj.face_group.push_back(group);
      obj.face_line.push_back(line_no);
    } else if (key == "g") {
      group = w.size() > 1 ? std::string(w[1]) : std::string();
    } else if (key == "o" || key == "s" || key == "vn" || key == "vt" || key == "usemtl" || key == "mtllib") {
      continue;
    } else {
      return bad(fmt::format("unknown OBJ statement \"{}\"", key));
    }
  }
  if (obj.faces.empty()) return fail(ErrorKind::invalid_input, fmt::format("{}: no faces", file));
  return obj;
}

// ---- SVG: a 2x3 affine transform, parsed from `transform` attributes.
using Affine = std::array<double, 6>;  // x' = a x + c y + e, y' = b x + d y + f
constexpr Affine kIdentity{1, 0, 0, 1, 0, 0};

Affine compose(const Affine& m, const Affine& n) {  // m after n
  return {m[0] * n[0] + m[2] * n[1], m[1] * n[0] + m[3] * n[1],        m[0] * n[2] + m[2] * n[3],
          m[1] * n[2] + m[3] * n[3], m[0] * n[4] + m[2] * n[5] + m[4], m[1] * n[4] + m[3] * n[5] + m[5]};
}

Vec2d transform_point(const Affine& m, const Vec2d& p) {
  return {m[0] * p[0] + m[2] * p[1] + m[4], m[1] * p[0] + m[3] * p[1] + m[5]};
}

std::vector<double> numbers_in(std::string_view s) {
  std::vector<double> out;
  std::string token;
  const auto flush = [&] {
    if (token.empty()) return;
    if (auto v = number(token))
      out.push_back(*v);
    else
      out.push_back(std::nan(""));
    token.clear();
  };
  for (char ch : s) {
    if (ch == ',' || ch == ' ' || ch == '\t' || ch == '\n' || ch == '\r')
      flush();
    else if (ch == '-' && !token.empty() && token.back() != 'e' && token.back() != 'E') {
      flush();
      token += ch;
    } else
      token += ch;
  }
  flush();
  return out;
}

std::optional<Affine> parse_transform(std::string_view s) {
  Affine m = kIdentity;
  constexpr double kPi = 3.14159265358979323846;
  while (!trim(s).empty()) {
    s = trim(s);
    const std::size_t open = s.find('('), close = s.find(')');
    if (open == s.npos || close == s.npos || close < open) return std::nullopt;
    const std::string_view name = trim(s.substr(0, open));
    const auto a = numbers_in(s.substr(open + 1, close - open - 1));
    s.remove_prefix(close + 1);
    if (std::any_of(a.begin(), a.end(), [](double v) { return !std::isfinite(v); })) return std::nullopt;
    Affine t = kIdentity;
    if (name == "matrix" && a.size() == 6)
      t = {a[0], a[1], a[2], a[3], a[4], a[5]};
    else if (name == "translate" && (a.size() == 1 || a.size() == 2))
      t = {1, 0, 0, 1, a[0], a.size() == 2 ? a[1] : 0};
    else if (name == "scale" && (a.size() == 1 || a.size() == 2))
      t = {a[0], 0, 0, a.size() == 2 ? a[1] : a[0], 0, 0};
    else if (name == "rotate" && (a.size() == 1 || a.size() == 3)) {
      const double r = a[0] * kPi / 180, c = std::cos(r), sn = std::sin(r);
      t = {c, sn, -sn, c, 0, 0};
      if (a.size() == 3) t = compose(compose({1, 0, 0, 1, a[1], a[2]}, t), {1, 0, 0, 1, -a[1], -a[2]});
    } else
      return std::nullopt;
    m = compose(m, t);
  }
  return m;
}

std::optional<double> mm_length(std::string_view s) {
  s = trim(s);
  if (s.size() < 3 || s.substr(s.size() - 2) != "mm") return std::nullopt;
  auto v = number(s.substr(0, s.size() - 2));
  if (!v || !std::isfinite(*v) || *v <= 0) return std::nullopt;
  return v;
}

int line_of(std::string_view text, std::ptrdiff_t offset) {
  if (offset < 0) return 0;
  const auto end = text.begin() + std::min<std::ptrdiff_t>(offset, static_cast<std::ptrdiff_t>(text.size()));
  return 1 + static_cast<int>(std::count(text.begin(), end, '\n'));
}

pugi::xml_node layer(const pugi::xml_node& root, const char* name) {
  return root.find_node([&](const pugi::xml_node& n) {
    return std::string_view(n.name()) == "g" && (std::string_view(n.attribute("id").value()) == name ||
                                                 std::string_view(n.attribute("inkscape:label").value()) == name);
  });
}

std::string all_text(const pugi::xml_node& node) {
  std::string out;
  for (pugi::xml_node n = node.first_child(); n; n = n.next_sibling()) {
    if (n.type() == pugi::node_pcdata || n.type() == pugi::node_cdata)
      out += n.value();
    else if (n.type() == pugi::node_element)
      out += all_text(n);
  }
  return out;
}

// Edge between two face sides: which sides (face, k) a paper edge has.
std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t{a} << 32) | b;
}

double dist(const Vec2d& a, const Vec2d& b) { return std::hypot(a[0] - b[0], a[1] - b[1]); }

double segment_distance(const Vec2d& p, const Vec2d& a, const Vec2d& b) {
  const double vx = b[0] - a[0], vy = b[1] - a[1];
  const double len2 = vx * vx + vy * vy;
  const double t = len2 > 0 ? std::clamp(((p[0] - a[0]) * vx + (p[1] - a[1]) * vy) / len2, 0.0, 1.0) : 0.0;
  return dist(p, {a[0] + t * vx, a[1] + t * vy});
}

std::string sheet_name(double w, double h) {
  struct Named {
    const char* name;
    double w, h;
  };
  for (const Named& n : {Named{"A4", 210, 297}, Named{"A3", 297, 420}, Named{"Letter", 215.9, 279.4}})
    if ((std::abs(w - n.w) < 1 && std::abs(h - n.h) < 1) || (std::abs(w - n.h) < 1 && std::abs(h - n.w) < 1))
      return n.name;
  return fmt::format("{:.1f} x {:.1f} mm", w, h);
}

}  // namespace

Result<mesh::TriMesh> parse_paper_obj(std::string_view text, const std::string& file) {
  auto obj = parse_obj(text, file);
  if (!obj) return obj.error();
  mesh::TriMesh m;
  m.source = file;
  for (const auto& v : obj->vertices)
    m.positions.push_back({static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])});
  for (const auto& f : obj->faces) m.triangles.push_back({f[0], f[1], f[2]});
  return m;
}

Result<NetObj> parse_net_obj(std::string_view text, const std::string& file) {
  auto obj = parse_obj(text, file);
  if (!obj) return obj.error();
  // z = 0 on every vertex: net.obj is flat; the line of a bad vertex is not kept, so say which.
  for (std::size_t i = 0; i < obj->vertices.size(); ++i)
    if (obj->vertices[i][2] != 0)
      return fail(ErrorKind::invalid_input, fmt::format("{}: vertex {} has z = {} (a net vertex is `v x y 0`)", file,
                                                        i + 1, obj->vertices[i][2]));
  NetObj net;
  for (std::size_t f = 0; f < obj->faces.size(); ++f) {
    const std::string& g = obj->face_group[f];
    int page = 0;
    if (g.rfind("page-", 0) == 0) {
      const std::string_view n = std::string_view(g).substr(5);
      auto [p, ec] = std::from_chars(n.data(), n.data() + n.size(), page);
      if (ec != std::errc() || p != n.data() + n.size()) page = 0;
    }
    if (page < 1)
      return fail(ErrorKind::invalid_input,
                  fmt::format("{}:{}: face {} is in group \"{}\", not in a `g page-N` (N >= 1)", file,
                              obj->face_line[f], f, g));
    std::array<Vec2d, 3> c{};
    for (int k = 0; k < 3; ++k) c[k] = {obj->vertices[obj->faces[f][k]][0], obj->vertices[obj->faces[f][k]][1]};
    net.corners.push_back(c);
    net.face_page.push_back(page);
    net.pages = std::max(net.pages, page);
  }
  return net;
}

Result<SvgPage> parse_net_svg(std::string_view text, const std::string& file) {
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_buffer(text.data(), text.size());
  if (!parsed)
    return fail(ErrorKind::invalid_input,
                fmt::format("{}:{}: not valid XML ({})", file, line_of(text, parsed.offset), parsed.description()));
  const pugi::xml_node svg = doc.child("svg");
  if (!svg) return fail(ErrorKind::invalid_input, fmt::format("{}: no <svg> root element", file));
  const int svg_line = line_of(text, svg.offset_debug());
  SvgPage page;
  const auto w = mm_length(svg.attribute("width").value()), h = mm_length(svg.attribute("height").value());
  if (!w || !h)
    return fail(ErrorKind::invalid_input,
                fmt::format("{}:{}: width and height must be positive lengths in mm (\"{}\", \"{}\")", file, svg_line,
                            svg.attribute("width").value(), svg.attribute("height").value()));
  page.width_mm = *w;
  page.height_mm = *h;
  if (const auto vb = numbers_in(svg.attribute("viewBox").value()); !vb.empty()) {
    if (vb.size() != 4 || vb[0] != 0 || vb[1] != 0 || std::abs(vb[2] - *w) > 1e-6 || std::abs(vb[3] - *h) > 1e-6)
      return fail(ErrorKind::invalid_input,
                  fmt::format("{}:{}: viewBox \"{}\" is not \"0 0 {} {}\" (user units must be mm)", file, svg_line,
                              svg.attribute("viewBox").value(), *w, *h));
  }
  const pugi::xml_node tabs = layer(svg, "tabs"), labels = layer(svg, "labels");
  if (!tabs) return fail(ErrorKind::invalid_input, fmt::format("{}: no `tabs` layer", file));
  if (!labels) return fail(ErrorKind::invalid_input, fmt::format("{}: no `labels` layer", file));
  for (const pugi::xpath_node& x : tabs.select_nodes(".//polygon")) {
    const pugi::xml_node poly = x.node();
    const int line = line_of(text, poly.offset_debug());
    for (pugi::xml_node n = poly; n && n != tabs.parent(); n = n.parent())
      if (n.attribute("transform"))
        return fail(
            ErrorKind::invalid_input,
            fmt::format("{}:{}: a tab polygon under a transform (tabs are in page mm without transforms)", file, line));
    const auto v = numbers_in(poly.attribute("points").value());
    if (v.size() < 6 || v.size() % 2 != 0 ||
        std::any_of(v.begin(), v.end(), [](double d) { return !std::isfinite(d); }))
      return fail(ErrorKind::invalid_input,
                  fmt::format("{}:{}: a tab polygon needs at least 3 finite x,y points (points=\"{}\")", file, line,
                              poly.attribute("points").value()));
    std::vector<Vec2d> pts;
    for (std::size_t i = 0; i + 1 < v.size(); i += 2) pts.push_back({v[i], v[i + 1]});
    page.tabs.push_back(std::move(pts));
    page.tab_lines.push_back(line);
  }
  for (const pugi::xpath_node& x : labels.select_nodes(".//text")) {
    const pugi::xml_node t = x.node();
    const int line = line_of(text, t.offset_debug());
    const std::string value(trim(all_text(t)));
    int n = 0;
    auto [p, ec] = std::from_chars(value.data(), value.data() + value.size(), n);
    if (value.empty() || ec != std::errc() || p != value.data() + value.size() || n <= 0)
      continue;  // not an edge label
    pugi::xml_node anchor = t;
    if (!t.attribute("x") && t.child("tspan").attribute("x")) anchor = t.child("tspan");
    const auto xs = numbers_in(anchor.attribute("x").value()), ys = numbers_in(anchor.attribute("y").value());
    Vec2d at{xs.empty() ? 0.0 : xs[0], ys.empty() ? 0.0 : ys[0]};
    for (pugi::xml_node node = anchor; node && node != labels.parent(); node = node.parent()) {
      if (!node.attribute("transform")) continue;
      const auto m = parse_transform(node.attribute("transform").value());
      if (!m)
        return fail(ErrorKind::invalid_input,
                    fmt::format("{}:{}: unreadable transform \"{}\"", file, line_of(text, node.offset_debug()),
                                node.attribute("transform").value()));
      at = transform_point(*m, at);
    }
    if (!std::isfinite(at[0]) || !std::isfinite(at[1]))
      return fail(ErrorKind::invalid_input, fmt::format("{}:{}: label {} has no finite position", file, line, n));
    page.labels.push_back({at, n, line});
  }
  return page;
}

Result<ReadNet> assemble_net(mesh::TriMesh paper, const NetObj& obj, const std::vector<SvgPage>& pages,
                             double margin_mm) {
  const std::size_t faces = paper.triangles.size();
  if (obj.corners.size() != faces)
    return fail(ErrorKind::invalid_input,
                fmt::format("net.obj has {} faces but paper.obj has {}", obj.corners.size(), faces));
  if (pages.empty()) return fail(ErrorKind::invalid_input, "no net-N.svg pages");
  ReadNet out;
  Net& net = out.net;
  net.sheet = {pages[0].width_mm, pages[0].height_mm, margin_mm, sheet_name(pages[0].width_mm, pages[0].height_mm)};
  for (std::size_t i = 1; i < pages.size(); ++i)
    if (std::abs(pages[i].width_mm - pages[0].width_mm) > 1e-6 ||
        std::abs(pages[i].height_mm - pages[0].height_mm) > 1e-6)
      out.problems.push_back(fmt::format("net-{}.svg is {} x {} mm but net-1.svg is {} x {} mm", i + 1,
                                         pages[i].width_mm, pages[i].height_mm, pages[0].width_mm, pages[0].height_mm));
  if (static_cast<std::size_t>(obj.pages) != pages.size())
    out.problems.push_back(
        fmt::format("net.obj has faces on {} pages but there are {} net-N.svg files", obj.pages, pages.size()));
  net.pages = obj.pages;
  net.corners = obj.corners;

  // Joins: a paper edge whose two faces lie on one page with the edge's two points in common.
  std::map<std::uint64_t, std::vector<std::pair<std::uint32_t, int>>> sides;
  for (std::uint32_t f = 0; f < faces; ++f)
    for (int k = 0; k < 3; ++k)
      sides[edge_key(paper.triangles[f][k], paper.triangles[f][(k + 1) % 3])].push_back({f, k});
  std::vector<std::uint32_t> piece_root(faces);
  std::iota(piece_root.begin(), piece_root.end(), 0U);
  const auto find = [&](std::uint32_t x) {
    while (piece_root[x] != x) x = piece_root[x] = piece_root[piece_root[x]];
    return x;
  };
  std::vector<std::array<bool, 3>> cut(faces, {true, true, true});
  for (const auto& [key, list] : sides) {
    NetEdge e;
    e.vertices = {static_cast<std::uint32_t>(key >> 32), static_cast<std::uint32_t>(key & 0xFFFFFFFFU)};
    e.faces = {list[0].first, list.size() > 1 ? list[1].first : list[0].first};
    if (list.size() == 2) {
      const auto [f, k] = list[0];
      const auto [g, j] = list[1];
      const bool joined = obj.face_page[f] == obj.face_page[g] &&
                          dist(obj.corners[f][k], obj.corners[g][(j + 1) % 3]) <= kSamePointMm &&
                          dist(obj.corners[f][(k + 1) % 3], obj.corners[g][j]) <= kSamePointMm;
      if (joined) {
        e.kind = EdgeKind::flat;  // a fold; which way it folds the checker does not judge
        cut[f][k] = cut[g][j] = false;
        piece_root[find(f)] = find(g);
      }
    }
    net.edges.push_back(e);
  }
  std::map<std::uint32_t, int> piece_of_root;
  net.face_piece.assign(faces, 0);
  for (std::uint32_t f = 0; f < faces; ++f) {
    auto [it, fresh] = piece_of_root.emplace(find(f), static_cast<int>(net.pieces.size()));
    if (fresh) net.pieces.push_back({static_cast<int>(net.pieces.size()) + 1, {}, obj.face_page[f]});
    net.face_piece[f] = it->second;
    net.pieces[it->second].faces.push_back(f);
  }
  std::map<std::uint64_t, std::uint32_t> edge_index;
  for (std::uint32_t i = 0; i < net.edges.size(); ++i)
    edge_index[edge_key(net.edges[i].vertices[0], net.edges[i].vertices[1])] = i;

  // Per page, the face sides that are cuts (labels go to these) and all sides (tabs stand on one).
  std::map<int, std::vector<std::pair<std::uint32_t, int>>> page_sides;
  for (std::uint32_t f = 0; f < faces; ++f)
    for (int k = 0; k < 3; ++k) page_sides[obj.face_page[f]].push_back({f, k});
  const auto side_points = [&](std::uint32_t f, int k) {
    return std::pair{obj.corners[f][k], obj.corners[f][(k + 1) % 3]};
  };

  out.marks.side_labels.assign(faces, {0, 0, 0});
  std::vector<std::array<double, 3>> label_distance(faces, {1e300, 1e300, 1e300});
  for (std::size_t p = 0; p < pages.size(); ++p) {
    const int page = static_cast<int>(p) + 1;
    const auto& list = page_sides[page];
    for (std::size_t t = 0; t < pages[p].tabs.size(); ++t) {
      const auto& poly = pages[p].tabs[t];
      Tab tab{kNone, kNone, poly};
      // The side both ends of one of the tab's outline edges lie on; a cut side first.
      for (bool want_cut : {true, false}) {
        for (const auto& [f, k] : list) {
          if (tab.face != kNone || cut[f][k] != want_cut) continue;
          const auto [a, b] = side_points(f, k);
          for (std::size_t i = 0; i < poly.size() && tab.face == kNone; ++i) {
            const Vec2d& u = poly[i];
            const Vec2d& v = poly[(i + 1) % poly.size()];
            if (dist(u, v) > kSamePointMm && segment_distance(u, a, b) <= kSamePointMm &&
                segment_distance(v, a, b) <= kSamePointMm) {
              tab.face = f;
              tab.edge = edge_index[edge_key(paper.triangles[f][k], paper.triangles[f][(k + 1) % 3])];
            }
          }
        }
      }
      net.tabs.push_back(std::move(tab));
      out.marks.tab_pages.push_back(page);
    }
    for (const SvgLabel& label : pages[p].labels) {
      double best = kLabelReachMm;
      std::pair<std::uint32_t, int> at{kNone, 0};
      for (const auto& [f, k] : list) {
        if (!cut[f][k]) continue;
        const auto [a, b] = side_points(f, k);
        const double d = segment_distance(label.at, a, b);
        if (d < best) best = d, at = {f, k};
      }
      if (at.first == kNone) continue;  // far from every cut: a piece number or a hint
      auto& slot = out.marks.side_labels[at.first][at.second];
      auto& slot_distance = label_distance[at.first][at.second];
      if (best < slot_distance) slot = label.value, slot_distance = best;
    }
  }
  // The edge's label: the one both of its sides show (the checker counts those that differ).
  for (NetEdge& e : net.edges) {
    if (e.kind != EdgeKind::cut) continue;
    const auto& list = sides[edge_key(e.vertices[0], e.vertices[1])];
    const int a = out.marks.side_labels[list[0].first][list[0].second];
    const int b = list.size() > 1 ? out.marks.side_labels[list[1].first][list[1].second] : 0;
    e.label = a == b ? a : 0;
  }
  out.paper = std::move(paper);
  return out;
}

Result<ReadNet> read_net_files(const std::filesystem::path& dir, double margin_mm) {
  auto paper_text = files::read_file(dir / "paper.obj", kMaxObjBytes);
  if (!paper_text) return paper_text.error();
  auto paper = parse_paper_obj(*paper_text, (dir / "paper.obj").string());
  if (!paper) return paper.error();
  auto net_text = files::read_file(dir / "net.obj", kMaxObjBytes);
  if (!net_text) return net_text.error();
  auto obj = parse_net_obj(*net_text, (dir / "net.obj").string());
  if (!obj) return obj.error();
  std::vector<SvgPage> pages;
  for (int p = 1; p <= obj->pages; ++p) {
    const auto file = dir / fmt::format("net-{}.svg", p);
    auto text = files::read_file(file, kMaxSvgBytes);
    if (!text) return text.error();
    auto page = parse_net_svg(*text, file.string());
    if (!page) return page.error();
    pages.push_back(std::move(page).value());
  }
  auto net = assemble_net(std::move(paper).value(), *obj, pages, margin_mm);
  if (!net) return net.error();
  std::error_code ec;
  if (const auto extra = dir / fmt::format("net-{}.svg", obj->pages + 1); std::filesystem::exists(extra, ec))
    net->problems.push_back(
        fmt::format("{} exists but net.obj has faces on {} pages only", extra.string(), obj->pages));
  return net;
}

}  // namespace ae::papercraft

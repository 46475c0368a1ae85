// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/papercraft/net_svg.h"

#include <cmath>

#include <fmt/format.h>
#include <opencv2/core.hpp>

#include "pipeline/papercraft/net_drawing.h"
#include "pipeline/print/page.h"
#include "pipeline/print/write_png.h"

namespace ae::papercraft {
namespace {

// Line styles (mm): cut solid and widest; mountain dashed, valley dash-dot (rendering-and-papercraft.md §9).
constexpr const char* kCutStyle = "fill:none;stroke:#000000;stroke-width:0.3;stroke-linecap:round";
constexpr const char* kMountainStyle = "fill:none;stroke:#000000;stroke-width:0.2;stroke-dasharray:2,1";
constexpr const char* kValleyStyle = "fill:none;stroke:#000000;stroke-width:0.2;stroke-dasharray:2,0.6,0.3,0.6";
constexpr const char* kTabStyle = "fill:#000000;fill-opacity:0.08;stroke:none";

std::string base64(const std::string& bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += {kAlphabet[v >> 18], kAlphabet[(v >> 12) & 63], kAlphabet[(v >> 6) & 63], kAlphabet[v & 63]};
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    out += {kAlphabet[v >> 18], kAlphabet[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == bytes.size()) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8);
    out += {kAlphabet[v >> 18], kAlphabet[(v >> 12) & 63], kAlphabet[(v >> 6) & 63], '='};
  }
  return out;
}

std::string layer(const char* id, const std::string& body, const char* style = nullptr) {
  return fmt::format("<g id=\"{0}\" inkscape:groupmode=\"layer\" inkscape:label=\"{0}\"{1}>\n{2}</g>\n", id,
                     style ? fmt::format(" style=\"{}\"", style) : std::string(), body);
}

std::string lines(const std::vector<Segment>& segments) {
  std::string out;
  for (const Segment& s : segments)
    fmt::format_to(std::back_inserter(out), "<line x1=\"{:.6f}\" y1=\"{:.6f}\" x2=\"{:.6f}\" y2=\"{:.6f}\"/>\n", s.a[0],
                   s.a[1], s.b[0], s.b[1]);
  return out;
}

}  // namespace

Result<cv::Mat> page_texture(const Net& net, int page, const NetTextures* textures) {
  if (textures == nullptr || page < 1 || static_cast<std::size_t>(page) > textures->pages.size()) return cv::Mat();
  const cv::Mat& t = textures->pages[static_cast<std::size_t>(page - 1)];
  if (t.empty()) return cv::Mat();
  if (textures->dpi < 1 || textures->dpi > 2400)
    return fail(fmt::format("the texture resolution {} dpi is out of range (1-2400)", textures->dpi));
  if (t.type() != CV_32FC3)
    return fail(fmt::format("the texture of page {} must be CV_32FC3 (C, M, Y), got type {}", page, t.type()));
  const int w = print::mm_to_px(net.sheet.width_mm, textures->dpi),
            h = print::mm_to_px(net.sheet.height_mm, textures->dpi);
  if (t.cols != w || t.rows != h)
    return fail(fmt::format("the texture of page {} is {} x {} px, the page at {} dpi is {} x {} px", page, t.cols,
                            t.rows, textures->dpi, w, h));
  return t;
}

Result<std::string> net_svg_text(const Net& net, int page, const NetTextures* textures) {
  auto drawing = draw_page(net, page);
  if (!drawing) return drawing.error().context(fmt::format("failed to draw page {}", page));
  auto texture = page_texture(net, page, textures);
  if (!texture) return texture.error();
  const double w = net.sheet.width_mm, h = net.sheet.height_mm;
  std::string out = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" "
      "xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" version=\"1.1\" "
      "width=\"{0:g}mm\" height=\"{1:g}mm\" viewBox=\"0 0 {0:g} {1:g}\">\n"
      "<title>page {2} of {3}, {4}</title>\n",
      w, h, page, net.pages, net.sheet.name);

  std::string print;
  if (!texture->empty()) {
    cv::Mat cmy = texture->clone(), rgb;
    cv::patchNaNs(cmy, 0);                        // no ink, as in the PDF
    cv::subtract(cv::Scalar(1, 1, 1), cmy, rgb);  // C, M, Y -> R, G, B: the channel order already matches
    auto png = print::encode_png_rgb(rgb, textures->dpi);
    if (!png) return png.error().context(fmt::format("failed to encode the texture of page {}", page));
    const double iw = texture->cols * 25.4 / textures->dpi, ih = texture->rows * 25.4 / textures->dpi;
    print = fmt::format(
        "<image x=\"0\" y=\"0\" width=\"{:.4f}\" height=\"{:.4f}\" preserveAspectRatio=\"none\" "
        "xlink:href=\"data:image/png;base64,{}\"/>\n",
        iw, ih, base64(*png));
  }
  out += layer("print", print);

  std::string tabs;
  for (const TabOutline& t : drawing->tabs) {
    const Tab& tab = net.tabs[t.tab];
    std::string points;
    for (const Vec2d& p : t.polygon)
      fmt::format_to(std::back_inserter(points), "{}{:.6f},{:.6f}", points.empty() ? "" : " ", p[0], p[1]);
    fmt::format_to(std::back_inserter(tabs),
                   "<polygon points=\"{}\" data-edge=\"{}\" data-face=\"{}\" data-label=\"{}\"/>\n", points, tab.edge,
                   tab.face, net.edges[tab.edge].label);
  }
  out += layer("tabs", tabs, kTabStyle);
  out += layer("mountain", lines(drawing->mountain), kMountainStyle);
  out += layer("valley", lines(drawing->valley), kValleyStyle);
  out += layer("cut", lines(drawing->cut), kCutStyle);

  std::string labels;
  for (const TextMark& m : drawing->edge_labels)
    fmt::format_to(
        std::back_inserter(labels),
        "<text class=\"edge-label\" data-edge=\"{}\" x=\"{:.4f}\" y=\"{:.4f}\" font-size=\"{:.2f}\">{}</text>\n",
        m.edge, m.at[0], m.at[1], m.size_mm, m.text);
  for (const TextMark& m : drawing->piece_numbers) {
    fmt::format_to(
        std::back_inserter(labels),
        "<circle cx=\"{:.3f}\" cy=\"{:.3f}\" r=\"{:.3f}\" style=\"fill:none;stroke:#000000;stroke-width:0.2\"/>\n"
        "<text class=\"piece-number\" data-piece=\"{}\" x=\"{:.3f}\" y=\"{:.3f}\" font-size=\"{:.2f}\" "
        "font-weight=\"bold\">{}</text>\n",
        m.at[0], m.at[1], piece_circle_radius(m), m.text, m.at[0], m.at[1], m.size_mm, m.text);
  }
  out += layer("labels", labels,
               "font-family:Helvetica,Arial,sans-serif;text-anchor:middle;dominant-baseline:central;fill:#000000");
  out += "</svg>\n";
  return out;
}

}  // namespace ae::papercraft

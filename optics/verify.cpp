// SPDX-License-Identifier: GPL-2.0-or-later
#include "optics/verify.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <unordered_map>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/quality/qualityssim.hpp>

namespace ae::optics {

namespace {

constexpr std::size_t kMaxLayers = 64;  // one bit each in a pixel's pattern
constexpr double kBlackest = 1e-4;      // block dyes reach L = 0: density 4 stands in for infinity

const cv::Mat& tolerance_kernel() {
  static const cv::Mat k = cv::getStructuringElement(cv::MORPH_RECT, {3, 3});  // ±1 px, diagonals included
  return k;
}

cv::Mat dilated(const cv::Mat& mask) {
  cv::Mat out;
  cv::dilate(mask, out, tolerance_kernel());
  return out;
}

cv::Mat binary(const cv::Mat& mask) {
  cv::Mat out;
  cv::compare(mask, 0, out, cv::CMP_GT);
  return out;
}

// A median medians_in computes: over the non-zero pixels of `mask`, of channel `channel`.
struct MedianQuery {
  const cv::Mat* mask;
  int channel = 0;
};

// Medians (the (n/2)-th smallest value, as nth_element picks it, clamped to [0, 1]; `none` for an
// empty mask) of several masked channels of one CV_32F image, all in one pass over it: the values
// are counted in 65536 bins over [0, 1], each bin also keeping its smallest and largest value.
// The median is exact when its bin holds one value (a uniform patch, a pedestal), else placed by
// rank between the bin's extremes: within 1/65536 of the exact one. Nothing is copied out (a
// page-sized copy is fresh memory and a sort), and one pass instead of several matters here:
// a print run takes about twenty medians of page-sized images.
std::vector<double> medians_in(const cv::Mat& image, const std::vector<MedianQuery>& queries, double none) {
  static constexpr int kBins = 1 << 16;
  struct Histogram {
    std::vector<std::uint32_t> count = std::vector<std::uint32_t>(kBins, 0);
    std::vector<float> low = std::vector<float>(kBins, 2.0F);
    std::vector<float> high = std::vector<float>(kBins, -1.0F);
    std::uint64_t n = 0;
    void add(float v) {
      const float c = v > 0.0F ? (v < 1.0F ? v : 1.0F) : 0.0F;  // NaN goes to 0
      const auto bin = std::min(static_cast<int>(c * static_cast<float>(kBins)), kBins - 1);
      ++count[bin];
      low[bin] = std::min(low[bin], c);
      high[bin] = std::max(high[bin], c);
      ++n;
    }
    [[nodiscard]] double median() const {
      std::uint64_t k = n / 2;
      int bin = 0;
      while (k >= count[bin]) k -= count[bin++];
      if (low[bin] == high[bin]) return low[bin];  // one value (so a bin of one count too)
      const double t = static_cast<double>(k) / static_cast<double>(count[bin] - 1);
      return low[bin] + t * (high[bin] - low[bin]);
    }
  };
  const int step = image.channels();
  std::vector<Histogram> histograms(queries.size());
  for (int r = 0; r < image.rows; ++r) {
    const auto* v = image.ptr<float>(r);
    for (std::size_t q = 0; q < queries.size(); ++q) {
      const auto* mq = queries[q].mask->ptr<std::uint8_t>(r);
      const float* vq = v + queries[q].channel;
      Histogram& h = histograms[q];
      for (int c = 0; c < image.cols; ++c)
        if (mq[c] != 0) h.add(vq[c * step]);
    }
  }
  std::vector<double> out(queries.size(), none);
  for (std::size_t q = 0; q < queries.size(); ++q)
    if (histograms[q].n > 0) out[q] = histograms[q].median();
  return out;
}

std::size_t channel_of(const std::string& primary) { return primary == "red" ? 0 : (primary == "green" ? 1 : 2); }

std::string join(const std::vector<std::string>& items, std::string_view sep) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : std::string(sep)) + s;
  return out;
}

Status check_print_and_layers(const cv::Mat& cmy, const std::vector<LayerSpec>& layers) {
  if (cmy.empty()) return fail("print is empty");
  if (cmy.type() != CV_32FC3)
    return fail(fmt::format("print must be CV_32FC3 (C, M, Y ink amounts), got depth {} with {} channels", cmy.depth(),
                            cmy.channels()));
  std::set<std::string> names;
  for (const auto& layer : layers) {
    if (layer.name.empty()) return fail("a layer has no name");
    if (!names.insert(layer.name).second) return fail(fmt::format("layer \"{}\" given twice", layer.name));
    const std::string where = fmt::format("layer \"{}\"", layer.name);
    if (layer.mask.empty()) return fail(where + ": mask is empty");
    if (layer.mask.type() != CV_8UC1)
      return fail(fmt::format("{}: mask must be CV_8UC1, got depth {} with {} channels", where, layer.mask.depth(),
                              layer.mask.channels()));
    if (layer.mask.size() != cmy.size())
      return fail(fmt::format("{}: mask is {}x{} but the print is {}x{}", where, layer.mask.cols, layer.mask.rows,
                              cmy.cols, cmy.rows));
    if (layer.coverage.empty()) continue;
    if (layer.coverage.type() != CV_8UC1)
      return fail(ErrorKind::invalid_input,
                  fmt::format("{}: coverage must be CV_8UC1 (0–255), got depth {} with {} channels", where,
                              layer.coverage.depth(), layer.coverage.channels()));
    if (layer.coverage.size() != cmy.size())
      return fail(ErrorKind::invalid_input, fmt::format("{}: coverage is {}x{} but the print is {}x{}", where,
                                                        layer.coverage.cols, layer.coverage.rows, cmy.cols, cmy.rows));
  }
  if (layers.size() > kMaxLayers)
    return fail(ErrorKind::invalid_input,
                fmt::format("{} layers given, at most {} can be checked together", layers.size(), kMaxLayers));
  return ok();
}

Status check_lights(const std::vector<LayerSpec>& layers, const std::map<std::string, Light>& lights) {
  for (const auto& layer : layers) {
    for (const auto& primary : revealing_primaries(layer.ink)) {
      if (lights.count(primary) == 0) {
        std::vector<std::string> have;
        for (const auto& [key, light] : lights) have.push_back(key);
        return fail(fmt::format("layer \"{}\" ({}) needs a {} light (have: {})", layer.name, name(layer.ink), primary,
                                have.empty() ? "none" : join(have, ", ")));
      }
    }
  }
  for (const auto& [key, light] : lights)
    if (light.reveals != key)
      return fail(fmt::format("light \"{}\" is given as the {} light but reveals {}", light.name, key, light.reveals));
  return ok();
}

Status check_thresholds(const Thresholds& t) {
  const auto in_unit = [](double v) { return std::isfinite(v) && v >= 0.0 && v <= 1.0; };
  if (!in_unit(t.min_iou) || !in_unit(t.max_leak))
    return fail(
        ErrorKind::invalid_input,
        fmt::format("thresholds must be numbers in [0, 1], got min_iou {} and max_leak {}", t.min_iou, t.max_leak));
  return ok();
}

bool figures_finite(const LayerFigures& f) {
  for (const double v : {f.coverage, f.ink_luminance, f.background, f.structure_luminance, f.contrast, f.threshold,
                         f.iou, f.dice, f.iou_single, f.dice_single, f.ssim})
    if (!std::isfinite(v)) return false;
  for (const auto* leaks : {&f.leak_outside_by_layer, &f.leak_matched_by_layer, &f.leak_by_layer})
    for (const auto& [other, ghost] : *leaks)
      if (!std::isfinite(ghost)) return false;
  return true;
}

// SSIM's size for an image: area-downscaled so the longer side is at most max_side (0 = as is).
cv::Size ssim_size(cv::Size size, int max_side) {
  const int side = std::max(size.width, size.height);
  if (max_side <= 0 || side <= max_side) return size;
  const double f = static_cast<double>(max_side) / side;
  return {std::max(1, static_cast<int>(std::lround(size.width * f))),
          std::max(1, static_cast<int>(std::lround(size.height * f)))};
}

cv::Mat resized_to(const cv::Mat& image, cv::Size size) {
  if (image.size() == size) return image;
  cv::Mat out;
  cv::resize(image, out, size, 0, 0, cv::INTER_AREA);
  return out;
}

// Mean SSIM of two same-size CV_32FC1 images in [0, 1], on the 0–255 scale SSIM's constants assume.
double ssim255(const cv::Mat& reference, const cv::Mat& image) {
  cv::Mat ref255, img255;  // never in place: the inputs may share the caller's pixels
  reference.convertTo(ref255, CV_32F, 255.0);
  image.convertTo(img255, CV_32F, 255.0);
  return cv::quality::QualitySSIM::compute(ref255, img255, cv::noArray())[0];
}

bool reveals(const std::string& primary, Ink ink) {
  const auto ps = revealing_primaries(ink);
  return std::find(ps.begin(), ps.end(), primary) != ps.end();
}

// Relative difference of a ghost from what surrounds it: darker and lighter both show.
double ghost_contrast(double ghost, double reference) {
  if (!(reference > 0.0)) return 0.0;
  return std::clamp(std::abs(1.0 - ghost / reference), 0.0, 1.0);
}

// The ghost of each layer not meant to show under a light, outside the layers it reveals,
// against the measured background (README.md, "Leak outside").
std::map<std::string, double> ghosts_outside(const std::string& primary, const cv::Mat& revealed, double background,
                                             const PreparedPrint& print) {
  cv::Mat shown = cv::Mat::zeros(revealed.size(), CV_8UC1);
  for (std::size_t i = 0; i < print.layers.size(); ++i)
    if (reveals(primary, print.layers[i].ink)) shown |= print.wide_masks[i];
  std::map<std::string, double> out;
  for (std::size_t i = 0; i < print.layers.size(); ++i) {
    if (reveals(primary, print.layers[i].ink)) continue;
    const cv::Mat inside = print.masks[i] & ~shown;
    out[print.layers[i].name] =
        cv::countNonZero(inside) > 0 ? ghost_contrast(cv::mean(revealed, inside)[0], background) : 0.0;
  }
  return out;
}

// Sum and count of L per (pixel pattern, coverage bin) inside one layer's mask. Dense while that
// is small (the usual few layers); a hash map for many distinct patterns.
class PatternSums {
 public:
  PatternSums(std::size_t patterns, int bins) : bins_(bins) {
    if (patterns * static_cast<std::size_t>(bins) <= kDenseLimit) dense_.resize(patterns * bins);
  }
  void add(int id, int bin, double value) { slot(key(id, bin)) += value; }
  /// mean L and count for one (pattern, bin), count 0 when none
  [[nodiscard]] std::pair<double, std::int64_t> get(int id, int bin) const {
    const std::size_t k = key(id, bin);
    const Acc* a = nullptr;
    if (!dense_.empty()) {
      a = &dense_[k];
    } else if (auto it = sparse_.find(k); it != sparse_.end()) {
      a = &it->second;
    }
    if (a == nullptr || a->n == 0) return {0.0, 0};
    return {a->sum / static_cast<double>(a->n), a->n};
  }
  [[nodiscard]] int bins() const { return bins_; }

 private:
  struct Acc {
    double sum = 0;
    std::int64_t n = 0;
    Acc& operator+=(double v) {
      sum += v;
      ++n;
      return *this;
    }
  };
  static constexpr std::size_t kDenseLimit = std::size_t{1} << 20;  // 16 MB
  [[nodiscard]] std::size_t key(int id, int bin) const {
    return static_cast<std::size_t>(id) * static_cast<std::size_t>(bins_) + static_cast<std::size_t>(bin);
  }
  Acc& slot(std::size_t k) { return dense_.empty() ? sparse_[k] : dense_[k]; }
  int bins_;
  std::vector<Acc> dense_;
  std::unordered_map<std::size_t, Acc> sparse_;
};

// Below this L (density 2, darker than any process ink) a ratio of two luminances measures only
// rounding: the ideal model's near-solid ink is L ≈ 0.
constexpr double kDarkestTwin = 0.01;

// Matched ghost of layer o from sums over groups of (pattern, coverage bin): each group where o
// is present against its twin without o, weighted by the pixels where o is present.
double matched_ghost(const PatternSums& sums, std::size_t o, const PreparedPrint& print,
                     const std::unordered_map<std::uint64_t, int>& id_of) {
  const std::uint64_t bit = std::uint64_t{1} << o;
  double weighted = 0.0, weight = 0.0;
  for (std::size_t p = 0; p < print.patterns.size(); ++p) {
    if ((print.patterns[p] & bit) == 0) continue;
    const auto q = id_of.find(print.patterns[p] & ~bit);
    if (q == id_of.end()) continue;
    for (int bin = 0; bin < sums.bins(); ++bin) {
      const auto [with, n_with] = sums.get(static_cast<int>(p), bin);
      const auto [without, n_without] = sums.get(q->second, bin);
      if (n_with == 0 || n_without == 0) continue;
      weighted +=
          std::min(1.0, std::abs(with - without) / std::max(without, kDarkestTwin)) * static_cast<double>(n_with);
      weight += static_cast<double>(n_with);
    }
  }
  return weight > 0.0 ? weighted / weight : 0.0;
}

// Sums of L per (pattern, coverage bin) over the pixels of mask r. The bin is r's coverage when
// given (its 256 values), else the print's amount of the ink this light reveals (channel ch) in
// kInkBins steps: fine, because near solid ink a step of 1/255 is a large relative step in L.
constexpr int kInkBins = 4096;
PatternSums sums_inside(const cv::Mat& revealed, std::size_t r, std::size_t ch, const PreparedPrint& print) {
  const cv::Mat& cov = print.layers[r].coverage;
  PatternSums sums(print.patterns.size(), cov.empty() ? kInkBins : 256);
  const cv::Mat& mask = print.masks[r];
  for (int y = 0; y < revealed.rows; ++y) {
    const auto* l = revealed.ptr<float>(y);
    const auto* m = mask.ptr<std::uint8_t>(y);
    const auto* id = print.pattern_id.ptr<std::int32_t>(y);
    const std::uint8_t* c = cov.empty() ? nullptr : cov.ptr<std::uint8_t>(y);
    const auto* ink = print.cmy.ptr<cv::Vec3f>(y);
    for (int x = 0; x < revealed.cols; ++x) {
      if (m[x] == 0 || id[x] < 0) continue;
      const int bin =
          c != nullptr ? c[x] : static_cast<int>(std::lround((kInkBins - 1) * std::clamp(ink[x][ch], 0.0F, 1.0F)));
      sums.add(id[x], bin, l[x]);
    }
  }
  return sums;
}

// The matched ghost of each layer o not meant to show under a light inside layer r, which the
// light reveals (README.md, "Leaks"): pixels of r whose patterns differ only in o, at the same
// coverage of r. Without r's coverage, its printed ink amount stands in: exact for a direct print
// (o's ink is another channel), not for a compensated one, whose caller must give the coverage.
std::map<std::string, double> ghosts_matched(const std::string& primary, const cv::Mat& revealed, std::size_t r,
                                             const PreparedPrint& print) {
  std::unordered_map<std::uint64_t, int> id_of;
  for (std::size_t i = 0; i < print.patterns.size(); ++i) id_of[print.patterns[i]] = static_cast<int>(i);
  const PatternSums sums = sums_inside(revealed, r, channel_of(primary), print);
  std::map<std::string, double> out;
  for (std::size_t o = 0; o < print.layers.size(); ++o)
    if (o != r && !reveals(primary, print.layers[o].ink))
      out[print.layers[o].name] = matched_ghost(sums, o, print, id_of);
  return out;
}

// Which layers each pixel lies in (bit i = inside mask i), as an index into a list of the
// patterns that occur; −1 on the ±1 px edge of any layer, where "inside or not" is unsure.
void make_patterns(PreparedPrint& p) {
  p.pattern_id = cv::Mat(p.cmy.size(), CV_32SC1);
  std::unordered_map<std::uint64_t, std::int32_t> index;
  std::vector<const std::uint8_t*> inner(p.masks.size()), wide(p.masks.size());
  for (int y = 0; y < p.pattern_id.rows; ++y) {
    for (std::size_t i = 0; i < p.masks.size(); ++i) {
      inner[i] = p.masks[i].ptr<std::uint8_t>(y);
      wide[i] = p.wide_masks[i].ptr<std::uint8_t>(y);
    }
    auto* out = p.pattern_id.ptr<std::int32_t>(y);
    std::uint64_t last = ~std::uint64_t{0};
    std::int32_t last_id = -1;
    for (int x = 0; x < p.pattern_id.cols; ++x) {
      std::uint64_t bits = 0;
      bool edge = false;
      for (std::size_t i = 0; i < p.masks.size(); ++i) {
        if (inner[i][x] != 0)
          bits |= std::uint64_t{1} << i;
        else if (wide[i][x] != 0)
          edge = true;
      }
      if (edge) {
        out[x] = -1;
        continue;
      }
      if (bits != last) {  // patterns come in long runs: look up only where one changes
        auto [it, added] = index.try_emplace(bits, static_cast<std::int32_t>(p.patterns.size()));
        if (added) p.patterns.push_back(bits);
        last = bits;
        last_id = it->second;
      }
      out[x] = last_id;
    }
  }
}

// The box of the inked pixels: the figure area a separation printed, a pedestal included (empty
// when the page has no ink).
cv::Rect ink_box(const cv::Mat& cmy) {
  int top = cmy.rows, bottom = -1, left = cmy.cols, right = -1;
  for (int r = 0; r < cmy.rows; ++r) {
    const auto* p = cmy.ptr<cv::Vec3f>(r);
    for (int c = 0; c < cmy.cols; ++c) {
      if (p[c][0] > 0.0F || p[c][1] > 0.0F || p[c][2] > 0.0F) {
        top = std::min(top, r);
        bottom = r;
        left = std::min(left, c);
        right = std::max(right, c);
      }
    }
  }
  return bottom < 0 ? cv::Rect() : cv::Rect(left, top, right - left + 1, bottom - top + 1);
}

// The part of the page where anything is: ink in the print or a layer's mask, padded so that the
// ±1 px tolerance and the SSIM window see paper around it. Outside it every figure is paper on
// paper, so the checks run on this crop alone (a page is mostly margin and background).
cv::Rect content_box(const cv::Rect& ink, const cv::Mat& cmy, const std::vector<LayerSpec>& layers) {
  cv::Rect box = ink;
  for (const LayerSpec& layer : layers) {
    const cv::Rect m = cv::boundingRect(layer.mask);
    if (m.area() > 0) box = box.area() > 0 ? (box | m) : m;
  }
  if (box.area() == 0) return {0, 0, cmy.cols, cmy.rows};
  constexpr int kPad = 16;
  const cv::Rect padded(box.x - kPad, box.y - kPad, box.width + 2 * kPad, box.height + 2 * kPad);
  return padded & cv::Rect(0, 0, cmy.cols, cmy.rows);
}

// tolerant_overlap of binary (0 / 255) masks a and b, with b's ±1 px dilation and its pixel count
// already known (a prepared layer's): one dilation instead of two, no binarising copies.
Overlap overlap_with(const cv::Mat& a, const cv::Mat& b, const cv::Mat& wide_b, int count_b) {
  const int count_a = cv::countNonZero(a);
  if (count_a + count_b == 0) return {1.0, 1.0};
  cv::Mat both;
  cv::bitwise_and(a, wide_b, both);
  int hits = cv::countNonZero(both);
  cv::bitwise_and(b, dilated(a), both);
  hits += cv::countNonZero(both);
  const double dice = static_cast<double>(hits) / static_cast<double>(count_a + count_b);
  return {dice / (2.0 - dice), dice};
}

}  // namespace

std::vector<std::string> revealing_primaries(Ink ink) {
  const auto comps = process_components(ink);
  std::vector<std::string> out;
  constexpr std::array<const char*, 3> primary = {"red", "green", "blue"};  // C, M, Y absorb these
  for (std::size_t i = 0; i < 3; ++i)
    if (comps[i] > 0) out.emplace_back(primary[i]);
  return out;
}

Overlap tolerant_overlap(const cv::Mat& a, const cv::Mat& b) {
  const cv::Mat bb = binary(b);
  return overlap_with(binary(a), bb, dilated(bb), cv::countNonZero(bb));
}

double ssim01(const cv::Mat& reference, const cv::Mat& image, int max_side) {
  // Downscale first, then scale to 0–255: the page-sized copies would cost more than the SSIM.
  const cv::Size size = ssim_size(reference.size(), max_side);
  return ssim255(resized_to(reference, size), resized_to(image, size));
}

Result<PreparedPrint> prepare_print(const cv::Mat& cmy_page, const std::vector<LayerSpec>& layers_page,
                                    const VerifyOptions& options) {
  if (auto s = check_print_and_layers(cmy_page, layers_page); !s.ok())
    return s.error().context("failed to verify print");
  if (!cv::checkRange(cmy_page)) return fail("failed to verify print: print contains NaN or infinite ink amounts");
  PreparedPrint p;
  const cv::Rect inked = ink_box(cmy_page);
  p.has_ink = inked.area() > 0;
  p.box = content_box(inked, cmy_page, layers_page);
  p.cmy = cmy_page(p.box);
  p.options = options;
  p.ssim_size = ssim_size(p.box.size(), options.ssim_max_side);
  cv::Mat any = cv::Mat::zeros(p.box.size(), CV_8UC1);
  for (const LayerSpec& page_layer : layers_page) {
    LayerSpec layer = page_layer;
    layer.mask = page_layer.mask(p.box);
    if (!layer.coverage.empty()) layer.coverage = page_layer.coverage(p.box);
    p.masks.push_back(binary(layer.mask));
    p.wide_masks.push_back(dilated(p.masks.back()));
    any |= p.wide_masks.back();
    p.coverage.push_back({});  // below, for every layer in one go
    // The ideal revealed image is the background outside the mask and the structure inside, so its
    // area-downscaled copy is background + (structure − background) × (the mask's downscaled fill).
    cv::Mat fill;
    p.masks.back().convertTo(fill, CV_32F, 1.0 / 255.0);
    p.ssim_fill.push_back(resized_to(fill, p.ssim_size));
    p.layers.push_back(std::move(layer));
  }
  // Each layer's typical amount of its own inks: every median of the print in one pass.
  std::vector<MedianQuery> queries;
  std::vector<std::pair<std::size_t, std::size_t>> asked;  // (layer, channel) of each query
  for (std::size_t li = 0; li < p.layers.size(); ++li) {
    const auto comps = process_components(p.layers[li].ink);
    for (std::size_t ch = 0; ch < 3; ++ch) {
      if (comps[ch] <= 0) continue;
      queries.push_back({&p.masks[li], static_cast<int>(ch)});
      asked.emplace_back(li, ch);
    }
  }
  const std::vector<double> amounts = medians_in(p.cmy, queries, 0.0);
  for (std::size_t q = 0; q < asked.size(); ++q) p.coverage[asked[q].first][asked[q].second] = amounts[q];
  p.background = cv::Mat::zeros(p.box.size(), CV_8UC1);
  if (p.has_ink) {
    const cv::Rect figure = (inked - p.box.tl()) & cv::Rect(0, 0, p.box.width, p.box.height);
    p.background(figure).setTo(255);
    p.background &= ~any;
  }
  make_patterns(p);
  return p;
}

Result<Verdict> verify_print(const PreparedPrint& prepared, const std::map<std::string, Light>& light_for_primary,
                             InkModelKind kind, const Thresholds& thresholds) {
  if (auto s = check_lights(prepared.layers, light_for_primary); !s.ok())
    return s.error().context("failed to verify print");
  if (auto s = check_thresholds(thresholds); !s.ok()) return s.error().context("failed to verify print");
  const cv::Mat& cmy = prepared.cmy;
  const std::vector<LayerSpec>& layers = prepared.layers;
  const std::vector<cv::Mat>& masks = prepared.masks;
  const std::vector<cv::Mat>& wide_masks = prepared.wide_masks;
  const VerifyOptions& options = prepared.options;

  Verdict verdict;
  verdict.model = std::string(name(kind));
  verdict.thresholds = thresholds;
  // One light at a time: its revealed image gives every figure that needs it and is then let go
  // (kept only for keep_revealed), so a verdict holds one page-sized float image, not three.
  struct LightRow {        // a layer under one of the lights that reveal it
    double structure = 1;  // median L inside the mask
    double threshold = 0;  // what counts as dark
    cv::Mat dark;          // L < threshold (0 / 255)
    double ssim = 0;
    std::map<std::string, double> matched;  // matched ghosts of the other layers
  };
  std::map<std::string, double> background;                                // measured background per primary
  std::map<std::string, std::map<std::string, double>> outside;            // ghosts outside, per primary
  std::vector<std::map<std::string, LightRow>> light_rows(layers.size());  // [layer][primary]
  for (const auto& [primary, light] : light_for_primary) {
    auto image = reveal_finite(cmy, light, kind, options.model);  // prepare_print checked it
    if (!image) return image.error().context("failed to verify print");
    const cv::Mat small = resized_to(*image, prepared.ssim_size);
    // The background and the structures this light reveals, all medians of one image in one go.
    std::vector<MedianQuery> queries{{&prepared.background, 0}};
    std::vector<std::size_t> revealed_layers;
    for (std::size_t li = 0; li < layers.size(); ++li) {
      if (!reveals(primary, layers[li].ink)) continue;
      queries.push_back({&masks[li], 0});
      revealed_layers.push_back(li);
    }
    const std::vector<double> medians = medians_in(*image, queries, 1.0);
    const double bg = medians[0];
    background[primary] = bg;
    outside[primary] = ghosts_outside(primary, *image, bg, prepared);
    for (std::size_t i = 0; i < revealed_layers.size(); ++i) {
      const std::size_t li = revealed_layers[i];
      LightRow row;
      // Midway in density between the structure and what surrounds it, both as measured, so a
      // tinted background is not dark and any separation is judged alike. A structure no darker
      // than its background has no dark region at all.
      row.structure = medians[i + 1];
      row.threshold = row.structure < bg ? std::sqrt(bg * std::max(row.structure, kBlackest)) : 0.0;
      cv::compare(*image, row.threshold, row.dark, cv::CMP_LT);
      const cv::Mat expected_small = prepared.ssim_fill[li] * (row.structure - bg) + bg;
      row.ssim = ssim255(expected_small, small);
      row.matched = ghosts_matched(primary, *image, li, prepared);
      light_rows[li][primary] = std::move(row);
    }
    if (options.keep_revealed) verdict.revealed[light.name] = *image;
  }

  std::vector<std::string> failures;
  std::set<std::string> seen;
  const auto add_failure = [&](std::string message) {
    if (seen.insert(message).second) failures.push_back(std::move(message));
  };

  if (!prepared.has_ink) add_failure("the page has no ink: nothing can be revealed");
  for (std::size_t li = 0; li < layers.size(); ++li) {
    const LayerSpec& layer = layers[li];
    const cv::Mat& mask = masks[li];
    // An empty mask would compare equal to an empty dark region (IoU 1): a structure that covers
    // nothing in the view is not revealed.
    const int mask_count = cv::countNonZero(mask);
    const bool covers_nothing = mask_count == 0;
    if (covers_nothing) add_failure(fmt::format("{} covers nothing in the view: its mask is empty", layer.name));
    const std::array<double, 3>& cov = prepared.coverage[li];  // typical C, M, Y of the layer's own inks

    struct Row {
      std::string primary;
      const Light* light;
      const LightRow* figures;
      const cv::Mat& dark() const { return figures->dark; }
    };
    std::vector<Row> rows;
    for (const auto& primary : revealing_primaries(layer.ink))
      rows.push_back({primary, &light_for_primary.at(primary), &light_rows[li].at(primary)});

    // The layer's rule: dark under every light its ink needs. Nothing else: a structure inside
    // another stays in, and other layers' ghosts count against the reveal (false positives here
    // when darker than the threshold, leaks below), never hidden by a rule.
    cv::Mat region = rows.size() == 1 ? rows.front().dark() : rows.front().dark().clone();
    std::vector<std::string> light_names;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      if (k > 0) region &= rows[k].dark();
      light_names.push_back(rows[k].light->name);
    }
    const std::string rule = "dark under " + join(light_names, " and ");
    // Other layers meant to go dark under one of the same lights (a blue layer under red, beside
    // a cyan one) are dark by design: their pixels, ±1 px, are left out of this layer's comparison.
    cv::Mat dont_care;  // empty: every pixel counts (no other layer shares a light with this one)
    const auto own = revealing_primaries(layer.ink);
    for (std::size_t oi = 0; oi < layers.size(); ++oi) {
      if (oi == li) continue;
      const bool shares =
          std::any_of(own.begin(), own.end(), [&](const std::string& p) { return reveals(p, layers[oi].ink); });
      if (!shares) continue;
      if (dont_care.empty()) dont_care = cv::Mat::zeros(mask.size(), CV_8UC1);
      dont_care |= wide_masks[oi];
    }
    if (!dont_care.empty()) dont_care &= ~mask;  // the layer's own pixels always count
    const auto cared = [&](const cv::Mat& dark) -> cv::Mat { return dont_care.empty() ? dark : dark & ~dont_care; };
    const Overlap rule_overlap = overlap_with(cared(region), mask, wide_masks[li], mask_count);
    const bool revealed = !covers_nothing && rule_overlap.iou >= thresholds.min_iou;
    if (!revealed && !covers_nothing)
      add_failure(fmt::format("{} not revealed under {}: IoU {:.2f} < {:.2f}", layer.name, join(light_names, " and "),
                              rule_overlap.iou, thresholds.min_iou));

    for (const auto& row : rows) {
      LayerFigures f;
      f.layer = layer.name;
      f.light = row.light->name;
      f.ink = std::string(name(layer.ink));
      f.rule = rule;
      f.coverage = cov[channel_of(row.primary)];
      f.ink_luminance = luminance(cov[0], cov[1], cov[2], *row.light, kind, options.model);
      f.background = background[row.primary];
      f.structure_luminance = row.figures->structure;
      f.contrast = f.background / std::max(row.figures->structure, kBlackest);
      f.threshold = row.figures->threshold;
      f.iou = rule_overlap.iou;
      f.dice = rule_overlap.dice;
      // With one light the single-light region is the rule's region.
      const Overlap single =
          rows.size() == 1 ? rule_overlap : overlap_with(cared(row.dark()), mask, wide_masks[li], mask_count);
      f.iou_single = single.iou;
      f.dice_single = single.dice;
      f.ssim = row.figures->ssim;
      f.leak_outside_by_layer = outside[row.primary];
      f.leak_matched_by_layer = row.figures->matched;
      for (const auto& [other, ghost] : f.leak_outside_by_layer)
        f.leak_by_layer[other] = std::max(ghost, f.leak_matched_by_layer[other]);
      f.revealed = revealed;
      if (!figures_finite(f)) {
        f.revealed = false;
        add_failure(fmt::format("{} under {}: a figure is not a finite number", layer.name, row.light->name));
      }
      for (const auto& [other, ghost] : f.leak_by_layer) {
        if (!(ghost <= thresholds.max_leak)) {
          f.leak_ok = false;
          add_failure(
              fmt::format("{} leaks under {}: {:.2f} > {:.2f}", other, row.light->name, ghost, thresholds.max_leak));
        }
      }
      verdict.layers.push_back(std::move(f));
    }
  }
  verdict.failures = std::move(failures);
  verdict.pass = verdict.failures.empty();
  return verdict;
}

Result<Verdict> verify_print(const cv::Mat& cmy, const std::vector<LayerSpec>& layers,
                             const std::map<std::string, Light>& light_for_primary, InkModelKind kind,
                             const Thresholds& thresholds, const VerifyOptions& options) {
  if (auto s = check_lights(layers, light_for_primary); !s.ok()) return s.error().context("failed to verify print");
  auto prepared = prepare_print(cmy, layers, options);
  if (!prepared) return prepared.error();
  return verify_print(*prepared, light_for_primary, kind, thresholds);
}

}  // namespace ae::optics

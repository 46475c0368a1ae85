// SPDX-License-Identifier: GPL-2.0-or-later
#include "optics/ink_model.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/core/utility.hpp>

#include <fmt/format.h>

namespace ae::optics {

namespace {

constexpr std::array<double, 3> kRec709 = {0.2126, 0.7152, 0.0722};

double clamp01(float v) { return std::clamp(static_cast<double>(v), 0.0, 1.0); }

// sRGB encoding sampled finely enough for 8-bit output (its steepest slope, 12.92, still gives
// steps far below 1/255), so previews avoid a pow() per channel and pixel.
constexpr std::size_t kSrgbSteps = 16384;
const std::vector<float>& srgb_table() {
  static const std::vector<float> table = [] {
    std::vector<float> t(kSrgbSteps + 1);
    for (std::size_t i = 0; i <= kSrgbSteps; ++i) t[i] = static_cast<float>(srgb_encode(double(i) / kSrgbSteps));
    return t;
  }();
  return table;
}

// Linear interpolation in the table: within 1e-7 of srgb_encode.
float encode_srgb_fast(const std::vector<float>& table, double linear) {
  const double x = std::clamp(linear, 0.0, 1.0) * kSrgbSteps;
  const auto i = std::min(static_cast<std::size_t>(x), kSrgbSteps - 1);
  const double t = x - double(i);
  return static_cast<float>((1.0 - t) * table[i] + t * table[i + 1]);
}

// The value of the last ink mix seen: pages come in long runs of one mix (bare paper, the
// compensated pedestal, solid ink), and an exact repeat needs no model evaluation. Starts as
// bare paper (0, 0, 0).
template <typename Value>
class RunCache {
 public:
  explicit RunCache(Value paper) : value_(paper) {}
  [[nodiscard]] const Value* find(const cv::Vec3f& mix) const {
    return mix[0] == mix_[0] && mix[1] == mix_[1] && mix[2] == mix_[2] ? &value_ : nullptr;
  }
  const Value& put(const cv::Vec3f& mix, const Value& value) {
    mix_ = mix;
    value_ = value;
    return value_;
  }

 private:
  cv::Vec3f mix_{0.0F, 0.0F, 0.0F};
  Value value_;
};

// What every function of a print needs, NaN aside.
Status check_print_image(const cv::Mat& cmy) {
  if (cmy.empty()) return fail("print is empty");
  if (cmy.type() != CV_32FC3)
    return fail(fmt::format("print must be CV_32FC3 (C, M, Y ink amounts), got depth {} with {} channels", cmy.depth(),
                            cmy.channels()));
  return ok();
}

Status check_print(const cv::Mat& cmy) {
  if (auto s = check_print_image(cmy); !s.ok()) return s;
  if (!cv::checkRange(cmy)) return fail("print contains NaN or infinite ink amounts");
  return ok();
}

// Measured-model primaries per channel for the white-light preview.
std::array<Primaries, 3> block_primaries() {
  std::array<Primaries, 3> out{};
  const std::array<const char*, 3> names = {"red", "green", "blue"};
  for (std::size_t i = 0; i < 3; ++i) out[i] = light_by_name(names[i]).value().primaries;
  return out;
}

// The model's tone value increase: none for block dyes (an ideal print has no dots).
std::array<double, 3> tvi_of(InkModelKind kind, const ModelOptions& options) {
  return kind == InkModelKind::measured ? options.tvi_at_50 : std::array<double, 3>{0.0, 0.0, 0.0};
}

// Neugebauer mix at the printed coverages of file amounts c, m, y in [0, 1].
double printed_mix(const Primaries& primaries, double c, double m, double y, double n,
                   const std::array<double, 3>& tvi) {
  return neugebauer_mix(primaries, effective_coverage(c, tvi[0]), effective_coverage(m, tvi[1]),
                        effective_coverage(y, tvi[2]), n);
}

}  // namespace

ModelOptions printed_sheet_model() {
  ModelOptions options;
  options.tvi_at_50 = kFogra39TviAt50;
  return options;
}

ModelOptions sheet_model(const LightSet& lights) {
  ModelOptions options = printed_sheet_model();
  double n_sum = 0;
  int n_count = 0;
  std::array<double, 3> tvi_sum{};
  int tvi_count = 0;
  for (const auto& [primary, fit] : lights.fit_by_primary) {
    if (fit.yule_nielsen_n) n_sum += *fit.yule_nielsen_n, ++n_count;
    if (fit.tvi_at_50) {
      for (std::size_t k = 0; k < 3; ++k) tvi_sum[k] += (*fit.tvi_at_50)[k];
      ++tvi_count;
    }
  }
  if (n_count > 0) options.yule_nielsen_n = n_sum / n_count;
  if (tvi_count > 0)
    for (std::size_t k = 0; k < 3; ++k) options.tvi_at_50[k] = tvi_sum[k] / tvi_count;
  return options;
}

Status check_model_options(const ModelOptions& options) {
  if (!std::isfinite(options.yule_nielsen_n) || options.yule_nielsen_n < 1.0 || options.yule_nielsen_n > 10.0)
    return fail(ErrorKind::invalid_input,
                fmt::format("Yule-Nielsen n must be a number in [1, 10], got {}", options.yule_nielsen_n));
  constexpr std::array<const char*, 3> inks = {"cyan", "magenta", "yellow"};
  for (std::size_t i = 0; i < 3; ++i)
    if (!std::isfinite(options.tvi_at_50[i]) || options.tvi_at_50[i] < 0.0 || options.tvi_at_50[i] > 0.25)
      return fail(ErrorKind::invalid_input,
                  fmt::format("the {} tone value increase at 50 % must be a number in [0, 0.25], got {}", inks[i],
                              options.tvi_at_50[i]));
  return ok();
}

double srgb_encode(double linear) {
  const double v = std::clamp(linear, 0.0, 1.0);
  return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

Primaries model_primaries(const Light& light, InkModelKind kind) {
  if (kind == InkModelKind::measured) return light.primaries;
  // Block dyes as Neugebauer primaries (paper, C, M, Y, MY, CY, CM, CMY): an ink is black in its
  // own third of the spectrum and clear elsewhere. Demichel interpolation of these corners gives
  // exactly 1 − c (red) etc., and the Rec. 709 mix for white, since both are linear in c, m, y.
  if (light.reveals == "red") return {1, 0, 1, 1, 1, 0, 0, 0};
  if (light.reveals == "green") return {1, 1, 0, 1, 0, 1, 0, 0};
  if (light.reveals == "blue") return {1, 1, 1, 0, 0, 0, 1, 0};
  const auto [r, g, b] = kRec709;
  return {1, g + b, r + b, r + g, r, g, b, 0};
}

double luminance(double c, double m, double y, const Light& light, InkModelKind kind, const ModelOptions& options) {
  const double n = kind == InkModelKind::measured ? options.yule_nielsen_n : 1.0;
  return printed_mix(model_primaries(light, kind), c, m, y, n, tvi_of(kind, options));
}

Result<cv::Mat> reveal(const cv::Mat& cmy, const Light& light, InkModelKind kind, const ModelOptions& options) {
  if (auto s = check_print(cmy); !s.ok())
    return s.error().context(fmt::format("failed to reveal under {}", light.name));
  return reveal_finite(cmy, light, kind, options);
}

Result<cv::Mat> reveal_finite(const cv::Mat& cmy, const Light& light, InkModelKind kind, const ModelOptions& options) {
  if (auto s = check_print_image(cmy); !s.ok())
    return s.error().context(fmt::format("failed to reveal under {}", light.name));
  if (auto s = check_model_options(options); !s.ok() && kind == InkModelKind::measured)
    return s.error().context(fmt::format("failed to reveal under {}", light.name));
  const Primaries primaries = model_primaries(light, kind);
  const double n = kind == InkModelKind::measured ? options.yule_nielsen_n : 1.0;
  const std::array<double, 3> tvi = tvi_of(kind, options);
  cv::Mat out(cmy.size(), CV_32FC1);
  const auto paper = static_cast<float>(neugebauer_mix(primaries, 0.0, 0.0, 0.0, n));
  // Rows in parallel: an A4 page at 300 dpi is 8.7 Mpx, and a print set reveals it a dozen times.
  cv::parallel_for_(cv::Range(0, cmy.rows), [&](const cv::Range& rows) {
    for (int r = rows.start; r < rows.end; ++r) {
      const auto* in = cmy.ptr<cv::Vec3f>(r);
      auto* dst = out.ptr<float>(r);
      RunCache<float> last(paper);  // a page is mostly runs of one ink mix (paper, a pedestal, solid ink)
      for (int col = 0; col < cmy.cols; ++col) {
        const cv::Vec3f& p = in[col];
        if (const float* hit = last.find(p)) {
          dst[col] = *hit;
          continue;
        }
        dst[col] = last.put(
            p, p[0] <= 0.0F && p[1] <= 0.0F && p[2] <= 0.0F
                   ? paper
                   : static_cast<float>(printed_mix(primaries, clamp01(p[0]), clamp01(p[1]), clamp01(p[2]), n, tvi)));
      }
    }
  });
  return out;
}

PreviewPainter::PreviewPainter(const Light& light, InkModelKind kind, const ModelOptions& options)
    : white_(light.reveals == "white"),
      ideal_(kind == InkModelKind::ideal),
      n_(kind == InkModelKind::measured ? options.yule_nielsen_n : 1.0),
      tvi_(tvi_of(kind, options)),
      primaries_(model_primaries(light, kind)),
      tint_(light.tint) {
  if (white_ && !ideal_) blocks_ = block_primaries();
  paper_ = pixel(0.0, 0.0, 0.0);
}

cv::Vec3f PreviewPainter::pixel(double c, double m, double y) const {
  const auto& encode = srgb_table();
  std::array<double, 3> rgb{};
  if (white_ && ideal_) {
    rgb = {1.0 - c, 1.0 - m, 1.0 - y};
  } else if (white_) {
    for (std::size_t i = 0; i < 3; ++i) rgb[i] = printed_mix(blocks_[i], c, m, y, n_, tvi_);
  } else {
    const double l = printed_mix(primaries_, c, m, y, n_, tvi_);
    for (std::size_t i = 0; i < 3; ++i) rgb[i] = l * tint_[i];
  }
  cv::Vec3f out;
  for (std::size_t i = 0; i < 3; ++i) out[static_cast<int>(i)] = encode_srgb_fast(encode, rgb[i]);
  return out;
}

void PreviewPainter::paint_row(const cv::Vec3f* cmy, int count, cv::Vec3f* rgb) const {
  RunCache<cv::Vec3f> last(paper_);
  for (int i = 0; i < count; ++i) {
    if (const cv::Vec3f* hit = last.find(cmy[i])) {
      rgb[i] = *hit;
      continue;
    }
    rgb[i] = last.put(cmy[i], cmy[i][0] <= 0.0F && cmy[i][1] <= 0.0F && cmy[i][2] <= 0.0F  // bare paper
                                  ? paper_
                                  : pixel(clamp01(cmy[i][0]), clamp01(cmy[i][1]), clamp01(cmy[i][2])));
  }
}

void PreviewPainter::paint_row(const cv::Vec3f* cmy, int count, std::uint8_t* rgb8) const {
  const auto to8 = [](float v) { return cv::saturate_cast<std::uint8_t>(v * 255.0F); };  // as convertTo rounds
  using Rgb8 = std::array<std::uint8_t, 3>;
  const Rgb8 paper8 = {to8(paper_[0]), to8(paper_[1]), to8(paper_[2])};
  RunCache<Rgb8> last(paper8);
  for (int i = 0; i < count; ++i, rgb8 += 3) {
    const Rgb8* v = last.find(cmy[i]);
    if (v == nullptr) {
      Rgb8 painted = paper8;
      if (!(cmy[i][0] <= 0.0F && cmy[i][1] <= 0.0F && cmy[i][2] <= 0.0F)) {
        const cv::Vec3f f = pixel(clamp01(cmy[i][0]), clamp01(cmy[i][1]), clamp01(cmy[i][2]));
        painted = {to8(f[0]), to8(f[1]), to8(f[2])};
      }
      v = &last.put(cmy[i], painted);
    }
    rgb8[0] = (*v)[0], rgb8[1] = (*v)[1], rgb8[2] = (*v)[2];
  }
}

Result<cv::Mat> preview_rgb(const cv::Mat& cmy, const Light& light, InkModelKind kind, const ModelOptions& options) {
  if (auto s = check_print(cmy); !s.ok())
    return s.error().context(fmt::format("failed to preview under {}", light.name));
  if (auto s = check_model_options(options); !s.ok() && kind == InkModelKind::measured)
    return s.error().context(fmt::format("failed to preview under {}", light.name));
  cv::Mat out(cmy.size(), CV_32FC3);
  const PreviewPainter painter(light, kind, options);
  cv::parallel_for_(cv::Range(0, cmy.rows), [&](const cv::Range& rows) {
    for (int r = rows.start; r < rows.end; ++r)
      painter.paint_row(cmy.ptr<cv::Vec3f>(r), cmy.cols, out.ptr<cv::Vec3f>(r));
  });
  return out;
}

}  // namespace ae::optics

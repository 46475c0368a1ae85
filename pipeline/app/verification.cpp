// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/app/verification.h"

#include "common/parallel/parallel_for.h"
#include "pipeline/recipe/recipe.h"
#include "optics/light.h"

namespace ae::app {

optics::Thresholds default_thresholds() {
  const recipe::VerifyRecipe defaults;
  return {defaults.min_iou, defaults.max_leak};
}

optics::InkModelKind default_model() { return recipe::VerifyRecipe{}.model; }

std::vector<std::string> judging_lights(optics::InkModelKind model) {
  if (model == optics::InkModelKind::ideal) return {"red", "green", "blue"};
  return {"red-led", "green-led", "blue-led"};
}

Result<optics::Verdict> verify_under(const cv::Mat& cmy, const std::vector<optics::LayerSpec>& layers,
                                     optics::InkModelKind model, const std::vector<std::string>& lights,
                                     const optics::Thresholds& thresholds) {
  auto light_map = optics::light_map(lights);
  if (!light_map) return light_map.error();
  return optics::verify_print(cmy, layers, *light_map, model, thresholds);
}

Result<optics::PreparedPrint> prepare_verification(const cv::Mat& cmy, const std::vector<optics::LayerSpec>& layers) {
  optics::VerifyOptions options;
  options.keep_revealed = false;  // only the figures go into the report
  return optics::prepare_print(cmy, layers, options);
}

std::vector<std::function<Status()>> verification_jobs(const optics::PreparedPrint& print,
                                                       const optics::Thresholds& thresholds, Verdicts& out) {
  struct Run { optics::Verdict* verdict; optics::InkModelKind model; std::vector<std::string> lights; };
  const Run runs[] = {
      {&out.ideal, optics::InkModelKind::ideal, judging_lights(optics::InkModelKind::ideal)},
      {&out.measured_led, optics::InkModelKind::measured, judging_lights(optics::InkModelKind::measured)},
      {&out.measured_gel, optics::InkModelKind::measured, {"red-gel", "green-gel", "blue-gel"}},
  };
  std::vector<std::function<Status()>> jobs;
  for (const Run& run : runs) {
    jobs.emplace_back([&print, thresholds, run]() -> Status {
      auto light_map = optics::light_map(run.lights);
      if (!light_map) return light_map.error();
      auto verdict = optics::verify_print(print, *light_map, run.model, thresholds);
      if (!verdict) return verdict.error();
      *run.verdict = std::move(verdict).value();
      return ok();
    });
  }
  return jobs;
}

Result<Verdicts> verify_all(const cv::Mat& cmy, const std::vector<optics::LayerSpec>& layers,
                            const optics::Thresholds& thresholds) {
  auto prepared = prepare_verification(cmy, layers);
  if (!prepared) return prepared.error();
  Verdicts out;
  // Two sets at a time: a set's reveals use every core, but its mask figures and SSIM run on
  // one, which leaves the other core to the next set.
  if (Status s = parallel::run_tasks(verification_jobs(*prepared, thresholds, out), 2); !s) return s.error();
  return out;
}

}  // namespace ae::app

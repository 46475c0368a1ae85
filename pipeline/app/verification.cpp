// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/app/verification.h"

#include "common/parallel/parallel_for.h"
#include "optics/light.h"
#include "pipeline/recipe/recipe.h"

namespace ae::app {

optics::Thresholds default_thresholds() {
  const recipe::VerifyRecipe defaults;
  return {defaults.min_iou, defaults.max_leak};
}

optics::InkModelKind default_model() { return recipe::VerifyRecipe{}.model; }

const optics::LightSet& judging_set(optics::InkModelKind model, const optics::LightSet& lights) {
  static const optics::LightSet ideal = [] {
    auto set = optics::builtin_light_set("ideal");
    return set ? std::move(set).value() : optics::LightSet{};  // built in: cannot fail
  }();
  return model == optics::InkModelKind::ideal ? ideal : lights;
}

std::string describe_judging(optics::InkModelKind model, const optics::LightSet& lights) {
  if (model == optics::InkModelKind::ideal) return "ideal model under the ideal block filters";
  return "measured model under " + lights.name + (lights.label.empty() ? "" : ": " + lights.label);
}

Result<optics::Verdict> verify_under(const cv::Mat& cmy, const std::vector<optics::LayerSpec>& layers,
                                     optics::InkModelKind model, const optics::LightSet& lights,
                                     const optics::Thresholds& thresholds) {
  optics::VerifyOptions options;
  options.model = optics::sheet_model(lights);  // the ideal model ignores it
  return optics::verify_print(cmy, layers, judging_set(model, lights).by_primary, model, thresholds, options);
}

Result<optics::PreparedPrint> prepare_verification(const cv::Mat& cmy, const std::vector<optics::LayerSpec>& layers,
                                                   const optics::LightSet& lights) {
  optics::VerifyOptions options;
  options.model = optics::sheet_model(lights);
  options.keep_revealed = false;  // only the figures go into the report
  return optics::prepare_print(cmy, layers, options);
}

std::vector<std::function<Status()>> verification_jobs(const optics::PreparedPrint& print,
                                                       const optics::LightSet& lights,
                                                       const optics::Thresholds& thresholds, Verdicts& out) {
  out.lights = lights;
  struct Run {
    optics::Verdict* verdict;
    optics::InkModelKind model;
  };
  const Run runs[] = {{&out.measured, optics::InkModelKind::measured}, {&out.ideal, optics::InkModelKind::ideal}};
  std::vector<std::function<Status()>> jobs;
  for (const Run& run : runs) {
    jobs.emplace_back([&print, &lights, thresholds, run]() -> Status {
      auto verdict = optics::verify_print(print, judging_set(run.model, lights).by_primary, run.model, thresholds);
      if (!verdict) return verdict.error();
      *run.verdict = std::move(verdict).value();
      return ok();
    });
  }
  return jobs;
}

Result<Verdicts> verify_all(const cv::Mat& cmy, const std::vector<optics::LayerSpec>& layers,
                            const optics::LightSet& lights, const optics::Thresholds& thresholds) {
  auto prepared = prepare_verification(cmy, layers, lights);
  if (!prepared) return prepared.error();
  Verdicts out;
  // Both at once: a set's reveals use every core, but its mask figures and SSIM run on one,
  // which leaves the other core to the other set.
  if (Status s = parallel::run_tasks(verification_jobs(*prepared, lights, thresholds, out), 2); !s) return s.error();
  return out;
}

}  // namespace ae::app

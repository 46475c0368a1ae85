// SPDX-License-Identifier: GPL-2.0-or-later
// bench_render: the atlas pelvis scene (bones, muscles, vessels; ~370 k triangles) rendered as an
// A4 300 dpi print (2480 x 3508, supersample 2) in the anterior orthographic view.
//
//   bench_render [--backend gl|cpu] [--width W --height H] [--supersample S] [--repeat N]
//                [--async-warm-up] [--out DIR]
// --async-warm-up calls render::warm_up_gl_async() before loading the meshes, as a print command can.
//
// Reports the cold first call (as one print command does it), then seconds per layer and in total
// (best of N repeats, warm). Wall and process CPU time: on a loaded machine compare CPU time. LP_NUM_THREADS defaults to 2 here (the print target's budget), GALLIUM_DRIVER to llvmpipe.
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "pipeline/camera/camera.h"
#include "pipeline/mesh/layer_files.h"
#include "pipeline/mesh/load_meshes.h"
#include "pipeline/render/brighten.h"
#include "pipeline/render/composite.h"
#include "pipeline/render/render_layers.h"
#include "tests/support/paths.h"

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// Process CPU time (all threads, including llvmpipe's), seconds: on a shared, loaded machine this is
/// the figure to compare; wall time = CPU time / cores only on an idle one.
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// CPU time of the calling thread: the part of the work that cannot spread over llvmpipe's threads.
double main_thread_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// Wall time on an idle machine, estimated from CPU times: the calling thread's work is serial,
/// the rest (llvmpipe's rasteriser threads) spreads over `threads` cores.
double idle_estimate(double cpu, double main, int threads) { return main + (cpu - main) / std::max(1, threads); }

struct Timing {
  double wall = 1e30, cpu = 1e30, main = 1e30;
  void keep_best(double w, double c, double m) {
    if (c < cpu) wall = w, cpu = c, main = m;
  }
};

struct LayerDef {
  const char* name;
  std::vector<std::string> patterns;
};

}  // namespace

int main(int argc, char** argv) {
  setenv("LP_NUM_THREADS", "2", 0);
  setenv("GALLIUM_DRIVER", "llvmpipe", 0);
  setenv("MESA_SHADER_CACHE_DISABLE", "true", 0);

  ae::render::RenderOptions options;
  options.width = 2480;
  options.height = 3508;
  int repeat = 3;
  std::string out_dir;
  bool async_warm_up = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--backend" && has_value) {
      options.backend = std::string(argv[++i]) == "cpu" ? ae::render::RenderOptions::Backend::cpu
                                                       : ae::render::RenderOptions::Backend::gl;
    } else if (a == "--width" && has_value) {
      options.width = std::atoi(argv[++i]);
    } else if (a == "--height" && has_value) {
      options.height = std::atoi(argv[++i]);
    } else if (a == "--supersample" && has_value) {
      options.supersample = std::atoi(argv[++i]);
    } else if (a == "--repeat" && has_value) {
      repeat = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--async-warm-up") {
      async_warm_up = true;
    } else if (a == "--out" && has_value) {
      out_dir = argv[++i];
    } else {
      std::fprintf(stderr, "usage: bench_render [--backend gl|cpu] [--width W --height H] [--supersample S] "
                           "[--repeat N] [--async-warm-up] [--out DIR]\n");
      return 2;
    }
  }

  const std::filesystem::path data = ae::test::shared_data("spl-abdominal-atlas/Data");
  if (!std::filesystem::exists(data)) {
    std::fprintf(stderr, "bench_render: atlas not found at %s (set AE_SHARED_DATA)\n", data.c_str());
    return 1;
  }
  const std::vector<LayerDef> defs = {
      {"bones", {"Model_299_Pelvis.vtk", "Model_600_Sacrum.vtk", "Model_50[1-5]_Lumbar*.vtk"}},
      {"muscles", {"*psoas*.vtk", "*iliacus*.vtk", "*gluteus*.vtk"}},
      {"vessels", {"Model_7_aorta.vtk", "Model_8_inferior_vena_cava.vtk", "*iliac_artery*.vtk", "*iliac_vein*.vtk"}},
  };

  // As the print command can: create the GL context while the meshes load.
  const auto t_start = Clock::now();
  const ae::render::GlWarmUp warm_up = async_warm_up
                                           ? ae::render::warm_up_gl_async(options.width, options.height, options.supersample)
                                           : ae::render::GlWarmUp{};
  const auto t_load = Clock::now();
  std::vector<std::vector<ae::mesh::TriMesh>> meshes;
  std::size_t triangles = 0;
  ae::mesh::Box3 box;
  for (const LayerDef& d : defs) {
    auto files = ae::mesh::expand_layer_files(d.patterns, data);
    if (!files) {
      std::fprintf(stderr, "bench_render: %s\n", files.error().message().c_str());
      return 1;
    }
    auto loaded = ae::mesh::load_meshes(*files);
    if (!loaded) {
      std::fprintf(stderr, "bench_render: %s\n", loaded.error().message().c_str());
      return 1;
    }
    for (const ae::mesh::TriMesh& m : *loaded) triangles += m.triangles.size(), box.add(ae::mesh::bounds(m));
    meshes.push_back(std::move(*loaded));
  }
  std::vector<std::vector<const ae::mesh::TriMesh*>> layers;
  for (const auto& layer : meshes) {
    layers.emplace_back();
    for (const ae::mesh::TriMesh& m : layer) layers.back().push_back(&m);
  }
  std::printf("loaded %zu layers, %zu triangles in %.3f s\n", layers.size(), triangles, seconds_since(t_load));

  ae::camera::ViewSpec spec;
  auto camera = ae::camera::fit_camera(spec, box, double(options.width) / double(options.height));
  if (!camera) {
    std::fprintf(stderr, "bench_render: %s\n", camera.error().message().c_str());
    return 1;
  }
  const int lp_threads = std::max(1, std::atoi(std::getenv("LP_NUM_THREADS")));
  const char* backend = options.backend == ae::render::RenderOptions::Backend::gl ? "gl" : "cpu";
  std::printf("backend %s, %d x %d, supersample %d, LP_NUM_THREADS=%s, %.4f mm/px\n", backend, options.width,
              options.height, options.supersample, std::getenv("LP_NUM_THREADS"), camera->mm_per_pixel(options.height));

  // Cold: what one `edutainer print` does: the first call in the process creates the GL context,
  // compiles the shaders and allocates the page-sized buffers.
  {
    const auto t0 = Clock::now();
    const double c0 = cpu_seconds(), m0 = main_thread_seconds();
    auto r = ae::render::render_layers(layers, *camera, options);
    if (!r) {
      std::fprintf(stderr, "bench_render: %s\n", r.error().message().c_str());
      return 1;
    }
    const double cpu = cpu_seconds() - c0, main = main_thread_seconds() - m0;
    std::printf("load + first render, from the start: %.3f s wall\n", seconds_since(t_start));
    std::printf("cold, first call (context, shaders, buffers, all %zu layers): %.3f s wall, %.3f s cpu "
                "(%.3f s on the calling thread; idle %d-core estimate %.3f s)\n",
                layers.size(), seconds_since(t0), cpu, main, lp_threads, idle_estimate(cpu, main, lp_threads));
  }

  for (std::size_t i = 0; i < layers.size(); ++i) {
    Timing best;
    for (int k = 0; k < repeat; ++k) {
      const auto t0 = Clock::now();
      const double c0 = cpu_seconds(), m0 = main_thread_seconds();
      auto r = ae::render::render_layers({layers[i]}, *camera, options);
      if (!r) {
        std::fprintf(stderr, "bench_render: %s\n", r.error().message().c_str());
        return 1;
      }
      best.keep_best(seconds_since(t0), cpu_seconds() - c0, main_thread_seconds() - m0);
    }
    std::size_t tris = 0;
    for (const auto* m : layers[i]) tris += m->triangles.size();
    std::printf("layer %-8s %7zu triangles: %.3f s wall, %.3f s cpu (%.3f calling thread; idle estimate %.3f s)\n",
                defs[i].name, tris, best.wall, best.cpu, best.main, idle_estimate(best.cpu, best.main, lp_threads));
  }
  Timing total;
  std::vector<ae::render::LayerImage> images;
  for (int k = 0; k < repeat; ++k) {
    const auto t0 = Clock::now();
    const double c0 = cpu_seconds(), m0 = main_thread_seconds();
    auto r = ae::render::render_layers(layers, *camera, options);
    if (!r) {
      std::fprintf(stderr, "bench_render: %s\n", r.error().message().c_str());
      return 1;
    }
    total.keep_best(seconds_since(t0), cpu_seconds() - c0, main_thread_seconds() - m0);
    images = std::move(*r);
  }
  std::printf("total, all %zu layers in one call: %.3f s wall, %.3f s cpu (%.3f calling thread; idle estimate %.3f s; "
              "best of %d)\n", layers.size(), total.wall, total.cpu, total.main,
              idle_estimate(total.cpu, total.main, lp_threads), repeat);

  // The compositing stage of a print: brighten each layer, multiply the inks, convert to RGB.
  {
    const auto t0 = Clock::now();
    const double c0 = cpu_seconds();
    std::vector<cv::Mat> coverage;
    for (const ae::render::LayerImage& img : images) coverage.push_back(ae::render::brighten(img, {}).value());
    const double t_brighten = seconds_since(t0);
    const ae::optics::Ink inks[] = {ae::optics::Ink::cyan, ae::optics::Ink::magenta, ae::optics::Ink::yellow};
    std::vector<ae::render::InkedCoverage> inked;
    for (std::size_t i = 0; i < coverage.size(); ++i) inked.push_back({&coverage[i], inks[i % 3]});
    const cv::Mat rgb = ae::render::cmy_to_rgb(ae::render::composite_cmy(inked).value()).value();
    std::printf("brighten %.3f s, composite + cmy_to_rgb %.3f s wall (%.3f s cpu in all), %d x %d\n", t_brighten,
                seconds_since(t0) - t_brighten, cpu_seconds() - c0, rgb.cols, rgb.rows);
  }

  if (!out_dir.empty()) {
    std::filesystem::create_directories(out_dir);
    for (std::size_t i = 0; i < images.size(); ++i) {
      cv::Mat d8;
      images[i].density.convertTo(d8, CV_8UC1, -255.0, 255.0);  // dark = dense
      cv::imwrite((std::filesystem::path(out_dir) / (std::string(defs[i].name) + "_density.png")).string(), d8);
      cv::imwrite((std::filesystem::path(out_dir) / (std::string(defs[i].name) + "_mask.png")).string(), images[i].mask);
    }
    // A small side-by-side preview of the layers' densities.
    std::vector<cv::Mat> small;
    for (const ae::render::LayerImage& img : images) {
      cv::Mat d8, r;
      img.density.convertTo(d8, CV_8UC1, -255.0, 255.0);
      cv::resize(d8, r, cv::Size(), 0.2, 0.2, cv::INTER_AREA);
      small.push_back(r);
    }
    cv::Mat preview;
    cv::hconcat(small, preview);
    cv::imwrite((std::filesystem::path(out_dir) / "preview.png").string(), preview);
    std::printf("wrote density and mask PNGs and preview.png to %s\n", out_dir.c_str());
  }
  return 0;
}

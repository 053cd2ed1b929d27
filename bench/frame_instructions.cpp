// A fixed amount of work for instruction counting (scripts/callgrind.sh): renders the first frame
// of configs/bench/frame.yaml N times with one model on one thread, at a given size. Instruction
// counts from callgrind are repeatable on a noisy machine where times are not.
//   frame_instructions MODEL [FRAMES=2] [WIDTH=320] [HEIGHT=180]
#include <cstdio>
#include <cstdlib>
#include <string>

#include <tbb/global_control.h>

#include "core/config/scene_loader.h"
#include "core/sky/model_registry.h"
#include "core/render/frame_plan.h"
#include "core/render/frame_renderer.h"
#include "core/scene/flight_path.h"
#include "core/shade/reference_lighting.h"

namespace sr = skyrender;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: frame_instructions MODEL [FRAMES] [WIDTH] [HEIGHT]\n");
    return 2;
  }
  const std::string model_name = argv[1];
  const int frames = argc > 2 ? std::atoi(argv[2]) : 2;
  const int width = argc > 3 ? std::atoi(argv[3]) : 320;
  const int height = argc > 4 ? std::atoi(argv[4]) : 180;
  tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
  const sr::Scene scene = sr::load_scene(std::string(SKYRENDER_SOURCE_DIR) + "/configs/bench/frame.yaml");
  const sr::Heightfield terrain = sr::make_fbm_heightfield(scene.terrain.fbm);
  const auto tracer = sr::TerrainTracer::create(terrain);
  const sr::Lighting lighting = sr::make_reference_lighting(scene.atmosphere, sr::default_cache_dir());
  sr::ModelBuildOptions build;
  build.atmosphere = scene.atmosphere;
  auto model = sr::make_model(model_name, build);
  const sr::FlightPath flight(scene.flight, scene.sun);
  sr::FrameSetup setup = sr::make_frame_setup(flight.pose(0.0), scene.camera.vertical_fov_deg, flight.sun(0.0));
  sr::FrameRenderer renderer(width, height, &terrain, tracer.get(), lighting, scene.terrain.shadows, sr::Rgb(0.1f));
  sr::FrameImage image;
  // The model's set-up (its tables read or built, the first frame's prepare) before the counted
  // frames: render() then finds the conditions prepared and counts the per-frame work alone.
  model->prepare(setup.conditions);
  double checksum = 0;
  for (int i = 0; i < frames; ++i) {
    renderer.render(setup, *model, image);
    checksum += sr::luminance(image.pixels[image.pixels.size() / 2]);
  }
  std::printf("%s %dx%d frames %d checksum %.6g\n", model_name.c_str(), width, height, frames, checksum);
  return 0;
}

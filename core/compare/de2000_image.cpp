#include "core/compare/de2000_image.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <array>
#include <filesystem>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/compare/cielab.h"
#include "core/compare/false_colour.h"

namespace skyrender {
void write_de2000_image(const std::string& path, int width, int height, const std::vector<float>& de2000) {
  const std::string ext = std::filesystem::path(path).extension().string();
  const bool exr = ext == ".exr" || ext == ".EXR";
  const int channels = exr ? 4 : 3;
  OIIO::ImageSpec spec(width, height, channels, exr ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::UINT8);
  if (exr) {
    spec.channelnames = {"R", "G", "B", "de2000"};
    spec.attribute("compression", "zip");
    spec.attribute("DateTime", "");
  }
  spec.attribute("ImageDescription", "skyrender diff: CIEDE2000 per pixel (0 black, 1 blue, 2 green, 5 yellow, 10 red, 20 white)");
  std::vector<float> pixels(static_cast<std::size_t>(width) * height * channels);
  for (std::size_t i = 0; i < de2000.size(); ++i) {
    const SrgbColour c = de2000_false_colour(de2000[i]);
    float* p = &pixels[i * channels];
    if (exr) {
      p[0] = static_cast<float>(srgb_decode(c.r));
      p[1] = static_cast<float>(srgb_decode(c.g));
      p[2] = static_cast<float>(srgb_decode(c.b));
      p[3] = std::min(de2000[i], 65504.0f);
    } else {
      p[0] = c.r;
      p[1] = c.g;
      p[2] = c.b;
    }
  }
  AtomicFile file(path);
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw RunError(path + ": no image writer for this extension: " + OIIO::geterror());
  if (!out->open(file.temp_path().string(), spec)) throw RunError(path + ": cannot open for writing: " + out->geterror());
  if (!out->write_image(OIIO::TypeDesc::FLOAT, pixels.data())) throw RunError(path + ": write failed: " + out->geterror());
  if (!out->close()) throw RunError(path + ": close failed: " + out->geterror());
  file.commit();
}

}  // namespace skyrender

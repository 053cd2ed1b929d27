#include "core/output/image_writers.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <functional>

#include "core/common/atomic_file.h"
#include "core/common/error.h"

namespace skyrender {
namespace {

void apply_metadata(OIIO::ImageSpec& spec, const Metadata& metadata, bool text_only) {
  for (const auto& m : metadata) {
    if (const auto* s = std::get_if<std::string>(&m.value)) {
      spec.attribute(m.name, *s);
    } else if (const auto* i = std::get_if<int>(&m.value)) {
      if (text_only) spec.attribute(m.name, std::to_string(*i));
      else spec.attribute(m.name, *i);
    } else if (const auto* f = std::get_if<float>(&m.value)) {
      if (text_only) spec.attribute(m.name, std::to_string(*f));
      else spec.attribute(m.name, *f);
    } else if (const auto* v = std::get_if<std::vector<float>>(&m.value)) {
      if (text_only) {
        std::string t;
        for (float x : *v) {
          if (!t.empty()) t += ' ';
          t += std::to_string(x);
        }
        spec.attribute(m.name, t);
      } else {
        spec.attribute(m.name, OIIO::TypeDesc(OIIO::TypeDesc::FLOAT, static_cast<int>(v->size())), v->data());
      }
    }
  }
}

void write_with_oiio(const std::string& path, const OIIO::ImageSpec& spec, OIIO::TypeDesc pixel_type, const void* pixels) {
  AtomicFile file(path);
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw RunError(path + ": no image writer for this format: " + OIIO::geterror());
  if (!out->open(file.temp_path().string(), spec)) throw RunError(path + ": cannot open for writing: " + out->geterror());
  if (!out->write_image(pixel_type, pixels)) throw RunError(path + ": write failed: " + out->geterror());
  if (!out->close()) throw RunError(path + ": close failed: " + out->geterror());
  file.commit();
}

float component(const Rgb& c, int i) { return i == 0 ? c.r : (i == 1 ? c.g : c.b); }

constexpr float kHalfMax = 65504.0f;

}  // namespace

void write_exr(const std::string& path, const FrameImage& image, const Metadata& metadata, const std::string& compression) {
  OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::HALF);
  spec.channelnames = {"R", "G", "B"};
  spec.attribute("compression", compression);
  // OIIO would otherwise stamp nothing time-dependent into an EXR; say what the numbers are.
  spec.attribute("skyrender:colorspace", "lin_rec709 (scene-linear Rec.709 primaries, D65)");
  // OIIO stamps the wall-clock time into "DateTime" unless one is given; an empty one keeps the
  // bytes of a frame a function of its inputs alone.
  spec.attribute("DateTime", "");
  spec.attribute("skyrender:units", "kcd/m^2");
  spec.attribute("skyrender:to_cd_m2", kExrUnit_cd_m2);
  apply_metadata(spec, metadata, false);
  if (!image.aovs.any()) {
    // The beauty alone: the default frame, its bytes unchanged by the layers' code.
    std::vector<float> scaled(image.pixels.size() * 3);
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
      const Rgb& c = image.pixels[i];
      scaled[3 * i + 0] = std::min(c.r / kExrUnit_cd_m2, kHalfMax);
      scaled[3 * i + 1] = std::min(c.g / kExrUnit_cd_m2, kHalfMax);
      scaled[3 * i + 2] = std::min(c.b / kExrUnit_cd_m2, kHalfMax);
    }
    write_with_oiio(path, spec, OIIO::TypeDesc::FLOAT, scaled.data());
    return;
  }
  // The AOV layers beside the beauty, named as OpenEXR layers ("layer.R") so that oiiotool, Nuke
  // and Blender see them as layers; half float like the beauty, except Z in float32 (half stops at
  // 65504 m, and a view along the ground sees farther). Radiance layers in the beauty's kcd m^-2,
  // clamped like it.
  const FrameAovs& a = image.aovs;
  const std::size_t n = image.pixels.size();
  struct Channel {
    std::string name;
    OIIO::TypeDesc type;
    std::function<float(std::size_t)> value;
  };
  const auto radiance = [&](const std::vector<Rgb>& v, int c) {
    return [&v, c](std::size_t i) { return std::min(component(v[i], c) / kExrUnit_cd_m2, kHalfMax); };
  };
  std::vector<Channel> channels;
  for (int c = 0; c < 3; ++c) channels.push_back({std::string(1, "RGB"[c]), OIIO::TypeDesc::HALF, radiance(image.pixels, c)});
  if (!a.depth_m.empty()) channels.push_back({"Z", OIIO::TypeDesc::FLOAT, [&](std::size_t i) { return a.depth_m[i]; }});
  const auto layer = [&](const std::string& name, const std::vector<Rgb>& v, bool is_radiance) {
    if (v.empty()) return;
    for (int c = 0; c < 3; ++c) {
      if (is_radiance) channels.push_back({name + "." + "RGB"[c], OIIO::TypeDesc::HALF, radiance(v, c)});
      else channels.push_back({name + "." + "RGB"[c], OIIO::TypeDesc::HALF, [&v, c](std::size_t i) { return component(v[i], c); }});
    }
  };
  layer("transmittance", a.transmittance, false);
  layer("inscatter", a.inscatter, true);
  layer("object", a.object, true);
  if (!a.hit.empty()) channels.push_back({"hit", OIIO::TypeDesc::HALF, [&](std::size_t i) { return static_cast<float>(a.hit[i]); }});

  spec.nchannels = static_cast<int>(channels.size());
  spec.channelnames.clear();
  spec.channelformats.clear();
  for (std::size_t c = 0; c < channels.size(); ++c) {
    spec.channelnames.push_back(channels[c].name);
    spec.channelformats.push_back(channels[c].type);
    if (channels[c].name == "Z") spec.z_channel = static_cast<int>(c);
  }
  spec.attribute("skyrender:aov_identity", "R,G,B = object * transmittance + inscatter on every pixel; sky: object 0, transmittance 0, "
                                           "inscatter the sky radiance");
  if (!a.depth_m.empty()) spec.attribute("skyrender:aov_Z", "m along the view ray to the hit, float32; +inf for sky");
  if (!a.hit.empty()) spec.attribute("skyrender:aov_hit", "0 sky, 1 terrain, 2 ground sphere");
  const std::size_t nc = channels.size();
  std::vector<float> values(n * nc);
  for (std::size_t c = 0; c < nc; ++c)
    for (std::size_t i = 0; i < n; ++i) values[i * nc + c] = channels[c].value(i);
  write_with_oiio(path, spec, OIIO::TypeDesc::FLOAT, values.data());
}

void write_png(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb8, const Metadata& metadata,
               int compression_level) {
  OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
  spec.attribute("png:compressionLevel", compression_level);
  spec.attribute("png:filter", 16);  // SUB
  spec.attribute("oiio:ColorSpace", "sRGB");
  apply_metadata(spec, metadata, true);
  write_with_oiio(path, spec, OIIO::TypeDesc::UINT8, rgb8.data());
}

FrameImage read_image(const std::string& path, Metadata* metadata) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw InputError(path + ": cannot read image: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.nchannels < 3) throw InputError(path + ": expected an RGB image, found " + std::to_string(spec.nchannels) + " channel(s)");
  FrameImage image(spec.width, spec.height);
  std::vector<float> buf(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, buf.data()))
    throw InputError(path + ": corrupt or truncated image: " + in->geterror());
  // The beauty by name (an EXR with AOV layers may store them first); otherwise the first three.
  int rgb[3] = {0, 1, 2};
  {
    const int r = spec.channelindex("R"), g = spec.channelindex("G"), b = spec.channelindex("B");
    if (r >= 0 && g >= 0 && b >= 0) rgb[0] = r, rgb[1] = g, rgb[2] = b;
  }
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    const float* p = &buf[i * spec.nchannels];
    image.pixels[i] = {p[rgb[0]], p[rgb[1]], p[rgb[2]]};
  }
  if (metadata) {
    for (const auto& a : spec.extra_attribs) metadata->push_back({a.name().string(), a.get_string()});
  }
  in->close();
  return image;
}

}  // namespace skyrender

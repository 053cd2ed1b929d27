#include "core/output/image_writers.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/half.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <map>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/output/exr_encoder.h"
#include "core/output/half_conversion.h"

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

// The channels of an EXR frame and its pixels in their file formats, interleaved (encode_exr's
// input, and OIIO's for the other compressions).
struct ExrPixels {
  std::vector<ExrChannel> channels;
  std::vector<std::uint8_t> bytes;
  Metadata notes;  // beyond the caller's metadata: what the channels mean
};

ExrPixels beauty_pixels(const FrameImage& image) {
  // Converted to half here (half_conversion.h), R, G, B of each pixel in turn as in image.pixels.
  static_assert(sizeof(Rgb) == 3 * sizeof(float), "Rgb is three packed floats");
  ExrPixels p;
  p.channels = {{"R"}, {"G"}, {"B"}};
  std::vector<std::uint16_t> bits(image.pixels.size() * 3);
  radiance_to_half(&image.pixels.data()->r, bits.size(), bits.data());
  p.bytes.resize(bits.size() * 2);
  std::memcpy(p.bytes.data(), bits.data(), p.bytes.size());
  return p;
}

// The AOV layers beside the beauty, named as OpenEXR layers ("layer.R") so that oiiotool, Nuke
// and Blender see them as layers; half float like the beauty, except Z in float32 (half stops at
// 65504 m, and a view along the ground sees farther). Radiance layers in the beauty's kcd m^-2,
// clamped like it.
ExrPixels aov_pixels(const FrameImage& image) {
  const FrameAovs& a = image.aovs;
  const std::size_t n = image.pixels.size();
  struct Channel {
    std::string name;
    const Rgb* rgb = nullptr;            // component `component` of rgb[i]; or
    int component = 0;
    const float* depth_m = nullptr;      // depth_m[i]; or
    const std::uint8_t* hit = nullptr;   // hit[i]
    bool radiance = false;               // cd m^-2 -> kcd m^-2 (as the beauty alone), clamped to half's range
    bool float32 = false;
  };
  std::vector<Channel> channels;
  const auto rgb_layer = [&](const std::string& prefix, const std::vector<Rgb>& v, bool radiance) {
    if (v.empty()) return;
    for (int c = 0; c < 3; ++c) {
      Channel ch;
      ch.name = prefix + std::string(1, "RGB"[c]);
      ch.rgb = v.data();
      ch.component = c;
      ch.radiance = radiance;
      channels.push_back(ch);
    }
  };
  rgb_layer("", image.pixels, true);
  if (!a.depth_m.empty()) {
    Channel z;
    z.name = "Z";
    z.depth_m = a.depth_m.data();
    z.float32 = true;
    channels.push_back(z);
  }
  rgb_layer("transmittance.", a.transmittance, false);
  rgb_layer("inscatter.", a.inscatter, true);
  rgb_layer("object.", a.object, true);
  if (!a.hit.empty()) {
    Channel h;
    h.name = "hit";
    h.hit = a.hit.data();
    channels.push_back(h);
  }

  ExrPixels p;
  std::size_t pixel_bytes = 0;
  for (const Channel& ch : channels) {
    p.channels.push_back({ch.name, ch.float32 ? ExrPixelType::kFloat : ExrPixelType::kHalf});
    pixel_bytes += ch.float32 ? 4 : 2;
  }
  p.notes = {{"skyrender:aov_identity", std::string("R,G,B = object * transmittance + inscatter on every pixel; sky: object 0, "
                                                    "transmittance 0, inscatter the sky radiance")}};
  if (!a.depth_m.empty()) p.notes.push_back({"skyrender:aov_Z", std::string("m along the view ray to the hit, float32; +inf for sky")});
  if (!a.hit.empty()) p.notes.push_back({"skyrender:aov_hit", std::string("0 sky, 1 terrain, 2 ground sphere")});
  p.bytes.resize(n * pixel_bytes);
  std::size_t offset = 0;
  for (const Channel& ch : channels) {
    unsigned char* out = p.bytes.data() + offset;
    for (std::size_t i = 0; i < n; ++i, out += pixel_bytes) {
      if (ch.depth_m) {
        std::memcpy(out, &ch.depth_m[i], 4);
        continue;
      }
      float v = 0.0f;
      if (ch.hit) {
        v = static_cast<float>(ch.hit[i]);
      } else {
        const Rgb& px = ch.rgb[i];
        v = ch.component == 0 ? px.r : (ch.component == 1 ? px.g : px.b);
        if (ch.radiance) v = std::min(v / kExrUnit_cd_m2, kExrHalfMax);
      }
      const std::uint16_t bits = Imath::half(v).bits();
      std::memcpy(out, &bits, 2);
    }
    offset += ch.float32 ? 4 : 2;
  }
  return p;
}

// The frame's header: what the numbers are, the caller's metadata (whose names may replace
// them), then the layers' notes; one list for both writers.
Metadata exr_metadata(const Metadata& metadata, const Metadata& notes) {
  Metadata all = {{"skyrender:colorspace", std::string("lin_rec709 (scene-linear Rec.709 primaries, D65)")},
                  {"skyrender:units", std::string("kcd/m^2")},
                  {"skyrender:to_cd_m2", kExrUnit_cd_m2}};
  all.insert(all.end(), metadata.begin(), metadata.end());
  all.insert(all.end(), notes.begin(), notes.end());
  return all;
}

// The same as the encoder's typed attributes.
std::vector<ExrAttribute> exr_attributes(const Metadata& metadata) {
  std::vector<ExrAttribute> a;
  for (const MetadataValue& m : metadata) {
    if (const auto* s = std::get_if<std::string>(&m.value)) a.push_back(exr_string(m.name, *s));
    else if (const auto* i = std::get_if<int>(&m.value)) a.push_back(exr_int(m.name, *i));
    else if (const auto* f = std::get_if<float>(&m.value)) a.push_back(exr_float(m.name, *f));
    else a.push_back(exr_floats(m.name, std::get<std::vector<float>>(m.value)));
  }
  return a;
}

// Compressions other than none, zip and zips: OIIO's writer (OpenEXR's own codecs).
void write_exr_with_oiio(const std::string& path, int width, int height, const ExrPixels& p, const Metadata& metadata,
                         const std::string& compression) {
  OIIO::ImageSpec spec(width, height, static_cast<int>(p.channels.size()), OIIO::TypeDesc::HALF);
  spec.channelnames.clear();
  spec.channelformats.clear();
  for (std::size_t c = 0; c < p.channels.size(); ++c) {
    spec.channelnames.push_back(p.channels[c].name);
    spec.channelformats.push_back(p.channels[c].type == ExrPixelType::kFloat ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::HALF);
    if (p.channels[c].name == "Z") spec.z_channel = static_cast<int>(c);
  }
  spec.attribute("compression", compression);
  // OIIO stamps the wall-clock time into "DateTime" unless one is given; an empty one keeps the
  // bytes of a frame a function of its inputs alone.
  spec.attribute("DateTime", "");
  apply_metadata(spec, exr_metadata(metadata, p.notes), false);
  // The pixels go to OIIO in the file's own packed layout (per-channel formats): its conversion of
  // a float buffer to per-channel formats costs ~0.5 s a 1280x720 frame.
  const bool mixed = std::any_of(p.channels.begin(), p.channels.end(), [](const ExrChannel& c) { return c.type != ExrPixelType::kHalf; });
  write_with_oiio(path, spec, mixed ? OIIO::TypeDesc::UNKNOWN : OIIO::TypeDesc::HALF, p.bytes.data());
}

}  // namespace

void write_exr(const std::string& path, const FrameImage& image, const Metadata& metadata, const std::string& compression, int zip_level) {
  const ExrPixels p = image.aovs.any() ? aov_pixels(image) : beauty_pixels(image);
  // none, zip and zips: our encoder (exr_encoder.h); zip and zips on rendered frames smaller and
  // cheaper than piz (docs/performance.md, "Writing"). The others: OIIO's.
  static const std::map<std::string, ExrCompression> kOwn = {
      {"none", ExrCompression::kNone}, {"zip", ExrCompression::kZip}, {"zips", ExrCompression::kZips}};
  const auto own = kOwn.find(compression);
  if (own == kOwn.end()) {
    write_exr_with_oiio(path, image.width, image.height, p, metadata, compression);
    return;
  }
  write_file_atomically(path, encode_exr(image.width, image.height, p.channels, p.bytes, exr_attributes(exr_metadata(metadata, p.notes)),
                                         own->second, zip_level));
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

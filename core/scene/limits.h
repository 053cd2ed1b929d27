#pragma once
// The ranges of every value a render can take from a scene file, a bench suite or the command
// line, in one place. The YAML loaders and the command line check the same numbers with the same
// functions, so that an override can never pass what the scene key it replaces refuses (a
// `--width 16384 --height 16384` used to pass the command line although output.width/height
// refuse that frame).
//
// The *_problem functions return what is wrong with a value ("a 16384x16384 frame exceeds ...")
// or nullopt; the caller prefixes where the value came from (FILE:LINE:COLUMN: key, or the
// option). The check_option_* functions throw that as an InputError naming the option.
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace skyrender {

// Frame size: each side, and the whole frame, so that a typo does not allocate 100 GB.
inline constexpr int kMinFrameSide_px = 1;
inline constexpr int kMaxFrameSide_px = 16384;
inline constexpr long kMaxFramePixels = 8192L * 8192L;

// Worker threads (render, bench, bake).
inline constexpr int kMinThreads = 1;
inline constexpr int kMaxThreads = 1024;

// An observer: above the ground sphere and below the top of the reference atmosphere.
inline constexpr double kMinAltitude_m = 0.0;
inline constexpr double kMaxAltitude_m = 60000.0;

// The sun: from the zenith to 30 degrees below the horizon (twilight; models refuse what they
// cannot answer).
inline constexpr double kMinSunZenith_deg = 0.0;
inline constexpr double kMaxSunZenith_deg = 120.0;

// The atmosphere's turbidity.
inline constexpr double kMinTurbidity = 1.0;
inline constexpr double kMaxTurbidity = 20.0;

// An aerial-perspective segment (`sky --length-m`): the longest chord through a 60 km shell
// around the Earth is about 1,760 km, so 10,000 km bounds every segment and still catches a typo.
inline constexpr double kMinSegmentLength_m = 0.0;
inline constexpr double kMaxSegmentLength_m = 1e7;

// "a WxH frame exceeds the limit of N pixels", or nullopt (the sides are checked separately).
std::optional<std::string> frame_size_problem(long width_px, long height_px);

// The image formats a render writes.
struct ImageFormats {
  bool exr = false;
  bool png = false;
};
// One element of a format list (the scene's output.formats, the --formats option): adds it to
// `formats`, or says what was expected.
std::optional<std::string> add_image_format(std::string_view name, ImageFormats& formats);

// The AOV layers a render adds to its EXR beside the beauty R,G,B (the scene's output.aovs, the
// --aovs option; docs/pipeline.md): depth (channel Z, float32 metres along the view ray, +inf for
// sky), transmittance, inscatter and object (X.R, X.G, X.B), hit (0 sky, 1 terrain, 2 ground sphere).
struct AovSet {
  bool depth = false;
  bool transmittance = false;
  bool inscatter = false;
  bool object = false;
  bool hit = false;
  bool any() const { return depth || transmittance || inscatter || object || hit; }
  bool operator==(const AovSet&) const = default;
};
// "depth, transmittance, inscatter, object, hit, or all"
inline constexpr const char* kAovNames = "depth, transmittance, inscatter, object, hit, or all";
// One element of an AOV list (output.aovs, --aovs): adds it to `aovs` ("all": every layer), or
// says what is wrong (not an AOV, or one already in the list).
std::optional<std::string> add_aov(std::string_view name, AovSet& aovs);

// `--frames A:B` against a sequence of `frame_count` frames: A must be a frame of the sequence
// (otherwise nothing would be rendered, silently); B beyond the end stops at the last frame.
std::optional<std::string> frame_range_problem(int first, int last, int frame_count);

// "OPTION VALUE: expected MIN..MAX[ (why)]" for a value outside [min, max] or not finite.
void check_option_range(std::string_view option, double value, double min, double max, std::string_view why = {});
void check_option_range(std::string_view option, int value, int min, int max, std::string_view why = {});

// The command-line forms. Each throws an InputError naming the option and what was expected.
// "exr,png", "png,exr", "exr", "png" or "none" (no images: only the logs, for timing).
ImageFormats parse_formats_option(std::string_view text);
// A comma-separated list of AOV names (add_aov), or "none" (no layers: overrides the scene's list).
AovSet parse_aovs_option(std::string_view text);
// "A:B" with 0 <= A < B: frames A to B-1.
std::pair<int, int> parse_frames_option(std::string_view text);
// "I/N" with 0 <= I < N.
std::pair<int, int> parse_shard_option(std::string_view text);

}  // namespace skyrender

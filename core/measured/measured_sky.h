#pragma once
// Measured sky files: real sky samples for validation and `skyrender fit-atmosphere`
// (docs/spec/cli.md, "fit-atmosphere"; the project's scans are data/measured-sky/).
//
// A CSV file. Lines starting with '#' are comments; one of them holds `sun_zenith_deg=NUMBER`
// (the sun's zenith angle at the observer, 0..120 deg like every sun of the project,
// core/scene/limits.h). The first other line is the header; every further non-blank line is a
// sample with as many comma-separated fields as the header. Columns, by name, in any order:
//   view_zenith_deg, view_azimuth_deg  required; zenith 0..90 (measured skies are above the
//                                      horizon), azimuth from the sun's azimuth, -360..720
//   Y                                  required; luminance in cd/m^2, finite and > 0 (errors are
//                                      relative to it)
//   x, y                               optional, both or neither; CIE 1931 chromaticity, 0..1
//   flags                              optional; a non-empty value leaves the row out (its other
//                                      fields are not read: a flagged row may hold anything)
//   L360, L370, ..., L830              optional, all 48 or none (kSpectrumSamples); spectral
//                                      radiance in W m^-2 sr^-1 nm^-1, finite and >= 0
// Any other column (sun_distance_deg, X, Z, ...) is allowed and ignored. A field may be padded
// with spaces; lines may end in CRLF.
//
// Every problem is an InputError with a one-line message naming the file and, where there is
// one, the line, the column (1-based character position of the field) and the column's name:
//   "scan.csv:12:40: Y: expected a finite number > 0, found '-3'"
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/spectral/spectrum.h"

namespace skyrender {

struct Chromaticity {
  double x = 0.0;
  double y = 0.0;
};

struct MeasuredSample {
  int line = 0;  // the sample's line in the file (1-based), for reports and messages
  double view_zenith_deg = 0.0;
  double view_azimuth_deg = 0.0;  // from the sun's azimuth, as in the file
  double sun_distance_deg = 0.0;  // angle between the view and the sun, from the geometry (0..180)
  double Y_cd_m2 = 0.0;
  std::optional<Chromaticity> xy;         // when the file has x,y
  std::optional<Spectrum> radiance;       // W m^-2 sr^-1 nm^-1, when the file has L360..L830
};

// A row the file's `flags` column left out.
struct FlaggedRow {
  int line = 0;
  std::string flag;  // the flags field, trimmed
};

struct MeasuredSky {
  std::string file;  // as given to the reader
  double sun_zenith_deg = 0.0;
  std::vector<MeasuredSample> samples;  // the usable rows, in file order (never empty)
  std::vector<FlaggedRow> flagged;      // the rows left out by their flags, in file order
  bool has_chromaticity = false;        // every sample has xy
  bool has_spectrum = false;            // every sample has radiance
};

// Reads and checks a measured sky file. Throws InputError (above) when it cannot be read, is
// empty, lacks `sun_zenith_deg=`, a required column or a usable row, or holds a bad value.
MeasuredSky read_measured_sky(const std::string& file);
// The same from the file's text; `file` names it in messages.
MeasuredSky parse_measured_sky(std::string_view text, const std::string& file);

// Angle in degrees (0..180) between the view (zenith, azimuth from the sun's) and the sun.
double sun_distance_deg(double view_zenith_deg, double view_azimuth_deg, double sun_zenith_deg);

// The sky without the samples closer to the sun than `exclude_deg` (sun_distance_deg <
// exclude_deg; the instrument's field of view and the aureole make them unreliable). Throws
// InputError when exclude_deg is not in 0..180, or when no sample is left (naming the file).
MeasuredSky without_sun_neighbourhood(const MeasuredSky& sky, double exclude_deg);

}  // namespace skyrender

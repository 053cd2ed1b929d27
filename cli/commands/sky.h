#pragma once
// `skyrender sky --model NAME --altitude-m H --sun-zenith-deg S [--turbidity T] [--atmosphere FILE.yaml] [--lut FILE]
//                [--directions thesis271|FILE.csv] [--length-m D] --out FILE.csv`
// Writes the sky sample file of docs/spec/reference-atmosphere.md for any model.
#include <optional>
#include <string>
#include <vector>

namespace skyrender {

struct SkyCommandOptions {
  std::string model;
  double altitude_m = 0.0;
  double sun_zenith_deg = 0.0;
  std::optional<double> turbidity;  // alone: the reference atmosphere with this turbidity (default 3)
  std::string atmosphere_file;      // an atmosphere: block (core/config/atmosphere_block.h); not with --turbidity
  std::string lut_file;
  std::string directions = "thesis271";
  std::optional<double> length_m;  // not given: sky radiance; given: aerial perspective of the first length_m
  std::string out_file;
  std::string cache_dir;
};

struct ViewDirection {
  double zenith_deg, azimuth_deg;  // azimuth from the sun's
};
// The thesis's sky map: the zenith plus rings at 10..90 deg, azimuths 0, 12, ..., 348 (271).
std::vector<ViewDirection> thesis_271_directions();
// A CSV with view_zenith_deg,view_azimuth_deg (header row, '#' comments). Throws InputError
// naming file:line.
std::vector<ViewDirection> read_directions_csv(const std::string& file);

int run_sky(const SkyCommandOptions& options);

}  // namespace skyrender

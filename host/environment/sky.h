#pragma once
// A procedural HDR sky, as an equirectangular map in the environment's convention (Z up, Cycles'
// lat-long; host/environment/map.h): a blue gradient above the horizon with a glow around a sun
// disk 1.5° in radius, and a grey ground below. Built in for `facet demo --env` and the
// benchmarks, so that neither needs a file from elsewhere.
#include <array>

#include "io/exr_image.h"

namespace facet {

struct SkyParams {
  double sun_elevation_deg = 35, sun_azimuth_deg = 60;  // azimuth atan2(y, x) of the sun
  double sun_radiance = 2000;  // at the disk's centre; the disk gives an irradiance of ~3 facing it (0.7 π r² of it)
};

// The sky's radiance in world direction d (unit).
std::array<double, 3> sky_radiance(const std::array<double, 3>& d, const SkyParams& p = {});

// width × width/2 texels of RGB at their centres (no filtering: the sun's edge is one texel wide).
Image procedural_sky(int width, const SkyParams& p = {});

}  // namespace facet

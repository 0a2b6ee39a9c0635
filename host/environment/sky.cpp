#include "environment/sky.h"

#include <algorithm>
#include <cmath>

namespace facet {

std::array<double, 3> sky_radiance(const std::array<double, 3>& d, const SkyParams& p) {
  const double se = p.sun_elevation_deg * M_PI / 180, sa = p.sun_azimuth_deg * M_PI / 180;
  const double sun[3] = {std::cos(se) * std::cos(sa), std::cos(se) * std::sin(sa), std::sin(se)};
  const double c = std::clamp(d[0] * sun[0] + d[1] * sun[1] + d[2] * sun[2], -1.0, 1.0);
  const double angle = std::acos(c);
  const double zenith[3] = {0.18, 0.36, 0.95}, horizon[3] = {1.05, 1.0, 0.95}, ground[3] = {0.16, 0.15, 0.13};
  // Above the horizon the gradient, below it the ground, blended over 2° so the map stays smooth.
  const double up = std::clamp(d[2] / std::sin(2 * M_PI / 180) * 0.5 + 0.5, 0.0, 1.0);
  const double t = std::sqrt(std::max(d[2], 0.0));
  const double glow = 1.5 * std::exp(-angle * angle / 0.06);
  const double r = 1.5 * M_PI / 180;  // the disk's radius, with a linear limb darkening to 40%
  const double disk = angle < r ? p.sun_radiance * (1 - 0.6 * (angle / r) * (angle / r)) : 0;
  const double tint[3] = {1.0, 0.93, 0.82};
  std::array<double, 3> out;
  for (int k = 0; k < 3; ++k) {
    const double sky = horizon[k] + (zenith[k] - horizon[k]) * t + glow * tint[k];
    out[k] = up * sky + (1 - up) * ground[k] * (0.6 + 0.4 * std::min(1.0, -d[2] * 4 + 1)) + disk * tint[k] * up;
  }
  return out;
}

Image procedural_sky(int width, const SkyParams& p) {
  Image img;
  img.width = width, img.height = width / 2, img.channels = {"R", "G", "B"};
  img.pixels.resize(size_t(img.width) * img.height * 3);
  for (int j = 0; j < img.height; ++j) {
    const double v = 1 - (j + 0.5) / img.height, lat = (v - 0.5) * M_PI;
    for (int i = 0; i < width; ++i) {
      const double u = (i + 0.5) / width, phi = 2 * M_PI * (0.5 - u);
      const auto L = sky_radiance({std::cos(lat) * std::cos(phi), std::cos(lat) * std::sin(phi), std::sin(lat)}, p);
      for (int k = 0; k < 3; ++k) img.pixels[(size_t(j) * width + i) * 3 + k] = float(L[k]);
    }
  }
  img.meta["facet:sky"] = "procedural: gradient, sun disk of 1.5 deg radius, ground";
  return img;
}

}  // namespace facet

// Gmsh 4.8.4's colour maps (see colormap.h): each map is a function of the position s in
// [0, 1] of a colour in the table (x = s - bias for most maps), giving 0-255 components
// truncated as Gmsh's integer casts; then the gamma (Beta), inversion and opacity.
#include "post/render/colormap.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "post/render/colormap_data.h"
#include "post/render/scene.h"

namespace geovm::post::render {

namespace {

using Rgb = std::array<int, 3>;

double clamp01(double x) { return std::clamp(x, 0., 1.); }
// Matlab's "hot" ramps: red over [0, 3/8], green over [3/8, 6/8], blue over [6/8, 1].
double hotRed(double x) { return x < 0 ? 0 : x < 3. / 8. ? 8. / 3. * x : 1; }
double hotGreen(double x) { return x < 3. / 8. ? 0 : x < 6. / 8. ? 8. / 3. * (x - 3. / 8.) : 1; }
double hotBlue(double x) { return x < 6. / 8. ? 0 : x < 1 ? 8. / 2. * (x - 6. / 8.) : 1; }
Rgb scaled(double r, double g, double b) { return {int(255. * r), int(255. * g), int(255. * b)}; }
// c0 + c1 x + c2 x^2 + c3 x^3, summed in that order (Gmsh's rounding).
double poly3(const double c[4], double x) {
  return c[0] + c[1] * x + c[2] * x * x + c[3] * x * x * x;
}

// Hue h in [0, 6) (sextants) at full saturation and value; h >= 6 gives white, as Gmsh.
Rgb fromHue(double h) {
  const int i = int(h);
  const double f = h - double(float(i)), up = 1. - (1. - f), down = 1. - f;
  switch (i) {
    case 0: return scaled(1, up, 0);
    case 1: return scaled(down, 1, 0);
    case 2: return scaled(0, 1, up);
    case 3: return scaled(0, down, 1);
    case 4: return scaled(up, 0, 1);
    case 5: return scaled(1, 0, down);
    default: return scaled(1, 1, 1);
  }
}

// Matlab's "jet" in 128 steps of x (blue, cyan, yellow, red).
Rgb jet(double x) {
  const double k = std::clamp(x * 128., 0., 128.), d = 1. / 32.;
  const double r = k <= 46 ? 0 : k >= 111 ? 1 - d * (k - 111) : k >= 78 ? 1 : d * (k - 46);
  const double g = k <= 14 || k >= 111 ? 0 : k >= 79 ? -d * (k - 111) : k <= 46 ? d * (k - 14) : 1;
  const double b = k >= 79 ? 0 : k >= 47 ? -d * (k - 79) : k <= 14 ? d * (k - 14) + 1 : 1;
  return scaled(r, g, b);
}

// Samcef's blue, green, red.
Rgb lucie(double x) {
  if (x <= 0) return {0, 0, 255};
  if (x <= 0.4) return {0, int(x * 637.5), int(255. - x * 637.5)};
  if (x <= 0.6) return {int(1275. * (x - 0.4)), 255, 0};
  if (x <= 1) return {255, int(255. - 637.5 * (x - 0.6)), 0};
  return {255, 0, 0};
}

// The rainbow, its green and yellow bands moved by the curvature c (which Gmsh nudges
// off +-0.25 to avoid a division by zero, for the rest of the table).
Rgb rainbow(double x, double& c) {
  if (x <= 0) return {0, 0, 255};
  if (x <= 0.25 + c) {
    if (c == -0.25) c = -0.26;
    return {0, int(x * (255. / (0.25 + c))), 255};
  }
  if (x <= 0.5) {
    if (c == 0.25) c = 0.26;
    return {0, 255, int(255. - (255. / (0.25 - c)) * (x - 0.25 - c))};
  }
  if (x <= 0.75 - c) {
    if (c == 0.25) c = 0.26;
    return {int((x - 0.5) * (255. / (0.25 - c))), 255, 0};
  }
  if (x <= 1) {
    if (c == -0.25) c = -0.26;
    return {255, int(255. - (255. / (0.25 + c)) * (x - 0.75 + c)), 0};
  }
  return {255, 0, 0};
}

// EMC2000: the rainbow from black to white.
Rgb emc2000(double x) {
  if (x <= 0) return {0, 0, 0};
  if (x <= 0.2) return {int(57 * (1 - 100 * (x - 0.1) * (x - 0.1))), 0, int(x * (255. / 0.2))};
  if (x <= 0.3624) return {0, int((x - 0.2) * (255. / 0.1624)), 255};
  if (x <= 0.5) return {0, 255, int(255. - (255. / 0.1376) * (x - 0.3624))};
  if (x <= 0.6376) return {int((x - 0.5) * (255. / 0.1376)), 255, 0};
  if (x <= 0.8) return {255, int(255. - (255. / 0.1624) * (x - 0.6376)), 0};
  if (x <= 1)
    return {255, int((255. / 0.2) * (x - 0.8)), int(-3187.66 * x * x + 7012.76 * x - 3570.61)};
  return {255, 255, 255};
}

// The French flag: blue, white, red.
Rgb frenchFlag(double x) {
  const double k = clamp01(x);
  const double r = k >= .75 ? 2 * (0.75 - k) + 1 : k >= .5 ? 1 : k >= .25 ? 4 * (k - 0.25) : 0;
  const double g = k <= .25   ? 1.33333 * k
                   : k <= .5  ? 0.33333 + 2.66667 * (k - 0.25)
                   : k <= .75 ? 1 - 2.66667 * (k - 0.5)
                              : 1.33333 * (1 - k);
  const double b = k <= .25 ? 2 * k + 0.5 : k <= .5 ? 1 : k <= .75 ? 4 * (0.75 - k) : 0;
  return scaled(r, g, b);
}

Rgb tabulated(const double (&t)[256][3], size_t i) {
  const double* c = t[std::min<size_t>(i, 255)];
  return scaled(c[0], c[1], c[2]);
}

// The colour at table index i (position s) of map `number`; c is the running curvature.
Rgb mapColor(int number, size_t i, double s, double bias, double& c) {
  static const double kIncandescent[3][4] = {{-0.0506169, 2.81633, -1.87033, 0.0524573},
                                             {0.0485868, -1.26109, 6.3074, -4.12498},
                                             {0.364662, 1.50814, -7.36756, 6.51847}};
  const double x = s - bias, g = clamp01(x);
  switch (number) {
    case 1: {
      const double t = (c + 1.4) * (s - (1. + bias) / 2.);
      return {int(128. + 127. * std::atan(7. * t) / 1.57),
              int(128. + 127. * (2 * std::exp(-7 * t * t) - 1)),
              int(128. + 127. * std::atan(-7. * t) / 1.57)};
    }
    case 2: return jet(x);
    case 3: return lucie(x);
    case 4: return rainbow(x, c);
    case 5: return emc2000(x);
    case 6:
      return scaled(poly3(kIncandescent[0], x), poly3(kIncandescent[1], x),
                    poly3(kIncandescent[2], x));
    case 7: return scaled(hotRed(x), hotGreen(x), hotBlue(x));
    case 8:
      return scaled(std::sqrt((2. * g + hotRed(x)) / 3.), std::sqrt((2. * g + hotGreen(x)) / 3.),
                    std::sqrt((2. * g + hotBlue(x)) / 3.));
    case 9: {
      const int v = x <= 0 ? 0 : int(255 * (1. - c) * std::min(x, 1.));
      return {v, v, v};
    }
    case 10: return frenchFlag(x);
    case 11: return fromHue(6. * s + 1.e-10);
    case 12: return fromHue(5. * s + 1.e-10);
    case 13:  // 255 (7 g + hot) / 8, in that order
      return {int(255. * (7. * g + hotBlue(x)) / 8.), int(255. * (7. * g + hotGreen(x)) / 8.),
              int(255. * (7. * g + hotRed(x)) / 8.)};
    case 14: return scaled(1, g, 1 - g);
    case 15: return scaled(g, 0.5 + g / 2., 0.4);
    case 16: return scaled(1, g, 0);
    case 17: return scaled(0, g, 0.5 + (1. - g) / 2.);
    case 18: return scaled(g, 1 - g, 1);
    case 19:
      return scaled(std::min(1., g * 1.25), std::min(1., g * 0.7812), std::min(1., g * 0.4975));
    case 20: return tabulated(kMagma, i);
    case 21: return tabulated(kInferno, i);
    case 22: return tabulated(kPlasma, i);
    case 23: return tabulated(kViridis, i);
    case 24: return tabulated(kTurbo, i);
    default: return {0, 0, 0};  // 0 (black) and unknown numbers
  }
}

}  // namespace

std::vector<uint32_t> colorMap(const ColormapParams& p) {
  const int size = p.number >= 20 && p.number <= 24 ? 256 : 255;
  std::vector<uint32_t> table(static_cast<size_t>(size));
  double c = p.curvature;
  for (int i = 0; i < size; ++i) {
    int k = i + p.rotation;  // the rotation rolls the positions round the table
    if (k < 0)
      k += size;
    else if (k > size - 1)
      k -= size;
    double s = double(k) / double(size - 1);
    if (p.swap) s = 1. - s;
    Rgb rgb = mapColor(p.number, size_t(i), s, p.bias, c);
    const double opacity = p.alphaPower != 0 ? std::pow(s != 0 ? s : 1.e-10, p.alphaPower) : 1.;
    int a = int(255. * opacity * p.alpha);
    if (p.beta != 0) {
      const double gamma = p.beta > 0 ? 1. - p.beta : 1. / (1.001 + p.beta);
      for (int& v : rgb) v = int(255. * std::pow(double(v) / 255., gamma));
    }
    if (p.invert)
      for (int& v : rgb) v = 255 - v;
    for (int& v : rgb) v = std::clamp(v, 0, 255);
    a = std::clamp(a, 0, 255);
    table[size_t(i)] = pack(rgb[0], rgb[1], rgb[2], a);
  }
  return table;
}

std::vector<uint32_t> colorMap(int number, int size) {
  ColormapParams p;
  p.number = number;
  std::vector<uint32_t> t = colorMap(p);
  if (size == int(t.size()) || size < 1) return t;
  // another size: the map sampled at the positions of `size` colours
  std::vector<uint32_t> out(static_cast<size_t>(size));
  for (size_t i = 0; i < out.size(); ++i)
    out[i] = t[size > 1 ? i * (t.size() - 1) / size_t(size - 1) : 0];
  return out;
}

}  // namespace geovm::post::render

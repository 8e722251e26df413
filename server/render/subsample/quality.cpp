#include "render/subsample/quality.h"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <vector>

namespace paprsek {
namespace {

void checkSameSize(const Image8& a, const Image8& b) {
  if (a.width != b.width || a.height != b.height)
    throw std::invalid_argument("images differ in size: " + std::to_string(a.width) + "x" +
                                std::to_string(a.height) + " and " + std::to_string(b.width) + "x" +
                                std::to_string(b.height));
}

std::vector<double> luma(const Image8& image) {
  std::vector<double> y(size_t(image.width) * size_t(image.height));
  for (size_t i = 0; i < y.size(); ++i) {
    const uint8_t* p = &image.pixels[i * 3];
    y[i] = 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
  }
  return y;
}

}  // namespace

double psnr(const Image8& a, const Image8& b) {
  checkSameSize(a, b);
  double sum = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    const double d = double(a.pixels[i]) - double(b.pixels[i]);
    sum += d * d;
  }
  if (sum == 0) return std::numeric_limits<double>::infinity();
  return 10 * std::log10(255.0 * 255.0 / (sum / double(a.pixels.size())));
}

double ssim(const Image8& a, const Image8& b) {
  checkSameSize(a, b);
  constexpr int kWindow = 8, kStep = 4;
  constexpr double c1 = (0.01 * 255) * (0.01 * 255), c2 = (0.03 * 255) * (0.03 * 255);
  const std::vector<double> ya = luma(a), yb = luma(b);
  double total = 0;
  size_t windows = 0;
  for (int y0 = 0; y0 + kWindow <= a.height; y0 += kStep)
    for (int x0 = 0; x0 + kWindow <= a.width; x0 += kStep) {
      double ma = 0, mb = 0, va = 0, vb = 0, cov = 0;
      for (int y = y0; y < y0 + kWindow; ++y)
        for (int x = x0; x < x0 + kWindow; ++x) {
          const size_t i = size_t(y) * size_t(a.width) + size_t(x);
          ma += ya[i], mb += yb[i];
          va += ya[i] * ya[i], vb += yb[i] * yb[i], cov += ya[i] * yb[i];
        }
      const double n = kWindow * kWindow;
      ma /= n, mb /= n;
      va = va / n - ma * ma, vb = vb / n - mb * mb, cov = cov / n - ma * mb;
      total += ((2 * ma * mb + c1) * (2 * cov + c2)) / ((ma * ma + mb * mb + c1) * (va + vb + c2));
      ++windows;
    }
  return windows ? total / double(windows) : 1.0;
}

double fractionWithin(const Image8& a, const Image8& b, int tolerance) {
  checkSameSize(a, b);
  size_t within = 0, pixels = a.pixels.size() / 3;
  for (size_t i = 0; i < pixels; ++i) {
    bool ok = true;
    for (size_t c = 0; c < 3; ++c)
      ok &= std::abs(int(a.pixels[i * 3 + c]) - int(b.pixels[i * 3 + c])) <= tolerance;
    within += ok;
  }
  return pixels ? double(within) / double(pixels) : 1.0;
}

}  // namespace paprsek

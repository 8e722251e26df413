#pragma once
// Image quality against the full-quality render (what the thesis did not
// measure): PSNR, SSIM and the share of pixels within a tolerance.

#include "render/texture/image.h"

namespace paprsek {

/// Peak signal-to-noise ratio over all channels, in dB (infinite when equal).
double psnr(const Image8& a, const Image8& b);
/// Mean structural similarity of the luma, over 8x8 windows every 4 pixels.
double ssim(const Image8& a, const Image8& b);
/// Fraction of pixels whose every channel differs by at most `tolerance`.
double fractionWithin(const Image8& a, const Image8& b, int tolerance);

}  // namespace paprsek

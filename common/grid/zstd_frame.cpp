#include "grid/zstd_frame.h"

#include <zstd.h>

#include <string>

#include "grid/grid_codec.h"

namespace paprsek::grid {
namespace {

constexpr int kLevel = 3;  // zstd's default: fast, and most of the gain

}  // namespace

std::vector<uint8_t> zstdCompress(std::span<const uint8_t> raw, const char* what) {
  std::vector<uint8_t> out(ZSTD_compressBound(raw.size()));
  const size_t n = ZSTD_compress(out.data(), out.size(), raw.data(), raw.size(), kLevel);
  if (ZSTD_isError(n)) throw GridCodecError(std::string(what) + ": zstd: " + ZSTD_getErrorName(n));
  out.resize(n);
  return out;
}

std::vector<uint8_t> zstdDecompress(std::span<const uint8_t> in, size_t limit, const char* what) {
  const std::string prefix = std::string(what) + ": ";
  const unsigned long long size = ZSTD_getFrameContentSize(in.data(), in.size());
  if (size == ZSTD_CONTENTSIZE_ERROR) throw GridCodecError(prefix + "not a zstd frame");
  if (size == ZSTD_CONTENTSIZE_UNKNOWN) throw GridCodecError(prefix + "zstd frame without a size");
  if (size > limit)
    throw GridCodecError(prefix + std::to_string(size) + " bytes decoded exceed the limit of " +
                         std::to_string(limit));
  std::vector<uint8_t> out(size);
  const size_t n = ZSTD_decompress(out.data(), out.size(), in.data(), in.size());
  if (ZSTD_isError(n) || n != size)
    throw GridCodecError(prefix +
                         "zstd: " + (ZSTD_isError(n) ? ZSTD_getErrorName(n) : "short frame"));
  return out;
}

}  // namespace paprsek::grid

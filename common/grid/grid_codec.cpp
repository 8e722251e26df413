#include "grid/grid_codec.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>

#include "grid/canonical_order.h"
#include "grid/cell_geometry.h"
#include "grid/parallel_pair.h"
#include "grid/sample_prediction.h"
#include "grid/traced_prediction.h"
#include "grid/validate.h"
#include "grid/zstd_frame.h"

namespace paprsek::grid {
namespace {

constexpr uint8_t kMagic[4] = {'P', 'G', 'R', 'D'};
// 2: samples predicted; 3: traced pixels too; 4: textured samples' depth.
constexpr uint8_t kVersion = 4;
uint16_t toFixed(float c) { return uint16_t(std::lround(quantizeChannel(c) * kFixedScale)); }
float fromFixed(uint16_t v) { return float(v) / kFixedScale; }

class Writer {
 public:
  void u8(uint8_t v) { out_.push_back(v); }
  void u16(uint16_t v) { u8(uint8_t(v)), u8(uint8_t(v >> 8)); }
  void u32(uint32_t v) { u16(uint16_t(v)), u16(uint16_t(v >> 16)); }
  void varint(uint64_t v) {
    for (; v >= 0x80; v >>= 7) u8(uint8_t(v | 0x80));
    u8(uint8_t(v));
  }
  void signedDelta(int64_t d) { varint(uint64_t(d) << 1 ^ uint64_t(d >> 63)); }  // zigzag
  void bytes(const std::vector<uint8_t>& b) { out_.insert(out_.end(), b.begin(), b.end()); }
  std::vector<uint8_t>& data() { return out_; }

 private:
  std::vector<uint8_t> out_;
};

class Reader {
 public:
  explicit Reader(std::span<const uint8_t> in) : in_(in) {}
  uint8_t u8() {
    if (at_ == in_.size()) truncated("a byte");
    return in_[at_++];
  }
  uint16_t u16() { return uint16_t(u8() | u8() << 8); }
  uint32_t u32() { return uint32_t(u16()) | uint32_t(u16()) << 16; }
  uint64_t varint() {
    uint64_t v = 0;
    for (int shift = 0; shift < 42; shift += 7) {  // 42 bits hold every value the grid has
      const uint8_t b = u8();
      v |= uint64_t(b & 0x7f) << shift;
      if (!(b & 0x80)) return v;
    }
    tooLong();
  }
  int64_t signedDelta() { return unzigzag(varint()); }
  /// n of them into out[0], out[stride], ...: unchecked while a longest
  /// number still fits.
  void signedDeltas(size_t n, int64_t* out, size_t stride) {
    constexpr size_t kLongest = 6;  // 42 bits, 7 a byte
    const uint8_t* p = in_.data() + at_;
    size_t k = 0;
    for (; k < n && size_t(in_.data() + in_.size() - p) >= kLongest; ++k) {
      uint64_t v = 0;
      for (int shift = 0;; shift += 7) {
        const uint8_t b = *p++;
        v |= uint64_t(b & 0x7f) << shift;
        if (!(b & 0x80)) break;
        if (shift == 7 * (kLongest - 1)) tooLong();
      }
      out[k * stride] = unzigzag(v);
    }
    at_ = size_t(p - in_.data());
    for (; k < n; ++k) out[k * stride] = signedDelta();
  }
  void bytes(size_t n, std::vector<uint8_t>& out) {
    if (in_.size() - at_ < n) truncated(std::to_string(n) + " pixel bytes");
    out.assign(in_.begin() + ptrdiff_t(at_), in_.begin() + ptrdiff_t(at_ + n));
    at_ += n;
  }
  size_t left() const { return in_.size() - at_; }

 private:
  static int64_t unzigzag(uint64_t v) { return int64_t(v >> 1) ^ -int64_t(v & 1); }
  [[noreturn]] static void tooLong() {
    throw GridCodecError("grid: a variable-length number is too long");
  }
  // The message is made only on failure: u8() runs for every byte.
  [[noreturn]] void truncated(const std::string& what) const {
    throw GridCodecError("grid: truncated at byte " + std::to_string(at_) + ", expected " + what);
  }
  std::span<const uint8_t> in_;
  size_t at_ = 0;
};

constexpr int64_t kMaxFixedColor = 0xffff;
constexpr int64_t kMaxFixedCoordinate = 16383 * 65536ll;

/// One value per sample (zero where absent), as the wire codes it.
template <class Get>
std::vector<int64_t> valuesOf(const std::vector<Sample>& samples, Get get) {
  std::vector<int64_t> values(samples.size(), 0);
  for (size_t i = 0; i < samples.size(); ++i) values[i] = get(samples[i]);
  return values;
}

void writeValues(Writer& w, const SamplePrediction& prediction, std::vector<int64_t> values) {
  prediction.walk(values,
                  [&](size_t i, int64_t predicted) { w.signedDelta(values[i] - predicted); });
}

/// A coded field, for its range check and its errors.
struct Field {
  const char* what;
  int64_t lo, hi;
};

/// N fields' values, sample by sample (left unset where a sample has none:
/// nothing reads them). Within 32 bits: colours are 16, coordinates 31
/// with sign.
using Rows = std::unique_ptr<int32_t[]>;
using Deltas = std::unique_ptr<int64_t[]>;

/// N fields of `count` samples, on the wire one field after another, each
/// value as its delta from the prediction; kept sample by sample.
template <size_t N>
Deltas readDeltas(Reader& r, size_t count) {
  auto deltas = std::make_unique_for_overwrite<int64_t[]>(N * count);
  for (size_t f = 0; f < N; ++f) r.signedDeltas(count, deltas.get() + f, N);
  return deltas;
}

/// N fields' values from their deltas (readDeltas), the predictions walked
/// once for all N.
template <size_t N>
Rows walkFields(const SamplePrediction& prediction, const int64_t* deltas,
                const std::array<Field, N>& fields) {
  Rows rows = std::make_unique_for_overwrite<int32_t[]>(prediction.sampleCount() * N);
  const int64_t* d = deltas;
  prediction.walk<N>(rows.get(), [&](size_t i, const std::array<int64_t, N>& predicted) {
    bool outside = false;
    for (size_t f = 0; f < N; ++f) {
      const int64_t v = predicted[f] + d[f];
      outside |= v < fields[f].lo || v > fields[f].hi;
      rows[i * N + f] = int32_t(v);
    }
    if (outside) [[unlikely]]
      for (size_t f = 0; f < N; ++f)
        if (const int64_t v = predicted[f] + d[f]; v < fields[f].lo || v > fields[f].hi)
          throw GridCodecError(std::string("grid: ") + fields[f].what + " of sample " +
                               std::to_string(i) + " is out of range");
    d += N;
  });
  return rows;
}

constexpr float Rgb::*kChannels[3] = {&Rgb::r, &Rgb::g, &Rgb::b};

void writeColors(Writer& w, const SamplePrediction& prediction, const std::vector<Sample>& samples,
                 Rgb Sample::*field) {
  for (float Rgb::*channel : kChannels)
    writeValues(w, prediction,
                valuesOf(samples, [&](const Sample& s) { return toFixed(s.*field.*channel); }));
}

constexpr Field kColor{"a colour", 0, kMaxFixedColor};

/// What follows the structure on the wire, read but not yet predicted.
struct SampleSection {
  Deltas colors;               // 3 per sample
  std::vector<bool> textured;  // per sample
  size_t texturedCount = 0;
  Deltas texturing;  // 10 per textured sample
};

SampleSection readSampleSection(Reader& r, size_t samples) {
  SampleSection s;
  s.colors = readDeltas<3>(r, samples);
  std::vector<uint8_t> flags;
  r.bytes((samples + 7) / 8, flags);
  s.textured.resize(samples);
  for (size_t i = 0; i < samples; ++i) {
    s.textured[i] = flags[i / 8] & (1u << (i % 8));
    s.texturedCount += s.textured[i];
  }
  s.texturing = readDeltas<10>(r, s.texturedCount);
  return s;
}

void decodeColors(const std::vector<Predictor>& predictors, const SampleSection& section,
                  std::vector<Sample>& samples) {
  const SamplePrediction everyOne(predictors, std::vector<bool>(samples.size(), true));
  const auto c = walkFields<3>(everyOne, section.colors.get(), {kColor, kColor, kColor});
  for (size_t i = 0; i < samples.size(); ++i)
    samples[i].color = {fromFixed(uint16_t(c[i * 3])), fromFixed(uint16_t(c[i * 3 + 1])),
                        fromFixed(uint16_t(c[i * 3 + 2]))};
}

/// The textured samples' texture, coordinates, modulating and additive
/// colours (a grid without textured samples carries none of them).
void decodeTexturing(const std::vector<Predictor>& predictors, const SampleSection& section,
                     std::vector<Sample>& samples) {
  if (section.texturedCount == 0) return;
  const std::vector<bool>& textured = section.textured;
  const SamplePrediction texturedOnly(predictors, textured);
  constexpr Field kCoordinate{"a texture coordinate", -kMaxFixedCoordinate, kMaxFixedCoordinate};
  const auto t = walkFields<10>(
      texturedOnly, section.texturing.get(),
      {Field{"the texture index", 0, 0x7fffffff}, kCoordinate, kCoordinate,
       Field{"a depth", 1, kMaxFixedCoordinate}, kColor, kColor, kColor, kColor, kColor, kColor});
  const auto color = [](const int32_t* c) {
    return Rgb{fromFixed(uint16_t(c[0])), fromFixed(uint16_t(c[1])), fromFixed(uint16_t(c[2]))};
  };
  for (size_t i = 0; i < samples.size(); ++i) {
    if (!textured[i]) continue;
    const int32_t* v = &t[i * 10];
    Sample& s = samples[i];
    s.texture = v[0];
    s.u = float(v[1]) / kCoordinateScale;
    s.v = float(v[2]) / kCoordinateScale;
    s.depth = float(v[3]) / kCoordinateScale;
    s.modulate = color(v + 4);
    s.add = color(v + 7);
  }
}

}  // namespace

std::vector<uint8_t> encodeGrid(const GridFrame& g) {
  if (auto error = validate(g)) throw GridCodecError("grid: " + *error);
  Writer w;
  for (uint8_t b : kMagic) w.u8(b);
  w.u8(kVersion);
  w.u16(uint16_t(g.width)), w.u16(uint16_t(g.height)), w.u8(uint8_t(g.scale));
  w.u16(uint16_t(g.baseWidth)), w.u16(uint16_t(g.baseHeight)), w.u8(uint8_t(g.depth));
  w.u32(uint32_t(g.samples.size())), w.u32(uint32_t(g.cells.size()));
  w.u32(uint32_t(g.tracedPixels.size()));
  const std::optional<std::vector<Predictor>> predictors = canonicalPredictors(g);
  if (!predictors) throw GridCodecError("grid: samples are not in canonical order");
  const std::vector<uint8_t> structure = encodeStructure(g);
  w.u32(uint32_t(structure.size()));
  w.bytes(structure);
  std::vector<bool> all(g.samples.size(), true), textured(g.samples.size());
  for (size_t i = 0; i < g.samples.size(); ++i) textured[i] = g.samples[i].texture >= 0;
  const SamplePrediction everyOne(*predictors, all), texturedOnly(*predictors, textured);
  writeColors(w, everyOne, g.samples, &Sample::color);
  std::vector<uint8_t> flags((g.samples.size() + 7) / 8, 0);
  for (size_t i = 0; i < g.samples.size(); ++i)
    if (textured[i]) flags[i / 8] |= uint8_t(1u << (i % 8));
  w.bytes(flags);
  writeValues(w, texturedOnly, valuesOf(g.samples, [](const Sample& s) { return s.texture; }));
  writeValues(w, texturedOnly,
              valuesOf(g.samples, [](const Sample& s) { return coordinateToFixed(s.u); }));
  writeValues(w, texturedOnly,
              valuesOf(g.samples, [](const Sample& s) { return coordinateToFixed(s.v); }));
  writeValues(w, texturedOnly,
              valuesOf(g.samples, [](const Sample& s) { return coordinateToFixed(s.depth); }));
  writeColors(w, texturedOnly, g.samples, &Sample::modulate);
  writeColors(w, texturedOnly, g.samples, &Sample::add);
  w.bytes(tracedResiduals(g));
  return zstdCompress(w.data(), "grid");
}

GridFrame decodeGrid(std::span<const uint8_t> bytes, ParallelPair& pair) {
  const std::vector<uint8_t> raw = zstdDecompress(bytes, kMaxDecodedGridBytes, "grid");
  Reader r(raw);
  for (uint8_t b : kMagic)
    if (r.u8() != b) throw GridCodecError("grid: bad magic");
  if (uint8_t v = r.u8(); v != kVersion)
    throw GridCodecError("grid: version " + std::to_string(v) + ", expected " +
                         std::to_string(kVersion));
  GridFrame g;
  g.width = r.u16(), g.height = r.u16(), g.scale = r.u8();
  g.baseWidth = r.u16(), g.baseHeight = r.u16(), g.depth = r.u8();
  const uint32_t samples = r.u32(), cells = r.u32(), traced = r.u32();
  // Every count is bounded by the bytes left, so nothing below allocates
  // more than the input can describe.
  if (samples > r.left() || cells > r.left() * 8 || traced > r.left())
    throw GridCodecError("grid: counts exceed the data");
  if (g.baseWidth < 1 || g.baseHeight < 1 || g.depth > kMaxDepth ||
      size_t(g.baseWidth) * size_t(g.baseHeight) > cells)
    throw GridCodecError("grid: base grid " + std::to_string(g.baseWidth) + "x" +
                         std::to_string(g.baseHeight) + " depth " + std::to_string(g.depth) +
                         " does not fit " + std::to_string(cells) + " cells");
  std::vector<uint8_t> structure;
  r.bytes(r.u32(), structure);
  // The structure and the samples' values follow one another on the wire
  // but are decoded apart: each half of the decode is two parts that run
  // at once when `pair` lends a thread.
  std::vector<Predictor> predictors;
  SampleSection section;
  runBoth(
      pair,
      [&] {
        const size_t made = decodeStructure(structure, g, cells, &predictors);  // canonical corners
        if (made != samples || g.cells.size() != cells)
          throw GridCodecError("grid: " + std::to_string(samples) + " samples and " +
                               std::to_string(cells) + " cells announced, the structure makes " +
                               std::to_string(made) + " and " + std::to_string(g.cells.size()));
      },
      [&] {
        section = readSampleSection(r, samples);
        r.bytes(traced, g.tracedPixels);
        if (r.left() != 0)
          throw GridCodecError("grid: " + std::to_string(r.left()) + " bytes left over");
      });
  g.samples.resize(samples);
  // The traced pixels are restored from the colours beside the texturing
  // and the validation: decodeStructure made cells that tile the grid with
  // corners among the samples, so only the pixels' count is left to check.
  runBoth(
      pair,
      [&] {
        decodeColors(predictors, section, g.samples);
        if (tracedPixelBytes(g) == g.tracedPixels.size()) restoreTracedPixels(g);
      },
      [&] {
        decodeTexturing(predictors, section, g.samples);
        if (auto error = validate(g)) throw GridCodecError("grid: " + *error);
      });
  return g;
}

}  // namespace paprsek::grid

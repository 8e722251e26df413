#include "probe/report.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "protocol/stats.h"

namespace paprsek::probe {
namespace {

using nlohmann::json;

const char* kindName(proto::FrameKind k) {
  switch (k) {
    case proto::FrameKind::Draft:
      return "draft";
    case proto::FrameKind::Refined:
      return "refined";
    case proto::FrameKind::AntiAliased:
      return "anti_aliased";
  }
  return "?";
}

json valueJson(const proto::Value& v) {
  return std::visit([](auto x) { return json(x); }, v);
}

json spread(const std::vector<double>& v) {
  if (v.empty()) return json{{"count", 0}};
  double mean = std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
  return {{"count", v.size()},        {"mean", mean},
          {"p50", percentile(v, 50)}, {"p95", percentile(v, 95)},
          {"p99", percentile(v, 99)}, {"max", *std::max_element(v.begin(), v.end())}};
}

json frameJson(const FrameRecord& f) {
  json stats = json::object();
  for (const auto& e : f.stats) stats[proto::statName(e.key)] = valueJson(e.value);
  return {{"index", f.index},
          {"number", f.info.number},
          {"kind", kindName(f.info.kind)},
          {"mode", f.grid ? "grid" : "jpeg"},
          {"camera_sequence", f.info.cameraSequence},
          {"settings_sequence", f.info.settingsSequence},
          {"scene", f.info.sceneIndex},
          {"width", f.info.width},
          {"height", f.info.height},
          {"animation_time", f.info.animationTime},
          {"bytes", f.wireBytes},
          {"received_ms", double(f.receivedUs) / 1000.0},
          {"render_ms", f.info.renderMs},
          {"encode_ms", f.info.encodeMs},
          {"latency_ms", f.latencyMs ? json(*f.latencyMs) : json()},
          {"stats", stats}};
}

}  // namespace

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  size_t rank = size_t(std::ceil(p / 100.0 * double(values.size())));
  return values[std::clamp<size_t>(rank, 1, values.size()) - 1];
}

void Report::add(const ReceivedFrame& f) {
  FrameRecord r{frames_.size(), f.info, f.grid, f.wireBytes, f.receivedUs, f.latencyMs, {}};
  if (f.stats) r.stats = f.stats->entries;
  frames_.push_back(std::move(r));
}

json Report::summary() const {
  std::vector<double> latency, bytes, render, encode, jpegBytes, gridBytes;
  json kinds = {{"draft", 0}, {"refined", 0}, {"anti_aliased", 0}};
  for (const FrameRecord& f : frames_) {
    if (f.latencyMs) latency.push_back(*f.latencyMs);
    bytes.push_back(double(f.wireBytes));
    (f.grid ? gridBytes : jpegBytes).push_back(double(f.wireBytes));
    render.push_back(f.info.renderMs);
    encode.push_back(f.info.encodeMs);
    kinds[kindName(f.info.kind)] = kinds[kindName(f.info.kind)].get<int>() + 1;
  }
  double fps = 0;
  if (frames_.size() >= 2) {
    double span = double(frames_.back().receivedUs - frames_.front().receivedUs) / 1e6;
    if (span > 0) fps = double(frames_.size() - 1) / span;
  }
  return {{"frames", frames_.size()},
          {"seconds", elapsed_},
          {"fps", fps},
          {"by_kind", kinds},
          {"latency_ms", spread(latency)},
          {"bytes_per_frame", spread(bytes)},
          {"bytes_by_mode", {{"jpeg", spread(jpegBytes)}, {"grid", spread(gridBytes)}}},
          {"asset_bytes", assetBytes_},
          {"render_ms", spread(render)},
          {"encode_ms", spread(encode)},
          {"reconnects", reconnects_}};
}

json Report::toJson(bool withFrames) const {
  json out = summary();
  if (welcome_) {
    json scenes = json::array();
    for (const auto& s : welcome_->scenes) scenes.push_back(s.name);
    out["server"] = {{"name", welcome_->serverName},
                     {"version", welcome_->version},
                     {"frames_in_flight", welcome_->framesInFlight},
                     {"current_scene", welcome_->currentScene},
                     {"scenes", scenes}};
  }
  out["error"] = error_;
  if (withFrames) {
    out["frame_list"] = json::array();
    for (const FrameRecord& f : frames_) out["frame_list"].push_back(frameJson(f));
  }
  return out;
}

std::string Report::toText() const {
  json s = summary();
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(2);
  auto line = [&](const char* name, const json& v, const char* unit) {
    if (v["count"].get<int>() == 0) return;
    out << name << ": mean " << v["mean"].get<double>() << unit << ", p50 "
        << v["p50"].get<double>() << ", p95 " << v["p95"].get<double>() << ", max "
        << v["max"].get<double>() << "\n";
  };
  out << "frames: " << frames_.size() << " in " << elapsed_ << " s, " << s["fps"].get<double>()
      << " frames/s (draft " << s["by_kind"]["draft"] << ", refined " << s["by_kind"]["refined"]
      << ", anti-aliased " << s["by_kind"]["anti_aliased"] << ")\n";
  line("latency", s["latency_ms"], " ms");
  line("bytes/frame", s["bytes_per_frame"], "");
  line("bytes/frame jpeg", s["bytes_by_mode"]["jpeg"], "");
  line("bytes/frame grid", s["bytes_by_mode"]["grid"], "");
  if (assetBytes_ > 0) out << "scene assets: " << assetBytes_ << " bytes\n";
  line("render", s["render_ms"], " ms");
  line("encode", s["encode_ms"], " ms");
  if (reconnects_ > 0) out << "reconnects: " << reconnects_ << "\n";
  if (!error_.is_null()) out << "error: " << error_.dump() << "\n";
  return out.str();
}

}  // namespace paprsek::probe

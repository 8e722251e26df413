#include "probe/camera_script.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace paprsek::probe {
namespace {

proto::Vec3f parseVec(const std::string& text, const std::string& what) {
  proto::Vec3f v{};
  char c1 = 0, c2 = 0;
  std::istringstream in(text);
  if (!(in >> v[0] >> c1 >> v[1] >> c2 >> v[2]) || c1 != ',' || c2 != ',' || !in.eof())
    throw std::invalid_argument(what + ": expected X,Y,Z, got '" + text + "'");
  return v;
}

double parseSeconds(std::istringstream& in, const std::string& command) {
  double s = 0;
  if (!(in >> s) || !(s >= 0) || !std::isfinite(s))
    throw std::invalid_argument(command + ": expected a duration in seconds");
  return s;
}

ScriptStep parseLine(const std::string& command, std::istringstream& in) {
  ScriptStep step;
  std::string word;
  if (command == "still") {
    step.seconds = parseSeconds(in, command);
  } else if (command == "orbit") {
    step.kind = ScriptStep::Kind::Orbit;
    step.seconds = parseSeconds(in, command);
    step.period = step.seconds;
    while (in >> word) {
      if (word.rfind("period=", 0) != 0)
        throw std::invalid_argument("orbit: unknown '" + word + "'");
      step.period = std::stod(word.substr(7));
      if (!(step.period > 0)) throw std::invalid_argument("orbit: period must be positive");
    }
  } else if (command == "fly") {
    step.kind = ScriptStep::Kind::Fly;
    step.seconds = parseSeconds(in, command);
    bool hasTo = false;
    while (in >> word) {
      if (word.rfind("to=", 0) == 0) {
        step.to = parseVec(word.substr(3), "fly to"), hasTo = true;
      } else if (word.rfind("look=", 0) == 0) {
        step.look = parseVec(word.substr(5), "fly look"), step.hasLook = true;
      } else {
        throw std::invalid_argument("fly: unknown '" + word + "'");
      }
    }
    if (!hasTo) throw std::invalid_argument("fly: needs to=X,Y,Z");
  } else if (command == "set") {
    step.kind = ScriptStep::Kind::Set;
    if (!(in >> word)) throw std::invalid_argument("set: expected NAME=VALUE");
    step.setting = proto::parseSettingText(word);
  } else if (command == "scene") {
    step.kind = ScriptStep::Kind::Scene;
    if (!(in >> step.scene)) throw std::invalid_argument("scene: expected a scene name");
  } else {
    throw std::invalid_argument("unknown step '" + command + "'");
  }
  if (in >> word) throw std::invalid_argument(command + ": unexpected '" + word + "'");
  return step;
}

bool instant(const ScriptStep& s) {
  return s.kind == ScriptStep::Kind::Set || s.kind == ScriptStep::Kind::Scene;
}

}  // namespace

std::vector<ScriptStep> parseScript(std::string_view text) {
  std::vector<ScriptStep> steps;
  std::istringstream lines{std::string(text)};
  int number = 0;
  for (std::string line; std::getline(lines, line);) {
    ++number;
    line = line.substr(0, line.find('#'));
    std::istringstream in(line);
    std::string command;
    if (!(in >> command)) continue;
    try {
      steps.push_back(parseLine(command, in));
    } catch (const std::exception& e) {
      throw std::invalid_argument("script line " + std::to_string(number) + ": " + e.what());
    }
  }
  return steps;
}

ScriptRunner::ScriptRunner(std::vector<ScriptStep> steps, Pose start)
    : steps_(std::move(steps)), start_(start) {}

Pose ScriptRunner::poseIn(const ScriptStep& step, double local) const {
  Pose p = start_;
  if (step.kind == ScriptStep::Kind::Orbit) {
    if (step.hasLook) p.target = step.look;
    double dx = p.eye[0] - p.target[0], dz = p.eye[2] - p.target[2];
    double radius = std::hypot(dx, dz);
    double angle = std::atan2(dz, dx) + 2 * std::numbers::pi * local / step.period;
    p.eye[0] = p.target[0] + float(radius * std::cos(angle));
    p.eye[2] = p.target[2] + float(radius * std::sin(angle));
  } else if (step.kind == ScriptStep::Kind::Fly) {
    double f = step.seconds > 0 ? std::min(1.0, local / step.seconds) : 1.0;
    for (int i = 0; i < 3; ++i) p.eye[i] = float(p.eye[i] + (step.to[i] - p.eye[i]) * f);
    if (step.hasLook) p.target = step.look;
  }
  return p;
}

ScriptRunner::State ScriptRunner::advance(double t, std::vector<ScriptStep>& events) {
  while (current_ < steps_.size()) {
    const ScriptStep& step = steps_[current_];
    if (instant(step)) {
      events.push_back(step);
    } else if (t < stepStart_ + step.seconds) {
      return {poseIn(step, t - stepStart_), step.kind != ScriptStep::Kind::Still, false};
    } else {
      start_ = endOf(step);
      stepStart_ += step.seconds;
    }
    ++current_;
  }
  return {start_, false, true};
}

}  // namespace paprsek::probe

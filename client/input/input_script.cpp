#include "input/input_script.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "input/key_map.h"
#include "protocol/settings.h"

namespace paprsek::client {
namespace {

using Kind = ScriptStep::Kind;

struct StepSyntax {
  std::string_view word;
  Kind kind;
  int numbers;  // how many numbers follow; -1: one word of text
};

constexpr StepSyntax kSyntax[] = {
    {"wait", Kind::Wait, 1},   {"frames", Kind::Frames, 1}, {"synced", Kind::Synced, 0},
    {"key", Kind::Key, -1},    {"move", Kind::Move, 3},     {"look", Kind::Look, 2},
    {"orbit", Kind::Orbit, 2}, {"fov", Kind::Fov, 1},       {"resize", Kind::Resize, 2},
    {"set", Kind::Set, -1},    {"shot", Kind::Shot, -1},    {"quit", Kind::Quit, 0},
};

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line.substr(0, line.find('#')));
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

double number(const std::string& word, const std::string& where) {
  double v = 0;
  auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), v);
  if (ec != std::errc() || end != word.data() + word.size() || !std::isfinite(v))
    throw std::invalid_argument(where + "'" + word + "' is not a number");
  return v;
}

void checkStep(const ScriptStep& s, const std::string& where) {
  if ((s.kind == Kind::Wait || s.kind == Kind::Frames) && s.values[0] < 0)
    throw std::invalid_argument(where + "a count or time must not be negative");
  if (s.kind == Kind::Fov && !(s.values[0] > 0 && s.values[0] < 180))
    throw std::invalid_argument(where + "fov must be in (0, 180) degrees");
  if (s.kind == Kind::Resize)
    for (double v : {s.values[0], s.values[1]})
      if (v != std::floor(v) || v < 1 || v > 4096)
        throw std::invalid_argument(where + "a window size must be whole pixels in 1..4096");
  if (s.kind == Kind::Set) proto::parseSettingText(s.text);  // throws naming the setting
}

ScriptStep parseLine(const std::vector<std::string>& w, const std::string& where) {
  const StepSyntax* syntax = nullptr;
  for (const StepSyntax& s : kSyntax)
    if (s.word == w[0]) syntax = &s;
  if (!syntax) throw std::invalid_argument(where + "unknown step '" + w[0] + "'");
  size_t expected = syntax->numbers < 0 ? 1 : size_t(syntax->numbers);
  if (w.size() - 1 != expected)
    throw std::invalid_argument(where + "'" + w[0] + "' takes " + std::to_string(expected) +
                                (syntax->numbers < 0 ? " word" : " numbers") + ", got " +
                                std::to_string(w.size() - 1));
  ScriptStep step;
  step.kind = syntax->kind;
  if (syntax->numbers < 0) step.text = w[1];
  for (size_t i = 0; syntax->numbers > 0 && i < expected; ++i)
    step.values[i] = number(w[i + 1], where);
  if (step.kind == Kind::Key) {
    auto key = keyByName(step.text);
    if (!key) throw std::invalid_argument(where + "unknown key '" + step.text + "'");
    step.key = *key;
  }
  checkStep(step, where);
  return step;
}

}  // namespace

std::vector<ScriptStep> parseInputScript(std::string_view text, std::string_view source) {
  std::vector<ScriptStep> steps;
  std::istringstream in{std::string(text)};
  int lineNumber = 0;
  for (std::string line; std::getline(in, line);) {
    ++lineNumber;
    auto w = words(line);
    if (w.empty()) continue;
    std::string where = std::string(source) + ":" + std::to_string(lineNumber) + ": ";
    try {
      steps.push_back(parseLine(w, where));
    } catch (const std::invalid_argument& e) {
      std::string what = e.what();
      throw std::invalid_argument(what.rfind(where, 0) == 0 ? what : where + what);
    }
    steps.back().line = lineNumber;
  }
  return steps;
}

std::vector<ScriptStep> loadInputScript(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("--script: cannot open " + path.string());
  std::stringstream text;
  text << in.rdbuf();
  return parseInputScript(text.str(), path.string());
}

}  // namespace paprsek::client

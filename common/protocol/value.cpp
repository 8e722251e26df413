#include "protocol/value.h"

#include <cmath>
#include <sstream>

namespace paprsek::proto {

ValueType valueType(const Value& v) {
  if (std::holds_alternative<bool>(v)) return ValueType::Bool;
  if (std::holds_alternative<int64_t>(v)) return ValueType::Int;
  return ValueType::Float;
}

const char* valueTypeName(ValueType type) {
  switch (type) {
    case ValueType::Bool:
      return "bool";
    case ValueType::Int:
      return "int";
    case ValueType::Float:
      return "float";
  }
  return "?";
}

std::string valueText(const Value& v) {
  if (auto* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (auto* i = std::get_if<int64_t>(&v)) return std::to_string(*i);
  std::ostringstream out;
  out << std::get<double>(v);
  return out.str();
}

void writeValue(WireWriter& w, const Value& v) {
  w.u8(uint8_t(valueType(v)));
  if (auto* b = std::get_if<bool>(&v))
    w.u8(*b ? 1 : 0);
  else if (auto* i = std::get_if<int64_t>(&v))
    w.i64(*i);
  else
    w.f64(std::get<double>(v));
}

Value readValue(WireReader& r, const std::string& field) {
  uint8_t tag = r.u8();
  switch (ValueType(tag)) {
    case ValueType::Bool:
      return r.boolean(field.c_str());
    case ValueType::Int:
      return r.i64();
    case ValueType::Float: {
      double d = r.f64();
      if (!std::isfinite(d)) r.fail(ErrorCode::InvalidValue, field + ": not a finite number");
      return d;
    }
  }
  r.fail(ErrorCode::InvalidValue, field + ": unknown value type " + std::to_string(tag));
}

}  // namespace paprsek::proto

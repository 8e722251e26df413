#pragma once
// Typed values of key/value lists (settings, statistics):
//   u8 type (1 bool: u8 0|1, 2 int: i64, 3 float: f64), then the value.

#include <cstdint>
#include <string>
#include <variant>

#include "protocol/wire_reader.h"
#include "protocol/wire_writer.h"

namespace paprsek::proto {

enum class ValueType : uint8_t { Bool = 1, Int = 2, Float = 3 };

using Value = std::variant<bool, int64_t, double>;

ValueType valueType(const Value& v);
const char* valueTypeName(ValueType type);
/// The value as JSON-like text: true, 12, 0.5.
std::string valueText(const Value& v);

void writeValue(WireWriter& w, const Value& v);
/// Reads a typed value; a bad type tag, a bool other than 0/1 or a
/// non-finite float fail, naming `field`.
Value readValue(WireReader& r, const std::string& field);

}  // namespace paprsek::proto

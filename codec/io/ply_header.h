// PLY header model and parser (internal to the PLY reader). Follows the PLY format as described
// by Greg Turk (1994): "ply", a format line, then elements, each with scalar or list
// properties, then "end_header"; the body holds the elements in header order.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "codec/core/status.h"

namespace edmc::ply {

enum class Type { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };
enum class Format { kAscii, kBinaryLittleEndian, kBinaryBigEndian };

size_t TypeSize(Type type);
bool IsInteger(Type type);

struct Property {
  std::string name;
  Type type = Type::kFloat32;  // the item type for a list
  bool is_list = false;
  Type count_type = Type::kUint8;  // lists only
};

struct Element {
  std::string name;
  uint64_t count = 0;
  std::vector<Property> properties;

  // Index of the first property called `name`, or -1.
  int Find(const std::string& name) const;
  // Bytes one element needs at least in a binary body (a list with no items needs its count).
  size_t MinBinarySize() const;
};

struct Header {
  Format format = Format::kAscii;
  std::vector<Element> elements;
  size_t body_offset = 0;  // first byte after the "end_header" line
};

// Parses the header at the start of data[0, size). kBadInput "<name>: header line 3: ..." on
// a missing magic, unknown format, type or keyword, a malformed count, or no end_header.
Expected<Header> ParseHeader(const uint8_t* data, size_t size, const std::string& name);

}  // namespace edmc::ply

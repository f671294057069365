// PLY header parsing (see mesh_io_ply_header.h).
#include "codec/io/ply_header.h"

#include <charconv>
#include <string_view>

#include "codec/io/mesh_io_internal.h"

namespace edmc::ply {

size_t TypeSize(Type type) {
  switch (type) {
    case Type::kInt8: case Type::kUint8: return 1;
    case Type::kInt16: case Type::kUint16: return 2;
    case Type::kInt32: case Type::kUint32: case Type::kFloat32: return 4;
    case Type::kFloat64: return 8;
  }
  return 0;
}

bool IsInteger(Type type) { return type != Type::kFloat32 && type != Type::kFloat64; }

int Element::Find(const std::string& property_name) const {
  for (size_t i = 0; i < properties.size(); ++i)
    if (properties[i].name == property_name) return int(i);
  return -1;
}

size_t Element::MinBinarySize() const {
  size_t bytes = 0;
  for (const Property& p : properties) bytes += TypeSize(p.is_list ? p.count_type : p.type);
  return bytes;
}

namespace {

// Both the classic names and the sized ones from later PLY writers.
bool ParseType(std::string_view word, Type* type) {
  static const struct { const char* name; Type type; } kNames[] = {
      {"char", Type::kInt8},     {"int8", Type::kInt8},       {"uchar", Type::kUint8},
      {"uint8", Type::kUint8},   {"short", Type::kInt16},     {"int16", Type::kInt16},
      {"ushort", Type::kUint16}, {"uint16", Type::kUint16},   {"int", Type::kInt32},
      {"int32", Type::kInt32},   {"uint", Type::kUint32},     {"uint32", Type::kUint32},
      {"float", Type::kFloat32}, {"float32", Type::kFloat32}, {"double", Type::kFloat64},
      {"float64", Type::kFloat64}};
  for (const auto& entry : kNames) {
    if (word == entry.name) {
      *type = entry.type;
      return true;
    }
  }
  return false;
}

std::vector<std::string_view> Split(std::string_view line) {
  std::vector<std::string_view> words;
  size_t pos = 0;
  while (pos < line.size()) {
    while (pos < line.size() && (line[pos] == ' ' || line[pos] == '\t')) ++pos;
    size_t start = pos;
    while (pos < line.size() && line[pos] != ' ' && line[pos] != '\t') ++pos;
    if (pos > start) words.push_back(line.substr(start, pos - start));
  }
  return words;
}

// Applies one header line (already split into words) to *header; "" or why it is wrong.
std::string ApplyLine(const std::vector<std::string_view>& w, Header* header, bool* has_format) {
  if (w.empty() || w[0] == "comment" || w[0] == "obj_info") return "";
  if (w[0] == "format") {
    if (w.size() != 3) return "format line needs 2 words";
    if (w[1] == "ascii") header->format = Format::kAscii;
    else if (w[1] == "binary_little_endian") header->format = Format::kBinaryLittleEndian;
    else if (w[1] == "binary_big_endian") header->format = Format::kBinaryBigEndian;
    else return "unsupported format '" + std::string(w[1]) + "'";
    *has_format = true;
    return "";
  }
  if (w[0] == "element") {
    if (w.size() != 3) return "element line needs a name and a count";
    Element element;
    element.name = std::string(w[1]);
    auto [ptr, ec] = std::from_chars(w[2].data(), w[2].data() + w[2].size(), element.count);
    if (ec != std::errc() || ptr != w[2].data() + w[2].size())
      return "element " + element.name + ": bad count '" + std::string(w[2]) + "'";
    header->elements.push_back(std::move(element));
    return "";
  }
  if (w[0] == "property") {
    if (header->elements.empty()) return "property before any element";
    Property p;
    const bool list = w.size() >= 2 && w[1] == "list";
    if (list ? w.size() != 5 : w.size() != 3) return "malformed property line";
    if (list && !ParseType(w[2], &p.count_type)) return "unknown type '" + std::string(w[2]) + "'";
    std::string_view type_word = w[list ? 3 : 1];
    if (!ParseType(type_word, &p.type)) return "unknown type '" + std::string(type_word) + "'";
    p.is_list = list;
    p.name = std::string(w.back());
    header->elements.back().properties.push_back(std::move(p));
    return "";
  }
  return "unsupported header keyword '" + std::string(w[0]) + "'";
}

}  // namespace

constexpr size_t kMaxHeaderBytes = 1 << 16;

Expected<Header> ParseHeader(const uint8_t* data, size_t size, const std::string& name) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::string prefix = mesh_io::Prefix(name);
  Header header;
  bool has_format = false;
  size_t pos = 0;
  // A header is a few hundred bytes: garbage without a newline fails here, not after a scan of
  // the whole file.
  const std::string_view head = text.substr(0, kMaxHeaderBytes);
  if (head.substr(0, 3) != "ply") return BadInput(prefix + "not a PLY file (first line is not 'ply')");
  for (size_t line_number = 1;; ++line_number) {
    const size_t end = head.find('\n', pos);
    if (end == std::string_view::npos)
      return BadInput(prefix + (line_number == 1 ? "not a PLY file (no header)"
                                                 : "PLY header has no end_header line in its first " +
                                                       std::to_string(kMaxHeaderBytes) + " bytes"));
    std::string_view line = text.substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos = end + 1;
    if (line_number == 1) {
      if (line != "ply") return BadInput(prefix + "not a PLY file (first line is not 'ply')");
      continue;
    }
    const std::vector<std::string_view> words = Split(line);
    if (words.size() == 1 && words[0] == "end_header") break;
    std::string why = ApplyLine(words, &header, &has_format);
    if (!why.empty()) return BadInput(prefix + "PLY header line " + std::to_string(line_number) + ": " + why);
  }
  if (!has_format) return BadInput(prefix + "PLY header has no format line");
  header.body_offset = pos;
  return header;
}

}  // namespace edmc::ply

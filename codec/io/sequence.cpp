// Finding, ordering and loading the frames of a sequence (see sequence.h).
#include "codec/io/sequence.h"

#include <algorithm>
#include <charconv>
#include <filesystem>

#include "codec/io/mesh_io.h"

namespace edmc {

namespace fs = std::filesystem;

namespace {

bool IsDigit(char c) { return c >= '0' && c <= '9'; }

// One part of A:B:STEP: empty (*present = false, *value untouched) or digits; else why not.
std::string ParseRangePart(std::string_view part, bool* present, int64_t* value) {
  *present = !part.empty();
  if (part.empty()) return "";
  // Built with append: GCC 12 warns (-Wrestrict, a false positive) on "'" + std::string(...).
  std::string quoted;
  quoted.append(1, '\'').append(part).append(1, '\'');
  if (!std::all_of(part.begin(), part.end(), IsDigit)) return quoted + " is not a frame number";
  auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), *value);
  if (ec != std::errc() || ptr != part.data() + part.size()) return quoted + " is too large";
  return "";
}

}  // namespace

Expected<FrameRange> ParseFrameRange(std::string_view text) {
  const std::string context = "frame range '" + std::string(text) + "': ";
  std::vector<std::string_view> parts;
  for (size_t start = 0;;) {
    const size_t colon = text.find(':', start);
    parts.push_back(text.substr(start, colon == std::string_view::npos ? std::string_view::npos : colon - start));
    if (colon == std::string_view::npos) break;
    start = colon + 1;
  }
  if (parts.size() > 3) return UsageError(context + "expected A:B[:STEP]");
  bool present[3] = {false, false, false};
  int64_t values[3] = {0, -1, 1};
  for (size_t i = 0; i < parts.size(); ++i) {
    std::string why = ParseRangePart(parts[i], &present[i], &values[i]);
    if (!why.empty()) return UsageError(context + why);
  }
  FrameRange range{values[0], values[1], values[2]};
  if (parts.size() == 1) {  // "N": that one frame
    if (!present[0]) return UsageError(context + "expected A:B[:STEP] or a frame number");
    if (range.first == INT64_MAX) return UsageError(context + "frame number too large");
    return FrameRange{range.first, range.first + 1, 1};
  }
  if (present[2] && range.step == 0) return UsageError(context + "STEP must be at least 1");
  if (present[1] && range.end <= range.first) return UsageError(context + "the range is empty (B <= A)");
  return range;
}

bool NaturalLess(std::string_view a, std::string_view b) {
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (IsDigit(a[i]) && IsDigit(b[j])) {
      // Compare the runs as numbers: skip leading zeros, then more digits = larger.
      size_t ie = i, je = j;
      while (ie < a.size() && IsDigit(a[ie])) ++ie;
      while (je < b.size() && IsDigit(b[je])) ++je;
      std::string_view ra = a.substr(i, ie - i), rb = b.substr(j, je - j);
      ra.remove_prefix(std::min(ra.find_first_not_of('0'), ra.size()));
      rb.remove_prefix(std::min(rb.find_first_not_of('0'), rb.size()));
      if (ra.size() != rb.size()) return ra.size() < rb.size();
      if (ra != rb) return ra < rb;
      i = ie;
      j = je;
      continue;
    }
    if (a[i] != b[j]) return static_cast<unsigned char>(a[i]) < static_cast<unsigned char>(b[j]);
    ++i;
    ++j;
  }
  if ((i == a.size()) != (j == b.size())) return i == a.size();
  return a < b;  // numerically equal ("f01" vs "f1"): byte order keeps the order total
}

namespace {

// A file-name pattern with one integer conversion: prefix, at least min_digits digits, suffix.
struct Pattern {
  std::string prefix, suffix;
  size_t min_digits = 1;
  bool Matches(const std::string& name) const {
    if (name.size() < prefix.size() + suffix.size() + 1) return false;
    if (name.compare(0, prefix.size(), prefix) != 0) return false;
    if (name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) return false;
    std::string_view digits(name.data() + prefix.size(), name.size() - prefix.size() - suffix.size());
    return digits.size() >= min_digits && std::all_of(digits.begin(), digits.end(), IsDigit);
  }
};

// Parses the conversion at name[*i] == '%' (not "%%"): flags, width, d/i/u.
Status ParseConversion(const std::string& name, size_t* i, size_t* min_digits) {
  size_t k = *i + 1;
  const bool zero = k < name.size() && name[k] == '0';
  if (zero) ++k;
  size_t width = 0;
  while (k < name.size() && IsDigit(name[k]) && width < 1000) width = width * 10 + size_t(name[k++] - '0');
  if (k >= name.size() || (name[k] != 'd' && name[k] != 'i' && name[k] != 'u'))
    return UsageError("pattern '" + name + "': only %d or %0Nd conversions are supported");
  if (width > 0 && !zero)
    return UsageError("pattern '" + name + "': space-padded %Nd is not supported (use %0Nd)");
  *min_digits = std::max<size_t>(width, 1);
  *i = k;
  return Status::Ok();
}

// *found = false when the name has no conversion (only literal text and "%%").
Expected<Pattern> ParsePattern(const std::string& name, bool* found) {
  Pattern pattern;
  *found = false;
  for (size_t i = 0; i < name.size(); ++i) {
    std::string& out = *found ? pattern.suffix : pattern.prefix;
    if (name[i] != '%') {
      out += name[i];
    } else if (i + 1 < name.size() && name[i + 1] == '%') {
      out += '%';
      ++i;
    } else if (*found) {
      return UsageError("pattern '" + name + "': more than one conversion");
    } else {
      EDMC_RETURN_IF_ERROR(ParseConversion(name, &i, &pattern.min_digits));
      *found = true;
    }
  }
  return pattern;
}

// Files in `dir` (not recursive) for which keep(file name) is true, as paths joined to `dir`.
Expected<std::vector<std::string>> ListFolder(const fs::path& dir, const std::string& input,
                                              const std::function<bool(const std::string&)>& keep) {
  std::error_code ec;
  const fs::path where = dir.empty() ? fs::path(".") : dir;
  if (!fs::is_directory(where, ec)) return BadInput(input + ": folder " + where.string() + " does not exist");
  std::vector<std::string> names;
  for (fs::directory_iterator it(where, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    std::error_code type_ec;
    if (fs::is_regular_file(it->path(), type_ec) && keep(name)) names.push_back(name);
  }
  if (ec) return BadInput(input + ": cannot list folder " + where.string() + ": " + ec.message());
  std::sort(names.begin(), names.end(), [](const std::string& a, const std::string& b) { return NaturalLess(a, b); });
  std::vector<std::string> paths;
  for (const std::string& name : names) paths.push_back((dir / name).string());
  return paths;
}

Expected<std::vector<std::string>> ListAllFrames(const std::string& input) {
  std::error_code ec;
  if (fs::is_directory(input, ec)) return ListFolder(input, input, IsMeshFileName);
  if (fs::is_regular_file(input, ec)) return std::vector<std::string>{input};
  const fs::path path(input);
  bool is_pattern = false;
  EDMC_ASSIGN_OR_RETURN(const Pattern pattern, ParsePattern(path.filename().string(), &is_pattern));
  if (!is_pattern) return BadInput(input + ": no such file or folder");
  return ListFolder(path.parent_path(), input, [&](const std::string& name) { return pattern.Matches(name); });
}

}  // namespace

Expected<std::vector<std::string>> ListSequenceFrames(const std::string& input, const FrameRange& range) {
  if (range.first < 0 || range.step < 1)
    return UsageError(input + ": frame range needs first >= 0 and step >= 1");
  EDMC_ASSIGN_OR_RETURN(const std::vector<std::string> all, ListAllFrames(input));
  if (all.empty()) return BadInput(input + ": no .obj or .ply frames found");
  const auto count = int64_t(all.size());
  if (range.first >= count)
    return BadInput(input + ": frame range starts at frame " + std::to_string(range.first) + ", but there are only " +
                    std::to_string(count) + " frames");
  const int64_t end = range.end < 0 ? count : std::min(range.end, count);
  std::vector<std::string> paths;
  for (int64_t i = range.first; i < end; i = end - i > range.step ? i + range.step : end)
    paths.push_back(all[size_t(i)]);  // (no i + step overflow for a huge step)
  if (paths.empty())
    return BadInput(input + ": frame range [" + std::to_string(range.first) + ", " + std::to_string(range.end) +
                    ") selects no frames");
  return paths;
}

Expected<Sequence> LoadSequence(const std::string& input, const FrameRange& range, const LoadProgress& progress) {
  Sequence sequence;
  EDMC_ASSIGN_OR_RETURN(sequence.paths, ListSequenceFrames(input, range));
  sequence.frames.reserve(sequence.paths.size());
  for (const std::string& path : sequence.paths) {
    EDMC_ASSIGN_OR_RETURN(Mesh frame, ReadMesh(path, &sequence.cleaning));  // errors name the path
    sequence.frames.push_back(std::move(frame));
    if (progress && !progress(sequence.frames.size(), sequence.paths.size())) return Cancelled();
  }
  return sequence;
}

}  // namespace edmc

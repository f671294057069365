#include "app/common/args.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "app/common/exit_codes.h"

namespace edmc::cli {

namespace {

const FlagSpec kCommon[] = {
    {"--help", "-h", "", "show this help"},
    {"--quiet", "-q", "", "no progress on stderr"},
};

const FlagSpec* FindFlag(const CommandSpec& spec, const std::string& arg) {
  for (const FlagSpec& f : spec.flags)
    if (arg == f.name || (!f.alias.empty() && arg == f.alias)) return &f;
  for (const FlagSpec& f : kCommon)
    if (arg == f.name || arg == f.alias) return &f;
  return nullptr;
}

}  // namespace

std::string Args::get(const std::string& flag, const std::string& fallback) const {
  auto it = values_.find(flag);
  return it == values_.end() ? fallback : it->second;
}

Expected<int> Args::GetInt(const std::string& flag, int fallback) const {
  if (!has(flag)) return fallback;
  const std::string& s = values_.at(flag);
  int v = 0;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size())
    return UsageError(flag + " expects an integer, got '" + s + "'");
  return v;
}

Expected<double> Args::GetNumber(const std::string& flag, double fallback) const {
  if (!has(flag)) return fallback;
  const std::string& s = values_.at(flag);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end || !std::isfinite(v)) return UsageError(flag + " expects a number, got '" + s + "'");
  return v;
}

Expected<Args> ParseArgs(const CommandSpec& spec, int argc, char** argv) {
  Args args;
  for (int i = 0; i < argc; ++i) {
    std::string a = argv[i];
    if (a.size() < 2 || a[0] != '-') {
      args.positionals_.push_back(a);
      continue;
    }
    std::string value;
    bool inline_value = false;
    if (size_t eq = a.find('='); a.rfind("--", 0) == 0 && eq != std::string::npos) {
      value = a.substr(eq + 1);
      a = a.substr(0, eq);
      inline_value = true;
    }
    const FlagSpec* f = FindFlag(spec, a);
    if (!f) return UsageError("edmc " + spec.name + ": unknown option '" + a + "' (see --help)");
    if (f->value.empty()) {
      if (inline_value) return UsageError("edmc " + spec.name + ": " + f->name + " takes no value");
      args.values_[f->name] = "1";
      continue;
    }
    if (!inline_value) {
      if (i + 1 >= argc) return UsageError("edmc " + spec.name + ": " + f->name + " needs a value (" + f->value + ")");
      value = argv[++i];
    }
    args.values_[f->name] = value;
  }
  args.help = args.has("--help");
  const bool count_ok = spec.more_positionals ? args.positionals_.size() >= spec.positionals
                                             : args.positionals_.size() == spec.positionals;
  if (!args.help && !count_ok)
    return UsageError("edmc " + spec.name + ": expected " + (spec.more_positionals ? "at least " : "") +
                      std::to_string(spec.positionals) + " argument(s), got " +
                      std::to_string(args.positionals_.size()) + "\nusage: edmc " + spec.name + " " + spec.synopsis);
  return args;
}

std::string HelpText(const CommandSpec& spec) {
  std::string out = "usage: edmc " + spec.name + " " + spec.synopsis + "\n\n" + spec.description + "\n\noptions:\n";
  auto line = [&](const FlagSpec& f) {
    std::string left = "  " + (f.alias.empty() ? "" : f.alias + ", ") + f.name + (f.value.empty() ? "" : " " + f.value);
    if (left.size() < 28) left.resize(28, ' ');
    std::string help = f.help;  // continuation lines line up under the first
    for (size_t at = help.find('\n'); at != std::string::npos; at = help.find('\n', at + 1))
      help.insert(at + 1, std::string(29, ' '));
    out += left + " " + help + "\n";
  };
  for (const FlagSpec& f : spec.flags) line(f);
  for (const FlagSpec& f : kCommon) line(f);
  return out;
}

std::optional<Args> ParseCommand(const CommandSpec& spec, int argc, char** argv, int* exit_code) {
  Expected<Args> args = ParseArgs(spec, argc, argv);
  if (!args.ok()) {
    *exit_code = Fail(args.status());
    return std::nullopt;
  }
  if (args->help) {
    std::fputs(HelpText(spec).c_str(), stdout);
    *exit_code = kExitOk;
    return std::nullopt;
  }
  return std::move(args).value();
}

}  // namespace edmc::cli

// A small flag parser for the edmc subcommands: positional arguments plus --long / -s flags
// declared up front, so an unknown or incomplete flag is a usage error (exit 1), never ignored.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "codec/core/status.h"

namespace edmc::cli {

struct FlagSpec {
  std::string name;       // "--gof"
  std::string alias;      // "-o", may be empty
  std::string value;      // placeholder for the help ("N"); empty for a switch
  std::string help;
};

struct CommandSpec {
  std::string name;          // "encode"
  std::string synopsis;      // "INPUT -o OUT.edm [options]"
  std::string description;
  size_t positionals = 0;    // exact count required (the minimum when `more_positionals`)
  std::vector<FlagSpec> flags;
  bool more_positionals = false;
};

class Args {
 public:
  bool has(const std::string& flag) const { return values_.count(flag) > 0; }
  std::string get(const std::string& flag, const std::string& fallback = "") const;
  Expected<int> GetInt(const std::string& flag, int fallback) const;
  // A finite number (strtod syntax); kUsage naming the flag otherwise.
  Expected<double> GetNumber(const std::string& flag, double fallback) const;
  const std::vector<std::string>& positionals() const { return positionals_; }
  bool help = false;

 private:
  friend Expected<Args> ParseArgs(const CommandSpec&, int, char**);
  std::map<std::string, std::string> values_;
  std::vector<std::string> positionals_;
};

// argv excludes the program and subcommand names. Adds --help and --quiet to every command.
Expected<Args> ParseArgs(const CommandSpec& spec, int argc, char** argv);
std::string HelpText(const CommandSpec& spec);

// The start of every subcommand: parses argv; on an error prints it and sets *exit_code (1); on
// --help prints the help and sets *exit_code (0). Returns the arguments only when the command
// should run.
std::optional<Args> ParseCommand(const CommandSpec& spec, int argc, char** argv, int* exit_code);

}  // namespace edmc::cli

// edmc info IN.edm [--json FILE|-]
#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/report_file.h"
#include "app/cli/stream_facts.h"
#include "app/common/args.h"
#include "app/common/exit_codes.h"
#include "codec/core/file_util.h"

namespace edmc::cli {

namespace {

CommandSpec InfoSpec() {
  return {"info", "IN.edm [options]",
          "Prints the sequence header, the GoF index and every frame's type and size. --json writes the\n"
          "same as JSON (keys in README.md; the header's keys are those of Python's edmc.info()).",
          1,
          {{"--json", "", "FILE|-", "also write the report as JSON (- for stdout, instead of the table)"},
           {"--yes", "-y", "", "overwrite an existing JSON file"}}};
}

}  // namespace

int RunInfo(int argc, char** argv) {
  int exit_code = kExitOk;
  std::optional<Args> args = ParseCommand(InfoSpec(), argc, argv, &exit_code);
  if (!args) return exit_code;
  const std::string& path = args->positionals()[0];
  const std::string json = args->get("--json");
  if (Status s = CheckReportTarget(json, args->has("--yes")); !s.ok()) return Fail(s);
  Expected<MappedFile> bytes = MappedFile::Open(path, format::kMaxStreamFileBytes);
  if (!bytes.ok()) return Fail(bytes.status());  // a missing input is exit 2, as in every command
  Expected<ParsedStream> s = ParseStream(bytes->data(), bytes->size());
  if (!s.ok()) return Fail(s.status().WithContext(path));
  Expected<StreamFacts> facts = GatherFacts(s->content, bytes->size());
  if (!facts.ok()) return Fail(facts.status().WithContext(path));
  if (json != "-") std::fputs(InfoTable(*facts).c_str(), stdout);
  if (Status st = WriteReport(json, InfoJson(*facts), args->has("--yes")); !st.ok()) return Fail(st);
  return kExitOk;
}

int RunBench(int argc, char** argv) {
  (void)argc;
  (void)argv;
  return Fail(UsageError("edmc bench: use the edmc-bench program (see docs/results.md)"));
}

}  // namespace edmc::cli

// edmc concat A.edm B.edm ... -o OUT.edm
#include <cstdio>
#include <filesystem>

#include "app/cli/commands.h"
#include "codec/export/output_folder.h"
#include "app/common/args.h"
#include "app/common/exit_codes.h"
#include "codec/core/file_util.h"
#include "codec/stream/concat.h"
#include "codec/stream/stream.h"

namespace edmc::cli {

namespace {

CommandSpec ConcatSpec() {
  CommandSpec spec{"concat", "SHARD.edm... -o OUT.edm [options]",
                   "Joins shards of one capture into one stream without re-encoding: streams encoded from\n"
                   "consecutive frame ranges, cut at segment boundaries (--segment) and with one bounding box\n"
                   "(--bbox-from). Checks that they fit and rebuilds the GoF index; the result has the bytes of\n"
                   "one encode of the whole range (docs/scaling.md).",
                   1,
                   {{"--output", "-o", "OUT.edm", "the joined stream (required)"},
                    {"--yes", "-y", "", "overwrite OUT.edm if it exists"}}};
  spec.more_positionals = true;
  return spec;
}

}  // namespace

int RunConcat(int argc, char** argv) {
  int exit_code = kExitOk;
  std::optional<Args> args = ParseCommand(ConcatSpec(), argc, argv, &exit_code);
  if (!args) return exit_code;
  const std::string out = args->get("--output");
  if (out.empty()) return Fail(UsageError("edmc concat: -o OUT.edm is required"));
  const bool overwrite = args->has("--yes");
  if (Status s = CheckOutputFile(out, overwrite); !s.ok()) return Fail(s);
  std::vector<StreamContent> shards;
  for (const std::string& path : args->positionals()) {
    Expected<MappedFile> bytes = MappedFile::Open(path, format::kMaxStreamFileBytes);
    if (!bytes.ok()) return Fail(bytes.status());
    Expected<StreamContent> s = ReadStream(bytes->data(), bytes->size());
    if (!s.ok()) return Fail(s.status().WithContext(path));
    shards.push_back(std::move(s).value());
  }
  Expected<StreamContent> joined = ConcatStreams(std::move(shards));
  if (!joined.ok()) return Fail(joined.status());
  const std::vector<uint8_t> bytes = WriteStream(*joined);
  if (Status s = WriteFileAtomic(out, bytes, overwrite); !s.ok()) return Fail(s);
  if (!args->has("--quiet"))
    std::fprintf(stderr, "edmc: %zu shards, %u frames, %zu bytes -> %s\n", args->positionals().size(),
                 joined->header.frame_count, bytes.size(), out.c_str());
  return kExitOk;
}

}  // namespace edmc::cli

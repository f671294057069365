// edmc: encode, decode, evaluate and inspect .edm streams of dynamic meshes.
#include <cstdio>
#include <cstring>
#include <new>

#include "app/cli/commands.h"
#include "app/common/exit_codes.h"
#include "edmc/version.h"

namespace {

const char kUsage[] =
    "usage: edmc <command> [options]\n"
    "\n"
    "Compresses human dynamic meshes whose topology changes every frame: Draco I-frames and\n"
    "embedded-deformation P-frames (one rotation and translation per key node).\n"
    "\n"
    "commands:\n"
    "  encode INPUT -o OUT.edm     code a sequence (folder, printf pattern or mesh file)\n"
    "  decode IN.edm -o OUTDIR     write every frame as frame_0000.obj ... (--format obj|ply|drc|glb)\n"
    "  eval SOURCE DECODED         distortion and rate (DECODED: folder, pattern or .edm); --mpeg: D1/D2\n"
    "  info IN.edm                 header, GoFs, frame types and sizes (--json)\n"
    "  concat A.edm B.edm -o OUT   join shards encoded from consecutive frame ranges\n"
    "  bdrate A.csv B.csv          Bjontegaard delta rate and PSNR between two RD curves\n"
    "\n"
    "'edmc <command> --help' describes each; 'edmc --version' prints the version. Exit codes: 0 ok,\n"
    "1 usage, 2 bad input, 3 corrupt or unsupported stream, 4 cannot write output, 5 cancelled,\n"
    "6 internal error.\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace edmc::cli;
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    std::fputs(kUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? kExitUsage : kExitOk;
  }
  if (!std::strcmp(argv[1], "--version") || !std::strcmp(argv[1], "-V")) {
    std::printf("edmc %s\n", EDMC_VERSION_STRING);  // the CMake project's version
    return kExitOk;
  }
  struct Command { const char* name; int (*run)(int, char**); };
  const Command commands[] = {{"encode", RunEncode}, {"decode", RunDecode}, {"eval", RunEval},
                              {"info", RunInfo}, {"concat", RunConcat}, {"bench", RunBench},
                              {"bdrate", RunBdrate}};
  try {
    for (const Command& c : commands)
      if (!std::strcmp(argv[1], c.name)) return c.run(argc - 2, argv + 2);
  } catch (const std::bad_alloc&) {
    std::fputs("edmc: error: out of memory\n", stderr);
    return kExitInternal;
  }
  std::fprintf(stderr, "edmc: unknown command '%s'\n\n%s", argv[1], kUsage);
  return kExitUsage;
}

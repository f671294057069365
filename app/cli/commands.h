// The edmc subcommands. Each takes the arguments after its name and returns an exit code.
#pragma once

namespace edmc::cli {

int RunEncode(int argc, char** argv);
int RunDecode(int argc, char** argv);
int RunEval(int argc, char** argv);
int RunInfo(int argc, char** argv);
int RunConcat(int argc, char** argv);
int RunBench(int argc, char** argv);
int RunBdrate(int argc, char** argv);

}  // namespace edmc::cli

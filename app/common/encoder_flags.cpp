#include "app/common/encoder_flags.h"

#include "api/encode_options.h"

namespace edmc::cli {
namespace {

std::vector<FlagSpec> Specs(EncoderOption::Scope scope) {
  std::vector<FlagSpec> out;
  for (const EncoderOption& o : EncoderOptions())
    if (o.scope == scope) out.push_back({o.flag(), "", o.metavar, o.help});
  return out;
}

}  // namespace

std::vector<FlagSpec> EncoderFlagSpecs() { return Specs(EncoderOption::Scope::kSettings); }
std::vector<FlagSpec> EncoderInputFlagSpecs() { return Specs(EncoderOption::Scope::kInput); }

Status ApplyEncoderFlags(const Args& args, EncoderSettings* settings) {
  EncodeJob job{*settings, {}, {}};
  for (const EncoderOption& o : EncoderOptions())
    if (o.scope == EncoderOption::Scope::kSettings && args.has(o.flag())) EDMC_RETURN_IF_ERROR(o.apply(args.get(o.flag()), &job));
  EDMC_RETURN_IF_ERROR(ValidateSettings(job.settings));
  *settings = job.settings;
  return Status::Ok();
}

}  // namespace edmc::cli

// Formats a SequenceEvaluation as a console table, JSON and CSV (field names in README.md).
#pragma once

#include <string>

#include "codec/metrics/evaluation.h"

namespace edmc::cli {

std::string EvalTable(const SequenceEvaluation& e);
std::string EvalJson(const SequenceEvaluation& e);
std::string EvalCsv(const SequenceEvaluation& e);

}  // namespace edmc::cli

#include "core/learners/trace_params.h"

#include <string>

#include "core/check.h"

namespace horde {

void validate(std::string_view where, const TraceParams& params) {
  const std::string context = std::string(where) + " trace";
  require_at_least_one(context, "cap", static_cast<long long>(params.cap));
  require_non_negative(context, "threshold", params.threshold);
}

}  // namespace horde

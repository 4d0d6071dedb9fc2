#include "questions/question_functions.h"

namespace horde {

const SignalFunctionTable& question_functions() {
  static const SignalFunctionTable table = [] {
    SignalFunctionTable t("question function");
    add_common_signal_functions(t);
    return t;
  }();
  return table;
}

}  // namespace horde

#include "questions/question_functions.h"

namespace horde {

const SignalFunctionTable& question_functions() {
  static const SignalFunctionTable table = [] {
    SignalFunctionTable t("question function");
    for (auto entry : {scaled_function, sum_function, product_function, indicator_function, clip_function,
                       terminate_when_function, timescale_function})
      t.add(entry());
    return t;
  }();
  return table;
}

}  // namespace horde

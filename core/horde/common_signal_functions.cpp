// The scalar functions every slot accepts. Each is a small SignalFunction reading signal
// slots resolved at compile time; none allocates when evaluated.
#include <cmath>
#include <limits>
#include <sstream>

#include "core/horde/builders.h"

namespace horde {
namespace {

// a·x + b.
class Scaled final : public SignalFunction {
 public:
  Scaled(Index x, double a, double b) : x_(x), a_(a), b_(b) {}
  double evaluate(std::span<const double> s) const override { return a_ * s[x_] + b_; }
  std::string describe() const override { return "scaled"; }

 private:
  Index x_;
  double a_, b_;
};

// Σ_k w_k·x_k (w = 1 when not given).
class Sum final : public SignalFunction {
 public:
  Sum(std::vector<Index> xs, std::vector<double> ws) : xs_(std::move(xs)), ws_(std::move(ws)) {}
  double evaluate(std::span<const double> s) const override {
    double total = 0;
    for (std::size_t k = 0; k < xs_.size(); ++k) total += ws_[k] * s[xs_[k]];
    return total;
  }
  std::string describe() const override { return "sum"; }

 private:
  std::vector<Index> xs_;
  std::vector<double> ws_;
};

// Π_k x_k.
class Product final : public SignalFunction {
 public:
  explicit Product(std::vector<Index> xs) : xs_(std::move(xs)) {}
  double evaluate(std::span<const double> s) const override {
    double p = 1;
    for (Index x : xs_) p *= s[x];
    return p;
  }
  std::string describe() const override { return "product"; }

 private:
  std::vector<Index> xs_;
};

// `inside` when min <= x <= max, else `outside` (interests, pseudo-terminations, events).
class Indicator final : public SignalFunction {
 public:
  Indicator(Index x, double lo, double hi, double inside, double outside)
      : x_(x), lo_(lo), hi_(hi), inside_(inside), outside_(outside) {}
  double evaluate(std::span<const double> s) const override {
    return s[x_] >= lo_ && s[x_] <= hi_ ? inside_ : outside_;
  }
  std::string describe() const override { return "indicator"; }

 private:
  Index x_;
  double lo_, hi_, inside_, outside_;
};

// x clamped to [min, max].
class Clip final : public SignalFunction {
 public:
  Clip(Index x, double lo, double hi) : x_(x), lo_(lo), hi_(hi) {}
  double evaluate(std::span<const double> s) const override { return std::clamp(s[x_], lo_, hi_); }
  std::string describe() const override { return "clip"; }

 private:
  Index x_;
  double lo_, hi_;
};

// A constant computed from parameters (timescale: γ = 1 − 1/steps).
class Constant final : public SignalFunction {
 public:
  Constant(double value, std::string what) : value_(value), what_(std::move(what)) {}
  double evaluate(std::span<const double>) const override { return value_; }
  std::string describe() const override { return what_; }

 private:
  double value_;
  std::string what_;
};

std::vector<Index> lookup_all(const std::vector<std::string>& names, const SignalLookup& lookup) {
  std::vector<Index> out;
  for (const auto& n : names) out.push_back(lookup(n));
  return out;
}

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

void add_common_signal_functions(SignalFunctionTable& table) {
  table.add({"scaled", "scale·signal + offset", {signal_param("signal", "the signal"),
              number_param("scale", "multiplier", 1.0), number_param("offset", "added after scaling", 0.0)},
             [](const Params& p, const SignalLookup& lookup) -> std::shared_ptr<const SignalFunction> {
               return std::make_shared<Scaled>(lookup(p.text("signal")), p.number("scale"), p.number("offset"));
             }});
  ParamSpec signals = typed_param("signals", ParamSpec::Type::signals, "the signals", true);
  ParamSpec weights = typed_param("weights", ParamSpec::Type::numbers, "one weight per signal (default 1 each)", false);
  table.add({"sum", "weighted sum of signals: Σ weights[k]·signals[k]", {signals, weights},
             [](const Params& p, const SignalLookup& lookup) -> std::shared_ptr<const SignalFunction> {
               auto xs = lookup_all(p.names("signals"), lookup);
               std::vector<double> ws = p.has("weights") ? p.numbers("weights") : std::vector<double>(xs.size(), 1.0);
               if (ws.size() != xs.size())
                 throw std::invalid_argument("weights: " + std::to_string(ws.size()) + " weights for " +
                                             std::to_string(xs.size()) + " signals");
               return std::make_shared<Sum>(std::move(xs), std::move(ws));
             }});
  table.add({"product", "product of signals", {signals},
             [](const Params& p, const SignalLookup& lookup) -> std::shared_ptr<const SignalFunction> {
               return std::make_shared<Product>(lookup_all(p.names("signals"), lookup));
             }});
  table.add({"indicator", "`inside` when min <= signal <= max, else `outside`",
             {signal_param("signal", "the signal"), number_param("min", "lower bound (inclusive)", -kInf),
              number_param("max", "upper bound (inclusive)", kInf), number_param("inside", "value inside", 1.0),
              number_param("outside", "value outside", 0.0)},
             [](const Params& p, const SignalLookup& lookup) -> std::shared_ptr<const SignalFunction> {
               return std::make_shared<Indicator>(lookup(p.text("signal")), p.number("min"), p.number("max"),
                                                  p.number("inside"), p.number("outside"));
             }});
  table.add({"clip", "signal clamped to [min, max]",
             {signal_param("signal", "the signal"), number_param("min", "lower bound", -kInf),
              number_param("max", "upper bound", kInf)},
             [](const Params& p, const SignalLookup& lookup) -> std::shared_ptr<const SignalFunction> {
               return std::make_shared<Clip>(lookup(p.text("signal")), p.number("min"), p.number("max"));
             }});
  table.add({"terminate_when", "γ that is 0 (a pseudo-termination) while min <= signal <= max, else gamma",
             {signal_param("signal", "the signal that signals termination"),
              number_param("min", "lower bound (inclusive)", 0.5), number_param("max", "upper bound (inclusive)", kInf),
              bounded(number_param("gamma", "γ when not terminating", 1.0), 0.0, 1.0)},
             [](const Params& p, const SignalLookup& lookup) -> std::shared_ptr<const SignalFunction> {
               return std::make_shared<Indicator>(lookup(p.text("signal")), p.number("min"), p.number("max"), 0.0,
                                                  p.number("gamma"));
             }});
  table.add({"timescale", "γ = 1 − 1/steps: a prediction over about `steps` steps (nexting)",
             {bounded(required(number_param("steps", "the timescale in steps")), 1.0, std::nullopt)},
             [](const Params& p, const SignalLookup&) -> std::shared_ptr<const SignalFunction> {
               std::ostringstream what;
               what << "timescale " << p.number("steps");
               return std::make_shared<Constant>(1.0 - 1.0 / p.number("steps"), what.str());
             }});
}

}  // namespace horde

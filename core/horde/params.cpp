#include "core/horde/params.h"

#include <algorithm>
#include <stdexcept>

namespace horde {
namespace {

[[noreturn]] void wrong(std::string_view name, const char* expected) {
  throw std::invalid_argument("parameter '" + std::string(name) + "': expected " + expected);
}

}  // namespace

void Params::set(std::string name, ParamValue value) {
  for (auto& [k, v] : values_)
    if (k == name) {
      v = std::move(value);
      return;
    }
  values_.emplace_back(std::move(name), std::move(value));
}

bool Params::has(std::string_view name) const noexcept {
  return std::any_of(values_.begin(), values_.end(), [&](const auto& kv) { return kv.first == name; });
}

const ParamValue& Params::get(std::string_view name) const {
  for (const auto& [k, v] : values_)
    if (k == name) return v;
  throw std::invalid_argument("parameter '" + std::string(name) + "': missing");
}

double Params::number(std::string_view name) const {
  const ParamValue& v = get(name);
  if (auto* d = std::get_if<double>(&v)) return *d;
  if (auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  wrong(name, "a number");
}

std::int64_t Params::integer(std::string_view name) const {
  const ParamValue& v = get(name);
  if (auto* i = std::get_if<std::int64_t>(&v)) return *i;
  if (auto* d = std::get_if<double>(&v); d && *d == static_cast<double>(static_cast<std::int64_t>(*d)))
    return static_cast<std::int64_t>(*d);
  wrong(name, "an integer");
}

bool Params::boolean(std::string_view name) const {
  if (auto* b = std::get_if<bool>(&get(name))) return *b;
  wrong(name, "true or false");
}

const std::string& Params::text(std::string_view name) const {
  if (auto* s = std::get_if<std::string>(&get(name))) return *s;
  wrong(name, "a string");
}

const std::vector<double>& Params::numbers(std::string_view name) const {
  if (auto* v = std::get_if<std::vector<double>>(&get(name))) return *v;
  wrong(name, "a list of numbers");
}

const std::vector<std::string>& Params::names(std::string_view name) const {
  if (auto* v = std::get_if<std::vector<std::string>>(&get(name))) return *v;
  wrong(name, "a list of names");
}

const std::vector<Params>& Params::records(std::string_view name) const {
  if (auto* v = std::get_if<std::vector<Params>>(&get(name))) return *v;
  wrong(name, "a list of maps");
}

double Params::number_or(std::string_view name, double fallback) const { return has(name) ? number(name) : fallback; }
std::int64_t Params::integer_or(std::string_view name, std::int64_t fallback) const {
  return has(name) ? integer(name) : fallback;
}
bool Params::boolean_or(std::string_view name, bool fallback) const { return has(name) ? boolean(name) : fallback; }
std::string Params::text_or(std::string_view name, std::string fallback) const {
  return has(name) ? text(name) : fallback;
}

ParamSpec number_param(std::string name, std::string doc, std::optional<double> fallback) {
  ParamSpec p = typed_param(std::move(name), ParamSpec::Type::number, std::move(doc), false);
  if (fallback) p.fallback = *fallback;
  return p;
}

ParamSpec integer_param(std::string name, std::string doc, std::optional<std::int64_t> fallback) {
  ParamSpec p = typed_param(std::move(name), ParamSpec::Type::integer, std::move(doc), false);
  if (fallback) p.fallback = *fallback;
  return p;
}

ParamSpec boolean_param(std::string name, std::string doc, bool fallback) {
  ParamSpec p = typed_param(std::move(name), ParamSpec::Type::boolean, std::move(doc), false);
  p.fallback = fallback;
  return p;
}

ParamSpec text_param(std::string name, std::string doc, std::vector<std::string> choices, std::string fallback) {
  ParamSpec p = typed_param(std::move(name), ParamSpec::Type::text, std::move(doc), false);
  p.choices = std::move(choices);
  p.fallback = std::move(fallback);
  return p;
}

ParamSpec signal_param(std::string name, std::string doc) {
  return typed_param(std::move(name), ParamSpec::Type::signal, std::move(doc), true);
}

ParamSpec typed_param(std::string name, ParamSpec::Type type, std::string doc, bool is_required) {
  ParamSpec p;
  p.name = std::move(name);
  p.type = type;
  p.doc = std::move(doc);
  p.required = is_required;
  return p;
}

ParamSpec required(ParamSpec spec) {
  spec.required = true;
  spec.fallback.reset();
  return spec;
}

ParamSpec bounded(ParamSpec spec, std::optional<double> min, std::optional<double> max, bool min_exclusive) {
  spec.min = min;
  spec.max = max;
  spec.min_exclusive = min_exclusive;
  return spec;
}

ParamSpec record_param(std::string name, std::string doc, std::vector<ParamSpec> fields) {
  ParamSpec p = typed_param(std::move(name), ParamSpec::Type::record, std::move(doc), false);
  p.fields = std::move(fields);
  return p;
}

}  // namespace horde

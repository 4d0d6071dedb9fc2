// The JSON of the run records (meta.json, status.json, summary.json, sweep.json), written and
// read with nlohmann-json: fields keep the order they were set in, numbers print in shortest
// round-trip form, and NaN and infinities print as null (JSON has no spelling for them).
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace horde {

using Json = nlohmann::ordered_json;  // an object's fields in insertion order

// `value` indented by two spaces, ending with a newline. Bytes that are not UTF-8 are
// written as U+FFFD (names are checked where they are declared, so none should reach here).
std::string json_text(const Json& value);

// The JSON document in `file`; std::runtime_error naming the file and what is wrong (missing,
// unreadable, or not JSON: with the parser's byte position).
Json read_json_file(const std::filesystem::path& file);

}  // namespace horde

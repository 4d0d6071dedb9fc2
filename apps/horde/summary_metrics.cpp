#include "apps/horde/summary_metrics.h"

#include <fstream>

namespace horde {
using nlohmann::json;

json read_summary(const std::filesystem::path& run_folder) {
  std::ifstream in(run_folder / "summary.json");
  if (!in) return nullptr;
  try {
    return json::parse(in);
  } catch (const json::exception&) {
    return nullptr;
  }
}

namespace {

// One step down from `node` by `segment`; nullptr when there is nothing there.
const json* child(const json& node, const std::string& segment) {
  if (node.is_object()) {
    const auto it = node.find(segment);
    return it == node.end() ? nullptr : &*it;
  }
  if (!node.is_array() || node.empty()) return nullptr;
  if (segment == "last") return &node.back();
  try {
    std::size_t used = 0;
    const long long k = std::stoll(segment, &used);
    const long long n = static_cast<long long>(node.size());
    if (used == segment.size() && k >= -n && k < n) return &node[static_cast<std::size_t>(k < 0 ? n + k : k)];
  } catch (const std::exception&) {
  }
  for (const json& item : node)
    if (item.is_object() && item.contains("name") && item["name"] == segment) return &item;
  return nullptr;
}

// In an array of named objects, the element whose name is the longest prefix of `rest` that
// ends where a segment ends (a name may hold dots: `demons.goal@0.9.rupee`); its name's length
// in *used. Null when none.
const json* named_prefix(const json& node, std::string_view rest, std::size_t* used) {
  const json* best = nullptr;
  std::size_t best_size = 0;
  for (const json& item : node) {
    if (!item.is_object() || !item.contains("name") || !item["name"].is_string()) continue;
    const std::string& name = item["name"].get_ref<const std::string&>();
    const bool whole = rest.size() == name.size() || (rest.size() > name.size() && rest[name.size()] == '.');
    if (whole && rest.starts_with(name) && name.size() > best_size) best = &item, best_size = name.size();
  }
  *used = best_size;
  return best;
}

}  // namespace

std::optional<double> summary_value(const json& summary, const std::string& path) {
  const json* node = &summary;
  std::size_t start = 0;
  while (node && start <= path.size()) {
    if (node->is_array()) {  // a name with dots first, then an index, `last` or a plain name
      std::size_t used = 0;
      if (const json* named = named_prefix(*node, std::string_view(path).substr(start), &used);
          named && path.find('.', start) != std::string::npos && path.find('.', start) < start + used) {
        node = named;
        if (start + used >= path.size()) break;
        start += used + 1;
        continue;
      }
    }
    const auto dot = path.find('.', start);
    node = child(*node, path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  if (!node || !node->is_number()) return std::nullopt;
  return node->get<double>();
}

std::vector<SweepMetric> default_metrics(const json& summary) {
  std::vector<SweepMetric> out;
  if (summary.contains("series")) {
    out.push_back({"series.mean_goal_difference", true});
    out.push_back({"series.bins.last.mean_goal_difference", true});
    return out;
  }
  if (summary.contains("mean_episode_steps_last_tenth")) out.push_back({"mean_episode_steps_last_tenth", false});
  if (summary.contains("demons") && summary["demons"].is_array())
    for (const json& d : summary["demons"])
      if (d.contains("name") && d["name"].is_string())
        out.push_back({"demons." + d["name"].get<std::string>() + ".mean_abs_td_error", false});
  return out;
}

}  // namespace horde

#include "core/horde/experience_log.h"

#include <cerrno>
#include <array>
#include <cstring>
#include <filesystem>

#include "core/horde/state_archive.h"

namespace horde {
namespace {

constexpr std::array<char, 8> kMagic = {'H', 'O', 'R', 'D', 'E', 'X', 'P', '1'};
constexpr std::uint32_t kVersion = 2;  // 2 adds the signals' declared ranges; 1 is still read

template <class T>
void put(std::ofstream& out, const T& value) {
  out.write(reinterpret_cast<const char*>(&value), sizeof(T));
}

std::uint8_t code(StepType t) { return static_cast<std::uint8_t>(t); }

}  // namespace

ExperienceWriter::ExperienceWriter(const std::string& path, const SignalTable& signals, std::size_t actions)
    : path_(path), out_(path, std::ios::binary | std::ios::trunc), signals_(signals.size()) {
  if (!out_) throw ExperienceFileError(path + ": cannot create the experience file");
  out_.write(kMagic.data(), kMagic.size());
  put(out_, kVersion);
  put(out_, static_cast<std::uint32_t>(actions));
  put(out_, static_cast<std::uint32_t>(signals.size()));
  for (const auto& name : signals.names()) {
    put(out_, static_cast<std::uint32_t>(name.size()));
    out_.write(name.data(), static_cast<std::streamsize>(name.size()));
  }
  for (std::size_t k = 0; k < signals.size(); ++k) {
    const std::optional<SignalRange> range = signals.range(k);
    put(out_, static_cast<std::uint8_t>(range ? 1 : 0));
    if (range) {
      put(out_, range->min);
      put(out_, range->max);
    }
  }
}

ExperienceWriter::ExperienceWriter(const std::string& path, const SignalTable& signals, std::uint64_t bytes,
                                   std::uint64_t records)
    : path_(path), signals_(signals.size()), records_(records) {
  std::error_code ec;
  const std::uint64_t size = std::filesystem::file_size(path, ec);
  if (ec || size < bytes)
    throw ExperienceFileError(path + ": cannot resume the recording: the file " +
                              (ec ? "is missing" : "has " + std::to_string(size) + " bytes") + ", the checkpoint expects " +
                              std::to_string(bytes));
  std::filesystem::resize_file(path, bytes, ec);
  if (ec) throw ExperienceFileError(path + ": cannot cut the recording back to byte " + std::to_string(bytes));
  out_.open(path, std::ios::binary | std::ios::app);
  if (!out_) throw ExperienceFileError(path + ": cannot reopen the experience file");
}

std::uint64_t ExperienceWriter::bytes() {
  flush();
  return static_cast<std::uint64_t>(out_.tellp());
}

void ExperienceWriter::write_step(StepType type, double reward, double discount, std::span<const double> observation,
                                  const Index* action, double behaviour_prob) {
  put(out_, code(type));
  put(out_, reward);
  put(out_, discount);
  out_.write(reinterpret_cast<const char*>(observation.data()),
             static_cast<std::streamsize>(signals_ * sizeof(double)));
  if (action) {
    put(out_, static_cast<std::uint32_t>(*action));
    put(out_, behaviour_prob);
  }
  ++records_;
  if (!out_) throw ExperienceFileError(path_ + ": cannot write: " + std::strerror(errno));
}

void ExperienceWriter::record(const Horde& horde) {
  const Index action = horde.action();
  const double prob = horde.behaviour_probability();
  const auto env_signals = [&](std::span<const double> all) { return all.first(signals_); };
  if (horde.steps() == 0) {  // just started: the first step of the first episode
    write_step(StepType::first, 0, 1, env_signals(horde.signals()), &action, prob);
    return;
  }
  const TimeStep& last = horde.last_step();
  if (horde.episode_ended()) {
    write_step(StepType::last, last.reward, last.discount, env_signals(horde.arrived_signals()), nullptr, 0);
    // A self-driven Horde has already begun the next episode; one driven from outside waits for begin().
    if (!horde.driven_externally()) write_step(StepType::first, 0, 1, env_signals(horde.signals()), &action, prob);
  } else if (horde.episode_steps() == 0) {  // driven from outside: begin() opened an episode
    write_step(StepType::first, 0, 1, env_signals(horde.signals()), &action, prob);
  } else {
    write_step(StepType::mid, last.reward, last.discount, env_signals(horde.signals()), &action, prob);
  }
}

void ExperienceWriter::flush() {
  out_.flush();
  if (!out_) throw ExperienceFileError(path_ + ": cannot write: " + std::strerror(errno));
}

ReplayEnvironment::Opened ReplayEnvironment::open(const std::string& path) {
  Opened o{std::ifstream(path, std::ios::binary), {}, {}, 0};
  std::ifstream& in = o.in;
  if (!in) throw ExperienceFileError(path + ": cannot open the experience file");
  auto bad = [&](const std::string& what) {
    return ExperienceFileError(path + ": byte " + std::to_string(static_cast<long long>(in.tellg())) + ": " + what);
  };
  std::array<char, 8> magic{};
  in.read(magic.data(), magic.size());
  if (!in || magic != kMagic) throw ExperienceFileError(path + ": byte 0: not a Horde experience file (bad magic)");
  std::uint32_t version = 0, actions = 0, count = 0;
  in.read(reinterpret_cast<char*>(&version), 4);
  if (!in) throw ExperienceFileError(path + ": byte 8: truncated header");
  if (version != 1 && version != kVersion)
    throw ExperienceFileError(path + ": byte 8: unsupported format version " + std::to_string(version) +
                              " (this build reads versions 1 and 2)");
  in.read(reinterpret_cast<char*>(&actions), 4);
  in.read(reinterpret_cast<char*>(&count), 4);
  if (!in) throw ExperienceFileError(path + ": byte 12: truncated header");
  if (actions == 0) throw ExperienceFileError(path + ": byte 12: the recording declares 0 actions");
  if (count > 100000) throw ExperienceFileError(path + ": byte 16: implausible signal count " + std::to_string(count));
  for (std::uint32_t k = 0; k < count; ++k) {
    std::uint32_t length = 0;
    in.read(reinterpret_cast<char*>(&length), 4);
    if (!in || length == 0 || length > 4096) throw bad("bad length of signal name " + std::to_string(k));
    std::string name(length, '\0');
    in.read(name.data(), length);
    if (!in) throw bad("truncated signal name " + std::to_string(k));
    o.signals.push_back(std::move(name));
  }
  o.ranges.assign(count, std::nullopt);
  for (std::uint32_t k = 0; version >= 2 && k < count; ++k) {
    std::uint8_t has = 0;
    in.read(reinterpret_cast<char*>(&has), 1);
    if (!in || has > 1) throw bad("bad range flag of signal " + std::to_string(k));
    if (!has) continue;
    SignalRange r;
    in.read(reinterpret_cast<char*>(&r.min), 8);
    in.read(reinterpret_cast<char*>(&r.max), 8);
    if (!in) throw bad("truncated range of signal " + std::to_string(k));
    if (!(r.min < r.max)) throw bad("empty range of signal " + std::to_string(k));
    o.ranges[k] = r;
  }
  o.actions = actions;
  return o;
}

ReplayEnvironment::ReplayEnvironment(const std::string& path) : ReplayEnvironment(path, open(path)) {}

ReplayEnvironment::ReplayEnvironment(const std::string& path, Opened opened)
    : Environment("replay", SignalTable(opened.signals, opened.ranges), opened.actions, 0),
      path_(path),
      in_(std::move(opened.in)) {}

void ReplayEnvironment::fail(const std::string& what) {
  throw ExperienceFileError(path_ + ": byte " + std::to_string(static_cast<long long>(in_.tellg())) + ": " + what);
}

bool ReplayEnvironment::read_record(StepType& type, double& reward, double& discount) {
  std::uint8_t t = 0;
  in_.read(reinterpret_cast<char*>(&t), 1);
  if (in_.eof() && in_.gcount() == 0) return false;
  const auto start = static_cast<long long>(in_.tellg()) - 1;
  auto truncated = [&](const char* what) {
    throw ExperienceFileError(path_ + ": byte " + std::to_string(start) + ": truncated record (" + what + ")");
  };
  if (t > 2) fail("unknown step type " + std::to_string(t) + " (expected 0 first, 1 mid, 2 last)");
  type = static_cast<StepType>(t);
  in_.read(reinterpret_cast<char*>(&reward), 8);
  in_.read(reinterpret_cast<char*>(&discount), 8);
  if (!in_) truncated("reward, discount");
  in_.read(reinterpret_cast<char*>(observation()), static_cast<std::streamsize>(signals().size() * sizeof(double)));
  if (!in_) truncated("observation");
  has_action_ = type != StepType::last;
  if (has_action_) {
    std::uint32_t a = 0;
    in_.read(reinterpret_cast<char*>(&a), 4);
    in_.read(reinterpret_cast<char*>(&behaviour_prob_), 8);
    if (!in_) truncated("action, behaviour probability");
    if (a >= num_actions())
      fail("action " + std::to_string(a) + " out of range (the recording has " + std::to_string(num_actions()) +
           " actions)");
    if (!(behaviour_prob_ > 0 && behaviour_prob_ <= 1))
      fail("behaviour probability " + std::to_string(behaviour_prob_) + " outside (0, 1]");
    action_ = a;
  }
  return true;
}

void ReplayEnvironment::begin_episode(Rng&) {
  StepType type;
  double reward, discount;
  if (!read_record(type, reward, discount)) throw EndOfExperience();
  if (type != StepType::first) fail("expected the first step of an episode");
}

Environment::Outcome ReplayEnvironment::transition(Index action, Rng&) {
  if (!has_action_ || action != action_) fail("the replayed action differs from the recorded one");
  StepType type;
  double reward, discount;
  if (!read_record(type, reward, discount)) throw EndOfExperience();
  if (type == StepType::first) fail("an episode starts before the previous one ended");
  const bool last = type == StepType::last;
  return Outcome{reward, discount, last && discount == 0, last && discount != 0};
}

void ReplayEnvironment::save_state(StateWriter& out) const {
  out.io(path_);
  out.io(static_cast<std::uint64_t>(const_cast<std::ifstream&>(in_).tellg()));
  out.io(has_action_);
  out.io(action_);
  out.io(behaviour_prob_);
}

void ReplayEnvironment::load_state(StateReader& in) {
  std::string path;
  in.io(path);
  if (path != path_) in.fail("the checkpoint replays " + path + ", this run replays " + path_);
  std::uint64_t position = 0;
  in.io(position);
  in_.clear();
  in_.seekg(static_cast<std::streamoff>(position));
  if (!in_) in.fail("cannot seek " + path_ + " to byte " + std::to_string(position));
  in.io(has_action_);
  in.io(action_);
  in.io(behaviour_prob_);
}

std::pair<Index, double> ReplayEnvironment::next_action() {
  if (!has_action_) fail("no recorded action at this step");
  return {action_, behaviour_prob_};
}

}  // namespace horde

#include "apps/horde/cell_pool.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <map>
#include <stdexcept>
#include <thread>

#include "apps/horde/interrupt.h"

namespace horde {
namespace fs = std::filesystem;

std::string self_executable() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the horde program through /proc/self/exe: " + ec.message());
  return exe.string();
}

pid_t start_cell(const std::string& program, const ManifestCell& cell) {
  const fs::path sweep = cell.sweep, run = sweep / cell.cell.folder;
  const fs::path log = sweep / "logs" / (std::to_string(cell.cell.index) + ".log");
  fs::remove_all(run);
  fs::create_directories(run.parent_path());
  fs::create_directories(log.parent_path());
  std::vector<std::string> args = {program, "run", cell.base};
  args.insert(args.end(), cell.cell.overrides.begin(), cell.cell.overrides.end());
  for (const char* a : {"--quiet", "--out"}) args.emplace_back(a);
  args.push_back(run.string());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("cannot start a cell: fork failed"));
  if (pid == 0) {
    setpgid(0, 0);  // Ctrl-C reaches the sweep only; the sweep stops its cells
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
      close(fd);
    }
    execv(argv[0], argv.data());
    _exit(127);
  }
  setpgid(pid, pid);  // also here, so that no signal to the sweep's group reaches the cell before it runs
  return pid;
}

CellOutcome outcome_of(int raw) {
  if (WIFEXITED(raw) && WEXITSTATUS(raw) == kInterruptedExit) return {"interrupted", kInterruptedExit};
  if (WIFEXITED(raw)) return {WEXITSTATUS(raw) == 0 ? "done" : "failed", WEXITSTATUS(raw)};
  return {"killed", WIFSIGNALED(raw) ? WTERMSIG(raw) : -1};
}

namespace {

// Stops every running cell and reports them, and the cells never started, as interrupted.
void stop_all(std::map<pid_t, const ManifestCell*>& running, const std::vector<ManifestCell>& cells, std::size_t next,
              const std::function<void(const ManifestCell&, const CellOutcome&)>& finished) {
  for (const auto& [pid, cell] : running) kill(pid, SIGTERM);
  for (const auto& [pid, cell] : running) {
    int raw = 0;
    while (waitpid(pid, &raw, 0) < 0 && errno == EINTR) {
    }
    const CellOutcome ended = outcome_of(raw);  // a cell that finished just before the interrupt is done
    finished(*cell, ended.status == "done" ? ended : CellOutcome{"interrupted", ended.exit_code});
  }
  running.clear();
  for (std::size_t k = next; k < cells.size(); ++k) finished(cells[k], {"interrupted", 0});
}

}  // namespace

bool run_cells(const std::vector<ManifestCell>& cells, std::size_t jobs,
               const std::function<void(const ManifestCell&, const CellOutcome&)>& finished,
               const std::function<void(const ManifestCell&)>& started) {
  const std::string program = self_executable();
  InterruptGuard guard;
  std::map<pid_t, const ManifestCell*> running;
  std::size_t next = 0;
  while (next < cells.size() || !running.empty()) {
    if (interrupted) {
      stop_all(running, cells, next, finished);
      return false;
    }
    while (running.size() < std::max<std::size_t>(1, jobs) && next < cells.size()) {
      running[start_cell(program, cells[next])] = &cells[next];
      if (started) started(cells[next]);
      ++next;
    }
    int raw = 0;
    const pid_t pid = waitpid(-1, &raw, WNOHANG);
    const auto it = pid > 0 ? running.find(pid) : running.end();
    if (it == running.end()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      continue;
    }
    const ManifestCell* cell = it->second;
    running.erase(it);
    finished(*cell, outcome_of(raw));
  }
  return true;
}

}  // namespace horde

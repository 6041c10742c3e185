#pragma once
/// @file Helpers for the fire team's end-to-end tests: child processes (the mini kernel and the launcher)
/// with their output in files, a temporary map folder (symlinked map.gml + a written scenario), and a helper
/// that runs one kernel + team pair and collects the kernel's JSON summary and the team's decision log.

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace rcrs::agent::e2e {

/// The whole content of a file ("" when absent).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

/// A child process with stdout and stderr redirected to files.
class Child {
 public:
  /// Starts `argv` (argv[0] is the program path).
  Child(const std::vector<std::string>& argv, const std::filesystem::path& out,
        const std::filesystem::path& err)
      : out_(out), err_(err) {
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&fa, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    if (posix_spawn(&pid_, args[0], &fa, nullptr, args.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&fa);
  }
  ~Child() {
    if (pid_ > 0 && !status_) {
      ::kill(pid_, SIGKILL);
      int st = 0;
      ::waitpid(pid_, &st, 0);
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  /// True when the process was started.
  bool started() const { return pid_ > 0; }
  /// The process id.
  pid_t pid() const { return pid_; }
  /// The process's peak resident set so far, kB (VmHWM of /proc/PID/status; -1 when unreadable).
  long peak_rss_kb() const {
    std::ifstream in("/proc/" + std::to_string(pid_) + "/status");
    std::string line;
    while (std::getline(in, line)) {
      if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
    }
    return -1;
  }
  /// Waits up to `timeout`; the exit code (128 + signal when killed), or nullopt on timeout.
  std::optional<int> wait(std::chrono::milliseconds timeout) {
    if (status_) return status_;
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (true) {
      int st = 0;
      const pid_t r = ::waitpid(pid_, &st, WNOHANG);
      if (r == pid_) {
        status_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
        return status_;
      }
      if (std::chrono::steady_clock::now() >= end) return std::nullopt;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  /// Sends a signal.
  void kill(int sig) { ::kill(pid_, sig); }
  /// Standard output so far.
  std::string out() const { return slurp(out_); }
  /// Standard error so far.
  std::string err() const { return slurp(err_); }

 private:
  pid_t pid_ = -1;
  std::optional<int> status_;
  std::filesystem::path out_, err_;
};

/// A fresh temporary folder, removed at the end.
class TempDir {
 public:
  /// Creates a folder named after `tag`.
  explicit TempDir(const std::string& tag) {
    static int counter = 0;
    dir_ = std::filesystem::temp_directory_path() /
           ("rcrs-fire-e2e-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_ / "map");
  }
  ~TempDir() {
    std::error_code ec;
    if (std::getenv("RCRS_KEEP_E2E") == nullptr) std::filesystem::remove_all(dir_, ec);
  }
  /// The folder.
  const std::filesystem::path& dir() const { return dir_; }
  /// Links a map.gml and writes scenario entries into dir()/map.
  void make_map(const std::filesystem::path& gml, const std::string& entries) const {
    std::filesystem::create_symlink(std::filesystem::absolute(gml), dir_ / "map" / "map.gml");
    std::ofstream(dir_ / "map" / "scenario.xml")
        << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<scenario:scenario "
           "xmlns:scenario=\"urn:roborescue:map:scenario\">\n"
        << entries << "</scenario:scenario>\n";
  }

 private:
  std::filesystem::path dir_;
};

/// Waits until the kernel printed its port ("listening on 127.0.0.1:PORT"); 0 on timeout.
inline int wait_for_port(const Child& kernel,
                         std::chrono::milliseconds timeout = std::chrono::milliseconds(20000)) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    const std::string out = kernel.out();
    const auto at = out.find("listening on ");
    if (at != std::string::npos) {
      const auto colon = out.find(':', at);
      const auto stop = out.find(' ', colon);
      if (colon != std::string::npos && stop != std::string::npos)
        return std::stoi(out.substr(colon + 1, stop - colon - 1));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return 0;
}

/// Reads a JSON-lines file.
inline std::vector<nlohmann::json> read_json_lines(const std::filesystem::path& p) {
  std::vector<nlohmann::json> out;
  std::ifstream in(p);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty()) out.push_back(nlohmann::json::parse(line));
  }
  return out;
}

}  // namespace rcrs::agent::e2e

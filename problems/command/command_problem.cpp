#include "optbench/problems/command/command_problem.hpp"

#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <thread>

#include <nlohmann/json.hpp>

#include "optbench/core/errors.hpp"
#include "optbench/core/json_input.hpp"
#include "optbench/core/parameters.hpp"
#include "optbench/problems/command/reply.hpp"

extern char** environ;

namespace optbench::command {

namespace {
using Clock = std::chrono::steady_clock;
constexpr const char* protocol_name = "optbench-command/1";

enum class Fault { crashed, hung, garbled };

struct ChildFault {
  Fault kind;
  std::string what;
};

int milliseconds_left(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
  if (left.count() <= 0) return 0;
  return static_cast<int>(std::min<long long>(left.count(), std::numeric_limits<int>::max()));
}
}  // namespace

// One program: its process (group) id and our end of the socket pair that is
// its stdin and stdout. pid < 0: not running.
struct CommandProblem::Child {
  pid_t pid = -1;
  int fd = -1;
  std::string pending;  // bytes read after the last complete line

  [[nodiscard]] bool running() const { return pid > 0; }

  void start(const std::string& command) {
    int sv[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0)
      throw NumericalError(std::string("command: socketpair failed: ") + std::strerror(errno));
    posix_spawn_file_actions_t actions;
    posix_spawnattr_t attributes;
    posix_spawn_file_actions_init(&actions);
    posix_spawnattr_init(&attributes);
    // The child's stdin and stdout are its end of the pair (dup2 clears
    // close-on-exec); ours is closed on exec. Its own process group, so a
    // kill reaches what the shell started; default SIGPIPE, empty mask.
    posix_spawn_file_actions_adddup2(&actions, sv[1], STDIN_FILENO);
    posix_spawn_file_actions_adddup2(&actions, sv[1], STDOUT_FILENO);
    sigset_t none, pipe_default;
    sigemptyset(&none);
    sigemptyset(&pipe_default);
    sigaddset(&pipe_default, SIGPIPE);
    posix_spawnattr_setsigmask(&attributes, &none);
    posix_spawnattr_setsigdefault(&attributes, &pipe_default);
    posix_spawnattr_setpgroup(&attributes, 0);
    posix_spawnattr_setflags(&attributes, static_cast<short>(POSIX_SPAWN_SETPGROUP |
                                                             POSIX_SPAWN_SETSIGMASK |
                                                             POSIX_SPAWN_SETSIGDEF));
    std::string shell = "/bin/sh", dash_c = "-c", line = command;
    char* argv[] = {shell.data(), dash_c.data(), line.data(), nullptr};
    pid_t spawned = -1;
    const int status = ::posix_spawn(&spawned, "/bin/sh", &actions, &attributes, argv, environ);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attributes);
    ::close(sv[1]);
    if (status != 0) {
      ::close(sv[0]);
      throw NumericalError(std::string("command: cannot start /bin/sh: ") + std::strerror(status));
    }
    pid = spawned;
    fd = sv[0];
    pending.clear();
  }

  // Ends the program at once (SIGKILL to its group) and reaps it.
  void kill_now() {
    if (fd >= 0) ::close(fd);
    fd = -1;
    if (pid > 0) {
      ::kill(-pid, SIGKILL);
      ::kill(pid, SIGKILL);
      int status = 0;
      while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
    }
    pid = -1;
    pending.clear();
  }

  // End of input for the program, a short grace period, then SIGKILL.
  void stop_gracefully() {
    if (pid <= 0) return;
    ::shutdown(fd, SHUT_WR);
    const auto deadline = Clock::now() + std::chrono::milliseconds(500);
    int status = 0;
    while (Clock::now() < deadline) {
      const pid_t done = ::waitpid(pid, &status, WNOHANG);
      if (done == pid || (done < 0 && errno != EINTR)) {
        ::kill(-pid, SIGKILL);  // whatever the shell left behind in the group
        ::close(fd);
        fd = -1;
        pid = -1;
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    kill_now();
  }

  void send_line(const std::string& line, Clock::time_point deadline) {
    std::size_t sent = 0;
    while (sent < line.size()) {
      pollfd p{fd, POLLOUT, 0};
      const int ready = ::poll(&p, 1, milliseconds_left(deadline));
      if (ready < 0 && errno == EINTR) continue;
      if (ready == 0) throw ChildFault{Fault::hung, "the program did not read its input in time"};
      const ssize_t n = ::send(fd, line.data() + sent, line.size() - sent, MSG_NOSIGNAL);
      if (n < 0) {
        if (errno == EINTR || errno == EAGAIN) continue;
        throw ChildFault{Fault::crashed, std::string("writing to the program failed (") +
                                             std::strerror(errno) + "): it died"};
      }
      sent += static_cast<std::size_t>(n);
    }
  }

  std::string read_line(Clock::time_point deadline) {
    for (;;) {
      const auto end = pending.find('\n');
      if (end != std::string::npos) {
        std::string line = pending.substr(0, end);
        pending.erase(0, end + 1);
        return line;
      }
      if (pending.size() > kMaxJsonBytes)
        throw ChildFault{Fault::garbled, "reply line longer than " +
                                             std::to_string(kMaxJsonBytes) + " bytes"};
      pollfd p{fd, POLLIN, 0};
      const int left = milliseconds_left(deadline);
      const int ready = left > 0 ? ::poll(&p, 1, left) : 0;
      if (ready < 0 && errno == EINTR) continue;
      if (ready == 0) throw ChildFault{Fault::hung, "no reply within the time limit"};
      char buffer[65536];
      const ssize_t n = ::recv(fd, buffer, sizeof buffer, 0);
      if (n < 0) {
        if (errno == EINTR || errno == EAGAIN) continue;
        throw ChildFault{Fault::crashed, std::string("reading from the program failed (") +
                                             std::strerror(errno) + ")"};
      }
      if (n == 0) throw ChildFault{Fault::crashed, "the program closed its output (it exited or crashed)"};
      pending.append(buffer, static_cast<std::size_t>(n));
    }
  }
};

CommandProblem::CommandProblem(CommandOptions options) : options_(std::move(options)) {
  if (options_.command.empty()) throw ConfigError("command: option 'command' is required");
  if (options_.dimension < 1)
    throw ConfigError("command: dimension = " + std::to_string(options_.dimension) +
                      " must be at least 1");
  if (!(options_.lower < options_.upper))
    throw ConfigError("command: lower = " + std::to_string(options_.lower) +
                      " must be below upper = " + std::to_string(options_.upper));
  if (!(options_.timeout > 0.0))
    throw ConfigError("command: timeout = " + std::to_string(options_.timeout) + " must be > 0");
  if (options_.processes < 1)
    throw ConfigError("command: processes = " + std::to_string(options_.processes) +
                      " must be at least 1");
}

CommandProblem::~CommandProblem() {
  std::lock_guard lock(mutex_);
  for (auto& child : idle_) child->stop_gracefully();
}

Bounds CommandProblem::bounds() const {
  return {Vector::Constant(options_.dimension, options_.lower),
          Vector::Constant(options_.dimension, options_.upper)};
}

std::unique_ptr<CommandProblem::Child> CommandProblem::acquire() const {
  std::unique_lock lock(mutex_);
  idle_changed_.wait(lock, [&] { return !idle_.empty() || running_ < options_.processes; });
  if (!idle_.empty()) {
    auto child = std::move(idle_.back());
    idle_.pop_back();
    return child;
  }
  ++running_;
  return std::make_unique<Child>();
}

void CommandProblem::release(std::unique_ptr<Child> child) const {
  {
    std::lock_guard lock(mutex_);
    idle_.push_back(std::move(child));
  }
  idle_changed_.notify_one();
}

void CommandProblem::request(Child& child, const Population& xs, Eigen::Index first,
                             Eigen::Index count, Eigen::Ref<Eigen::VectorXd> values) const {
  using nlohmann::json;
  const auto dims = static_cast<Eigen::Index>(options_.dimension);
  json batch = json::array();
  for (Eigen::Index c = first; c < first + count; ++c) {
    if (xs.rows() != dims)
      throw ConfigError("command: candidate has " + std::to_string(xs.rows()) +
                        " coordinates, dimension is " + std::to_string(dims));
    json row = json::array();
    for (Eigen::Index i = 0; i < dims; ++i) row.push_back(xs(i, c));
    batch.push_back(std::move(row));
  }
  const std::int64_t id = next_id_.fetch_add(1);
  const std::string line = json{{"id", id}, {"x", std::move(batch)}}.dump() + "\n";
  try {
    double allowance = options_.timeout * static_cast<double>(count);
    if (!child.running()) {
      allowance += options_.startup_timeout;
      if (starts_.load() >= options_.max_starts)
        throw NumericalError("command: the program was started " +
                             std::to_string(options_.max_starts) +
                             " times (max_starts); no more restarts");
      child.start(options_.command);
      ++starts_;
      json hello = {{"protocol", protocol_name},
                    {"dimension", options_.dimension},
                    {"lower", std::vector<double>(static_cast<std::size_t>(dims), options_.lower)},
                    {"upper", std::vector<double>(static_cast<std::size_t>(dims), options_.upper)}};
      child.send_line(hello.dump() + "\n",
                      Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                         std::chrono::duration<double>(options_.startup_timeout)));
    }
    ++requests_;
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(allowance));
    child.send_line(line, deadline);
    const std::string reply_text = child.read_line(deadline);
    try {
      read_reply(reply_text, id, count, values);
    } catch (const ConfigError& e) {
      throw ChildFault{Fault::garbled, e.what()};
    }
  } catch (const ChildFault& fault) {
    child.kill_now();
    switch (fault.kind) {
      case Fault::crashed: ++crashed_; break;
      case Fault::hung: ++hung_; break;
      case Fault::garbled: ++garbled_; break;
    }
    const char* kind = fault.kind == Fault::crashed ? "crashed"
                       : fault.kind == Fault::hung  ? "hung"
                                                    : "garbled reply";
    throw NumericalError(std::string("command (") + kind + "): " + fault.what);
  }
}

void CommandProblem::evaluate_batch(const Population& xs, Eigen::Index first, Eigen::Index count,
                                    Eigen::Ref<Eigen::VectorXd> values) const {
  if (count <= 0) return;
  auto child = acquire();
  try {
    request(*child, xs, first, count, values.segment(first, count));
  } catch (...) {
    release(std::move(child));
    throw;
  }
  release(std::move(child));
}

double CommandProblem::evaluate(const VectorRef& x) const {
  Population one = x;
  Eigen::VectorXd value(1);
  evaluate_batch(one, 0, 1, value);
  return value(0);
}

CommandFailures CommandProblem::failures() const {
  return {crashed_.load(), hung_.load(), garbled_.load(), starts_.load(), requests_.load()};
}

nlohmann::json CommandProblem::describe(const VectorRef& x) const {
  nlohmann::json out = {{"command", options_.command}};
  try {
    out["f"] = evaluate(x);
  } catch (const std::exception& e) {
    out["error"] = e.what();
  }
  const auto f = failures();
  out["failures"] = {{"crashed", f.crashed}, {"hung", f.hung}, {"garbled", f.garbled},
                     {"starts", f.starts}, {"requests", f.requests}};
  return out;
}

RegistryEntry<Problem> command_registry_entry() {
  return parsed_entry<Problem>(
      "command",
      "objective computed by an external program over JSON lines on stdin/stdout "
      "(optbench-command/1)",
      {ParameterSpec::text("command", "",
                           "program to run (by /bin/sh -c); speaks optbench-command/1 JSON lines "
                           "on stdin/stdout"),
       ParameterSpec::integer("dimension", 2, 1, 100000, "number of decision variables"),
       ParameterSpec::real("lower", -5.0, -1e300, 1e300, "lower bound of every coordinate"),
       ParameterSpec::real("upper", 5.0, -1e300, 1e300, "upper bound of every coordinate"),
       ParameterSpec::real("timeout", 10.0, 1e-3, 1e6,
                           "seconds per candidate for the reply (a batch of n gets n x timeout)"),
       ParameterSpec::real("startup_timeout", 30.0, 0.0, 1e6,
                           "extra seconds for the first reply after the program (re)starts"),
       ParameterSpec::integer("processes", 1, 1, 1024,
                              "program instances at most (one per concurrent batch)"),
       ParameterSpec::integer("max_starts", 100, 1, 1000000,
                              "program starts at most, restarts after a failure included")},
      [](const Parameters& p) -> std::unique_ptr<Problem> {
        CommandOptions o;
        o.command = p.text("command");
        o.dimension = static_cast<int>(p.integer("dimension"));
        o.lower = p.real("lower");
        o.upper = p.real("upper");
        o.timeout = p.real("timeout");
        o.startup_timeout = p.real("startup_timeout");
        o.processes = static_cast<int>(p.integer("processes"));
        o.max_starts = static_cast<int>(p.integer("max_starts"));
        return std::make_unique<CommandProblem>(o);
      });
}

}  // namespace optbench::command

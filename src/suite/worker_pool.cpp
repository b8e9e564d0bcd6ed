// Worker processes for the suite (worker_pool.h): a pipe of case indices in, a pipe of result
// lines out, a per-case deadline kept by the parent.
#include "suite/worker_pool.h"

#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstring>
#include <deque>
#include <filesystem>
#include <iostream>
#include <optional>
#include <thread>

#include <nlohmann/json.hpp>

#include "base/error.h"
#include "base/input_file.h"
#include "base/json_input.h"
#include "base/output_file.h"
#include "suite/case_runner.h"
#include "suite/child_processes.h"
#include "suite/ending_signals.h"
#include "suite/outside_command.h"
#include "suite/suite_json.h"

namespace pipediff {
namespace {

using Clock = std::chrono::steady_clock;

struct Worker {
  pid_t pid = -1;
  int to = -1, from = -1;          // its stdin, its result pipe
  std::string log;                 // its stderr
  std::string received;            // bytes of a result line not yet complete
  std::optional<std::size_t> job;  // index into the jobs being run
  Clock::time_point deadline;
};

struct Job {
  std::size_t case_index;
  int attempt = 0;
};

std::string ends_of(const std::string& log) {
  const std::string line = last_line_of(log, 300);
  return line.empty() ? "" : " (its last words: " + line + ")";
}

class Pool {
 public:
  Pool(const std::vector<SuiteCase>& cases, const std::vector<std::size_t>& chosen,
       const PoolOptions& options)
      : cases_(cases), chosen_(chosen), options_(options) {
    std::filesystem::create_directories(options.out + "/.work");
    cases_file_ = options.out + "/.work/cases.json";
    write_output_file(cases_file_, options.manifest_folder + "\n" + cases_json(cases) + "\n");
    for (std::size_t i = 0; i < chosen.size(); ++i) queue_.push_back({i, 0});
    results_.resize(chosen.size());
    first_.resize(chosen.size());
    const int jobs = int(std::min<std::size_t>(std::size_t(std::max(1, options.jobs)),
                                               std::max<std::size_t>(1, chosen.size())));
    workers_.resize(std::size_t(jobs));
  }

  // An idle worker is told to finish (end of its input); one with a case in hand, which an
  // error or a signal left, is killed. Then whatever they left behind.
  ~Pool() {
    for (Worker& w : workers_) stop(w, w.job.has_value());
    end_children_except({});
  }

  std::vector<CaseResult> run() {
    while (finished_ < chosen_.size()) {
      // The workers run in their own process groups, out of the terminal's reach: the pool's
      // destructor ends them.
      stop_if_ending();
      for (std::size_t i = 0; i < workers_.size(); ++i) hand_out(workers_[i], i);
      wait_for_results();
      if (options_.waiting) options_.waiting();
    }
    return std::move(results_);
  }

 private:
  double timeout_of(const SuiteCase& c) const {
    return options_.timeout > 0.0 ? options_.timeout : c.timeout;
  }

  void start(Worker& w, std::size_t slot) {
    int to[2], from[2];
    if (pipe(to) != 0 || pipe(from) != 0) throw InputError("suite: could not make a pipe");
    w.log = options_.out + "/.work/worker-" + std::to_string(slot) + ".log";
    const pid_t runner = getpid();
    const pid_t pid = fork();
    if (pid < 0) throw InputError("suite: could not start a worker process (fork)");
    if (pid == 0) {
      // Its own process group, out of the terminal's reach; SIGTERM when the runner ends, even
      // by kill -9, so that the worker ends its command and what that left (worker_main).
      setpgid(0, 0);
      if (!die_with_parent(runner, SIGTERM)) _exit(127);
      reset_signals_for_exec();
      dup2(to[0], 0);
      dup2(from[1], 3);
      const int log = open(w.log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
      if (log >= 0) dup2(log, 2);
      for (int fd = 4; fd < 1024; ++fd) close(fd);
      const int null = open("/dev/null", O_WRONLY);
      if (null >= 0) dup2(null, 1);
      const std::string threads = std::to_string(options_.threads);
      execl(options_.program.c_str(), "pipediff", "suite", "--worker", cases_file_.c_str(), "--out",
            options_.out.c_str(), "--threads", threads.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    setpgid(pid, pid);
    close(to[0]);
    close(from[1]);
    fcntl(to[1], F_SETFD, FD_CLOEXEC);
    fcntl(from[0], F_SETFD, FD_CLOEXEC);
    w.pid = pid;
    w.to = to[1];
    w.from = from[0];
    w.received.clear();
  }

  // Ends the worker: killed (its whole group) when `kill_it`, else told to finish by EOF. A
  // killed worker's command dies with it (outside_command.h) and what the command left comes to
  // this process, which adopted it: ended here, the other workers kept.
  int stop(Worker& w, bool kill_it) {
    if (w.pid < 0) return 0;
    if (kill_it) kill(-w.pid, SIGKILL);
    if (w.to >= 0) close(w.to);
    if (w.from >= 0) close(w.from);
    int status = 0;
    while (waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
    }
    w = Worker{};
    if (kill_it) end_children_except(worker_pids());
    return status;
  }

  std::vector<pid_t> worker_pids() const {
    std::vector<pid_t> pids;
    for (const Worker& w : workers_) {
      if (w.pid > 0) pids.push_back(w.pid);
    }
    return pids;
  }

  void hand_out(Worker& w, std::size_t slot) {
    if (w.job || queue_.empty()) return;
    if (w.pid < 0) start(w, slot);
    const std::size_t job = jobs_.size();
    jobs_.push_back(queue_.front());
    queue_.pop_front();
    const std::string line = std::to_string(chosen_[jobs_[job].case_index]) + "\n";
    w.job = job;
    w.deadline =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
                           timeout_of(cases_[chosen_[jobs_[job].case_index]])));
    if (write(w.to, line.data(), line.size()) != ssize_t(line.size())) {
      // The worker is gone already; reading its pipe says how.
    }
  }

  void wait_for_results() {
    std::vector<pollfd> fds;
    std::vector<Worker*> polled;
    Clock::time_point next = Clock::now() + std::chrono::milliseconds(500);
    for (Worker& w : workers_) {
      if (!w.job) continue;
      fds.push_back({w.from, POLLIN, 0});
      polled.push_back(&w);
      next = std::min(next, w.deadline);
    }
    const auto wait =
        std::chrono::duration_cast<std::chrono::milliseconds>(next - Clock::now()).count();
    if (poll(fds.data(), fds.size(), int(std::max<long long>(0, wait))) < 0 && errno != EINTR) {
      throw InputError(std::string("suite: poll failed: ") + std::strerror(errno));
    }
    for (std::size_t i = 0; i < fds.size(); ++i) {
      Worker& w = *polled[i];
      if (fds[i].revents) read_from(w);
    }
    const Clock::time_point now = Clock::now();
    for (Worker& w : workers_) {
      if (!w.job || now < w.deadline) continue;
      const Job job = jobs_[*w.job];
      const SuiteCase& c = cases_[chosen_[job.case_index]];
      stop(w, true);
      CaseResult r =
          unfinished(c, Outcome::timeout,
                     "ran past its time limit of " + seconds(timeout_of(c)) + " and was killed");
      r.seconds = timeout_of(c);
      record(job, std::move(r));
    }
  }

  void read_from(Worker& w) {
    char buffer[65536];
    const ssize_t n = read(w.from, buffer, sizeof buffer);
    if (n > 0) {
      w.received.append(buffer, std::size_t(n));
      const auto end = w.received.find('\n');
      if (end == std::string::npos) return;
      const std::string line = w.received.substr(0, end);
      w.received.erase(0, end + 1);
      const Job job = jobs_[*w.job];
      w.job.reset();
      run_error(line);
      CaseResult r;
      try {
        r = parse_case_json(line, "the worker's answer");
      } catch (const std::exception& e) {
        r = unfinished(cases_[chosen_[job.case_index]], Outcome::internal_error,
                       std::string("the worker's answer did not parse: ") + e.what());
      }
      record(job, std::move(r));
      return;
    }
    // End of the pipe: the worker died with the case in hand.
    const Job job = jobs_[*w.job];
    const std::string log = w.log;
    const int status = stop(w, false);
    std::string how = WIFSIGNALED(status)
                          ? "died of signal " + std::to_string(WTERMSIG(status)) + " (" +
                                strsignal(WTERMSIG(status)) + ")"
                          : "exited with status " + std::to_string(WEXITSTATUS(status));
    record(job, unfinished(cases_[chosen_[job.case_index]], Outcome::internal_error,
                           "the worker " + how + " while drawing this case" + ends_of(log)));
  }

  // A worker that could not write a case's outputs (a full disk) stops the run: exit 2 with its
  // reason, which names the path.
  static void run_error(const std::string& line) {
    if (!line.starts_with("{\"run_error\"")) return;
    std::string message = "a worker could not go on";
    try {
      message = parse_json(line, "the worker's answer").at("run_error").get<std::string>();
    } catch (const std::exception&) {
    }
    throw InputError(message);
  }

  static std::string seconds(double s) {
    char text[32];
    std::snprintf(text, sizeof text, "%g s", s);
    return text;
  }

  static CaseResult unfinished(const SuiteCase& c, Outcome outcome, std::string message) {
    CaseResult r;
    r.name = c.name;
    r.group = c.group;
    r.a = c.a.name;
    r.b = c.b.name;
    r.outcome = outcome;
    r.message = clipped(message, max_case_message_bytes);
    return r;
  }

  void record(const Job& job, CaseResult r) {
    const std::size_t i = job.case_index;
    if (job.attempt == 0 && is_failure(r.outcome) && options_.rerun_failures) {
      first_[i] = std::move(r);
      queue_.push_back({i, 1});
      return;
    }
    if (job.attempt == 1) {
      CaseResult& first = *first_[i];
      if (is_failure(r.outcome)) {
        r = std::move(first);  // the same again: the first run's figures stand
      } else {
        r.seconds += first.seconds;
        r.message = std::string(outcome_name(first.outcome)) + " first (" + first.message +
                    "), then " + std::string(outcome_name(r.outcome)) + " when run again";
        r.outcome = Outcome::flake;
      }
    }
    results_[i] = std::move(r);
    ++finished_;
    if (options_.finished) options_.finished(results_[i], finished_, chosen_.size());
  }

  const std::vector<SuiteCase>& cases_;
  const std::vector<std::size_t>& chosen_;
  const PoolOptions& options_;
  std::string cases_file_;
  std::vector<Worker> workers_;
  std::deque<Job> queue_;
  std::vector<Job> jobs_;
  std::vector<CaseResult> results_;
  std::vector<std::optional<CaseResult>> first_;
  std::size_t finished_ = 0;
};

}  // namespace

std::vector<CaseResult> run_in_workers(const std::vector<SuiteCase>& cases,
                                       const std::vector<std::size_t>& chosen,
                                       const PoolOptions& options) {
  // A worker that dies makes writes to its pipe fail with EPIPE instead of killing the runner.
  std::signal(SIGPIPE, SIG_IGN);
  // What a worker's command leaves behind when the worker is killed comes here, to be ended.
  adopt_orphans();
  Pool pool(cases, chosen, options);
  return pool.run();
}

namespace {

// A worker's ending signals (SIGTERM when its runner ends, SIGINT, SIGHUP) go to one thread,
// blocked everywhere else from the start (threads made later inherit the mask): it kills the
// running command's group and everything the worker adopted, then ends the worker.
void end_with_the_runner() {
  static sigset_t ending;
  sigemptyset(&ending);
  for (int s : {SIGTERM, SIGINT, SIGHUP}) sigaddset(&ending, s);
  pthread_sigmask(SIG_BLOCK, &ending, nullptr);
  std::thread([] {
    int signal = 0;
    while (sigwait(&ending, &signal) != 0) {
    }
    if (const pid_t group = running_command_group()) kill(-group, SIGKILL);
    end_children_except({});
    _exit(128 + signal);
  }).detach();
}

}  // namespace

int worker_main(const std::string& cases_file, const std::string& out, int threads) {
  end_with_the_runner();
  adopt_orphans();
  const std::string text = read_input_file(cases_file, "the cases file");
  const auto newline = text.find('\n');
  const std::string folder = text.substr(0, newline);
  const std::vector<SuiteCase> cases = parse_cases_json(text.substr(newline + 1));
  CaseRunner runner(folder, out, threads);
  // A test hook: the cases matching this glob crash the worker, as a driver bug would.
  const char* crash = std::getenv("PIPEDIFF_SUITE_CRASH");
  auto answer = [](const std::string& line) {
    return write(3, line.data(), line.size()) == ssize_t(line.size());
  };
  std::string line;
  while (std::getline(std::cin, line)) {
    const std::size_t index = std::stoul(line);
    if (index >= cases.size()) return 2;
    if (crash && matches_filter(cases[index].name, crash)) std::raise(SIGSEGV);
    try {
      if (!answer(case_json_line(runner.run(cases[index])) + "\n")) return 2;
    } catch (const OutputError& e) {
      // Not the case's fault: the run's outputs cannot be written. The runner stops the run.
      answer(nlohmann::json{{"run_error", e.what()}}.dump(
                 -1, ' ', false, nlohmann::json::error_handler_t::replace) +
             "\n");
      return 2;
    }
  }
  return 0;
}

}  // namespace pipediff

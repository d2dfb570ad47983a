// bench_wakeup_latency — wake-up latency of the host loop's executive against
// cyclictest (rt-tests), on the same machine, in the same benchmark run.
//
// For each period (default 1 ms and the loop's default 20 ms) it runs, one
// after the other and with the same cycle count and SCHED_FIFO priority:
//   ours        coopnav::rt::PeriodicLoop<MonotonicClock> in its own thread,
//               set up with apply_rt_setup (SCHED_FIFO, optional CPU pin,
//               mlockall, malloc tuning, prefaulted stack and heap), an empty
//               cycle; wake-up latency = actual start - absolute deadline.
//   cyclictest  `cyclictest -m -p PRIO -i PERIOD_US -l CYCLES -N -v -q
//               --default-system [-a CPU] --json=FILE`, one SCHED_FIFO thread
//               on clock_nanosleep(TIMER_ABSTIME), the same measurement
//               (wake-up time - programmed deadline). --default-system: it
//               does not pin /dev/cpu_dma_latency to 0 either, since our loop
//               does not, so both run on the same system settings.
// Every cyclictest sample (-v -N: one line per cycle, nanoseconds) goes into
// the same LatencyHistogram our loop uses, so min, mean, p50/p99/p99.9 and max
// are computed by the same code for both; cyclictest's own JSON summary
// (cycles, min, max) is cross-checked against the parsed samples.
//
// Background load: one busy process per online CPU (fork()ed before anything
// else, SCHED_OTHER), each writing one byte per 64-byte line across its own
// kLoadBufferBytes buffer for ever (cache and memory-bus pressure); started
// once, killed at the end (and by PR_SET_PDEATHSIG if this process dies).
//
// When SCHED_FIFO or cyclictest is refused (an unprivileged user), the report
// says so and our figures are still printed. Not a CTest test: it prints.
#include <fcntl.h>
#include <spawn.h>
#include <sys/prctl.h>
#include <sys/utsname.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "coopnav/rt/latency_histogram.hpp"
#include "coopnav/rt/periodic_loop.hpp"
#include "coopnav/rt/rt_setup.hpp"

extern char** environ;

namespace {

using coopnav::rt::LatencyHistogram;

constexpr std::size_t kLoadBufferBytes = 16u << 20;  // per load process: larger than the L2/L3 share
constexpr std::size_t kCacheLineBytes = 64;
constexpr std::int64_t kTargetRunNs = 3'000'000'000;  // default cycles: about 3 s per run ...
constexpr std::uint64_t kMinDefaultCycles = 250;      // ... but at least this many cycles
constexpr std::size_t kPrefaultStackBytes = 256u << 10;
constexpr std::size_t kPrefaultHeapBytes = 8u << 20;
constexpr std::size_t kMaxNotesShown = 6;  // cyclictest's own messages printed on failure

// ------------------------------------------------------------------ options

struct Options {
  std::vector<std::int64_t> periods_us{1'000, 20'000};
  std::uint64_t cycles = 0;  // 0: per period, about kTargetRunNs (at least kMinDefaultCycles)
  int priority = 80;
  int cpu = -1;
  int load_processes = -1;  // -1: one per online CPU
  std::string cyclictest = "cyclictest";
};

void print_help() {
  std::printf(
      "usage: bench_wakeup_latency [--cycles N] [--period-us US]... [--priority P] [--cpu C]\n"
      "                            [--load N] [--cyclictest PATH]\n"
      "Wake-up latency of coopnav::rt::PeriodicLoop vs cyclictest, same period, cycles and\n"
      "SCHED_FIFO priority, under the same background load, one after the other.\n"
      "  --cycles N       cycles per run, the same for both (default: about 3 s per run, >= %llu)\n"
      "  --period-us US   a period to measure (repeatable; default 1000 and 20000)\n"
      "  --priority P     SCHED_FIFO priority 1..99 for both (default 80)\n"
      "  --cpu C          pin both measuring threads to CPU C (default: not pinned)\n"
      "  --load N         busy memory-touching processes (default: one per online CPU; 0 = none)\n"
      "  --cyclictest P   the cyclictest executable (default: cyclictest on PATH)\n",
      static_cast<unsigned long long>(kMinDefaultCycles));
}

std::optional<long long> parse_integer(const char* text, long long lo, long long hi) {
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(text, &end, 10);
  if (errno != 0 || end == text || *end != '\0' || v < lo || v > hi) return std::nullopt;
  return v;
}

// Returns false (after printing why) on a bad command line.
bool parse_options(int argc, char** argv, Options& o, bool& help) {
  bool periods_given = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "-h" || arg == "--help") {
      help = true;
      return true;
    }
    if (i + 1 >= argc) {
      std::fprintf(stderr, "bench_wakeup_latency: %s needs a value (or unknown option; see --help)\n", arg.c_str());
      return false;
    }
    const char* value = argv[++i];
    auto need = [&](long long lo, long long hi) -> std::optional<long long> {
      auto v = parse_integer(value, lo, hi);
      if (!v)
        std::fprintf(stderr, "bench_wakeup_latency: %s %s: expected an integer in %lld..%lld\n", arg.c_str(), value, lo,
                     hi);
      return v;
    };
    if (arg == "--cycles") {
      const auto v = need(1, 100'000'000);
      if (!v) return false;
      o.cycles = static_cast<std::uint64_t>(*v);
    } else if (arg == "--period-us") {
      const auto v = need(100, 1'000'000);
      if (!v) return false;
      if (!periods_given) o.periods_us.clear();
      periods_given = true;
      o.periods_us.push_back(*v);
    } else if (arg == "--priority") {
      const auto v = need(1, 99);
      if (!v) return false;
      o.priority = static_cast<int>(*v);
    } else if (arg == "--cpu") {
      const auto v = need(0, 4095);
      if (!v) return false;
      o.cpu = static_cast<int>(*v);
    } else if (arg == "--load") {
      const auto v = need(0, 1024);
      if (!v) return false;
      o.load_processes = static_cast<int>(*v);
    } else if (arg == "--cyclictest") {
      o.cyclictest = value;
    } else {
      std::fprintf(stderr, "bench_wakeup_latency: unknown option %s (see --help)\n", arg.c_str());
      return false;
    }
  }
  return true;
}

std::uint64_t cycles_for(const Options& o, std::int64_t period_us) {
  if (o.cycles > 0) return o.cycles;
  return std::max<std::uint64_t>(kMinDefaultCycles, static_cast<std::uint64_t>(kTargetRunNs / (period_us * 1000)));
}

// ------------------------------------------------------------ background load

// One busy child process per slot; killed by stop() or the destructor.
class BackgroundLoad {
 public:
  BackgroundLoad() = default;
  BackgroundLoad(const BackgroundLoad&) = delete;
  BackgroundLoad& operator=(const BackgroundLoad&) = delete;
  ~BackgroundLoad() { stop(); }

  // Call before any thread exists (fork of a single-threaded process).
  void start(int processes) {
    const pid_t parent = getpid();
    for (int i = 0; i < processes; ++i) {
      const pid_t pid = fork();
      if (pid < 0) {
        std::fprintf(stderr, "bench_wakeup_latency: fork for the load: %s\n", std::strerror(errno));
        return;
      }
      if (pid == 0) run_child(parent);
      children_.push_back(pid);
    }
  }

  void stop() {
    for (const pid_t pid : children_) kill(pid, SIGTERM);
    for (const pid_t pid : children_) {
      int status = 0;
      while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
    }
    children_.clear();
  }

  std::size_t size() const { return children_.size(); }

 private:
  [[noreturn]] static void run_child(pid_t parent) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(0);  // the parent died before the prctl
    auto* buffer = static_cast<volatile unsigned char*>(std::calloc(kLoadBufferBytes, 1));
    if (buffer == nullptr) _exit(1);
    for (;;) {
      for (std::size_t i = 0; i < kLoadBufferBytes; i += kCacheLineBytes) {
        buffer[i] = static_cast<unsigned char>(buffer[i] + 1u);
      }
    }
  }

  std::vector<pid_t> children_;
};

// ------------------------------------------------------------------ our loop

struct OursResult {
  coopnav::rt::RtSetupRequest request;
  coopnav::rt::RtSetupReport report;
  std::unique_ptr<LatencyHistogram> latency = std::make_unique<LatencyHistogram>();
  std::uint64_t overruns = 0;
  std::uint64_t missed_cycles = 0;
};

OursResult run_ours(const Options& o, std::int64_t period_us, std::uint64_t cycles) {
  OursResult result;
  result.request.sched_fifo = true;
  result.request.fifo_priority = o.priority;
  result.request.cpu = o.cpu;
  result.request.lock_memory = true;
  result.request.tune_malloc = true;
  result.request.prefault_stack_bytes = kPrefaultStackBytes;
  result.request.prefault_heap_bytes = kPrefaultHeapBytes;

  coopnav::rt::MonotonicClock clock;
  // ~164 KiB of histograms: on the heap, allocated before the thread starts.
  auto loop = std::make_unique<coopnav::rt::PeriodicLoop<coopnav::rt::MonotonicClock>>(clock, period_us * 1000);
  std::thread worker([&] {
    result.report = coopnav::rt::apply_rt_setup(result.request);
    loop->run([](std::uint64_t, std::int64_t) { return coopnav::rt::CycleResult::kContinue; }, cycles);
  });
  worker.join();
  *result.latency = loop->stats().wakeup_latency;
  result.overruns = loop->stats().overruns;
  result.missed_cycles = loop->stats().missed_cycles;
  return result;
}

// ---------------------------------------------------------------- cyclictest

struct CyclictestResult {
  bool ran = false;                // exit status 0 and samples parsed
  std::string why;                 // when !ran: what went wrong
  std::vector<std::string> notes;  // its non-sample output lines
  std::string command;
  std::unique_ptr<LatencyHistogram> latency = std::make_unique<LatencyHistogram>();
  // Its own summary from --json (cross-check); -1 when not found.
  long long json_cycles = -1, json_min_ns = -1, json_max_ns = -1;
};

// `"key": <integer>` in cyclictest's JSON (thread 0 is the only thread).
long long json_integer(const std::string& json, const std::string& key) {
  const std::string pattern = "\"" + key + "\":";
  const std::size_t at = json.find(pattern);
  if (at == std::string::npos) return -1;
  return std::strtoll(json.c_str() + at + pattern.size(), nullptr, 10);
}

CyclictestResult run_cyclictest(const Options& o, std::int64_t period_us, std::uint64_t cycles) {
  CyclictestResult result;
  char json_path[] = "/tmp/bench_wakeup_latency_XXXXXX";
  const int json_fd = mkstemp(json_path);
  if (json_fd < 0) {
    result.why = std::string("mkstemp: ") + std::strerror(errno);
    return result;
  }
  close(json_fd);

  std::vector<std::string> args{o.cyclictest,
                                "-m",
                                "-p",
                                std::to_string(o.priority),
                                "-i",
                                std::to_string(period_us),
                                "-l",
                                std::to_string(cycles),
                                "-N",
                                "-v",
                                "-q",
                                "--default-system",
                                std::string("--json=") + json_path};
  if (o.cpu >= 0) {
    args.emplace_back("-a");
    args.push_back(std::to_string(o.cpu));
  }
  for (const auto& a : args) result.command += (result.command.empty() ? "" : " ") + a;
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  int pipe_fds[2];
  if (pipe2(pipe_fds, O_CLOEXEC) != 0) {
    result.why = std::string("pipe: ") + std::strerror(errno);
    unlink(json_path);
    return result;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDERR_FILENO);
  pid_t pid = -1;
  const int spawn_rc = posix_spawnp(&pid, o.cyclictest.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(pipe_fds[1]);
  if (spawn_rc != 0) {
    close(pipe_fds[0]);
    unlink(json_path);
    result.why = "cannot start " + o.cyclictest + ": " + std::strerror(spawn_rc) + " (Debian package rt-tests)";
    return result;
  }

  // Read everything while it runs (more than a pipe buffer of samples).
  std::string output;
  char chunk[4096];
  for (;;) {
    const ssize_t n = read(pipe_fds[0], chunk, sizeof chunk);
    if (n > 0) {
      output.append(chunk, static_cast<std::size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      break;
    }
  }
  close(pipe_fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }

  std::istringstream lines(output);
  std::string line;
  std::uint64_t samples = 0;
  while (std::getline(lines, line)) {
    unsigned thread = 0;
    unsigned long long index = 0;
    long long value_ns = 0;
    char tail = 0;
    // -v: "<thread>: <cycle>: <latency>" (ns with -N)
    if (std::sscanf(line.c_str(), " %u: %llu: %lld %c", &thread, &index, &value_ns, &tail) == 3) {
      result.latency->add(value_ns);
      ++samples;
    } else if (!line.empty()) {
      result.notes.push_back(line);
    }
  }

  std::ifstream json_file(json_path);
  const std::string json((std::istreambuf_iterator<char>(json_file)), std::istreambuf_iterator<char>());
  unlink(json_path);
  result.json_cycles = json_integer(json, "cycles");
  result.json_min_ns = json_integer(json, "min");
  result.json_max_ns = json_integer(json, "max");

  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    result.why = WIFEXITED(status) ? "cyclictest exited with status " + std::to_string(WEXITSTATUS(status))
                                   : "cyclictest was killed by signal " + std::to_string(WTERMSIG(status));
    return result;
  }
  if (samples == 0) {
    result.why = "cyclictest printed no samples";
    return result;
  }
  result.ran = true;
  return result;
}

// ------------------------------------------------------------------- report

double us(double ns) { return ns / 1000.0; }

void print_row(const char* name, const LatencyHistogram& h) {
  std::printf("  %-12s %9llu %9.1f %9.1f %9.1f %9.1f %9.1f %9.1f\n", name, static_cast<unsigned long long>(h.count()),
              us(static_cast<double>(h.min_ns())), us(h.mean_ns()), us(static_cast<double>(h.percentile_ns(0.50))),
              us(static_cast<double>(h.percentile_ns(0.99))), us(static_cast<double>(h.percentile_ns(0.999))),
              us(static_cast<double>(h.max_ns())));
}

double ratio(double ours, double theirs) { return theirs > 0.0 ? ours / theirs : 0.0; }

void print_machine(const Options& o, std::size_t load) {
  utsname u{};
  uname(&u);
  const bool preempt_rt = access("/sys/kernel/realtime", F_OK) == 0;
  std::printf("machine: %s %s %s, %ld online CPUs, PREEMPT_RT %s\n", u.sysname, u.release, u.machine,
              sysconf(_SC_NPROCESSORS_ONLN), preempt_rt ? "yes" : "no");
  std::printf("load: %zu busy process(es), each writing one byte per %zu-byte line across %zu MiB\n", load,
              kCacheLineBytes, kLoadBufferBytes >> 20);
  std::printf("both request: SCHED_FIFO priority %d, mlockall, %s; absolute deadlines on CLOCK_MONOTONIC\n", o.priority,
              o.cpu >= 0 ? ("pinned to CPU " + std::to_string(o.cpu)).c_str() : "not pinned");
}

bool same_report(const coopnav::rt::RtSetupReport& a, const coopnav::rt::RtSetupReport& b) {
  return a.sched_fifo == b.sched_fifo && a.affinity == b.affinity && a.lock_memory == b.lock_memory &&
         a.tune_malloc == b.tune_malloc && a.prefault_stack == b.prefault_stack && a.prefault_heap == b.prefault_heap;
}

// Prints one period's table; returns false when cyclictest ran but its own
// summary disagrees with the samples parsed from its output.
bool print_configuration(std::int64_t period_us, std::uint64_t cycles, const OursResult& ours,
                         const CyclictestResult& ct, bool print_rt_report) {
  std::printf("\nperiod %.3f ms, %llu cycles each\n", static_cast<double>(period_us) / 1000.0,
              static_cast<unsigned long long>(cycles));
  if (print_rt_report) {
    std::printf("our loop thread's rt set-up:\n");
    coopnav::rt::print_rt_setup_report(ours.request, ours.report, stdout);
  }
  std::printf("  wake-up latency (us)\n");
  std::printf("  %-12s %9s %9s %9s %9s %9s %9s %9s\n", "", "cycles", "min", "mean", "p50", "p99", "p99.9", "max");
  print_row("ours", *ours.latency);
  std::printf("  ours: %llu overrun(s), %llu missed cycle(s)\n", static_cast<unsigned long long>(ours.overruns),
              static_cast<unsigned long long>(ours.missed_cycles));
  if (!ct.ran) {
    std::printf("  cyclictest: not measured: %s\n  command: %s\n", ct.why.c_str(), ct.command.c_str());
    for (std::size_t i = 0; i < ct.notes.size() && i < kMaxNotesShown; ++i) {
      std::printf("  cyclictest said: %s\n", ct.notes[i].c_str());
    }
    return true;
  }
  print_row("cyclictest", *ct.latency);
  const LatencyHistogram& a = *ours.latency;
  const LatencyHistogram& b = *ct.latency;
  std::printf("  %-12s %9s %9s %9s %9.2f %9.2f %9s %9.2f\n", "ours/ct", "", "", "",
              ratio(static_cast<double>(a.percentile_ns(0.50)), static_cast<double>(b.percentile_ns(0.50))),
              ratio(static_cast<double>(a.percentile_ns(0.99)), static_cast<double>(b.percentile_ns(0.99))), "",
              ratio(static_cast<double>(a.max_ns()), static_cast<double>(b.max_ns())));
  // cyclictest's own summary must agree with the samples we parsed from it.
  const bool consistent = ct.json_cycles == static_cast<long long>(b.count()) && ct.json_min_ns == b.min_ns() &&
                          ct.json_max_ns == b.max_ns();
  std::printf("  cyclictest's own summary (--json): %lld cycles, min %.1f us, max %.1f us: %s\n", ct.json_cycles,
              us(static_cast<double>(ct.json_min_ns)), us(static_cast<double>(ct.json_max_ns)),
              consistent ? "matches the parsed samples" : "DOES NOT match the parsed samples");
  return consistent;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  bool help = false;
  if (!parse_options(argc, argv, options, help)) return 2;
  if (help) {
    print_help();
    return 0;
  }
  std::setvbuf(stdout, nullptr, _IOLBF, 0);

  BackgroundLoad load;  // forked first, while this process has one thread
  const long online = sysconf(_SC_NPROCESSORS_ONLN);
  load.start(options.load_processes >= 0 ? options.load_processes : static_cast<int>(std::max(1L, online)));

  print_machine(options, load.size());
  int status = 0;
  std::optional<coopnav::rt::RtSetupReport> first_report;
  for (const std::int64_t period_us : options.periods_us) {
    const std::uint64_t cycles = cycles_for(options, period_us);
    const OursResult ours = run_ours(options, period_us, cycles);
    const CyclictestResult ct = run_cyclictest(options, period_us, cycles);
    const bool print_rt_report = !first_report || !same_report(*first_report, ours.report);
    if (!first_report) first_report = ours.report;
    if (!print_configuration(period_us, cycles, ours, ct, print_rt_report)) status = 1;
  }
  load.stop();
  std::printf("\npercentiles: upper edge of a 1 us bucket below 1 ms (10 us up to 100 ms), the same code for both\n");
  return status;
}

#pragma once

// riserd as a library: the run manager, the API, the listener and the I/O threads, started by
// the constructor and stopped, on SIGTERM or SIGINT or stop(), in the order that loses nothing:
// stop accepting and drain submissions, close the connections, then stop the runs at their next
// step with a checkpoint (they resume on the next start). Tests start it in-process or as the
// riserd process.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "server/slurm_executor.hpp"
#include "sim/case/case_error.hpp"

namespace riser::server {

struct DaemonConfig {
  std::string address = "127.0.0.1";
  unsigned short port = 8080;  // 0: any free port (see Daemon::port)
  std::filesystem::path data_dir = "riserd-data";
  int workers = 1;
  // Threads of each run (riser run --threads; the results are the same for any count); 0:
  // the cores over the workers, at least 1.
  int threads_per_run = 0;
  std::string executor = "local";  // or "slurm": each run a Slurm job (slurm_executor.hpp)
  SlurmSettings slurm;             // with executor "slurm"
  int io_threads = 2;
  std::optional<std::string> token;
  std::vector<std::string> allowed_hosts;     // names besides IP addresses and localhost
  std::uintmax_t min_free_bytes = 64u << 20;  // ApiConfig::min_free_bytes
  std::filesystem::path web_dir;
  CaseLimits limits;
  std::size_t queue_limit = 16;
  std::size_t study_queue_limit = 1000;
  int viewers_per_run = 16;
  std::size_t body_limit = 1 << 20;
  std::size_t header_limit = 16 << 10;
  int viewer_timeout_s = 30;
  // Open connections at most (HTTP and WebSocket); 0: all the descriptors allow
  // (connections_the_descriptors_allow). More than that is refused at start: a run's files must
  // never lose a descriptor to a socket.
  std::size_t max_connections = 0;
};

// Descriptors never given to connections: 64 for the registry, the listener and the log, and 16
// for each worker's run (its series, snapshots, checkpoint, or a Slurm job's pipes).
std::size_t descriptors_kept_from_connections(int workers);
// The open-file limit (RLIMIT_NOFILE) less descriptors_kept_from_connections, at least 16.
std::size_t connections_the_descriptors_allow(int workers);

// The threads each run gets: threads_per_run, or when 0 the cores over the workers (at least 1).
int threads_per_run(const DaemonConfig& config);

// Why a configuration cannot start: listening beyond loopback without a token, and the like.
std::optional<std::string> config_problem(const DaemonConfig& config);

class Daemon {
 public:
  // Opens the registry (resuming interrupted runs), binds and starts serving; throws on failure.
  explicit Daemon(DaemonConfig config);
  ~Daemon();
  Daemon(const Daemon&) = delete;
  Daemon& operator=(const Daemon&) = delete;

  unsigned short port() const;
  // Blocks until SIGTERM, SIGINT or stop(), then shuts down as described above.
  void wait();
  void stop();

 private:
  struct Parts;
  std::unique_ptr<Parts> parts_;
};

}  // namespace riser::server

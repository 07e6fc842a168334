#include "server/daemon.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/address.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/thread_pool.hpp>
#include <condition_variable>
#include <csignal>
#include <mutex>
#include <thread>
#include <vector>

#include "server/api.hpp"
#include "server/in_process_executor.hpp"
#include "server/listener.hpp"
#include "server/metrics.hpp"
#include "server/run_manager.hpp"
#include "server/session_context.hpp"

namespace riser::server {

namespace net = boost::asio;

int threads_per_run(const DaemonConfig& config) {
  if (config.threads_per_run > 0) return config.threads_per_run;
  // A job's cores are the cluster's, not this machine's over the workers.
  if (config.executor == "slurm") return 1;
  const auto cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, cores / std::max(1, config.workers));
}

std::size_t descriptors_kept_from_connections(int workers) {
  return 64 + 16 * static_cast<std::size_t>(std::max(1, workers));
}

std::size_t connections_the_descriptors_allow(int workers) {
  rlimit limit{};
  if (getrlimit(RLIMIT_NOFILE, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) return 4096;
  const std::size_t kept = descriptors_kept_from_connections(workers);
  const auto open_files = static_cast<std::size_t>(limit.rlim_cur);
  return std::max<std::size_t>(16, open_files > kept ? open_files - kept : 0);
}

std::optional<std::string> config_problem(const DaemonConfig& config) {
  boost::system::error_code error;
  const net::ip::address address = net::ip::make_address(config.address, error);
  if (error) return "--listen: \"" + config.address + "\" is not an IP address";
  if (!address.is_loopback() && !config.token)
    return "--listen " + config.address +
           " is beyond loopback: give a token (--token T or RISER_TOKEN) that every mutating "
           "request must bear";
  if (config.token && config.token->size() < 16)
    return "--token: a token has at least 16 characters";
  if (config.workers < 1 || config.workers > 256) return "--workers: expected 1 to 256";
  if (config.threads_per_run < 0 || config.threads_per_run > 64)
    return "--threads-per-run: expected 1 to 64";
  if (config.io_threads < 1 || config.io_threads > 64) return "--io-threads: expected 1 to 64";
  if (config.queue_limit < 1) return "--queue-limit: expected at least 1";
  if (config.executor != "local" && config.executor != "slurm")
    return "--executor: expected local or slurm";
  if (config.executor == "slurm" && config.slurm.riser.empty())
    return "--executor slurm: no riser binary beside riserd; give --slurm-riser PATH";
  if (config.study_queue_limit < 1) return "--study-queue-limit: expected at least 1";
  if (config.viewers_per_run < 1) return "--viewers-per-run: expected at least 1";
  if (config.viewer_timeout_s < 1) return "--viewer-timeout: expected at least 1 s";
  const std::size_t most = connections_the_descriptors_allow(config.workers);
  if (config.max_connections > most)
    return "--max-connections: " + std::to_string(config.max_connections) +
           " is more than the descriptors allow; expected 1 to " + std::to_string(most) +
           " (the limit of open files, ulimit -n, less " +
           std::to_string(descriptors_kept_from_connections(config.workers)) +
           " kept for the registry and the runs' files); raise ulimit -n or lower it";
  return std::nullopt;
}

struct Daemon::Parts {
  explicit Parts(DaemonConfig c) : config(std::move(c)) {}

  DaemonConfig config;
  Metrics metrics;
  std::unique_ptr<RunManager> runs;
  std::unique_ptr<Api> api;
  std::unique_ptr<SessionContext> context;
  net::io_context io;
  net::thread_pool handler_threads{2};
  net::signal_set signals{io, SIGINT, SIGTERM};
  std::shared_ptr<Listener> listener;
  std::vector<std::thread> threads;
  std::mutex mutex;
  std::condition_variable stop_requested_changed;
  bool stop_requested = false;
  bool shut_down = false;

  void request_stop() {
    {
      const std::lock_guard lock(mutex);
      stop_requested = true;
    }
    stop_requested_changed.notify_all();
  }

  void shutdown() {
    if (shut_down) return;
    shut_down = true;
    api->drain();
    listener->stop();
    boost::system::error_code ignored;
    signals.cancel(ignored);
    io.stop();
    for (std::thread& thread : threads)
      thread.join();
    threads.clear();
    // No request arrives once the I/O threads are stopped; the handlers running finish, and
    // their answers are not written.
    handler_threads.join();
    runs.reset();  // running runs stop at their next step with a checkpoint
  }
};

Daemon::Daemon(DaemonConfig config) : parts_(std::make_unique<Parts>(std::move(config))) {
  Parts& p = *parts_;
  if (const std::optional<std::string> problem = config_problem(p.config))
    throw std::invalid_argument(*problem);
  RunManager::Config manager;
  manager.data_dir = p.config.data_dir;
  manager.workers = p.config.workers;
  manager.threads_per_run = threads_per_run(p.config);
  manager.queue_limit = p.config.queue_limit;
  manager.study_queue_limit = p.config.study_queue_limit;
  manager.viewers_per_run = p.config.viewers_per_run;
  manager.limits = p.config.limits;
  if (p.config.executor == "slurm") {
    SlurmSettings slurm = p.config.slurm;
    slurm.threads_per_run = manager.threads_per_run;
    manager.executor = std::make_shared<SlurmExecutor>(slurm);
  } else {
    manager.executor = in_process_executor();
  }
  p.runs = std::make_unique<RunManager>(manager);
  ApiConfig api;
  api.limits = p.config.limits;
  api.token = p.config.token;
  api.web_dir = p.config.web_dir;
  api.workers = p.config.workers;
  api.allowed_hosts = p.config.allowed_hosts;
  api.min_free_bytes = p.config.min_free_bytes;
  p.api = std::make_unique<Api>(*p.runs, p.metrics, api);
  // Built in place: the registry of idle connections holds a mutex and does not move.
  p.context.reset(new SessionContext{
      *p.api, p.handler_threads, *p.runs, p.metrics, p.config.body_limit, p.config.header_limit,
      std::chrono::seconds(30), std::chrono::seconds(p.config.viewer_timeout_s),
      p.config.max_connections > 0 ? p.config.max_connections
                                   : connections_the_descriptors_allow(p.config.workers)});
  const net::ip::tcp::endpoint endpoint(net::ip::make_address(p.config.address), p.config.port);
  p.listener = std::make_shared<Listener>(p.io, endpoint, *p.context);
  p.listener->start();
  p.signals.async_wait([&p](const boost::system::error_code& error, int) {
    if (!error) p.request_stop();
  });
  for (int k = 0; k < p.config.io_threads; ++k)
    p.threads.emplace_back([&p] { p.io.run(); });
}

Daemon::~Daemon() {
  parts_->request_stop();
  parts_->shutdown();
}

unsigned short Daemon::port() const {
  return parts_->listener->port();
}

void Daemon::wait() {
  std::unique_lock lock(parts_->mutex);
  parts_->stop_requested_changed.wait(lock, [this] { return parts_->stop_requested; });
  lock.unlock();
  parts_->shutdown();
}

void Daemon::stop() {
  parts_->request_stop();
}

}  // namespace riser::server

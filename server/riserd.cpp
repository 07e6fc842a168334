// riserd: the simulation daemon. Runs cases in worker threads, takes them over REST, streams
// frames over WebSocket and keeps its runs in a registry that survives a crash (docs/api.md).

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "server/daemon.hpp"

namespace {

constexpr int kExitUsage = 2;

constexpr std::string_view kUsage = R"(usage: riserd [options]
  --listen ADDR:PORT     where to listen (default 127.0.0.1:8080; port 0 picks a free one).
                         Beyond loopback a token is required.
  --data DIR             registry and run directories (default ./riserd-data)
  --workers N            runs computed at once (default: the number of cores; with
                         --executor slurm, the runs handed to sbatch at once, default 4: every
                         job is followed, however many, and waits in Slurm's queue)
  --threads-per-run N    threads of each run, 1 to 64 (default: the cores over the workers,
                         at least 1); a run's results are bit for bit the same for any count.
                         With --executor slurm, each job's --cpus-per-task (default 1)
  --executor local|slurm where runs are computed: in riserd's worker threads (local, the
                         default), or each as a Slurm batch job that runs `riser run` into the
                         run's directory, which the cluster's nodes must see at the same path
  --slurm-riser PATH     the riser binary the jobs run (default: riser beside riserd, or the
                         build's sim/riser)
  --sbatch-option OPT    an option for every sbatch, e.g. --sbatch-option --partition=debug
                         (repeatable)
  --slurm-poll S         how often the jobs are looked at, in seconds (default 0.5): one
                         squeue call for all the jobs followed; raise it on a busy cluster
  --token T              bearer token every POST, PATCH and DELETE must carry (default:
                         $RISER_TOKEN)
  --allow-host NAME      a DNS name the Host header may give besides IP addresses and
                         localhost (repeatable); requests for other names are refused (403),
                         as are changes and streams asked for by another site's page
  --web DIR              static files served at / (default: the viewer the build assembled,
                         ../viewer from riserd's directory, when it is there)
  --min-free-mb N        free space of --data, in MiB, below which riserd is not ready
                         (/readyz 503) and refuses submissions (507) (default 64; 0: none)
  --queue-limit N        runs that may wait for a worker (default 16); beyond, 503
  --study-queue-limit N  runs of studies that may wait (default 1000), apart from the above;
                         a study that would go beyond is refused whole with a 503
  --viewers-per-run N    WebSocket viewers of one run (default 16)
  --viewer-timeout S     close a viewer that answers no ping for S seconds (default 30)
  --io-threads N         threads serving connections (default 2)
  --body-limit BYTES     largest request body (default 1048576)
  --max-connections N    open connections at most (default and most: the open-file limit
                         less 64 and 16 per worker, kept for the registry and the runs' files);
                         beyond, the connection waiting longest on its client (idle, or
                         sending its headers or body) is closed to make room, or with none
                         waiting the new one gets a 503
  --max-cells N, --max-particles N, --max-end-time S, --max-steps N, --max-snapshots N
                         limits on a submitted case (defaults as `riser run`)
)";

template <typename Number>
bool parse_number(std::string_view text, Number& value) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size();
}

bool parse_listen(std::string_view text, riser::server::DaemonConfig& config) {
  const std::size_t colon = text.rfind(':');
  if (colon == std::string_view::npos) return false;
  std::string_view host = text.substr(0, colon);
  if (host.starts_with('[') && host.ends_with(']')) host = host.substr(1, host.size() - 2);
  config.address = std::string(host);
  return parse_number(text.substr(colon + 1), config.port);
}

}  // namespace

int main(int argc, char** argv) {
  riser::server::DaemonConfig config;
  config.workers = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (const char* token = std::getenv("RISER_TOKEN"); token != nullptr && *token != '\0')
    config.token = token;
  // The build assembles the viewer beside the server directory (build/<preset>/viewer).
  std::error_code ignored;
  const std::filesystem::path beside =
      std::filesystem::read_symlink("/proc/self/exe", ignored).parent_path().parent_path() /
      "viewer";
  if (std::filesystem::is_regular_file(beside / "index.html", ignored)) config.web_dir = beside;
  const std::vector<std::string_view> args(argv + 1, argv + argc);
  bool workers_given = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view option = args[i];
    if (option == "--help" || option == "-h") {
      std::cout << kUsage;
      return 0;
    }
    if (i + 1 == args.size()) {
      std::cerr << "riserd: " << option << " needs a value\n" << kUsage;
      return kExitUsage;
    }
    const std::string_view value = args[++i];
    bool good = true;
    if (option == "--listen") {
      good = parse_listen(value, config);
    } else if (option == "--data") {
      config.data_dir = std::string(value);
    } else if (option == "--threads-per-run") {
      good = parse_number(value, config.threads_per_run) && config.threads_per_run > 0;
    } else if (option == "--workers") {
      good = parse_number(value, config.workers);
      workers_given = true;
    } else if (option == "--allow-host") {
      good = !value.empty() && value.find_first_of(":/[] ") == std::string_view::npos;
      config.allowed_hosts.emplace_back(value);
    } else if (option == "--token") {
      config.token = std::string(value);
    } else if (option == "--web") {
      config.web_dir = std::string(value);
      good = std::filesystem::is_directory(config.web_dir);
    } else if (option == "--executor") {
      good = value == "local" || value == "slurm";
      config.executor = std::string(value);
    } else if (option == "--slurm-riser") {
      config.slurm.riser = std::filesystem::absolute(std::string(value));
      good = std::filesystem::is_regular_file(config.slurm.riser);
    } else if (option == "--sbatch-option") {
      config.slurm.sbatch_options.emplace_back(value);
    } else if (option == "--slurm-poll") {
      double seconds = 0.0;
      good = parse_number(value, seconds) && seconds >= 0.1 && seconds <= 600.0;
      config.slurm.poll = std::chrono::milliseconds(static_cast<long>(seconds * 1000.0));
    } else if (option == "--min-free-mb") {
      std::uintmax_t mib = 0;
      good = parse_number(value, mib) && mib <= (std::uintmax_t{1} << 40);
      config.min_free_bytes = mib << 20;
    } else if (option == "--queue-limit") {
      good = parse_number(value, config.queue_limit);
    } else if (option == "--study-queue-limit") {
      good = parse_number(value, config.study_queue_limit);
    } else if (option == "--viewers-per-run") {
      good = parse_number(value, config.viewers_per_run);
    } else if (option == "--viewer-timeout") {
      good = parse_number(value, config.viewer_timeout_s);
    } else if (option == "--io-threads") {
      good = parse_number(value, config.io_threads);
    } else if (option == "--max-connections") {
      good = parse_number(value, config.max_connections) && config.max_connections >= 1;
    } else if (option == "--body-limit") {
      good = parse_number(value, config.body_limit) && config.body_limit >= 1024;
    } else if (option == "--max-cells") {
      good = parse_number(value, config.limits.max_cells) && config.limits.max_cells > 0;
    } else if (option == "--max-particles") {
      good = parse_number(value, config.limits.max_particles) && config.limits.max_particles > 0;
    } else if (option == "--max-end-time") {
      good = parse_number(value, config.limits.max_end_time_s) && config.limits.max_end_time_s > 0;
    } else if (option == "--max-steps") {
      good = parse_number(value, config.limits.max_steps) && config.limits.max_steps > 0;
    } else if (option == "--max-snapshots") {
      good = parse_number(value, config.limits.max_snapshots) && config.limits.max_snapshots > 0;
    } else {
      std::cerr << "riserd: unknown option " << option << "\n" << kUsage;
      return kExitUsage;
    }
    if (!good) {
      std::cerr << "riserd: " << option << ": \"" << value << "\" is not valid (see --help)\n";
      return kExitUsage;
    }
  }
  if (config.executor == "slurm") {
    if (!workers_given) config.workers = 4;
    const std::filesystem::path here =
        std::filesystem::read_symlink("/proc/self/exe", ignored).parent_path();
    for (const std::filesystem::path& candidate :
         {here / "riser", here.parent_path() / "sim/riser"})
      if (config.slurm.riser.empty() && std::filesystem::is_regular_file(candidate, ignored))
        config.slurm.riser = candidate;
  }
  if (const std::optional<std::string> problem = riser::server::config_problem(config)) {
    std::cerr << "riserd: " << *problem << "\n";
    return kExitUsage;
  }
  try {
    riser::server::Daemon daemon(config);
    std::printf(
        "riserd: listening on http://%s:%u (data %s, %d workers of %d threads, %s executor%s)\n",
        config.address.find(':') != std::string::npos ? ("[" + config.address + "]").c_str()
                                                      : config.address.c_str(),
        daemon.port(), config.data_dir.c_str(), config.workers,
        riser::server::threads_per_run(config), config.executor.c_str(),
        config.token ? ", token required" : "");
    std::fflush(stdout);
    daemon.wait();
    std::printf(config.executor == "slurm"
                    ? "riserd: stopped; the Slurm jobs go on, and are followed again on the next "
                      "start\n"
                    : "riserd: stopped; running runs were checkpointed and resume on the next "
                      "start\n");
  } catch (const std::exception& error) {
    std::cerr << "riserd: " << error.what() << "\n";
    return 1;
  }
  return 0;
}

// Slurm's queue as riserd follows it (server/slurm_queue.cpp), against a stand-in for squeue:
// one call per poll for all the jobs followed, however many workers wait; a job squeue no longer
// lists has ended; a list squeue refuses because one job is unknown is asked job by job; a
// controller that does not answer leaves the jobs going on; watched jobs are looked at after every
// poll by the queue's one thread until their watch is done. And the parser of squeue's lines.

#include "server/slurm_queue.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <map>
#include <mutex>
#include <thread>

#include "server/slurm_job.hpp"

namespace riser::server {
namespace {

using namespace std::chrono_literals;

TEST(SlurmQueue, SqueueLinesReadAsStatesByJob) {
  const auto states =
      parse_squeue_states("  41 RUNNING\n42 PENDING\r\n\nnot a job line\n43_1 COMPLETING\n");
  EXPECT_EQ(states.size(), 3u);
  EXPECT_EQ(states.at("41"), "RUNNING");
  EXPECT_EQ(states.at("42"), "PENDING");
  EXPECT_EQ(states.at("43_1"), "COMPLETING");
  EXPECT_TRUE(parse_squeue_states("").empty());
}

TEST(SlurmQueue, OneCallPerPollForEveryJobFollowed) {
  std::atomic<int> calls = 0;
  std::atomic<std::size_t> most_jobs = 0;
  SlurmQueue queue(20ms, 1s, [&](const std::vector<std::string>& argv, std::chrono::milliseconds) {
    ++calls;
    const std::string list = argv.at(2).substr(std::string("--jobs=").size());
    most_jobs = std::max<std::size_t>(
        most_jobs, static_cast<std::size_t>(std::count(list.begin(), list.end(), ',')) + 1);
    CommandResult result;
    result.exit_status = 0;
    for (const char* job : {"1", "2", "3", "4"})
      if (list.find(job) != std::string::npos) result.out += std::string(job) + " RUNNING\n";
    return result;
  });
  std::vector<std::thread> workers;
  for (const char* job : {"1", "2", "3", "4"}) {
    workers.emplace_back([&queue, job] {
      for (int k = 0; k < 10; ++k)
        EXPECT_EQ(queue.next_state(job), "RUNNING");
    });
  }
  for (std::thread& worker : workers)
    worker.join();
  EXPECT_EQ(most_jobs.load(), 4u) << "the four jobs were asked for in one call";
  EXPECT_LE(calls.load(), 14) << "about one call per poll, not one per job and poll";
  EXPECT_EQ(static_cast<int>(queue.polls()), calls.load());
}

TEST(SlurmQueue, EndedUnknownAndUnansweredJobs) {
  std::atomic<bool> controller_down = false;
  SlurmQueue queue(10ms, 1s, [&](const std::vector<std::string>& argv, std::chrono::milliseconds) {
    CommandResult result;
    if (controller_down) {
      result.timed_out = true;
      return result;
    }
    const std::string list = argv.at(2);
    if (list.find("99") != std::string::npos) {
      result.exit_status = 1;  // squeue refuses a list naming a job it no longer knows
      result.err = "slurm_load_jobs error: Invalid job id specified";
      return result;
    }
    result.exit_status = 0;
    if (list.find('7') != std::string::npos) result.out = "7 RUNNING\n";
    return result;
  });
  EXPECT_EQ(queue.next_state("7"), "RUNNING");
  EXPECT_EQ(queue.next_state("8"), "") << "not listed: ended";
  queue.forget("8");
  std::thread other([&] { EXPECT_EQ(queue.next_state("99"), "") << "unknown: ended"; });
  EXPECT_EQ(queue.next_state("7"), "RUNNING") << "asked alone when the list is refused";
  other.join();
  queue.forget("99");
  controller_down = true;
  EXPECT_EQ(queue.next_state("7"), "RUNNING") << "a controller that does not answer: going on";
}

TEST(SlurmQueue, WatchedJobsAreLookedAtAfterEveryPollUntilTheirWatchIsDone) {
  std::atomic<int> calls = 0;
  std::atomic<bool> job_2_ended = false;
  SlurmQueue queue(10ms, 1s, [&](const std::vector<std::string>& argv, std::chrono::milliseconds) {
    ++calls;
    CommandResult result;
    result.exit_status = 0;
    const std::string list = argv.at(2);
    for (const char* job : {"1", "2", "3"})
      if (list.find(job) != std::string::npos && (job != std::string("2") || !job_2_ended))
        result.out += std::string(job) + " RUNNING\n";
    return result;
  });
  std::mutex seen_mutex;
  std::map<std::string, std::vector<std::string>> seen;
  std::atomic<int> done = 0;
  const std::thread::id test_thread = std::this_thread::get_id();
  for (const char* job : {"1", "2", "3"}) {
    const std::string id = job;
    queue.watch(id, [&, id](const std::string& state) {
      EXPECT_NE(std::this_thread::get_id(), test_thread);
      const std::lock_guard lock(seen_mutex);
      seen[id].push_back(state);
      if (id == "2" && seen[id].size() == 3) job_2_ended = true;
      const bool going_on = state == "RUNNING" && (id != "1" || seen[id].size() < 5);
      if (!going_on) ++done;
      return going_on;
    });
  }
  for (int k = 0; k < 500 && done < 2; ++k)
    std::this_thread::sleep_for(5ms);
  ASSERT_EQ(done.load(), 2) << "jobs 1 and 2 were done within 2.5 s";
  queue.forget("3");
  std::this_thread::sleep_for(50ms);  // a poll under way when job 3 was forgotten ends
  const int calls_when_done = calls;
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(calls.load(), calls_when_done) << "nothing followed: no more squeue calls";
  const std::lock_guard lock(seen_mutex);
  EXPECT_EQ(seen["1"].size(), 5u) << "looked at after every poll until the watch said done";
  EXPECT_EQ(seen["2"].back(), "") << "squeue no longer lists it: the watch hears it has ended";
  EXPECT_EQ(seen["2"].size(), 4u);
  EXPECT_GE(seen["3"].size(), 5u) << "forgotten, never done: watched while followed";
}

}  // namespace
}  // namespace riser::server

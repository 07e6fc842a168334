#include "server/run_state.hpp"

#include <array>

namespace riser::server {
namespace {

using S = RunState;
using E = RunEvent;
using F = RunEffect;

struct Row {
  RunState from;
  RunEvent event;
  RunState to;
  RunEffect effect;
};

// Every transition there is; a (state, event) pair that is not here conflicts.
constexpr std::array kTable{
    // Client controls. Pause and resume are idempotent, cancel of a cancelled run too.
    Row{S::queued, E::pause, S::paused, F::leave_queue},
    Row{S::running, E::pause, S::running, F::ask_to_stop_for_pause},
    Row{S::paused, E::pause, S::paused, F::none},
    Row{S::queued, E::resume, S::queued, F::withdraw_pause_request},
    Row{S::running, E::resume, S::running, F::withdraw_pause_request},
    Row{S::paused, E::resume, S::queued, F::enter_queue},
    Row{S::queued, E::cancel, S::cancelled, F::leave_queue},
    Row{S::running, E::cancel, S::running, F::ask_to_stop_for_cancel},
    Row{S::paused, E::cancel, S::cancelled, F::none},
    Row{S::cancelled, E::cancel, S::cancelled, F::none},
    Row{S::succeeded, E::remove, S::succeeded, F::remove_run},
    Row{S::failed, E::remove, S::failed, F::remove_run},
    Row{S::cancelled, E::remove, S::cancelled, F::remove_run},
    // A worker's part of a run.
    Row{S::queued, E::start, S::running, F::none},
    Row{S::running, E::succeeded, S::succeeded, F::none},
    Row{S::running, E::failed, S::failed, F::none},
    Row{S::running, E::stopped_for_pause, S::paused, F::none},
    Row{S::running, E::stopped_for_cancel, S::cancelled, F::none},
    // Queued in the registry, so that the next start queues it (this manager is stopping).
    Row{S::running, E::stopped_for_shutdown, S::queued, F::none},
    // At start: interrupted runs go back to the queue and continue from their checkpoint.
    Row{S::queued, E::restarted, S::queued, F::enter_queue},
    Row{S::running, E::restarted, S::queued, F::enter_queue},
    Row{S::paused, E::restarted, S::paused, F::none},
    Row{S::succeeded, E::restarted, S::succeeded, F::none},
    Row{S::failed, E::restarted, S::failed, F::none},
    Row{S::cancelled, E::restarted, S::cancelled, F::none},
    // Only a directory that holds what cannot be made again counts as lost: a succeeded run's
    // results, a paused run's checkpoint (an interrupted run restarts from its beginning).
    Row{S::succeeded, E::results_lost, S::failed, F::none},
    Row{S::paused, E::results_lost, S::failed, F::none},
    Row{S::queued, E::case_unreadable, S::failed, F::none},
    Row{S::running, E::case_unreadable, S::failed, F::none},
    Row{S::paused, E::case_unreadable, S::failed, F::none},
};

}  // namespace

std::string_view state_name(RunState state) {
  switch (state) {
    case RunState::queued:
      return "queued";
    case RunState::running:
      return "running";
    case RunState::paused:
      return "paused";
    case RunState::succeeded:
      return "succeeded";
    case RunState::failed:
      return "failed";
    case RunState::cancelled:
      return "cancelled";
  }
  return "unknown";
}

std::optional<RunState> state_named(std::string_view name) {
  for (const RunState state : kRunStates) {
    if (state_name(state) == name) return state;
  }
  return std::nullopt;
}

bool is_terminal(RunState state) {
  return state == RunState::succeeded || state == RunState::failed || state == RunState::cancelled;
}

std::string_view event_name(RunEvent event) {
  switch (event) {
    case RunEvent::pause:
      return "pause";
    case RunEvent::resume:
      return "resume";
    case RunEvent::cancel:
      return "cancel";
    case RunEvent::remove:
      return "remove";
    case RunEvent::start:
      return "start";
    case RunEvent::succeeded:
      return "succeeded";
    case RunEvent::failed:
      return "failed";
    case RunEvent::stopped_for_pause:
      return "stopped_for_pause";
    case RunEvent::stopped_for_cancel:
      return "stopped_for_cancel";
    case RunEvent::stopped_for_shutdown:
      return "stopped_for_shutdown";
    case RunEvent::restarted:
      return "restarted";
    case RunEvent::results_lost:
      return "results_lost";
    case RunEvent::case_unreadable:
      return "case_unreadable";
  }
  return "unknown";
}

std::optional<RunTransition> next(RunState state, RunEvent event) {
  for (const Row& row : kTable) {
    if (row.from == state && row.event == event) return RunTransition{row.to, row.effect};
  }
  return std::nullopt;
}

}  // namespace riser::server

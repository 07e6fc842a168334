#pragma once

// The life of a run (docs/design.md section 3.4) as one transition table: next(state, event) says
// where an event takes a run and what the manager must do about it, or that the event conflicts
// with the state. The run manager carries the answer out and keeps no transition of its own.
//
//   queued -> running -> succeeded | failed | cancelled (terminal: nothing leaves them)
//   queued | running -> paused -> queued (resume) ...
// Pause and cancel of a running run only ask it to stop at its next step boundary; the run
// reports how it stopped, and that report is the transition.

#include <optional>
#include <string_view>

namespace riser::server {

enum class RunState { queued, running, paused, succeeded, failed, cancelled };
inline constexpr RunState kRunStates[] = {RunState::queued, RunState::running,
                                          RunState::paused, RunState::succeeded,
                                          RunState::failed, RunState::cancelled};

std::string_view state_name(RunState state);
std::optional<RunState> state_named(std::string_view name);
bool is_terminal(RunState state);

enum class RunEvent {
  pause,   // a client's request
  resume,  // a client's request
  cancel,  // a client's request
  remove,  // a client's request (DELETE)
  start,   // a worker takes the run from the queue
  // How a started run ended its part; the three "stopped" ones are a stop at a step boundary
  // with a checkpoint, asked for by a pause, a cancel or the daemon's shutdown.
  succeeded,
  failed,
  stopped_for_pause,
  stopped_for_cancel,
  stopped_for_shutdown,
  // At start, for each run the registry holds.
  restarted,        // the daemon started again
  results_lost,     // its run directory is gone
  case_unreadable,  // its case no longer validates
};

std::string_view event_name(RunEvent event);

// What the manager does besides setting the new state.
enum class RunEffect {
  none,
  enter_queue,  // and wake a worker
  leave_queue,
  ask_to_stop_for_pause,  // the running run stops at its next step
  ask_to_stop_for_cancel,
  withdraw_pause_request,  // a resume before the pause took effect
  remove_run,              // its registry row, then its directory
};

struct RunTransition {
  RunState to;
  RunEffect effect = RunEffect::none;
};

// Where `event` takes a run in `state`; nullopt when the event conflicts with the state (an API
// 409, or for the run's own events a broken invariant).
std::optional<RunTransition> next(RunState state, RunEvent event);

}  // namespace riser::server
